/* ff_parts: what the modules of one simulation share -- the assemblies
 * (ff_assemble.c), the coupled step's equations (ff_coupled.c), the edge
 * load, the friction point data (ff_fpoint.c), the SPD step's mesh motion
 * (ff_motion.c), the step's iteration state (ff_step.c) and the rest
 * radius (ff_init.c).  Programs need only ff_sim.h; tests of one piece
 * include this. */
#ifndef FF_PARTS_H
#define FF_PARTS_H

#include "ff_sim.h"

/* The iteration state for nz unknowns, Anderson depth `depth`. */
int ff_iter_init(ff_iter *it, size_t nz, int depth, ff_err *err);
void ff_iter_free(ff_iter *it);

/* alpha = 0 rest state: R* with g(1/R*^2) = -(1-lambda) nu / R* + lambda F0
 * (for the tension edge with p = 3/2 the cubic R*^3 + nu R*^2 - 1 = 0). */
int ff_rest_radius(const ff_scene *s, double *R_star, ff_err *err);

/* Velocity step on node positions x with density rho (ff_assemble.c):
 * residual R(v) (2 nn) for nodal pressure g_new and edge load load_new,
 * and, if with_matrix, the iteration matrix into sim->vel.K. */
int ff_assemble_velocity(ff_sim *sim, const double *x, const double *rho,
                         double dt, const double *v, const double *g_new,
                         const double *load_new, double *R, int with_matrix,
                         ff_err *err);

/* The coupled step (ff_coupled.c; layout of z and the rows there), its
 * rows scaled so that they are affine in s = 1/dt: s = 1/dt is the
 * backward-Euler step of length dt, s = 0 the steady equations in the
 * cluster's frame (the mass row, mass sim->coupled.mass0, replacing the
 * density row of node sim->coupled.mass_node).  Residual F (FF_ZB nn + 4) at z, leaving x_new, u,
 * the field rows (in sim->coupled.Fp), the nodal pressure and the edge
 * load of z in sim->vel. */
int ff_coupled_residual(ff_sim *sim, double s, const double *z, double *F,
                        ff_err *err);
/* The whole Jacobian at the z of the last ff_coupled_residual into
 * sim->coupled.J. */
int ff_coupled_jacobian(ff_sim *sim, double s, const double *z, ff_err *err);
/* Positions in the comoving frame X = x + y and mesh velocity
 * u = W + s y of z; FF_ENUM if a triangle inverts. */
int ff_coupled_place(ff_sim *sim, double s, const double *z, double *x_new,
                     double *u, ff_err *err);
/* Momentum and density rows (3 nn, interleaved) at v, rho on positions x
 * with mesh velocity u and activity profile centre and extent YcLy. */
int ff_coupled_fields(ff_sim *sim, double s, const double *v,
                      const double *rho, const double *x, const double *u,
                      const double YcLy[2], double *F, ff_err *err);
/* z of the current state (no displacement, y = 0): v, rho per node, the
 * frame velocity W, Yc = C_y(x), Ly = L_y(x, Yc). */
void ff_coupled_state_z(const ff_sim *sim, const double W[2], double *z);
/* Mass sum_T int_T rho dA on positions x (P1 rho: |T| times the mean). */
double ff_coupled_mass(const ff_mesh *m, const double *x, const double *rho);
/* The coupled step's workspace sim->coupled (once per mesh): rays, rings
 * and colours on the reference mesh, and for time.solver = coupled the
 * pattern of J and its LU set-up (ff_coupled_free in ff_coupled.h). */
int ff_coupled_init(ff_sim *sim, ff_err *err);

/* Fixed-geometry part of the coupled Jacobian into sim->coupled.J
 * (ff_assemble.c). */
int ff_assemble_coupled(ff_sim *sim, double s, const double *v,
                        const double *rho, const double *x_new,
                        const double *u, ff_err *err);

/* Edge load on the edge with node positions x: for each node, the discrete
 * sum_e gamma_e t_e . (w_b - w_a) - int_e F n . w ds (2 nn). */
void ff_edge_load(const ff_sim *sim, const double *x, double *load);
/* Same with the centre Yc and extent Ly of the activity profile given. */
void ff_edge_load_at(const ff_sim *sim, const double *x, double Yc, double Ly,
                     double *load);

/* Density matrix s M(x_new) - C(x_flux, v - u) (+ CIP; x_flux:
 * ff_flux_point) into sim->dens.D and right-hand side s M(x_old) rho_old
 * into b: the step's rows divided by dt, s = 1/dt (s = 0: steady). */
void ff_assemble_density(ff_sim *sim, double s, const double *x_old,
                         const double *x_new, const double *v, const double *u,
                         const double *rho_old, double *b);

/* Mesh velocity u (2 nn) for the velocity v (ff_motion.c). */
int ff_motion_velocity(ff_sim *sim, double dt, const double *v, double *u,
                       ff_err *err);

/* What the friction law needs of the positions x and nodal density rho
 * before it is evaluated (ff_fpoint.c): the nodal distance to the edge
 * (patterned, propelled) and the recovered nodal density gradient
 * (propelled). */
void ff_fpoint_prepare(ff_sim *sim, const double *x, const double *rho);

/* The friction law's data at barycentric coordinates l of triangle tn
 * (node positions x, nodal density rho), after ff_fpoint_prepare: the
 * density gradient is the recovered field's or, for recover = 0, the
 * element's. */
void ff_fpoint_at(const ff_sim *sim, const double *x, const double *rho,
                  const int *tn, const double l[3], ff_fpoint *p);

#endif
