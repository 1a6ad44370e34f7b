/* ff_step: one time step, t -> t + dt.
 *
 *  1. Extrapolate the pressure and the edge load from the last two steps,
 *       g_pred = g^n + r (g^n - g^{n-1}),   L_pred = L^n + r (L^n - L^{n-1}),
 *     r = dt / dt_prev (0 on the first step); together with the implicit
 *     terms of ff_assemble.c this is implicit Euler for the elastic and
 *     capillary responses to first order, and exact at a steady state.
 *  2. Newton on the velocity residual (one iteration for linear friction),
 *     each iteration one CHOLMOD numeric factorisation.
 *  3. Mesh velocity u (ff_motion.c); x^{n+1} = x^n + dt u, checked for
 *     inverted triangles.
 *  4. Density: (M^{n+1} - dt C^{n+1/2}) rho^{n+1} = M^n rho^n (UMFPACK).
 *  5. Observables; the frame velocity becomes the new V.
 * A failed step restores the state it started from. */
#include <math.h>
#include <string.h>
#include <time.h>

#include "ff_sim.h"

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

#define NEWTON_MAX 50
#define NEWTON_TOL 1e-12

static int velocity_solve(ff_sim *sim, double dt, double *v, ff_err *err)
{
    size_t nn = (size_t)sim->mesh.nn;
    double r = (sim->step > 0 && sim->dt_prev > 0) ? dt / sim->dt_prev : 0.0;
    double *g_pred = sim->work, *load_pred = sim->work + nn;
    double *R = sim->work + 3 * nn, *dv = sim->work + 5 * nn;
    ff_edge_load(sim, sim->load);
    for (size_t i = 0; i < nn; i++) {
        double g = ff_eos_g(&sim->eos, sim->rho[i]);
        g_pred[i] = g + r * (g - sim->g_prev[i]);
    }
    for (size_t i = 0; i < 2 * nn; i++)
        load_pred[i] = sim->load[i] + r * (sim->load[i] - sim->load_prev[i]);
    memcpy(v, sim->v, 2 * nn * sizeof *v);

    for (int it = 1; it <= NEWTON_MAX; it++) {
        double t0 = now();
        FF_TRY(ff_assemble_velocity(sim, dt, v, g_pred, load_pred, R, err));
        double t1 = now();
        FF_TRY(ff_chol_factor(&sim->chol, &sim->K, err));
        double t2 = now();
        FF_TRY(ff_chol_solve(&sim->chol, R, dv, err));
        double t3 = now();
        sim->time.assemble += t1 - t0;
        sim->time.factor += t2 - t1;
        sim->time.solve += t3 - t2;
        double nv = 0, nd = 0;
        for (size_t i = 0; i < 2 * nn; i++) {
            v[i] -= dv[i];
            nv = fmax(nv, fabs(v[i]));
            nd = fmax(nd, fabs(dv[i]));
        }
        if (!isfinite(nd))
            return ff_err_set(err, FF_ENUM, "velocity not finite after "
                              "Newton iteration %d", it);
        sim->diag.newton = it;
        if (sim->friction.linear || nd <= NEWTON_TOL * (nv + 1e-300))
            return FF_OK;
    }
    return ff_err_set(err, FF_ENUM, "Newton did not converge in %d "
                      "iterations", NEWTON_MAX);
}

static int move_mesh(ff_sim *sim, double dt, const double *v, ff_err *err)
{
    ff_mesh *m = &sim->mesh;
    FF_TRY(ff_mesh_velocity(sim, dt, v, sim->u, err));
    for (int i = 0; i < 2 * m->nn; i++) m->x[i] = sim->x_old[i] + dt * sim->u[i];
    for (int t = 0; t < m->nt; t++)
        if (!(ff_mesh_tri_area(m, t) > 0))
            return ff_err_set(err, FF_ENUM, "triangle %d inverted by the mesh "
                              "motion (dt = %g too large?)", t, dt);
    return FF_OK;
}

static int density_solve(ff_sim *sim, double dt, ff_err *err)
{
    ff_mesh *m = &sim->mesh;
    double *b = sim->work;
    ff_assemble_density(sim, dt, sim->x_old, m->x, sim->rho_old, b);
    FF_TRY(ff_lu_factor(&sim->lu, &sim->D, err));
    FF_TRY(ff_lu_solve(&sim->lu, &sim->D, b, sim->rho, err));
    for (int i = 0; i < m->nn; i++)
        if (!(sim->rho[i] > 0) || !isfinite(sim->rho[i]))
            return ff_err_set(err, FF_ENUM, "density %g at node %d (%g, %g) "
                              "not positive", sim->rho[i], i, m->x[2 * i],
                              m->x[2 * i + 1]);
    return FF_OK;
}

int ff_sim_step(ff_sim *sim, double dt, ff_err *err)
{
    ff_mesh *m = &sim->mesh;
    size_t nn = (size_t)m->nn;
    double *v_old = sim->work + 8 * nn; /* 2 nn, kept to undo the step */
    memcpy(sim->x_old, m->x, 2 * nn * sizeof(double));
    memcpy(sim->rho_old, sim->rho, nn * sizeof(double));
    memcpy(v_old, sim->v, 2 * nn * sizeof(double));
    double *v_new = sim->u; /* u is free until the mesh moves */
    char where[64];
    snprintf(where, sizeof where, "step %ld (t = %g)", sim->step + 1, sim->t);

    int rc = velocity_solve(sim, dt, v_new, err);
    if (!rc) {
        memcpy(sim->v, v_new, 2 * nn * sizeof(double));
        double t0 = now();
        rc = move_mesh(sim, dt, sim->v, err);
        double t1 = now();
        if (!rc) rc = density_solve(sim, dt, err);
        sim->time.mesh += t1 - t0;
        sim->time.density += now() - t1;
    }
    if (rc) {
        memcpy(m->x, sim->x_old, 2 * nn * sizeof(double));
        memcpy(sim->rho, sim->rho_old, nn * sizeof(double));
        memcpy(sim->v, v_old, 2 * nn * sizeof(double));
        return ff_err_prefix(err, where);
    }
    for (size_t i = 0; i < nn; i++)
        sim->g_prev[i] = ff_eos_g(&sim->eos, sim->rho_old[i]);
    memcpy(sim->load_prev, sim->load, 2 * nn * sizeof(double));
    sim->t += dt;
    sim->dt_prev = dt;
    sim->step++;
    double t0 = now();
    ff_diag_compute(sim, sim->x_old, sim->rho_old, dt);
    sim->time.diag += now() - t0;
    sim->Vf = sim->diag.V;
    return FF_OK;
}
