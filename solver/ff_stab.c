/* ff_stab: the stability pencil of a steady state and its leading
 * eigenvalues (the equations in ff_stab.h). */
#include "ff_stab.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ff_cip.h"
#include "ff_clock.h"
#include "ff_eig.h"
#include "ff_parts.h"

void ff_stab_free(ff_stab_result *r)
{
    free(r->re); free(r->im); free(r->res);
    free(r->mode_rho); free(r->mode_y); free(r->mode_v);
    memset(r, 0, sizeof *r);
}

/* A matrix of J's pattern with its own values (p and i shared with J). */
static int like(const ff_csc *J, ff_csc *A, ff_err *err)
{
    *A = *J;
    A->x = calloc((size_t)J->p[J->n], sizeof(double));
    if (!A->x) return ff_err_set(err, FF_ENOMEM, "ff_stab: out of memory");
    return FF_OK;
}

/* J (s = 0) into J0, B = J(1) - J(0) with the mass row zeroed, at z */
static int pencil(ff_sim *sim, const double *z, double *F, ff_csc *J0,
                  ff_csc *B, ff_err *err)
{
    ff_csc *J = &sim->coupled.J;
    long nnz = J->p[J->n];
    FF_TRY(ff_coupled_residual(sim, 1.0, z, F, err));
    FF_TRY(ff_coupled_jacobian(sim, 1.0, z, err));
    memcpy(B->x, J->x, sizeof(double) * (size_t)nnz);
    FF_TRY(ff_coupled_residual(sim, 0.0, z, F, err));
    FF_TRY(ff_coupled_jacobian(sim, 0.0, z, err));
    memcpy(J0->x, J->x, sizeof(double) * (size_t)nnz);
    int mrow = FF_ZB * sim->coupled.mass_node + 2;
    for (int c = 0; c < B->n; c++)
        for (int k = B->p[c]; k < B->p[c + 1]; k++)
            B->x[k] = B->i[k] == mrow ? 0.0 : B->x[k] - J0->x[k];
    return FF_OK;
}

/* The density rows' CIP term, sum_e gamma |w_e| K_e(x) rho (ff_assemble.c,
 * cip_rows), takes its weight |w_e|, w_e = (v_a + v_b)/2 - V e_y at the
 * edge's ends, from the state the step starts from, and the coupled
 * Jacobian holds it fixed.  As a function of the state it varies with v
 * and the frame velocity: d/dv_{a,c} = d/dv_{b,c} = gamma w_c / (2 |w|)
 * K rho, d/dW_y = -gamma w_y / |w| K rho.  Added to J0 here, so that the
 * pencil is the linearisation of the equations with the weights at the
 * current state (their geometry K_e(x) is still held). */
static int cip_weights(ff_sim *sim, ff_csc *J0, ff_err *err)
{
    const ff_cip *c = &sim->cip;
    const double gamma = sim->scene->cip;
    int nn = sim->mesh.nn, G = FF_ZB * nn;
    if (!(gamma > 0)) return FF_OK;
    for (int e = 0; e < c->ne; e++) {
        const int *n = c->node + 4 * e;
        double w[2] = {0.5 * (sim->v[2 * n[0]] + sim->v[2 * n[1]]),
                       0.5 * (sim->v[2 * n[0] + 1] + sim->v[2 * n[1] + 1]) - sim->Vf};
        double wn = hypot(w[0], w[1]), K[4][4];
        if (!(wn > 0)) continue;
        ff_cip_edge(c, e, sim->mesh.x, K);
        for (int a = 0; a < 4; a++) {
            double kr = 0;
            for (int b = 0; b < 4; b++) kr += K[a][b] * sim->rho[n[b]];
            int row = FF_ZB * n[a] + 2;
            if (row == FF_ZB * sim->coupled.mass_node + 2) continue; /* the mass row */
            for (int end = 0; end < 2; end++)
                for (int q = 0; q < 2; q++) {
                    long k = ff_csc_find(J0, row, FF_ZB * n[end] + q);
                    if (k < 0)
                        return ff_err_set(err, FF_ENUM, "ff_stab: CIP weight entry "
                                          "(%d, %d) outside J's pattern", row,
                                          FF_ZB * n[end] + q);
                    J0->x[k] += gamma * w[q] / (2 * wn) * kr;
                }
            long k = ff_csc_find(J0, row, G + 1);
            if (k < 0)
                return ff_err_set(err, FF_ENUM, "ff_stab: CIP weight entry (%d, W_y) "
                                  "outside J's pattern", row);
            J0->x[k] -= gamma * w[1] / wn * kr;
        }
    }
    return FF_OK;
}

/* Sort the eigenvalues by decreasing real part (permutation in perm). */
static void order(const ff_eig_result *e, int *perm)
{
    for (int k = 0; k < e->nconv; k++) perm[k] = k;
    for (int a = 1; a < e->nconv; a++)
        for (int b = a; b > 0; b--) {
            int p = perm[b - 1], q = perm[b];
            int swap = e->re[q] > e->re[p] ||
                       (e->re[q] == e->re[p] && e->im[q] > e->im[p]);
            if (!swap) break;
            perm[b - 1] = q;
            perm[b] = p;
        }
}

int ff_stab_compute(ff_sim *sim, ff_stab_result *r, ff_err *err)
{
    const ff_scene *s = sim->scene;
    const ff_mesh *m = &sim->mesh;
    int nn = m->nn, n = FF_ZB * nn + 4;
    memset(r, 0, sizeof *r);
    if (s->solver != FF_SOLVER_COUPLED)
        return ff_err_set(err, FF_EINPUT, "stability.modes > 0 needs "
                          "time.solver = coupled");
    double t0 = ff_clock_now();
    long f0 = ff_sim_factorizations(sim);
    ff_csc J0 = {0}, B = {0}, M = {0};
    ff_eig_result e;
    memset(&e, 0, sizeof e);
    double *z = malloc(sizeof(double) * (size_t)n), *F = malloc(sizeof(double) * (size_t)n);
    int *perm = NULL, rc = FF_OK;
    if (!z || !F) { rc = ff_err_set(err, FF_ENOMEM, "ff_stab: out of memory"); goto done; }
    if ((rc = like(&sim->coupled.J, &J0, err)) || (rc = like(&sim->coupled.J, &B, err)) ||
        (rc = like(&sim->coupled.J, &M, err)))
        goto done;
    /* the state as the steady equations' unknowns, the mass row at its
     * own mass, the frame velocity the state's V */
    double W[2] = {0.0, sim->Vf};
    sim->coupled.mass0 = ff_coupled_mass(m, m->x, sim->rho);
    ff_coupled_state_z(sim, W, z);
    if ((rc = pencil(sim, z, F, &J0, &B, err))) goto done;
    if ((rc = cip_weights(sim, &J0, err))) goto done;
    double theta = s->stab_shift, jmax = 0;
    long nnz = J0.p[J0.n];
    for (long k = 0; k < nnz; k++) {
        M.x[k] = J0.x[k] + theta * B.x[k];
        jmax = fmax(jmax, fabs(J0.x[k]));
    }
    if ((rc = ff_lu_factor(&sim->coupled.lu, &M, err))) goto done;
    ff_eig_opts o = {s->stab_modes, 0, 0, 0, NULL};
    if ((rc = ff_eig_pencil(&sim->coupled.lu, &M, &B, theta, 0, NULL, &o, &e, err)))
        goto done;
    int k = e.nconv;
    r->re = malloc(sizeof(double) * (size_t)k);
    r->im = malloc(sizeof(double) * (size_t)k);
    r->res = malloc(sizeof(double) * (size_t)k);
    r->mode_rho = calloc((size_t)nn, sizeof(double));
    r->mode_y = calloc(2 * (size_t)nn, sizeof(double));
    r->mode_v = calloc(2 * (size_t)nn, sizeof(double));
    perm = malloc(sizeof(int) * (size_t)k);
    if (!r->re || !r->im || !r->res || !r->mode_rho || !r->mode_y || !r->mode_v || !perm) {
        rc = ff_err_set(err, FF_ENOMEM, "ff_stab: out of memory");
        goto done;
    }
    order(&e, perm);
    r->n = k;
    for (int j = 0; j < k; j++) {
        int q = perm[j];
        if (!isfinite(e.re[q]) || !isfinite(e.im[q])) {
            rc = ff_err_set(err, FF_ENUM, "ff_stab: eigenvalue %d not finite", j);
            goto done;
        }
        r->re[j] = e.re[q];
        r->im[j] = e.im[q];
        r->res[j] = jmax > 0 ? e.res[q] / jmax : e.res[q];
        r->n_unstable += e.re[q] > 0;
    }
    /* the leading mode's real part, largest density or displacement
     * entry 1 */
    const double *x = e.vr + (size_t)n * (size_t)perm[0];
    double big = 0;
    for (int i = 0; i < nn; i++)
        for (int c = 2; c < FF_ZB; c++) big = fmax(big, fabs(x[FF_ZB * i + c]));
    double f = big > 0 ? 1.0 / big : 1.0;
    for (int i = 0; i < nn; i++) {
        r->mode_v[2 * i] = f * x[FF_ZB * i];
        r->mode_v[2 * i + 1] = f * x[FF_ZB * i + 1];
        r->mode_rho[i] = f * x[FF_ZB * i + 2];
        r->mode_y[2 * i] = f * x[FF_ZB * i + 3];
        r->mode_y[2 * i + 1] = f * x[FF_ZB * i + 4];
    }
    r->nops = e.nops;
done:
    r->factorizations = ff_sim_factorizations(sim) - f0;
    r->wall = ff_clock_now() - t0;
    ff_eig_result_free(&e);
    free(J0.x); free(B.x); free(M.x);
    free(z); free(F); free(perm);
    return rc;
}
