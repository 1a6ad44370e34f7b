/* ff_steady: steady translating states by pseudo-transient continuation,
 * or by Newton on the steady equations (steady.method).
 *
 * Backward-Euler steps (ff_step.c) in the frame that follows the cluster,
 * dt growing by a factor while steps converge and shrinking on a rejected
 * step, until the steady residuals are below tolerance.  With backward
 * Euler the change per unit time over a step is the steady residual at the
 * new state, whatever dt, so the stopping test measures distance from the
 * steady equations, not the step size.  steady.control chooses how dt
 * grows after an accepted step (fixed factor, or by the residual's fall,
 * ff_steady.c).
 *
 * Newton (steady.method = newton, or auto from a warm start): the steady
 * travelling-wave equations are the coupled step's rows (ff_coupled.c) at
 * s = 1/dt = 0, in the cluster's frame:
 *   momentum      R_v(v, rho, X; Yc, Ly) = 0                (2 per node)
 *   density       -C(X, v - W) rho + CIP rho = 0, one interior node's row
 *                 (the nearest the centroid) replaced by
 *                 the mass condition sum_T int_T rho dA(X) = N, N the mass
 *                 of the starting state                     (1 per node)
 *   edge node k   (v_k - W) . N_k(X) = 0, on its ray; interior: L y = 0
 *   phase         C(X) = c (area centroid fixed), Yc = C_y(X),
 *                 Ly = L_y(X, Yc)
 * unknowns v, rho, y (X = x + y) per node and the frame velocity W, Yc,
 * Ly.  Each correction is taken into the state (the mesh moved to X, the
 * CIP weights and |N^n| from it), so the lagged quantities of the step
 * rows are those of the converged state at convergence.  The iteration is
 * a chord method with the exact Jacobian: refreshed (and refactorised)
 * when the simplified correction at the new iterate shrinks by less than
 * NEWTON_CONTRACT (and than a fresh matrix last did), or when a full
 * correction does not decrease it, before damping; damped by halving
 * (natural monotonicity test, Deuflhard) when the correction grows at a
 * fresh Jacobian or the mesh inverts.  Newton fails (the start restored)
 * when a step needs damping below 2^-NEWTON_HALVINGS (it is far outside
 * its basin) or after steady.newton_max iterations.
 * Converged when max |d rho/dt| / mean rho (the density rows over their
 * lumped mass), the normal edge speed in the frame over the radius, and
 * the last correction (|d rho| / mean rho, |d W_y| / |W| and
 * max |dv| / max |v|, each over steady.rate_time, and times
 * max(1, theta / (1 - theta)), theta the last contraction: the distance to
 * the solution) meet tol_rho, tol_shape, tol_V. */
#ifndef FF_STEADY_H
#define FF_STEADY_H

#include "ff_sim.h"

typedef struct {
    int converged;     /* 1 when all residuals met their tolerances        */
    char reason[256];  /* why not, for a point that did not converge       */
    long steps;        /* accepted steps (Newton: its iterations)          */
    long rejected;     /* rejected steps (dt reduced)                      */
    long iters;        /* iterations summed over accepted steps            */
    long factorizations; /* CHOLMOD numeric factorisations                 */
    double wall;       /* seconds                                          */
    double res_rho, res_shape, res_V; /* final residuals (relative)        */
    double dt_last;    /* last pseudo-time step; 0 for a Newton state      */
    int fell_back;     /* the first step (opts dt0 above steady.dt0) was
                          rejected and the solve went on with the ramp     */
    int newton;        /* the path that produced the state: 1 Newton on the
                          steady equations, 0 pseudo-time steps            */
    int newton_failed; /* Newton was tried, failed (its reason in
                          newton_reason) and pseudo-time went on from the
                          same start; its iterations and factorisations
                          are in the counts                                */
    long newton_iters; /* Newton iterations (in iters too)                 */
    char newton_reason[200];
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
    int warm;            /* the start is a steady state of a neighbouring
                            point or a saved state: steady.method = auto
                            takes Newton                                   */
} ff_steady_opts;

/* ff_steady_solve with options (NULL: the defaults). */
int ff_steady_run(ff_sim *sim, const ff_steady_opts *o, ff_steady_report *rep,
                  ff_err *err);

#endif
