/* ff_newton: the velocity problem of one step at frozen geometry and
 * pressure, solved as the convex minimisation it is.
 *
 * On node positions x with nodal pressure g and edge load L, P1 velocity v
 * minimises the Rayleighian
 *     Pi(v) = 1/2 int 2 eps(v):eps(v) + int phi(v) + int g div v + L . v,
 * phi the friction law's dissipation potential (f_fr = -d phi/dv, convex).
 * grad Pi is the residual R of ff_assemble_velocity and its Hessian the
 * viscous matrix plus the friction tangent, symmetric positive definite
 * (CHOLMOD).  Newton's method with an Armijo backtracking line search on Pi
 * converges from any start for a convex phi, quadratically once the full
 * step is accepted.  Near the minimum Pi changes below its own roundoff
 * (by ~|R|^2): a step whose Armijo test fails only by that much is taken. */
#ifndef FF_NEWTON_H
#define FF_NEWTON_H

#include "ff_sim.h"

#define FF_NEWTON_TRACE 64

typedef struct {
    int iters;                    /* Newton iterations (factorisations)   */
    int halvings;                 /* line-search step halvings in all      */
    double res[FF_NEWTON_TRACE];  /* ||R||_2 before iteration k            */
    double step[FF_NEWTON_TRACE]; /* accepted line-search step of k        */
} ff_newton_report;

/* Pi(v) on positions x with nodal pressure g and edge load load, the
 * friction law prepared for x and sim->rho_new (ff_fpoint_prepare). */
double ff_newton_energy(ff_sim *sim, const double *x, const double *g,
                        const double *load, const double *v);

/* Minimise Pi from v (2 nn, overwritten by the minimiser) until
 * max|dv| <= tol max|v| + v_floor (the scene's time.tol_step, v_floor) in at
 * most time.iter_max iterations; rho is the nodal density the friction law
 * may use.  Fails with FF_ENUM and the iteration when it does not converge
 * or the line search stalls. */
int ff_newton_velocity(ff_sim *sim, const double *x, const double *rho,
                       const double *g, const double *load, double *v,
                       ff_newton_report *rep, ff_err *err);

#endif
