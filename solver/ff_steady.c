#include "ff_steady.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ff_clock.h"
#include "ff_geom.h"
#include "ff_parts.h"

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

/* ---- Newton on the steady equations (ff_steady.h) ------------------- */

#define NEWTON_CONTRACT 0.5 /* chord: refresh J when a correction shrinks
                               by less than this                          */
#define NEWTON_HALVINGS 2   /* damping below 1/4: Newton is far outside
                               its basin; pseudo-time, the globalisation,
                               takes over (measured: the tension-free edge
                               of ci_fig3a lambda = 1 needed 1/16 on the
                               coarse mesh and converged to another state,
                               V 3.3e-3 off pseudo-time's)               */

/* The state Newton starts from, restored when it fails. */
typedef struct {
    double *x, *v, *rho, *rho_old, Vf, c[2];
    ff_diag diag;
} saved_state;

static int save_state(const ff_sim *sim, saved_state *st, ff_err *err)
{
    size_t nn = (size_t)sim->mesh.nn;
    st->x = malloc(sizeof(double) * 2 * nn);
    st->v = malloc(sizeof(double) * 2 * nn);
    st->rho = malloc(sizeof(double) * nn);
    st->rho_old = malloc(sizeof(double) * nn);
    if (!st->x || !st->v || !st->rho || !st->rho_old)
        return ff_err_set(err, FF_ENOMEM, "steady newton: out of memory");
    memcpy(st->x, sim->mesh.x, sizeof(double) * 2 * nn);
    memcpy(st->v, sim->v, sizeof(double) * 2 * nn);
    memcpy(st->rho, sim->rho, sizeof(double) * nn);
    memcpy(st->rho_old, sim->rho_old, sizeof(double) * nn);
    st->Vf = sim->Vf;
    st->c[0] = sim->coupled.c[0];
    st->c[1] = sim->coupled.c[1];
    st->diag = sim->diag;
    return FF_OK;
}

static void restore_state(ff_sim *sim, const saved_state *st)
{
    size_t nn = (size_t)sim->mesh.nn;
    memcpy(sim->mesh.x, st->x, sizeof(double) * 2 * nn);
    memcpy(sim->v, st->v, sizeof(double) * 2 * nn);
    memcpy(sim->rho, st->rho, sizeof(double) * nn);
    memcpy(sim->rho_old, st->rho_old, sizeof(double) * nn);
    sim->Vf = st->Vf;
    sim->coupled.c[0] = st->c[0];
    sim->coupled.c[1] = st->c[1];
    sim->diag = st->diag;
}

static void free_state(saved_state *st)
{
    free(st->x); free(st->v); free(st->rho); free(st->rho_old);
}


/* the iterate zt (whose positions ff_coupled_place gives) taken as the
 * state; W its frame velocity */
static int commit(ff_sim *sim, const double *zt, double W[2], ff_err *err)
{
    ff_mesh *m = &sim->mesh;
    int nn = m->nn, G = FF_ZB * nn;
    FF_TRY(ff_coupled_place(sim, 0.0, zt, sim->x_new, sim->u, err));
    memcpy(m->x, sim->x_new, sizeof(double) * 2 * (size_t)nn);
    for (int i = 0; i < nn; i++) {
        sim->v[2 * i] = zt[FF_ZB * i];
        sim->v[2 * i + 1] = zt[FF_ZB * i + 1];
        sim->rho[i] = zt[FF_ZB * i + 2];
    }
    W[0] = zt[G];
    W[1] = zt[G + 1];
    sim->Vf = W[1];
    return FF_OK;
}

/* the scales of the corrections and residuals at the current state */
typedef struct {
    double vmax, rmean, radius, Vs, rate;
    double *ml; /* nn: lumped mass of the nodes */
} nscale;

static void scales(const ff_sim *sim, const double W[2], nscale *sc)
{
    const ff_mesh *m = &sim->mesh;
    const ff_scene *s = sim->scene;
    double ctr[2], area = ff_geom_area(m, m->x, ctr);
    sc->vmax = s->v_floor;
    for (int i = 0; i < 2 * m->nn; i++) sc->vmax = fmax(sc->vmax, fabs(sim->v[i]));
    sc->rmean = sim->coupled.mass0 / area;
    sc->radius = sqrt(area / M_PI);
    sc->Vs = fmax(hypot(W[0], W[1]), s->st_V_floor);
    sc->rate = s->st_rate_time;
    memset(sc->ml, 0, sizeof(double) * (size_t)m->nn);
    for (int t = 0; t < m->nt; t++) {
        double A = ff_geom_tri_area(m, m->x, t) / 3.0;
        for (int a = 0; a < 3; a++) sc->ml[m->tri[3 * t + a]] += A;
    }
}

/* a correction's size, every unknown over its scale (max norm) */
static double size_of(const ff_sim *sim, const nscale *sc, const double *dz)
{
    int nn = sim->mesh.nn, G = FF_ZB * nn;
    double e = 0;
    for (int i = 0; i < nn; i++) {
        const double *d = dz + FF_ZB * i;
        e = fmax(e, fmax(fabs(d[0]), fabs(d[1])) / sc->vmax);
        e = fmax(e, fabs(d[2]) / sc->rmean);
        e = fmax(e, fmax(fabs(d[3]), fabs(d[4])) / sc->radius);
    }
    e = fmax(e, fmax(fabs(dz[G]), fabs(dz[G + 1])) / sc->Vs);
    return fmax(e, fmax(fabs(dz[G + 2]), fabs(dz[G + 3])) / sc->radius);
}

/* the relative steady residuals r[3] (tol_rho, tol_shape, tol_V) from the
 * residual F at the current state (field rows in sim->coupled.Fp) and the
 * correction dz solved from it, the correction's parts times q: the
 * distance to the solution of an iteration contracting by theta is
 * theta / (1 - theta) times its last correction */
static void newton_residuals(const ff_sim *sim, const nscale *sc,
                             const double *F, const double *dz, double q,
                             double r[3])
{
    const ff_mesh *m = &sim->mesh;
    int nn = m->nn, G = FF_ZB * nn;
    const double *F3 = sim->coupled.Fp;
    double rr = 0, rs = 0, drho = 0, dv = 0, dy = 0;
    for (int i = 0; i < nn; i++) {
        rr = fmax(rr, fabs(F3[3 * i + 2]) / (sc->ml[i] * sc->rmean));
        drho = fmax(drho, fabs(dz[FF_ZB * i + 2]));
        dv = fmax(dv, fmax(fabs(dz[FF_ZB * i]), fabs(dz[FF_ZB * i + 1])));
    }
    for (int k = 0; k < m->nb; k++) {
        int i = m->bnd[k];
        rs = fmax(rs, fabs(F[FF_ZB * i + 3])); /* y = 0: (v - W) . n */
        dy = fmax(dy, hypot(dz[FF_ZB * i + 3], dz[FF_ZB * i + 4]));
    }
    r[0] = fmax(rr, q * drho / sc->rmean / sc->rate);
    r[1] = fmax(rs, q * dy / sc->rate) / sc->radius;
    r[2] = q * fmax(fabs(dz[G + 1]) / sc->Vs, dv / sc->vmax) / sc->rate;
}

/* residual and (refresh) Jacobian with its factorisation at z */
static int newton_matrix(ff_sim *sim, const double *z, double *F, ff_err *err)
{
    FF_TRY(ff_coupled_residual(sim, 0.0, z, F, err));
    FF_TRY(ff_coupled_jacobian(sim, 0.0, z, err));
    return ff_lu_factor(&sim->coupled.lu, &sim->coupled.J, err);
}

/* Newton from the current state; FF_ENUM (err set) when it fails, the
 * state then being whatever the last iterate left (the caller restores). */
static int newton_iterate(ff_sim *sim, ff_steady_report *rep, ff_err *err)
{
    const ff_scene *s = sim->scene;
    const ff_mesh *m = &sim->mesh;
    int nn = m->nn;
    size_t nz = (size_t)FF_ZB * nn + 4;
    double *z = sim->it.z, *dz = sim->it.dz, *F = sim->it.F, *zt = sim->it.gz;
    double *Ft = malloc(sizeof(double) * nz), *dzt = malloc(sizeof(double) * nz);
    nscale sc;
    sc.ml = malloc(sizeof(double) * (size_t)nn);
    int rc = FF_OK;
    if (!Ft || !dzt || !sc.ml) {
        rc = ff_err_set(err, FF_ENOMEM, "steady newton: out of memory");
        goto done;
    }
    double W[2] = {0.0, sim->Vf};
    sim->coupled.mass0 = ff_coupled_mass(m, m->x, sim->rho);
    ff_coupled_state_z(sim, W, z);
    if ((rc = newton_matrix(sim, z, F, err))) goto done;
    int fresh = 1;
    double theta_fresh = 0; /* contraction of the last step on a fresh J */
    double theta_last = 0;  /* of the last step                          */
    if ((rc = ff_lu_solve(&sim->coupled.lu, &sim->coupled.J, F, dz, err))) goto done;
    for (int it = 1;; it++) {
        scales(sim, W, &sc);
        double r[3], e = size_of(sim, &sc, dz);
        double q = theta_last < 1 ? fmax(1.0, theta_last / (1.0 - theta_last)) : HUGE_VAL;
        newton_residuals(sim, &sc, F, dz, q, r);
        rep->res_rho = r[0];
        rep->res_shape = r[1];
        rep->res_V = r[2];
        if (sim->verbose)
            fprintf(stderr, "steady newton: it %2d |dz| %.2e V %.9e res_rho %.2e "
                    "res_shape %.2e res_V %.2e%s\n", it, e, W[1], r[0], r[1], r[2],
                    fresh ? " (new matrix)" : "");
        if (!isfinite(e)) {
            rc = ff_err_set(err, FF_ENUM, "correction not finite at iteration %d", it);
            goto done;
        }
        if (r[0] <= s->st_tol_rho && r[1] <= s->st_tol_shape && r[2] <= s->st_tol_V) {
            /* the last correction, below tolerance, taken */
            for (size_t i = 0; i < nz; i++) zt[i] = z[i] - dz[i];
            rc = commit(sim, zt, W, err);
            rep->newton_iters = it;
            goto done;
        }
        if (it > s->st_newton_max) {
            rc = ff_err_set(err, FF_ENUM, "no convergence in steady.newton_max = "
                            "%d iterations (residuals rho %.2e shape %.2e V %.2e)",
                            s->st_newton_max, r[0], r[1], r[2]);
            goto done;
        }
        /* damped step: the simplified correction at the trial point must
         * shrink (natural monotonicity); with a stale matrix a failure
         * refreshes it first */
        double lambda = 1.0, theta = 0;
        for (int half = 0;;) {
            for (size_t i = 0; i < nz; i++) zt[i] = z[i] - lambda * dz[i];
            ff_err e2 = {0, ""};
            int r2 = ff_coupled_residual(sim, 0.0, zt, Ft, &e2);
            if (r2 == FF_OK)
                r2 = ff_lu_solve(&sim->coupled.lu, &sim->coupled.J, Ft, dzt, &e2);
            if (r2 && r2 != FF_ENUM) { *err = e2; rc = r2; goto done; }
            theta = r2 ? HUGE_VAL : size_of(sim, &sc, dzt) / e;
            if (theta < 1.0 - lambda / 4) break;
            if (!fresh) {
                if ((rc = newton_matrix(sim, z, F, err))) goto done;
                if ((rc = ff_lu_solve(&sim->coupled.lu, &sim->coupled.J, F, dz, err))) goto done;
                fresh = 1;
                e = size_of(sim, &sc, dz);
                lambda = 1.0;
                continue;
            }
            if (++half > NEWTON_HALVINGS) {
                rc = ff_err_set(err, FF_ENUM, "damping failed at iteration %d "
                                "(%s)", it, r2 ? e2.msg : "no decrease of the "
                                "correction");
                goto done;
            }
            lambda *= 0.5;
            sim->diag.backtracks++;
            if (sim->verbose)
                fprintf(stderr, "steady newton: damping %g (theta %.2f)\n", lambda, theta);
        }
        if ((rc = commit(sim, zt, W, err))) goto done;
        ff_coupled_state_z(sim, W, z);
        if ((rc = ff_coupled_residual(sim, 0.0, z, F, err))) goto done;
        if (fresh) theta_fresh = theta;
        fresh = 0;
        theta_last = theta;
        /* the chord contracts poorly: a new matrix, unless a fresh one
         * contracted no better (an inexact Jacobian, e.g. the band law's
         * distance to the edge: refreshing would not help) */
        if (theta > fmax(NEWTON_CONTRACT, fmin(0.9, 1.1 * theta_fresh))) {
            if ((rc = ff_coupled_jacobian(sim, 0.0, z, err))) goto done;
            if ((rc = ff_lu_factor(&sim->coupled.lu, &sim->coupled.J, err))) goto done;
            fresh = 1;
        }
        if ((rc = ff_lu_solve(&sim->coupled.lu, &sim->coupled.J, F, dz, err))) goto done;
        rep->newton_iters = it;
    }
done:
    free(Ft); free(dzt); free(sc.ml);
    return rc;
}

/* Newton from the current state into rep; FF_OK with rep->converged = 0
 * (the start restored, rep->newton_reason) when it fails numerically. */
static int run_newton(ff_sim *sim, ff_steady_report *rep, ff_err *err)
{
    double t0 = ff_clock_now();
    long f0 = ff_sim_factorizations(sim);
    if (sim->scene->solver != FF_SOLVER_COUPLED)
        return ff_err_set(err, FF_EINPUT, "steady.method = newton needs "
                          "time.solver = coupled");
    saved_state st;
    memset(&st, 0, sizeof st);
    int rc = save_state(sim, &st, err);
    if (!rc) {
        ff_err e = {0, ""};
        rc = newton_iterate(sim, rep, &e);
        if (rc == FF_ENUM) {
            snprintf(rep->newton_reason, sizeof rep->newton_reason, "%s", e.msg);
            restore_state(sim, &st);
            rc = FF_OK;
        } else if (rc) {
            *err = e;
        } else {
            rep->converged = 1;
            rep->newton = 1;
            memcpy(sim->rho_old, sim->rho, sizeof(double) * (size_t)sim->mesh.nn);
            ff_sim_recentre(sim);
            ff_diag_compute(sim, sim->rho, 0.0);
            sim->Vf = sim->diag.V;
        }
    }
    free_state(&st);
    rep->steps += rep->newton_iters;
    rep->iters += rep->newton_iters;
    rep->factorizations += ff_sim_factorizations(sim) - f0;
    rep->wall += ff_clock_now() - t0;
    return rc;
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
    const ff_scene *s = sim->scene;
    double theta_phys = sim->flux_theta;
    sim->flux_theta = s->st_flux == FF_FLUX_NEW ? 1.0 : 0.5;
    int newton = s->st_method == FF_STEADY_NEWTON ||
                 (s->st_method == FF_STEADY_AUTO && o && o->warm &&
                  s->solver == FF_SOLVER_COUPLED);
    int rc = FF_OK;
    ff_steady_report nr;
    memset(&nr, 0, sizeof nr);
    if (newton) {
        rc = run_newton(sim, &nr, err);
        if (rc || nr.converged || s->st_method == FF_STEADY_NEWTON) {
            if (!rc && !nr.converged)
                snprintf(nr.reason, sizeof nr.reason, "newton: %s", nr.newton_reason);
            *rep = nr;
            sim->flux_theta = theta_phys;
            return rc;
        }
        if (sim->verbose)
            fprintf(stderr, "steady: newton failed (%s); pseudo-time from the "
                    "same start\n", nr.newton_reason);
    }
    rc = run_steps(sim, o, rep, err);
    if (newton) { /* the failed Newton's work counted with the fallback's */
        rep->newton_failed = 1;
        snprintf(rep->newton_reason, sizeof rep->newton_reason, "%s", nr.newton_reason);
        rep->newton_iters = nr.newton_iters;
        rep->iters += nr.iters;
        rep->factorizations += nr.factorizations;
        rep->wall += nr.wall;
    }
    sim->flux_theta = theta_phys;
    return rc;
}
