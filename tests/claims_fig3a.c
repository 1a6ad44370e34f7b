/* claims_fig3a: the published trends of Fig. 3(a) (traction blend),
 * listed in paper/claims_fig3a.tsv.
 *
 *   claims_fig3a CLAIMS.tsv PANEL.h5
 *
 * PANEL: curves z0.1, z1, z10 (zeta), lambda from 0 to 1, curve z1 with
 * snapshots at lambda = 0 and 1.  Exit status 1 if a CHECK claim fails
 * or a point did not converge. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "claims.h"
#include "ff_geom.h"

typedef struct {
    claims_panel p;
    int kz[3];       /* curves z0.1, z1, z10 */
    snapshot s0, s1; /* curve z1 at lambda = 0 and 1 */
    int symmetric;   /* the run's L_y: 2 max |y - Yc| (model.extent) */
} fig3a;

/* V of a rigid translation under the traction edge alone:
 * (1/(eta A)) sum_e n_y,e int_e F ds, F = lambda F0 [1 - 2 alpha (y - Yc)/Ly]
 * linear along each edge (trapezoid exact), Yc the area centroid, Ly as
 * the run defined it (the span, or 2 max |y - Yc|). */
static double V_rigid(const snapshot *s, int symmetric, double lambda, double F0,
                      double alpha, double eta)
{
    ff_mesh m = claims_mesh(s);
    double centre[2], ymin, ymax;
    double A = ff_geom_area(&m, m.x, centre);
    double Ly = ff_geom_extent_y(&m, m.x, &ymin, &ymax);
    claims_mesh_free(&m);
    double Yc = centre[1], Fy = 0;
    if (symmetric) Ly = 2 * fmax(ymax - Yc, Yc - ymin);
    for (int k = 0; k < s->nb; k++) {
        const double *a = s->x + 2 * s->bnd[k], *b = s->x + 2 * s->bnd[(k + 1) % s->nb];
        double Fa = lambda * F0 * (1 - 2 * alpha * (a[1] - Yc) / Ly);
        double Fb = lambda * F0 * (1 - 2 * alpha * (b[1] - Yc) / Ly);
        double ny_L = -(b[0] - a[0]); /* n_y |e| for the counter-clockwise loop */
        Fy += ny_L * 0.5 * (Fa + Fb);
    }
    return Fy / (eta * A);
}

static int eval(const char *id, double tol, double *m, int *pass, void *ctx)
{
    const fig3a *q = ctx;
    const curve *cs = q->p.cs;
    const int *kz = q->kz;
    const snapshot *s0 = &q->s0, *s1 = &q->s1;
    if (!strcmp(id, "rigid_lambda1")) {
        *m = claims_vc_max(s1) / fabs(s1->V);
        *pass = *m < tol;
    } else if (!strcmp(id, "V_net_force_lambda1")) {
        const curve *c = &cs[kz[1]];
        double Vr = V_rigid(s1, q->symmetric, s1->value, c->F0, c->alpha, c->zeta);
        *m = fabs(s1->V / Vr - 1);
        *pass = s1->value == 1.0 && *m < tol;
    } else if (!strcmp(id, "zetaV_line")) {
        /* largest |zeta V + lambda alpha F0| / (alpha F0) */
        *m = 0;
        for (int j = 0; j < 3; j++) {
            const curve *c = &cs[kz[j]];
            for (int i = 0; i < c->n; i++)
                *m = fmax(*m, fabs(c->zeta * c->V[i] + c->x[i] * c->alpha * c->F0) /
                                  (c->alpha * c->F0));
        }
        *pass = *m < tol;
    } else if (!strcmp(id, "zetaV_overlap")) {
        /* largest spread of zeta V across the three zeta, over alpha F0 */
        *m = 0;
        for (int i = 0; i < cs[kz[0]].n; i++) {
            double lo = HUGE_VAL, hi = -HUGE_VAL;
            for (int j = 0; j < 3; j++) {
                double q = cs[kz[j]].zeta * cs[kz[j]].V[i];
                lo = fmin(lo, q);
                hi = fmax(hi, q);
            }
            *m = fmax(*m, (hi - lo) / (cs[kz[0]].alpha * cs[kz[0]].F0));
        }
        *pass = *m < tol;
    } else if (!strcmp(id, "E_rises_to_1")) {
        /* smallest E at lambda = 1; E must not fall along lambda */
        int mono = 1;
        *m = HUGE_VAL;
        for (int j = 0; j < 3; j++) {
            const curve *c = &cs[kz[j]];
            for (int i = 1; i < c->n; i++) mono &= c->E[i] >= c->E[i - 1] * (1 - 1e-6);
            *m = fmin(*m, c->E[c->n - 1]);
        }
        *pass = mono && *m > tol;
    } else if (!strcmp(id, "zeta_delays_plateau")) {
        /* smallest ratio E(zeta_j) / E(zeta_j+1) at the second lambda */
        *m = fmin(cs[kz[0]].E[1] / cs[kz[1]].E[1], cs[kz[1]].E[1] / cs[kz[2]].E[1]);
        *pass = *m > tol;
    } else if (!strcmp(id, "fountain_fades")) {
        *m = claims_vc_max(s1) / claims_vc_max(s0);
        *pass = *m < tol;
    } else {
        return -1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    static fig3a q;
    claims_args(argc, 3, "claims_fig3a CLAIMS.tsv PANEL.h5");
    claims_open(&q.p, argv[2]);
    claims_zeta_series(&q.p, q.kz, "claims_fig3a", "snapshots at lambda 0 and 1");
    /* the curve's scene; files from before model.extent existed: span */
    const char *z1 = q.p.cs[q.kz[1]].name;
    char scene[96], ext[32];
    snprintf(scene, sizeof scene, "/%s/scene", z1);
    q.symmetric = panel_attr_str(q.p.f, scene, "model.extent", ext, sizeof ext) == 0 &&
                  !strcmp(ext, "symmetric");
    panel_snapshot(q.p.f, argv[2], z1, 0, &q.s0);
    panel_snapshot(q.p.f, argv[2], z1, 1, &q.s1);
    int status = claims_finish(argv[1], eval, &q, claims_unconverged_all(q.p.cs, q.p.nc), "");
    panel_snapshot_free(&q.s0);
    panel_snapshot_free(&q.s1);
    claims_close(&q.p);
    return status;
}
