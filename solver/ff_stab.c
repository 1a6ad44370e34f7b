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
 * edge's ends, and its geometry K_e(x) from the state the step starts
 * from; the coupled Jacobian holds both fixed.  As functions of the state
 * they vary with v, the frame velocity W and the positions:
 *   d/dv_{a,c} = d/dv_{b,c} = gamma w_c / (2 |w|) K rho,
 *   d/dW_y = -gamma w_y / |w| K rho,
 *   d/dx_{q,c} = gamma |w| (dK/dx_{q,c}) rho   (central differences of
 *                K_e, step 1e-7 R*, for the edge's four nodes q).
 * A position column reaches the rows of all four nodes of the edge's two
 * triangles, one pair (the two opposite vertices) beyond J's pattern: the
 * pencil is built on J's pattern widened by those pairs. */
typedef struct {
    int row, col;
    double v;
} entry;

static int cip_entries(ff_sim *sim, entry **out, long *n_out, ff_err *err)
{
    const ff_cip *c = &sim->cip;
    const double gamma = sim->scene->cip, h = 1e-7 * sim->R_star;
    int nn = sim->mesh.nn, G = FF_ZB * nn, mrow = FF_ZB * sim->coupled.mass_node + 2;
    *out = NULL;
    *n_out = 0;
    if (!(gamma > 0)) return FF_OK;
    entry *e = malloc(sizeof *e * (size_t)c->ne * 4 * (4 + 1 + 8));
    double *x = malloc(sizeof(double) * 2 * (size_t)nn);
    if (!e || !x) {
        free(e); free(x);
        return ff_err_set(err, FF_ENOMEM, "ff_stab: out of memory");
    }
    memcpy(x, sim->mesh.x, sizeof(double) * 2 * (size_t)nn);
    long k = 0;
    for (int ed = 0; ed < c->ne; ed++) {
        const int *n = c->node + 4 * ed;
        double w[2] = {0.5 * (sim->v[2 * n[0]] + sim->v[2 * n[1]]),
                       0.5 * (sim->v[2 * n[0] + 1] + sim->v[2 * n[1] + 1]) - sim->Vf};
        double wn = hypot(w[0], w[1]), K[4][4], Kp[4][4], Km[4][4];
        if (!(wn > 0)) continue;
        ff_cip_edge(c, ed, x, K);
        double kr[4], dkr[4][4][2];
        for (int a = 0; a < 4; a++) {
            kr[a] = 0;
            for (int b = 0; b < 4; b++) kr[a] += K[a][b] * sim->rho[n[b]];
        }
        for (int q = 0; q < 4; q++)
            for (int cc = 0; cc < 2; cc++) {
                double x0 = x[2 * n[q] + cc];
                x[2 * n[q] + cc] = x0 + h;
                ff_cip_edge(c, ed, x, Kp);
                x[2 * n[q] + cc] = x0 - h;
                ff_cip_edge(c, ed, x, Km);
                x[2 * n[q] + cc] = x0;
                for (int a = 0; a < 4; a++) {
                    double d = 0;
                    for (int b = 0; b < 4; b++)
                        d += (Kp[a][b] - Km[a][b]) / (2 * h) * sim->rho[n[b]];
                    dkr[a][q][cc] = d;
                }
            }
        for (int a = 0; a < 4; a++) {
            int row = FF_ZB * n[a] + 2;
            if (row == mrow) continue; /* the mass row */
            for (int end = 0; end < 2; end++)
                for (int q = 0; q < 2; q++)
                    e[k++] = (entry){row, FF_ZB * n[end] + q, gamma * w[q] / (2 * wn) * kr[a]};
            e[k++] = (entry){row, G + 1, -gamma * w[1] / wn * kr[a]};
            for (int q = 0; q < 4; q++)
                for (int cc = 0; cc < 2; cc++)
                    e[k++] = (entry){row, FF_ZB * n[q] + 3 + cc, gamma * wn * dkr[a][q][cc]};
        }
    }
    free(x);
    *out = e;
    *n_out = k;
    return FF_OK;
}

/* The pattern of J widened by the entries e; values zero. */
static int widen(const ff_csc *J, const entry *e, long ne, ff_csc *P, ff_err *err)
{
    long nj = J->p[J->n], np = nj + ne;
    int *row = malloc(sizeof(int) * (size_t)np), *col = malloc(sizeof(int) * (size_t)np);
    if (!row || !col) {
        free(row); free(col);
        return ff_err_set(err, FF_ENOMEM, "ff_stab: out of memory");
    }
    long q = 0;
    for (int c = 0; c < J->n; c++)
        for (int k = J->p[c]; k < J->p[c + 1]; k++) row[q] = J->i[k], col[q++] = c;
    for (long k = 0; k < ne; k++) row[q] = e[k].row, col[q++] = e[k].col;
    int rc = ff_csc_pairs(P, J->n, np, row, col, err);
    free(row);
    free(col);
    return rc;
}

/* A += the values of S (S's pattern inside A's). */
static void add_into(ff_csc *A, const ff_csc *S, double f)
{
    for (int c = 0; c < S->n; c++)
        for (int k = S->p[c]; k < S->p[c + 1]; k++) {
            long at = ff_csc_find(A, S->i[k], c);
            if (at >= 0) A->x[at] += f * S->x[k];
        }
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
    ff_csc J0 = {0}, B = {0}, Jw = {0}, Bw = {0}, Mw = {0};
    entry *ce = NULL;
    long nce = 0;
    ff_lu lu;
    int lu_live = 0;
    memset(&lu, 0, sizeof lu);
    ff_eig_result e;
    memset(&e, 0, sizeof e);
    double *z = malloc(sizeof(double) * (size_t)n), *F = malloc(sizeof(double) * (size_t)n);
    int *perm = NULL, rc = FF_OK;
    if (!z || !F) { rc = ff_err_set(err, FF_ENOMEM, "ff_stab: out of memory"); goto done; }
    if ((rc = like(&sim->coupled.J, &J0, err)) || (rc = like(&sim->coupled.J, &B, err)))
        goto done;
    /* the state as the steady equations' unknowns, the mass row at its
     * own mass, the frame velocity the state's V */
    double W[2] = {0.0, sim->Vf};
    sim->coupled.mass0 = ff_coupled_mass(m, m->x, sim->rho);
    ff_coupled_state_z(sim, W, z);
    /* the density flux on X, x_f = X: the semi-discrete equations' (a
     * flux mesh between x^n and X would halve its geometric derivative
     * and make S depend on x^n) */
    double theta_flux = sim->flux_theta;
    sim->flux_theta = 1.0;
    rc = pencil(sim, z, F, &J0, &B, err);
    sim->flux_theta = theta_flux;
    if (rc) goto done;
    if ((rc = cip_entries(sim, &ce, &nce, err))) goto done;
    /* one widened pattern; Bw and Mw share its p and i */
    if ((rc = widen(&J0, ce, nce, &Jw, err)) || (rc = like(&Jw, &Bw, err)) ||
        (rc = like(&Jw, &Mw, err)))
        goto done;
    add_into(&Jw, &J0, 1.0);
    for (long k = 0; k < nce; k++) Jw.x[ff_csc_find(&Jw, ce[k].row, ce[k].col)] += ce[k].v;
    add_into(&Bw, &B, 1.0);
    double theta = s->stab_shift, jmax = 0;
    long nnz = Jw.p[Jw.n];
    for (long k = 0; k < nnz; k++) {
        Mw.x[k] = Jw.x[k] + theta * Bw.x[k];
        jmax = fmax(jmax, fabs(Jw.x[k]));
    }
    if ((rc = ff_lu_analyze(&lu, &Mw, err)) || (rc = ff_lu_factor(&lu, &Mw, err))) goto done;
    lu_live = 1;
    ff_eig_opts o = {s->stab_modes, 0, 0, 0, NULL};
    if ((rc = ff_eig_pencil(&lu, &Mw, &Bw, theta, 0, NULL, &o, &e, err)))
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
    r->factorizations = ff_sim_factorizations(sim) - f0 + (lu_live ? lu.n_factor : 0);
    if (lu_live) ff_lu_free(&lu);
    free(Bw.x); free(Mw.x); /* p, i: Jw's */
    ff_csc_free(&Jw);
    free(ce);
    r->wall = ff_clock_now() - t0;
    ff_eig_result_free(&e);
    free(J0.x); free(B.x);
    free(z); free(F); free(perm);
    return rc;
}
