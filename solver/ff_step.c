/* ff_step: one backward-Euler time step, t -> t + dt (the drivers:
 * ff_steady.c, pseudo-time; ff_sim_advance below, physical time).
 *
 * Coupled step (default): Newton on the equations of ff_coupled.c, whose
 * unknowns are the new velocity, density and node positions; a step is
 * implicit in the pressure, the edge load, the density and the edge shape
 * (kinematic condition on the new edge), so it is stable for large dt and
 * its steady states do not depend on dt.  SPD step (time.solver = spd):
 * a velocity-only iteration with the SPD matrix of ff_assemble_velocity,
 * the mesh moved by ff_motion_velocity.  A step that does not converge,
 * inverts a triangle or makes the density non-positive is rejected and the
 * state left as before. */
#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ff_clock.h"
#include "ff_geom.h"
#include "ff_parts.h"

#define BACKTRACK_MAX 12
#define REFRESH_RATE 0.5

/* x_new and rho_new that follow from the velocity v over dt: with the
 * positions of the coupled iterate z, or with ff_motion_velocity (z NULL). */
static int advance_state(ff_sim *sim, double dt, const double *v,
                         const double *z, ff_err *err)
{
    const ff_mesh *m = &sim->mesh;
    double t0 = ff_clock_now();
    if (z) {
        FF_TRY(ff_coupled_place(sim, 1.0 / dt, z, sim->x_new, sim->u, err));
    } else {
        FF_TRY(ff_motion_velocity(sim, dt, v, sim->u, err));
        for (int i = 0; i < 2 * m->nn; i++) sim->x_new[i] = m->x[i] + dt * sim->u[i];
        for (int t = 0; t < m->nt; t++)
            if (!(ff_geom_tri_area(m, sim->x_new, t) > 0))
                return ff_err_set(err, FF_ENUM, "triangle %d inverted by the "
                                  "mesh motion", t);
    }
    double t1 = ff_clock_now();
    ff_assemble_density(sim, 1.0 / dt, m->x, sim->x_new, v, sim->u, sim->rho,
                        sim->dens.b);
    FF_TRY(ff_density_solve(&sim->dens, sim->rho_new, err));
    for (int i = 0; i < m->nn; i++)
        if (!(sim->rho_new[i] > 0) || !isfinite(sim->rho_new[i]))
            return ff_err_set(err, FF_ENUM, "density %g at node %d (%g, %g) "
                              "not positive", sim->rho_new[i], i,
                              sim->x_new[2 * i], sim->x_new[2 * i + 1]);
    sim->time.mesh += t1 - t0;
    sim->time.density += ff_clock_now() - t1;
    return FF_OK;
}

/* Coupled iteration on z (ff_coupled.c: velocity, density and displacement
 * per node; frame velocity W, Yc, Ly; s = 1/dt), converged iterate left in
 * sim->it.gz: Newton with the matrix refreshed on the first iteration,
 * every time.refactor iterations and when the chord stalls,
 * Anderson-accelerated; ends with the exact density solve for the
 * converged velocity and positions, so N is conserved to roundoff. */
#define STAGNATION 40

int ff_iter_init(ff_iter *it, size_t nz, int depth, ff_err *err)
{
    memset(it, 0, sizeof *it);
    it->z = calloc(nz, sizeof(double));
    it->gz = calloc(nz, sizeof(double));
    it->dz = calloc(nz, sizeof(double));
    it->F = calloc(nz, sizeof(double));
    it->z_ok = calloc(nz, sizeof(double));
    if (!it->z || !it->gz || !it->dz || !it->F || !it->z_ok)
        return ff_err_set(err, FF_ENOMEM, "ff_iter_init: out of memory");
    return ff_accel_init(&it->accel, (int)nz, depth, err);
}

void ff_iter_free(ff_iter *it)
{
    free(it->z); free(it->gz); free(it->dz); free(it->F); free(it->z_ok);
    ff_accel_free(&it->accel);
    memset(it, 0, sizeof *it);
}

static int iterate_coupled(ff_sim *sim, double dt, double *vk, ff_err *err)
{
    const ff_mesh *m = &sim->mesh;
    size_t nn = (size_t)m->nn, G = FF_ZB * nn;
    size_t nz = G + 4;
    const ff_scene *s = sim->scene;
    double *z = sim->it.z, *gz = sim->it.gz, *dz = sim->it.dz, *F = sim->it.F;
    const double sinv = 1.0 / dt;
    /* the state, no displacement; frame velocity guess: the last V
     * (comoving: the centroid does not translate) */
    const double W0[2] = {0.0, sim->Vf};
    ff_coupled_state_z(sim, W0, z);
    double *z_ok = sim->it.z_ok, e_prev = HUGE_VAL, e_anchor = HUGE_VAL;
    int last_refresh = 0, stalled = 0, it_anchor = 0;
    ff_accel_reset(&sim->it.accel, (int)nz);
    for (int it = 1; it <= s->iter_max; it++) {
        /* an iterate that inverts the mesh or empties a node is pulled back
         * towards the last admissible one (halving), history forgotten */
        double t0 = ff_clock_now();
        int rc = ff_coupled_residual(sim, sinv, z, F, err);
        for (int half = 0; rc == FF_ENUM && it > 1 && half < BACKTRACK_MAX; half++) {
            for (size_t i = 0; i < nz; i++) z[i] = 0.5 * (z[i] + z_ok[i]);
            if (sim->verbose > 1) fprintf(stderr, "  backtrack %d at iteration %d: %s\n", half, it, err->msg);
            ff_accel_reset(&sim->it.accel, (int)nz);
            sim->diag.backtracks++;
            rc = ff_coupled_residual(sim, sinv, z, F, err);
        }
        if (rc) {
            char where[48];
            snprintf(where, sizeof where, "iteration %d", it);
            return ff_err_prefix(err, where);
        }
        memcpy(z_ok, z, nz * sizeof *z);
        /* the matrix is refreshed on the first iteration, every
         * time.refactor iterations, and whenever the last update shrank by
         * less than REFRESH_RATE (the chord iteration has lost its
         * contraction, e.g. a stick-slip step that leaves the stick
         * branch) */
        int refresh = it == 1 || it - last_refresh >= s->refactor || stalled;
        if (refresh) {
            FF_TRY(ff_coupled_jacobian(sim, sinv, z, err));
            last_refresh = it;
        }
        double t2 = ff_clock_now();
        if (refresh) FF_TRY(ff_lu_factor(&sim->coupled.lu, &sim->coupled.J, err));
        double t3 = ff_clock_now();
        FF_TRY(ff_lu_solve(&sim->coupled.lu, &sim->coupled.J, F, dz, err));
        sim->time.assemble += t2 - t0;
        sim->time.factor += t3 - t2;
        sim->time.solve += ff_clock_now() - t3;
        double nv = 0, ndv = 0, nr = 0, ndr = 0, ndx = 0, xmax = 0;
        for (size_t i = 0; i < nz; i++) gz[i] = z[i] - dz[i];
        for (size_t i = 0; i < nn; i++) {
            const double *g = gz + FF_ZB * i, *d = dz + FF_ZB * i;
            nv = fmax(nv, fmax(fabs(g[0]), fabs(g[1])));
            ndv = fmax(ndv, fmax(fabs(d[0]), fabs(d[1])));
            nr = fmax(nr, fabs(g[2]));
            ndr = fmax(ndr, fabs(d[2]));
            ndx = fmax(ndx, fmax(fabs(d[3]), fabs(d[4])));
            xmax = fmax(xmax, fmax(fabs(sim->x_new[2 * i]), fabs(sim->x_new[2 * i + 1])));
        }
        /* the translation dt W against the displacements */
        for (int q = 0; q < 4; q++) ndx = fmax(ndx, (q < 2 ? dt : 1.0) * fabs(dz[G + q]));
        if (!isfinite(ndv + ndr + ndx))
            return ff_err_set(err, FF_ENUM, "iterate not finite at iteration %d", it);
        sim->diag.iters = it;
        double e = fmax(ndv / (nv + s->v_floor), ndr / nr);
        stalled = it > last_refresh + 1 && e > REFRESH_RATE * e_prev;
        e_prev = e;
        /* a step whose update has not halved in STAGNATION iterations
         * (with fresh matrices meanwhile) will not reach tol_step within
         * iter_max: reaching 1e-10 from 1 in 200 iterations halves the
         * update every 6 iterations on average.  It fails now, so that a
         * rejected pseudo-time step costs tens of iterations, not
         * iter_max. */
        if (e < 0.5 * e_anchor) {
            e_anchor = e;
            it_anchor = it;
        }
        if (it - it_anchor >= STAGNATION && it < s->iter_max)
            return ff_err_set(err, FF_ENUM, "no convergence: the update did not "
                              "halve in %d iterations (iteration %d, relative "
                              "update %.2e)", STAGNATION, it, e);
        if (sim->verbose > 2)
            fprintf(stderr, "    it %d |dv| %.3e/%.3e |drho| %.3e |dx| %.3e%s\n",
                    it, ndv, nv, ndr, ndx, refresh ? " (new matrix)" : "");
        /* displacements against dt times the velocity tolerance, with a
         * floor at the roundoff of the coordinates */
        if (ndv <= s->tol_step * nv + s->v_floor && ndr <= s->tol_step * nr &&
            ndx <= dt * (s->tol_step * nv + s->v_floor) + 64 * DBL_EPSILON * xmax) {
            for (size_t i = 0; i < nn; i++) {
                vk[2 * i] = gz[FF_ZB * i];
                vk[2 * i + 1] = gz[FF_ZB * i + 1];
            }
            return advance_state(sim, dt, vk, gz, err);
        }
        ff_accel_update(&sim->it.accel, z, gz);
    }
    return ff_err_set(err, FF_ENUM, "no convergence in %d iterations "
                      "(time.iter_max)", s->iter_max);
}

/* Velocity-only iteration with the SPD matrix (CHOLMOD): x^{n+1} and
 * rho^{n+1} follow from each iterate; leaves v in vk. */
static int iterate(ff_sim *sim, double dt, double *vk, ff_err *err)
{
    size_t nn = (size_t)sim->mesh.nn;
    double *g = sim->vel.g, *load = sim->vel.load, *R = sim->vel.R, *gk = sim->it.gz;
    const ff_scene *s = sim->scene;
    memcpy(vk, sim->v, 2 * nn * sizeof *vk);
    ff_accel_reset(&sim->it.accel, 2 * (int)nn);
    for (int it = 1; it <= s->iter_max; it++) {
        FF_TRY(advance_state(sim, dt, vk, NULL, err));
        ff_edge_load(sim, sim->x_new, load);
        for (size_t i = 0; i < nn; i++) g[i] = ff_eos_g(&sim->eos, sim->rho_new[i]);
        int with_matrix = it == 1 || !sim->friction.linear;
        double t0 = ff_clock_now();
        FF_TRY(ff_assemble_velocity(sim, sim->x_new, sim->rho_new, dt, vk, g,
                                    load, R, with_matrix, err));
        double t1 = ff_clock_now();
        if (with_matrix) FF_TRY(ff_chol_factor(&sim->vel.chol, &sim->vel.K, err));
        double t2 = ff_clock_now();
        FF_TRY(ff_chol_solve(&sim->vel.chol, R, R, err));
        sim->time.assemble += t1 - t0;
        sim->time.factor += t2 - t1;
        sim->time.solve += ff_clock_now() - t2;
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
        ff_accel_update(&sim->it.accel, vk, gk);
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
    if (sim->scene->solver == FF_SOLVER_COUPLED)
        /* the comoving step's positions translated by dt W into the lab */
        for (int c = 0; c < 2; c++) {
            double sig = dt * sim->it.gz[FF_ZB * nn + c];
            sim->coupled.c[c] += sig;
            for (size_t i = 0; i < nn; i++) sim->x_new[2 * i + c] += sig;
        }
    memcpy(sim->rho_old, sim->rho, nn * sizeof(double));
    memcpy(m->x, sim->x_new, 2 * nn * sizeof(double));
    memcpy(sim->rho, sim->rho_new, nn * sizeof(double));
    memcpy(sim->v, vk, 2 * nn * sizeof(double));
    sim->t += dt;
    sim->dt_prev = dt;
    sim->step++;
    double t0 = ff_clock_now();
    ff_diag_compute(sim, sim->rho_old, dt);
    sim->time.diag += ff_clock_now() - t0;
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

void ff_sim_recentre(ff_sim *sim)
{
    ff_mesh *m = &sim->mesh;
    double ctr[2];
    ff_geom_area(m, m->x, ctr);
    for (int i = 0; i < m->nn; i++)
        for (int c = 0; c < 2; c++) m->x[2 * i + c] -= ctr[c];
    sim->coupled.c[0] -= ctr[0];
    sim->coupled.c[1] -= ctr[1];
    sim->diag.Xc -= ctr[0];
    sim->diag.Yc -= ctr[1];
}
