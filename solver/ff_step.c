/* ff_step: one backward-Euler time step, t -> t + dt.
 *
 * Unknowns: the velocity v on the mesh x^n, the new positions x^{n+1} and
 * the new density rho^{n+1}.  Given an iterate v^k:
 *   x^k   = x^n + dt u(v^k)                       mesh motion (ff_motion.c)
 *   rho^k : (M(x^k) - dt C(x^{n+1/2}, v^k - u)) rho^k = M(x^n) rho^n
 *   v^{k+1} = v^k - K^{-1} R(v^k; g(rho^k), L(x^k))  (ff_assemble.c)
 * until max|v^{k+1} - v^k| <= tol max|v| + v_floor.  K is factorised once per step
 * (and per iteration for a nonlinear friction law, making the iteration a
 * Newton iteration in the friction).  The converged step is implicit in the
 * pressure, the edge load and the density, so it is stable for large dt
 * and its steady states do not depend on dt.  A step that does not
 * converge, inverts a triangle or makes the density non-positive is
 * rejected and the state left as before. */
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

/* x_new and rho_new that follow from the velocity v over dt. */
static int advance_state(ff_sim *sim, double dt, const double *v, ff_err *err)
{
    const ff_mesh *m = &sim->mesh;
    ff_mesh mk = *m;
    mk.x = sim->x_new;
    double t0 = now();
    FF_TRY(ff_mesh_velocity(sim, dt, v, sim->u, err));
    for (int i = 0; i < 2 * m->nn; i++) sim->x_new[i] = m->x[i] + dt * sim->u[i];
    for (int t = 0; t < m->nt; t++)
        if (!(ff_mesh_tri_area(&mk, t) > 0))
            return ff_err_set(err, FF_ENUM, "triangle %d inverted by the mesh "
                              "motion", t);
    double t1 = now();
    double *b = sim->work + 9 * (size_t)m->nn;
    ff_assemble_density(sim, dt, m->x, sim->x_new, v, sim->u, sim->rho, b);
    FF_TRY(ff_lu_factor(&sim->lu, &sim->D, err));
    FF_TRY(ff_lu_solve(&sim->lu, &sim->D, b, sim->rho_new, err));
    for (int i = 0; i < m->nn; i++)
        if (!(sim->rho_new[i] > 0) || !isfinite(sim->rho_new[i]))
            return ff_err_set(err, FF_ENUM, "density %g at node %d (%g, %g) "
                              "not positive", sim->rho_new[i], i,
                              sim->x_new[2 * i], sim->x_new[2 * i + 1]);
    sim->time.mesh += t1 - t0;
    sim->time.density += now() - t1;
    return FF_OK;
}

/* The step's fixed-point / Newton iteration; leaves v in vk. */
static int iterate(ff_sim *sim, double dt, double *vk, ff_err *err)
{
    size_t nn = (size_t)sim->mesh.nn;
    double *g = sim->work, *load = sim->work + nn, *R = sim->work + 3 * nn;
    const ff_scene *s = sim->scene;
    memcpy(vk, sim->v, 2 * nn * sizeof *vk);
    for (int it = 1; it <= s->iter_max; it++) {
        FF_TRY(advance_state(sim, dt, vk, err));
        ff_edge_load(sim, sim->x_new, load);
        for (size_t i = 0; i < nn; i++) g[i] = ff_eos_g(&sim->eos, sim->rho_new[i]);
        int with_matrix = it == 1 || !sim->friction.linear;
        double t0 = now();
        FF_TRY(ff_assemble_velocity(sim, dt, vk, g, load, R, with_matrix, err));
        double t1 = now();
        if (with_matrix) FF_TRY(ff_chol_factor(&sim->chol, &sim->K, err));
        double t2 = now();
        FF_TRY(ff_chol_solve(&sim->chol, R, R, err));
        sim->time.assemble += t1 - t0;
        sim->time.factor += t2 - t1;
        sim->time.solve += now() - t2;
        double nv = 0, nd = 0;
        for (size_t i = 0; i < 2 * nn; i++) {
            vk[i] -= R[i];
            nv = fmax(nv, fabs(vk[i]));
            nd = fmax(nd, fabs(R[i]));
        }
        if (!isfinite(nd))
            return ff_err_set(err, FF_ENUM, "velocity not finite at iteration "
                              "%d", it);
        sim->diag.iters = it;
        if (nd <= s->tol_step * nv + s->v_floor)
            return advance_state(sim, dt, vk, err);
    }
    return ff_err_set(err, FF_ENUM, "no convergence in %d iterations "
                      "(time.iter_max)", s->iter_max);
}

int ff_sim_step(ff_sim *sim, double dt, ff_err *err)
{
    ff_mesh *m = &sim->mesh;
    size_t nn = (size_t)m->nn;
    double *vk = sim->work + 6 * nn;
    int rc = iterate(sim, dt, vk, err);
    if (rc) {
        char where[80];
        snprintf(where, sizeof where, "step %ld (t = %g, dt = %g)",
                 sim->step + 1, sim->t, dt);
        return ff_err_prefix(err, where);
    }
    memcpy(sim->x_old, m->x, 2 * nn * sizeof(double));
    memcpy(sim->rho_old, sim->rho, nn * sizeof(double));
    memcpy(m->x, sim->x_new, 2 * nn * sizeof(double));
    memcpy(sim->rho, sim->rho_new, nn * sizeof(double));
    memcpy(sim->v, vk, 2 * nn * sizeof(double));
    sim->t += dt;
    sim->dt_prev = dt;
    sim->step++;
    double t0 = now();
    ff_diag_compute(sim, sim->x_old, sim->rho_old, dt);
    sim->time.diag += now() - t0;
    sim->Vf = sim->diag.V;
    return FF_OK;
}
