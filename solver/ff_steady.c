#include "ff_steady.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ff_clock.h"

/* Relative residuals of the state after a step: density change per unit
 * time over mean density, normal edge speed in the cluster frame over the
 * radius, |dV/dt| over |V| (V at least v_floor).  The two rates count a
 * step longer than T = steady.rate_time as taken over T: at large dt a
 * step is a Newton step on the steady equations, and its change, not that
 * change over dt, measures the distance to the steady state. */
static void residuals(const ff_sim *sim, double r[3])
{
    const ff_diag *d = &sim->diag;
    double Vs = fmax(fabs(d->V), sim->scene->st_V_floor);
    double f = fmax(1.0, d->dt / sim->scene->st_rate_time);
    r[0] = d->res_rho * f;
    r[1] = d->res_shape / d->radius;
    r[2] = d->res_V / Vs * f;
}

/* The step after an accepted step dt (the one before it: dt_prev) with
 * relative residuals r.  fixed: growth dt.  ser (switched evolution
 * relaxation, Mulder and van Leer 1985): dt rho_{n-1} / rho_n, rho =
 * max_i r_i / tol_i, the factor held in [1, growth]; and a step larger
 * than the one before over which rho grew sets a ceiling dt_prev on every
 * later step (*ceil): dt settles at the last step that still contracted
 * the residual instead of cycling through larger ones.  An accepted step
 * never shrinks dt (the residual is a difference over dt: shrinking on
 * its rise would feed on roundoff).  Both capped by steady.dt_max. */
static double next_dt(const ff_scene *s, double dt, double dt_prev,
                      const double r[3], double *r_prev, double *ceil)
{
    double rn = fmax(r[0] / s->st_tol_rho,
                     fmax(r[1] / s->st_tol_shape, r[2] / s->st_tol_V));
    double q = s->st_growth;
    if (s->st_control == FF_CONTROL_SER && *r_prev > 0) {
        q = fmax(1.0, fmin(s->st_growth, *r_prev / rn));
        if (rn > *r_prev && dt > dt_prev) *ceil = fmin(*ceil, dt_prev);
    }
    *r_prev = rn;
    return fmin(fmin(dt * q, *ceil), s->st_dt_max);
}

int ff_steady_solve(ff_sim *sim, ff_steady_report *rep, ff_err *err)
{
    return ff_steady_run(sim, NULL, rep, err);
}

static int run_steps(ff_sim *sim, const ff_steady_opts *o,
                     ff_steady_report *rep, ff_err *err)
{
    const ff_scene *s = sim->scene;
    double t0 = ff_clock_now(), dt = o && o->dt0 > 0 ? o->dt0 : s->st_dt0;
    long f0 = ff_sim_factorizations(sim);
    double r_prev = 0;          /* last residual in tolerances, 0: none */
    double dt_ceil = HUGE_VAL;  /* steady.control = ser: learned ceiling */
    double dt_taken = 0;        /* the accepted step before this one      */
    memset(rep, 0, sizeof *rep);
    while (rep->steps < s->st_steps_max) {
        ff_err e = {0, ""};
        int rc = ff_sim_step(sim, dt, &e);
        if (rc == FF_ENUM) {
            if (sim->verbose)
                fprintf(stderr, "steady: reject dt = %.3g: %s\n", dt, e.msg);
            rep->rejected++;
            /* a large first step (a continuation point's) that fails: the
             * ramp from its start, not a chain of shrinks down to it */
            if (rep->steps == 0 && dt > s->st_dt0 && !rep->fell_back) {
                rep->fell_back = 1;
                dt = s->st_dt0;
                continue;
            }
            dt *= s->st_shrink;
            if (dt < s->st_dt_min) {
                snprintf(rep->reason, sizeof rep->reason,
                         "dt fell below steady.dt_min = %g after %ld "
                         "rejections; last: %s", s->st_dt_min, rep->rejected,
                         e.msg);
                break;
            }
            continue;
        }
        if (rc) {
            *err = e;
            return rc;
        }
        rep->steps++;
        rep->iters += sim->diag.iters;
        ff_sim_recentre(sim);
        double r[3];
        residuals(sim, r);
        rep->res_rho = r[0];
        rep->res_shape = r[1];
        rep->res_V = r[2];
        rep->dt_last = dt;
        if (sim->verbose)
            fprintf(stderr, "steady: step %3ld dt %9.3g iters %3d V %.9e "
                    "res_rho %.2e res_shape %.2e res_V %.2e (relative; tolerances "
                    "%.0e %.0e %.0e)\n", rep->steps, dt,
                    sim->diag.iters, sim->diag.V, r[0], r[1], r[2],
                    s->st_tol_rho, s->st_tol_shape, s->st_tol_V);
        if (r[0] <= s->st_tol_rho && r[1] <= s->st_tol_shape && r[2] <= s->st_tol_V) {
            rep->converged = 1;
            break;
        }
        double dt_next = next_dt(s, dt, dt_taken, r, &r_prev, &dt_ceil);
        dt_taken = dt;
        dt = dt_next;
        if (o && o->hook) {
            rep->factorizations = ff_sim_factorizations(sim) - f0;
            rep->wall = ff_clock_now() - t0;
            FF_TRY(o->hook(o->ctx, sim, rep, dt, err));
        }
    }
    if (!rep->converged && !rep->reason[0])
        snprintf(rep->reason, sizeof rep->reason, "steady.steps_max = %d steps "
                 "reached; residuals rho %.2e shape %.2e V %.2e", s->st_steps_max,
                 rep->res_rho, rep->res_shape, rep->res_V);
    rep->factorizations = ff_sim_factorizations(sim) - f0;
    rep->wall = ff_clock_now() - t0;
    return FF_OK;
}

/* The steps take the density flux on the new mesh (steady.flux_mesh =
 * new): at a steady state the old and new meshes differ by a translation,
 * so the steady equations are those of the mid-step flux; away from it the
 * mid-step flux makes the step map keep half of the old shape at any dt
 * (README, the steady driver).  Physical time's flux mesh is restored on
 * every return. */
int ff_steady_run(ff_sim *sim, const ff_steady_opts *o, ff_steady_report *rep,
                  ff_err *err)
{
    double theta_phys = sim->flux_theta;
    sim->flux_theta = sim->scene->st_flux == FF_FLUX_NEW ? 1.0 : 0.5;
    int rc = run_steps(sim, o, rep, err);
    sim->flux_theta = theta_phys;
    return rc;
}
