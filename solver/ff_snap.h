/* ff_snap: the fields of one state written for pictures and movies -- the
 * sweep snapshots (/CURVE/snap_KKKK, ffsweep), the transient frames
 * (/frames/frame_KKKK, ffsim; names in ff_names.h), the final state
 * (/final) and a checkpoint's state (/checkpoint) share this layout:
 *   x (nn x 2), tri (nt x 3), bnd (nb)   the mesh (ff_h5_write_mesh)
 *   v (nn x 2)     velocity in the lab frame
 *   rho (nn)       density
 *   f_fr (nn x 2)  friction traction f_fr(v_i; x_i, rho_i) at the nodes
 *   eta_t (nn)     tangent friction coefficient d|f_fr|/d|v| at the nodes
 *                  (eta itself for the linear laws, eta(x) when patterned)
 *   v0 (nn x 2)    self-propulsion velocity (propelled law only)
 *   view/          the same fields as viewers want them (the XDMF sidecar
 *                  points at these, ff_xdmf.h): density_rel (nn) =
 *                  rho / rho*, and every vector field padded to nn x 3 with
 *                  a zero third component (ParaView orients glyphs only by
 *                  3-component arrays): velocity, velocity_cluster_frame
 *                  (v - V e_y), friction_traction, v0
 *   attributes     t, V, E, Yc, rho_star, and what a restart needs
 *                  (ff_state.h): step, Vf (frame velocity: the last V),
 *                  origin_x, origin_y (origin of the edge nodes' rays of the
 *                  coupled step), R_ref (radius of the disk meshed at the
 *                  start: the reference mesh is that disk)
 * The callers add their own attributes (value, best, converged, param). */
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
