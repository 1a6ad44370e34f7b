/* ff_steady: steady translating states by pseudo-transient continuation.
 *
 * Backward-Euler steps (ff_step.c) in the frame that follows the cluster,
 * dt growing by a factor while steps converge and shrinking on a rejected
 * step, until the steady residuals are below tolerance.  With backward
 * Euler the change per unit time over a step is the steady residual at the
 * new state, whatever dt, so the stopping test measures distance from the
 * steady equations, not the step size.  steady.control chooses how dt
 * grows after an accepted step (fixed factor, or by the residual's fall,
 * ff_steady.c). */
#ifndef FF_STEADY_H
#define FF_STEADY_H

#include "ff_sim.h"

typedef struct {
    int converged;     /* 1 when all residuals met their tolerances        */
    char reason[256];  /* why not, for a point that did not converge       */
    long steps;        /* accepted steps                                   */
    long rejected;     /* rejected steps (dt reduced)                      */
    long iters;        /* iterations summed over accepted steps            */
    long factorizations; /* CHOLMOD numeric factorisations                 */
    double wall;       /* seconds                                          */
    double res_rho, res_shape, res_V; /* final residuals (relative)        */
    double dt_last;
    int fell_back;     /* the first step (opts dt0 above steady.dt0) was
                          rejected and the solve went on with the ramp     */
} ff_steady_report;

/* Continue sim to a steady state with the scene's [steady] settings.
 * The pseudo-time path works in the comoving frame: after every step the
 * mesh is translated back to put its centroid at the origin (ff_sim_recentre),
 * so positions in a steady run are relative to the cluster, not the lab.
 * Returns FF_OK also when it does not converge (rep->converged = 0 and
 * rep->reason say why); an error code only for failures of the machinery. */
int ff_steady_solve(ff_sim *sim, ff_steady_report *rep, ff_err *err);

/* Called after every accepted pseudo-time step with the report so far and
 * the step dt_next the driver will try next; a nonzero return stops the
 * solve with that status (checkpoints, ffsim). */
typedef int (*ff_steady_hook)(void *ctx, ff_sim *sim,
                              const ff_steady_report *rep, double dt_next,
                              ff_err *err);

typedef struct {
    double dt0;          /* first pseudo-time step; 0: steady.dt0.  Above
                            steady.dt0 and rejected, the next is dt0       */
    ff_steady_hook hook; /* NULL: none                                     */
    void *ctx;
} ff_steady_opts;

/* ff_steady_solve with options (NULL: the defaults). */
int ff_steady_run(ff_sim *sim, const ff_steady_opts *o, ff_steady_report *rep,
                  ff_err *err);

#endif
