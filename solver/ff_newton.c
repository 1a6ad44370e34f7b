#include "ff_newton.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ff_p1.h"
#include "ff_parts.h"
#include "ff_quad.h"

#define ARMIJO 1e-4
#define HALVINGS_MAX 40

/* Pi(v) = sum_T [ 1/2 v_T^T K_T v_T + |T| gbar div v + sum_q w_q phi(v_q) ]
 *         + L . v,  with the friction law prepared for x (ff_fpoint_prepare),
 * viscous part exact (constant strain), phi by the degree-4 rule used for
 * the friction residual. */
double ff_newton_energy(ff_sim *sim, const double *x, const double *g,
                        const double *load, const double *v)
{
    const ff_mesh *m = &sim->mesh;
    const ff_quad_tri *q = ff_quad_tri_rule(4);
    double E = 0;
    for (int i = 0; i < 2 * m->nn; i++) E += load[i] * v[i];
    for (int t = 0; t < m->nt; t++) {
        const int *tn = m->tri + 3 * t;
        double gr[3][2], Ke[6][6], ve[6];
        double area = ff_p1_gradients(x + 2 * tn[0], x + 2 * tn[1],
                                      x + 2 * tn[2], gr);
        for (int a = 0; a < 3; a++) {
            ve[2 * a] = v[2 * tn[a]];
            ve[2 * a + 1] = v[2 * tn[a] + 1];
        }
        ff_p1_viscous(area, gr, Ke);
        double div = 0;
        for (int i = 0; i < 6; i++) {
            double s = 0;
            for (int j = 0; j < 6; j++) s += Ke[i][j] * ve[j];
            E += 0.5 * ve[i] * s;
            div += gr[i / 2][i % 2] * ve[i];
        }
        E += area * (g[tn[0]] + g[tn[1]] + g[tn[2]]) / 3.0 * div;
        for (int k = 0; k < q->n; k++) {
            const double *l = q->l[k];
            ff_fpoint p;
            double vq[2] = {0, 0};
            ff_fpoint_at(sim, x, sim->rho_new, tn, l, &p);
            for (int a = 0; a < 3; a++) {
                vq[0] += l[a] * ve[2 * a];
                vq[1] += l[a] * ve[2 * a + 1];
            }
            E += q->w[k] * area * sim->friction.potential(&sim->friction, &p, vq);
        }
    }
    return E;
}

int ff_newton_velocity(ff_sim *sim, const double *x, const double *rho,
                       const double *g, const double *load, double *v,
                       ff_newton_report *rep, ff_err *err)
{
    const ff_scene *s = sim->scene;
    size_t n = 2 * (size_t)sim->mesh.nn;
    double *R = sim->vel.R, *vt = sim->it.gz, *d = sim->it.dz;
    memset(rep, 0, sizeof *rep);
    /* the energy's friction potential reads the density from rho_new */
    if (rho != sim->rho_new) memcpy(sim->rho_new, rho, n / 2 * sizeof *rho);
    /* x and rho are frozen: what the law needs of them is computed once
     * (ff_assemble_velocity below recomputes the same) */
    ff_fpoint_prepare(sim, x, sim->rho_new);
    double Pi = ff_newton_energy(sim, x, g, load, v);
    for (int it = 0; it < s->iter_max; it++) {
        FF_TRY(ff_assemble_velocity(sim, x, rho, 0.0, v, g, load, R, 1, err));
        FF_TRY(ff_chol_factor(&sim->vel.chol, &sim->vel.K, err));
        FF_TRY(ff_chol_solve(&sim->vel.chol, R, d, err));
        double r2 = 0, slope = 0, nv = 0, nd = 0;
        for (size_t i = 0; i < n; i++) {
            r2 += R[i] * R[i];
            slope += R[i] * d[i];
            nv = fmax(nv, fabs(v[i]));
            nd = fmax(nd, fabs(d[i]));
        }
        if (it < FF_NEWTON_TRACE) rep->res[it] = sqrt(r2);
        rep->iters = it + 1;
        if (!isfinite(slope))
            return ff_err_set(err, FF_ENUM, "Newton iteration %d: update not "
                              "finite", it + 1);
        /* Armijo: Pi(v - a d) <= Pi(v) - c a R.d, halving a from 1 */
        double a = 1.0, Pt = 0;
        int h;
        for (h = 0; h <= HALVINGS_MAX; h++, a *= 0.5) {
            for (size_t i = 0; i < n; i++) vt[i] = v[i] - a * d[i];
            Pt = ff_newton_energy(sim, x, g, load, vt);
            /* the decrease is measurable only above roundoff of Pi */
            double fuzz = 64 * DBL_EPSILON * (fabs(Pi) + fabs(Pt));
            if (Pt <= Pi - ARMIJO * a * slope + fuzz) break;
            /* at roundoff level the energy cannot decrease measurably */
            if (a * nd <= s->tol_step * nv + s->v_floor) break;
        }
        if (h > HALVINGS_MAX)
            return ff_err_set(err, FF_ENUM, "Newton iteration %d: line search "
                              "stalled (%d halvings)", it + 1, h);
        rep->halvings += h;
        if (it < FF_NEWTON_TRACE) rep->step[it] = a;
        memcpy(v, vt, n * sizeof *v);
        Pi = Pt;
        if (a * nd <= s->tol_step * nv + s->v_floor) return FF_OK;
    }
    return ff_err_set(err, FF_ENUM, "Newton: no convergence in %d iterations "
                      "(time.iter_max)", s->iter_max);
}
