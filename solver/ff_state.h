/* ff_state: a saved state read back from a result file, to start a run
 * from it: scene key time.init = FILE.h5 or FILE.h5:/GROUP.
 *
 * GROUP is any group of the snapshot layout (ff_snap.h): the state of a
 * checkpoint file (/checkpoint), the end of an ffsim run (/final), a frame
 * (/frames/frame_KKKK) or a sweep snapshot (/CURVE/snap_KKKK).  Without
 * GROUP: /checkpoint if the file has one, else /final.
 *
 * What a state is: node positions x, velocity v, density rho on the mesh
 * tri, bnd, and the time t.  What makes a restarted transient run repeat
 * the uninterrupted one to roundoff, when present (ff_snap.h attributes):
 * step (the step counter: frames and series rows fall on the same steps),
 * Vf (frame velocity of the next step's mesh motion and its translation
 * guess), origin_x, origin_y (origin of the coupled step's edge rays) and
 * R_ref (radius of the disk meshed at the start: the harmonic extension
 * of the mesh motion is posed on that reference disk, so a restart meshes
 * the same disk and checks that it gets the same triangulation).
 * A steady checkpoint also has dt_next, the pseudo-time step about to be
 * taken. */
#ifndef FF_STATE_H
#define FF_STATE_H

#include "ff_sim.h"

typedef struct {
    char file[512];  /* the HDF5 file                                     */
    char group[256]; /* the group read, "/checkpoint"                      */
    int nn, nt, nb;
    double *x, *v, *rho; /* 2 nn, 2 nn, nn                                 */
    int *tri, *bnd;      /* 3 nt, nb                                       */
    double t;
    long step;           /* 0 when absent                                  */
    double Vf, origin[2], R_ref, dt_next; /* NAN when absent               */
} ff_state;

/* Split spec "FILE.h5[:/GROUP]" into file and group (group "" when not
 * given); FF_EINPUT if a part is too long. */
int ff_state_spec(const char *spec, char *file, size_t nfile, char *group,
                  size_t ngroup, ff_err *err);

/* Read the state named by spec; errors name the file and group. */
int ff_state_read(ff_state *st, const char *spec, ff_err *err);

/* Put st into sim, whose mesh was meshed for it (radius st->R_ref):
 * FF_EINPUT, naming what differs, unless the triangulation (node, triangle
 * and edge-node counts, every triangle and the edge loop) is the same. */
int ff_state_apply(ff_sim *sim, const ff_state *st, ff_err *err);

void ff_state_free(ff_state *st);

/* The checkpoint file of the result out: OUT.h5 -> OUT.ckpt.h5 (".ckpt.h5"
 * appended to a name that does not end in .h5). */
int ff_state_checkpoint_name(const char *out, char *buf, size_t n, ff_err *err);

#endif
