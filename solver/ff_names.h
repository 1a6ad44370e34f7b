/* ff_names: the names of the snapshot-layout groups (ff_snap.h), shared by
 * the writers (ffsim, ffsweep) and every reader (figures/, tests/).
 * Indices are zero-padded to four digits so that a listing by name (h5ls,
 * h5dump, h5py) is also the order of writing; the groups holding them
 * track creation order as well (ff_h5.c), which keeps that true past
 * 9999. */
#ifndef FF_NAMES_H
#define FF_NAMES_H

/* frame K of a transient run (ffsim, output.snapshot_every > 0) */
#define FF_FRAME_GROUP "/frames/frame_%04d"
/* snapshot K of curve NAME of a sweep (ffsweep), printf(NAME, K) */
#define FF_SNAP_GROUP "/%s/snap_%04d"

#endif
