/* ff_snap: the fields of one state written for pictures and movies -- the
 * sweep snapshots (/CURVE/snap_K, ffsweep) and the transient frames
 * (/frames/frame_K, ffsim) share this layout:
 *   x (nn x 2), tri (nt x 3), bnd (nb)   the mesh (ff_h5_write_mesh)
 *   v (nn x 2)     velocity in the lab frame
 *   rho (nn)       density
 *   f_fr (nn x 2)  friction traction f_fr(v_i; x_i, rho_i) at the nodes
 *   eta_t (nn)     tangent friction coefficient d|f_fr|/d|v| at the nodes
 *                  (eta itself for the linear laws, eta(x) when patterned)
 *   v0 (nn x 2)    self-propulsion velocity (propelled law only)
 *   attributes     t, V, E, Yc, rho_star
 * The callers add their own attributes (value, best, converged, step). */
#ifndef FF_SNAP_H
#define FF_SNAP_H

#include "ff_h5.h"
#include "ff_sim.h"

/* Nodal friction traction f (2 nn), tangent coefficient eta_t (nn) and
 * self-propulsion velocity v0 (2 nn, left untouched by laws without one)
 * of the current state. */
void ff_snap_friction(ff_sim *sim, double *f, double *eta_t, double *v0);

/* Write the fields and attributes above into group. */
int ff_snap_write(ff_h5 *h, const char *group, ff_sim *sim, ff_err *err);

#endif
