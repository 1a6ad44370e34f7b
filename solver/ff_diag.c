/* ff_diag: what a run reports.  Integrals of P1 products are exact:
 * int_T phi_a phi_b = |T|/12 (1 + delta_ab).  The efficiency
 *     E = V e_y . int f(V e_y) dS / int v . f(v) dS
 * uses the law's passive friction in both integrals (degree-4 quadrature). */
#include <math.h>
#include <string.h>

#include "ff_geom.h"
#include "ff_p1.h"
#include "ff_quad.h"
#include "ff_parts.h"

/* int_T a b for P1 fields with nodal values a[3], b[3] */
static double p1_dot(double A, const double a[3], const double b[3])
{
    double sa = a[0] + a[1] + a[2], sb = b[0] + b[1] + b[2];
    return A / 12.0 * (a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + sa * sb);
}

/* Centre-of-mass velocity int rho v / int rho on positions x. */
static void centre_of_mass_velocity(const ff_mesh *m, const double *x,
                                    const double *rho, const double *v,
                                    double V[2])
{
    double N = 0, M[2] = {0, 0}, one[3] = {1, 1, 1};
    for (int t = 0; t < m->nt; t++) {
        const int *tn = m->tri + 3 * t;
        double g[3][2];
        double A = ff_p1_gradients(x + 2 * tn[0], x + 2 * tn[1], x + 2 * tn[2], g);
        double r[3], vx[3], vy[3];
        for (int a = 0; a < 3; a++) {
            r[a] = rho[tn[a]];
            vx[a] = v[2 * tn[a]];
            vy[a] = v[2 * tn[a] + 1];
        }
        N += p1_dot(A, r, one);
        M[0] += p1_dot(A, r, vx);
        M[1] += p1_dot(A, r, vy);
    }
    V[0] = M[0] / N;
    V[1] = M[1] / N;
}

/* Friction integrals on positions x: the efficiency numerator and
 * denominator and the total friction force with its absolute value. */
static void friction_integrals(const ff_sim *sim, const double *x,
                               const double *rho, double V, double *num,
                               double *den, double F[2], double *Fabs)
{
    const ff_mesh *m = &sim->mesh;
    const ff_quad_tri *q = ff_quad_tri_rule(4);
    *num = *den = *Fabs = F[0] = F[1] = 0;
    ff_fpoint_prepare((ff_sim *)sim, x, rho);
    for (int t = 0; t < m->nt; t++) {
        const int *tn = m->tri + 3 * t;
        double g[3][2];
        double A = ff_p1_gradients(x + 2 * tn[0], x + 2 * tn[1], x + 2 * tn[2], g);
        for (int k = 0; k < q->n; k++) {
            const double *l = q->l[k];
            ff_fpoint p;
            double vq[2] = {0, 0}, VV[2] = {0, V}, f[2], fV[2], Kq[4];
            ff_fpoint_at(sim, x, rho, tn, l, &p);
            for (int a = 0; a < 3; a++) {
                vq[0] += l[a] * sim->v[2 * tn[a]];
                vq[1] += l[a] * sim->v[2 * tn[a] + 1];
            }
            double w = q->w[k] * A;
            ff_friction_passive(&sim->friction, &p, vq, f);
            ff_friction_passive(&sim->friction, &p, VV, fV);
            *num += w * VV[1] * fV[1];
            *den += w * (vq[0] * f[0] + vq[1] * f[1]);
            sim->friction.eval(&sim->friction, &p, vq, f, Kq);
            F[0] += w * f[0];
            F[1] += w * f[1];
            *Fabs += w * hypot(f[0], f[1]);
        }
    }
}

void ff_diag_compute(ff_sim *sim, const double *rho_old, double dt)
{
    ff_diag *d = &sim->diag;
    const ff_mesh *m = &sim->mesh;
    double V_before = d->V, Yc_before = d->Yc, V[2], ctr[2];

    centre_of_mass_velocity(m, m->x, sim->rho, sim->v, V);
    d->V = V[1];
    d->Vx = V[0];
    double num, den, F[2], Fabs;
    friction_integrals(sim, m->x, sim->rho, d->V, &num, &den, F, &Fabs);
    d->E = den != 0 ? num / den : 0.0;
    d->force_ratio = Fabs > 0 ? hypot(F[0], F[1]) / Fabs : 0.0;

    d->area = ff_geom_area(m, m->x, ctr);
    d->Xc = ctr[0];
    d->Yc = ctr[1];
    d->radius = sqrt(d->area / M_PI);
    d->quality = ff_geom_quality_min(m, m->x);
    double N = 0, one[3] = {1, 1, 1}, rmean;
    d->rho_min = HUGE_VAL;
    d->rho_max = -HUGE_VAL;
    for (int t = 0; t < m->nt; t++) {
        const int *tn = m->tri + 3 * t;
        double r[3] = {sim->rho[tn[0]], sim->rho[tn[1]], sim->rho[tn[2]]};
        N += p1_dot(ff_geom_tri_area(m, m->x, t), r, one);
    }
    d->N = N;
    rmean = N / d->area;
    d->vc_max = d->v_max = d->res_rho = 0;
    for (int i = 0; i < m->nn; i++) {
        const double *vi = sim->v + 2 * i;
        d->v_max = fmax(d->v_max, hypot(vi[0], vi[1]));
        d->vc_max = fmax(d->vc_max, hypot(vi[0], vi[1] - d->V));
        d->rho_min = fmin(d->rho_min, sim->rho[i]);
        d->rho_max = fmax(d->rho_max, sim->rho[i]);
        if (dt > 0)
            d->res_rho = fmax(d->res_rho,
                              fabs(sim->rho[i] - rho_old[i]) / (dt * rmean));
    }
    d->res_shape = 0;
    for (int k = 0; k < m->nb; k++) {
        const double *vi = sim->v + 2 * m->bnd[k];
        double n[2];
        ff_geom_vertex_normal(m, m->x, k, n);
        d->res_shape = fmax(d->res_shape,
                            fabs(n[0] * vi[0] + n[1] * (vi[1] - d->V)));
    }
    d->Vgeo = dt > 0 ? (d->Yc - Yc_before) / dt : 0.0;
    d->res_V = dt > 0 ? fabs(d->V - V_before) / dt : 0.0;
    d->t = sim->t;
    d->dt = dt;
}
