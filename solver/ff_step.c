/* ff_step: one backward-Euler time step, t -> t + dt.
 *
 * Unknowns: the velocity v at the new positions x^{n+1} and the new
 * density rho^{n+1}.  Given an iterate v^k:
 *   x^k   = x^n + dt u(v^k)                       mesh motion (ff_motion.c)
 *   rho^k : (M(x^k) - dt C(x^n, v^k - u)) rho^k = M(x^n) rho^n
 *   v^{k+1} = v^k - K^{-1} R(v^k; g(rho^k), L(x^k))  (ff_assemble.c)
 * until max|v^{k+1} - v^k| <= tol max|v| + v_floor, the iterates
 * accelerated by Anderson mixing (ff_accel.c).  K is factorised once per step
 * (time.refactor), also for the stick-slip law: the chord iteration with
 * Anderson mixing took 12 factorisations and 2.8 s where Newton took 238
 * and 11.9 s for the same steady state (measured, v* = 1e-3, CI mesh).
 * The converged step is implicit in the pressure, the edge load and the
 * density, so it is stable for large dt and its steady states do not
 * depend on dt.  A step that does not
 * converge, inverts a triangle or makes the density non-positive is
 * rejected and the state left as before. */
#include <float.h>
#include <math.h>
#include <string.h>
#include <time.h>

#include "ff_sim.h"

#define BACKTRACK_MAX 12
#define REFRESH_RATE 0.5

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* x_new and rho_new that follow from the velocity v over dt: with the ray
 * displacements s and then the translation sigma (s[nb], s[nb + 1];
 * coupled step), or with ff_mesh_velocity (s NULL). */
static int advance_state(ff_sim *sim, double dt, const double *v,
                         const double *s, ff_err *err)
{
    const ff_mesh *m = &sim->mesh;
    double t0 = now();
    if (s) {
        FF_TRY(ff_rays_place(sim, dt, s, s + m->nb, sim->x_new, sim->u, err));
    } else {
        ff_mesh mk = *m;
        mk.x = sim->x_new;
        FF_TRY(ff_mesh_velocity(sim, dt, v, sim->u, err));
        for (int i = 0; i < 2 * m->nn; i++) sim->x_new[i] = m->x[i] + dt * sim->u[i];
        for (int t = 0; t < m->nt; t++)
            if (!(ff_mesh_tri_area(&mk, t) > 0))
                return ff_err_set(err, FF_ENUM, "triangle %d inverted by the "
                                  "mesh motion", t);
    }
    double t1 = now();
    double *b = sim->b_rho;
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

/* Velocity and density rows of the coupled residual (3 nn) at velocity v,
 * density rho, positions x and mesh velocity u; Yc and Ly of the activity
 * profile given when YcLy is not NULL (the Jacobian's differences). */
static int field_residual(ff_sim *sim, double dt, const double *v,
                          const double *rho, const double *x, const double *u,
                          const double *YcLy, double *F, ff_err *err)
{
    const ff_mesh *m = &sim->mesh;
    size_t nn = (size_t)m->nn;
    double *R = sim->R, *Rr = sim->R_rho, *b = sim->b_rho;
    if (YcLy) ff_edge_load_at(sim, x, YcLy[0], YcLy[1], sim->load);
    else ff_edge_load(sim, x, sim->load);
    for (size_t i = 0; i < nn; i++) sim->g_node[i] = ff_eos_g(&sim->eos, rho[i]);
    FF_TRY(ff_assemble_velocity(sim, x, rho, dt, v, sim->g_node, sim->load, R,
                                0, err));
    ff_assemble_density(sim, dt, m->x, x, v, u, sim->rho, b);
    ff_csc_mult(&sim->D, rho, Rr);
    for (size_t i = 0; i < nn; i++) {
        F[3 * i] = R[2 * i];
        F[3 * i + 1] = R[2 * i + 1];
        F[3 * i + 2] = Rr[i] - b[i];
    }
    return FF_OK;
}

int ff_coupled_residual(ff_sim *sim, double dt, const double *z, double *F,
                        ff_err *err)
{
    const ff_mesh *m = &sim->mesh;
    size_t nn = (size_t)m->nn;
    double *v = sim->v_step, *rho = sim->rho_new;
    for (size_t i = 0; i < nn; i++) {
        v[2 * i] = z[3 * i];
        v[2 * i + 1] = z[3 * i + 1];
        rho[i] = z[3 * i + 2];
    }
    double t0 = now();
    const double *sig = z + 3 * nn + m->nb;
    FF_TRY(ff_rays_place(sim, dt, z + 3 * nn, sig, sim->x_new, sim->u, err));
    for (size_t i = 0; i < nn; i++)
        if (!(rho[i] > 0))
            return ff_err_set(err, FF_ENUM, "density %g at node %zu not "
                              "positive", rho[i], i);
    double t1 = now();
    FF_TRY(field_residual(sim, dt, v, rho, sim->x_new, sim->u, NULL, F, err));
    ff_rays_kinematic(sim, dt, v, sim->x_new, F + 3 * nn);
    ff_rays_origin(sim, sim->x_new, sig, F + 3 * nn + m->nb);
    sim->time.mesh += t1 - t0;
    sim->time.assemble += now() - t1;
    return FF_OK;
}

/* Columns of the ray displacements s_k (and of sigma) in the velocity and
 * density rows of sim->J: one-sided differences of the field residual F0 (at sim->x_new,
 * sim->u), one residual per colour (the edge nodes of a colour are moved
 * together along their rays; their rings are disjoint).  The interior
 * nodes are held in place and Yc, Ly frozen: the harmonic extension's
 * response and the profile's global dependence on the shape are left out
 * of the matrix (they steer only the convergence rate). */
static int ray_columns(ff_sim *sim, double dt, const double *F0, ff_err *err)
{
    const ff_mesh *m = &sim->mesh;
    const ff_rays *ry = &sim->rays;
    int nn = m->nn, nb = m->nb;
    double eps = 1e-8 * sim->R_star;
    double YcLy[2], ctr[2], ymin, ymax;
    ff_mesh mx = *m;
    mx.x = sim->x_new;
    ff_mesh_area(&mx, ctr);
    YcLy[0] = ctr[1];
    YcLy[1] = ff_mesh_extent_y(&mx, &ymin, &ymax);
    for (int col = 0; col < ry->n_color; col++) {
        for (int k = 0; k < nb; k++)
            for (int c = 0; c < 2; c++)
                ry->db[2 * k + c] = ry->color[k] == col ? eps * ry->ray[2 * k + c] : 0.0;
        FF_TRY(ff_motion_extend(sim, ry->db, sim->up, err));
        for (int i = 0; i < 2 * nn; i++) {
            sim->xp[i] = sim->x_new[i] + sim->up[i];
            sim->up[i] = sim->u[i] + sim->up[i] / dt;
        }
        FF_TRY(field_residual(sim, dt, sim->v_step, sim->rho_new, sim->xp,
                              sim->up, YcLy, sim->Fp, err));
        for (int k = 0; k < nb; k++) {
            if (ry->color[k] != col) continue;
            for (int q = ry->ring_ptr[k]; q < ry->ring_ptr[k + 1]; q++) {
                int i = ry->ring[q];
                for (int c = 0; c < 3; c++) {
                    long e = ff_csc_find(&sim->J, 3 * i + c, 3 * nn + k);
                    /* a ring lists a node once per triangle: set, not add */
                    if (e >= 0) sim->J.x[e] = (sim->Fp[3 * i + c] - F0[3 * i + c]) / eps;
                }
            }
        }
    }
    /* sigma: a rigid translation of x^{n+1} (u moves with it); only the
     * density rows respond (ALE advection by the translation) */
    for (int c = 0; c < 2; c++) {
        for (int i = 0; i < nn; i++) {
            sim->xp[2 * i] = sim->x_new[2 * i] + (c == 0 ? eps : 0.0);
            sim->xp[2 * i + 1] = sim->x_new[2 * i + 1] + (c == 1 ? eps : 0.0);
            sim->up[2 * i] = sim->u[2 * i] + (c == 0 ? eps / dt : 0.0);
            sim->up[2 * i + 1] = sim->u[2 * i + 1] + (c == 1 ? eps / dt : 0.0);
        }
        FF_TRY(field_residual(sim, dt, sim->v_step, sim->rho_new, sim->xp,
                              sim->up, NULL, sim->Fp, err));
        for (int i = 0; i < nn; i++) {
            long e = ff_csc_find(&sim->J, 3 * i + 2, 3 * nn + nb + c);
            if (e >= 0) sim->J.x[e] = (sim->Fp[3 * i + 2] - F0[3 * i + 2]) / eps;
        }
    }
    return FF_OK;
}

int ff_coupled_jacobian(ff_sim *sim, double dt, const double *F, ff_err *err)
{
    FF_TRY(ff_assemble_coupled(sim, dt, sim->v_step, sim->rho_new, sim->x_new,
                               sim->u, err));
    return ray_columns(sim, dt, F, err);
}

/* Coupled iteration in z = (v, rho^{n+1} per node; s per edge node;
 * sigma), converged iterate left in sim->g_it:
 * Newton (or chord, refactorising every time.refactor iterations) on the
 * residual of ff_coupled_residual, Anderson-accelerated; ends with the
 * exact density solve for the converged v and s, so N is conserved to
 * roundoff. */
static int iterate_coupled(ff_sim *sim, double dt, double *vk, ff_err *err)
{
    size_t nn = (size_t)sim->mesh.nn, nb = (size_t)sim->mesh.nb;
    size_t nz = 3 * nn + nb + 2;
    const ff_scene *s = sim->scene;
    double *z = sim->v_it, *gz = sim->g_it, *dz = sim->dz, *F = sim->Fz;
    for (size_t i = 0; i < nn; i++) {
        z[3 * i] = sim->v[2 * i];
        z[3 * i + 1] = sim->v[2 * i + 1];
        z[3 * i + 2] = sim->rho[i];
    }
    for (size_t k = 0; k < nb; k++) z[3 * nn + k] = 0.0;
    z[3 * nn + nb] = 0.0;
    z[3 * nn + nb + 1] = dt * sim->Vf; /* translation guess: the last V */
    double *z_ok = sim->z_ok, e_prev = HUGE_VAL;
    int last_refresh = 0, stalled = 0;
    ff_accel_reset(&sim->accel, (int)nz);
    for (int it = 1; it <= s->iter_max; it++) {
        /* an iterate that inverts the mesh or empties a node is pulled back
         * towards the last admissible one (halving), history forgotten */
        int rc = ff_coupled_residual(sim, dt, z, F, err);
        for (int half = 0; rc == FF_ENUM && it > 1 && half < BACKTRACK_MAX; half++) {
            for (size_t i = 0; i < nz; i++) z[i] = 0.5 * (z[i] + z_ok[i]);
            if (sim->verbose > 1) fprintf(stderr, "  backtrack %d at iteration %d: %s\n", half, it, err->msg);
            ff_accel_reset(&sim->accel, (int)nz);
            sim->diag.backtracks++;
            rc = ff_coupled_residual(sim, dt, z, F, err);
        }
        if (rc) {
            char where[48];
            snprintf(where, sizeof where, "iteration %d", it);
            return ff_err_prefix(err, where);
        }
        memcpy(z_ok, z, nz * sizeof *z);
        double t1 = now();
        /* the matrix is refreshed on the first iteration, every
         * time.refactor iterations, and whenever the last update shrank by
         * less than REFRESH_RATE (the chord iteration has lost its
         * contraction, e.g. a stick-slip step that leaves the stick
         * branch) */
        int refresh = it == 1 || it - last_refresh >= s->refactor || stalled;
        if (refresh) {
            FF_TRY(ff_coupled_jacobian(sim, dt, F, err));
            last_refresh = it;
        }
        double t2 = now();
        if (refresh) FF_TRY(ff_lu_factor(&sim->lu_J, &sim->J, err));
        double t3 = now();
        FF_TRY(ff_lu_solve(&sim->lu_J, &sim->J, F, dz, err));
        sim->time.assemble += t2 - t1;
        sim->time.factor += t3 - t2;
        sim->time.solve += now() - t3;
        double nv = 0, ndv = 0, nr = 0, ndr = 0, nds = 0;
        for (size_t i = 0; i < nz; i++) gz[i] = z[i] - dz[i];
        for (size_t i = 0; i < nn; i++) {
            nv = fmax(nv, fmax(fabs(gz[3 * i]), fabs(gz[3 * i + 1])));
            ndv = fmax(ndv, fmax(fabs(dz[3 * i]), fabs(dz[3 * i + 1])));
            nr = fmax(nr, fabs(gz[3 * i + 2]));
            ndr = fmax(ndr, fabs(dz[3 * i + 2]));
        }
        double xmax = 0;
        nds = fmax(fabs(dz[3 * nn + nb]), fabs(dz[3 * nn + nb + 1]));
        for (size_t k = 0; k < nb; k++) {
            int i = sim->mesh.bnd[k];
            nds = fmax(nds, fabs(dz[3 * nn + k]));
            xmax = fmax(xmax, fmax(fabs(sim->x_new[2 * i]), fabs(sim->x_new[2 * i + 1])));
        }
        if (!isfinite(ndv + ndr + nds))
            return ff_err_set(err, FF_ENUM, "iterate not finite at iteration %d", it);
        sim->diag.iters = it;
        double e = fmax(ndv / (nv + s->v_floor), ndr / nr);
        stalled = it > last_refresh + 1 && e > REFRESH_RATE * e_prev;
        e_prev = e;
        if (sim->verbose > 2)
            fprintf(stderr, "    it %d |dv| %.3e/%.3e |drho| %.3e |ds| %.3e\n",
                    it, ndv, nv, ndr, nds);
        if (ndv <= s->tol_step * nv + s->v_floor && ndr <= s->tol_step * nr &&
            nds <= dt * (s->tol_step * nv + s->v_floor) + 64 * DBL_EPSILON * xmax) {
            for (size_t i = 0; i < nn; i++) {
                vk[2 * i] = gz[3 * i];
                vk[2 * i + 1] = gz[3 * i + 1];
            }
            return advance_state(sim, dt, vk, gz + 3 * nn, err);
        }
        ff_accel_update(&sim->accel, z, gz);
    }
    return ff_err_set(err, FF_ENUM, "no convergence in %d iterations "
                      "(time.iter_max)", s->iter_max);
}

/* Velocity-only iteration with the SPD matrix (CHOLMOD): x^{n+1} and
 * rho^{n+1} follow from each iterate; leaves v in vk. */
static int iterate(ff_sim *sim, double dt, double *vk, ff_err *err)
{
    size_t nn = (size_t)sim->mesh.nn;
    double *g = sim->g_node, *load = sim->load, *R = sim->R, *gk = sim->g_it;
    const ff_scene *s = sim->scene;
    memcpy(vk, sim->v, 2 * nn * sizeof *vk);
    ff_accel_reset(&sim->accel, 2 * (int)nn);
    for (int it = 1; it <= s->iter_max; it++) {
        FF_TRY(advance_state(sim, dt, vk, NULL, err));
        ff_edge_load(sim, sim->x_new, load);
        for (size_t i = 0; i < nn; i++) g[i] = ff_eos_g(&sim->eos, sim->rho_new[i]);
        int with_matrix = it == 1 || !sim->friction.linear;
        double t0 = now();
        FF_TRY(ff_assemble_velocity(sim, sim->x_new, sim->rho_new, dt, vk, g,
                                    load, R, with_matrix, err));
        double t1 = now();
        if (with_matrix) FF_TRY(ff_chol_factor(&sim->chol, &sim->K, err));
        double t2 = now();
        FF_TRY(ff_chol_solve(&sim->chol, R, R, err));
        sim->time.assemble += t1 - t0;
        sim->time.factor += t2 - t1;
        sim->time.solve += now() - t2;
        double nv = 0, nd = 0;
        for (size_t i = 0; i < 2 * nn; i++) {
            gk[i] = vk[i] - R[i];
            nv = fmax(nv, fabs(gk[i]));
            nd = fmax(nd, fabs(R[i]));
        }
        if (!isfinite(nd))
            return ff_err_set(err, FF_ENUM, "velocity not finite at iteration "
                              "%d", it);
        sim->diag.iters = it;
        if (nd <= s->tol_step * nv + s->v_floor) {
            memcpy(vk, gk, 2 * nn * sizeof *vk);
            return advance_state(sim, dt, vk, NULL, err);
        }
        ff_accel_update(&sim->accel, vk, gk);
    }
    return ff_err_set(err, FF_ENUM, "no convergence in %d iterations "
                      "(time.iter_max)", s->iter_max);
}

int ff_sim_step(ff_sim *sim, double dt, ff_err *err)
{
    ff_mesh *m = &sim->mesh;
    size_t nn = (size_t)m->nn;
    double *vk = sim->v_step;
    int rc = sim->scene->solver == FF_SOLVER_COUPLED ?
             iterate_coupled(sim, dt, vk, err) : iterate(sim, dt, vk, err);
    if (rc) {
        char where[80];
        snprintf(where, sizeof where, "step %ld (t = %g, dt = %g)",
                 sim->step + 1, sim->t, dt);
        return ff_err_prefix(err, where);
    }
    if (sim->scene->solver == FF_SOLVER_COUPLED) {
        sim->rays.c[0] += sim->g_it[3 * nn + m->nb];
        sim->rays.c[1] += sim->g_it[3 * nn + m->nb + 1];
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
    ff_diag_compute(sim, sim->rho_old, dt);
    sim->time.diag += now() - t0;
    sim->Vf = sim->diag.V;
    return FF_OK;
}

int ff_sim_advance(ff_sim *sim, double dt, int depth, ff_err *err)
{
    int rc = ff_sim_step(sim, dt, err);
    if (rc != FF_ENUM || depth <= 0) return rc;
    /* a step that fails numerically is retried as two half steps (the
     * state was left as before it); each half may split again */
    if (sim->verbose)
        fprintf(stderr, "ffsim: t = %g: dt = %g split in two: %s\n", sim->t, dt,
                err->msg);
    sim->diag.substeps++;
    FF_TRY(ff_sim_advance(sim, 0.5 * dt, depth - 1, err));
    return ff_sim_advance(sim, 0.5 * dt, depth - 1, err);
}
