/* ff_xdmf: the XDMF sidecar of a result file, so that ParaView and VisIt
 * open it in one step (File > Open OUT.xdmf; the FEniCS convention: the
 * light XML describes the grids, the heavy arrays stay in the HDF5 file
 * and are referenced by path).
 *
 * Format: XDMF 3 ("XDMF Model and Format", xdmf.org): one Domain holding
 * one Grid of GridType Collection, CollectionType Spatial, named after the
 * file (ParaView 5.11's Xdmf3 reader keeps only the first of several top-
 * level grids when one is a temporal collection); in it each
 * snapshot-layout group of the file (ff_snap.h) is a Uniform Grid with a
 * Triangle Topology (tri, nt x 3, 0-based) and an XY Geometry (x, nn x 2);
 * a group of such groups is a Collection of CollectionType Temporal: the
 * frames /frames/frame_KKKK with Time t, a curve's snapshots
 * /CURVE/snap_KKKK with Time = the swept value (its key named in the
 * collection's Name and in an Information element), the curve's best
 * snapshot as a grid of its own.  Node-centred Attributes carry the names
 * of the movies' .vtu series (figures/vtk.c): density (rho), density /
 * rho* (view/density_rel), velocity, velocity_cluster_frame,
 * friction_traction, v0 (view/, padded to 3 components), eta_t; Grid-
 * centred Attributes (ParaView: field data) carry t, V, E, rho_star and,
 * where present, value, step, converged, best, inline.  Every DataItem
 * states the dimensions and number type read from the dataset it names,
 * as FILE.h5:/path with FILE.h5 the result file's base name (the sidecar
 * sits beside it).  A grid with a Time shows at that time only: /final at
 * its t beside the last frame, a curve's best snapshot at its value. */
#ifndef FF_XDMF_H
#define FF_XDMF_H

#include <stddef.h>

#include "ff_err.h"

/* The sidecar of h5: OUT.h5 -> OUT.xdmf (".xdmf" appended to a name that
 * does not end in .h5); FF_EINPUT if it does not fit in n bytes. */
int ff_xdmf_name(const char *h5, char *buf, size_t n, ff_err *err);

/* Write the sidecar of the complete HDF5 file h5 (read back, so every
 * reference names an existing dataset of the stated shape), under a
 * temporary name renamed into place.  A file with no snapshot-layout group
 * (a sweep without snapshots: its curves are 1-D arrays, nothing for a
 * mesh viewer) gets none, and a sidecar of that name is removed. */
int ff_xdmf_write(const char *h5, ff_err *err);

#endif
