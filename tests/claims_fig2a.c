/* claims_fig2a: test the published trends of Fig. 2(a) listed in
 * paper/claims_fig2a.tsv on a panel HDF5 file.
 *
 *   claims_fig2a CLAIMS.tsv PANEL.h5
 *
 * Prints, per claim, the measured value, the tolerance and PASS, FAIL or
 * DISAGREES (a claim the data file marks as contradicted by a converged
 * result; reported, not failed).  Exit status 1 if any CHECK claim fails,
 * or if a claim in the file has no test here. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "claims.h"

typedef struct {
    claims_panel p;
    snapshot lo, hi; /* curve nu 0.2, alpha 1 at its two snapshots */
} fig2a;

static int need(int k, const char *what)
{
    if (k < 0) {
        fprintf(stderr, "claims_fig2a: the panel lacks the curve %s\n", what);
        exit(1);
    }
    return k;
}

/* flow across the mid line y = Yc of a snapshot: retrograde (v_c,y > 0)
 * width fraction near the edge, and whether the pattern is
 * retrograde | anterograde | retrograde */
static void midline(const snapshot *s, double *frac, int *three)
{
    double yc = 0, ymin = 1e300, ymax = -1e300, R = 0;
    for (int i = 0; i < s->nn; i++) {
        ymin = fmin(ymin, s->x[2 * i + 1]);
        ymax = fmax(ymax, s->x[2 * i + 1]);
    }
    yc = 0.5 * (ymin + ymax);
    for (int i = 0; i < s->nn; i++) R = fmax(R, fabs(s->x[2 * i]));
    /* nodes in a band around the mid line, binned by |x| */
    enum { NB = 20 };
    double sum[NB] = {0}, cnt[NB] = {0}, band = 0.08 * R;
    for (int i = 0; i < s->nn; i++) {
        if (fabs(s->x[2 * i + 1] - yc) > band) continue;
        int b = (int)(fabs(s->x[2 * i]) / R * NB);
        if (b >= NB) b = NB - 1;
        sum[b] += s->v[2 * i + 1] - s->V;
        cnt[b] += 1;
    }
    int inner = -1, outer_retro = 0;
    for (int b = NB - 1; b >= 0; b--) {
        if (!cnt[b]) continue;
        double vy = sum[b] / cnt[b];
        if (vy > 0 && inner < 0) { outer_retro = 1; continue; }
        if (vy <= 0 && inner < 0) inner = b;
    }
    int b0 = 0;
    while (b0 < NB && !cnt[b0]) b0++;
    double vy0 = b0 < NB ? sum[b0] / cnt[b0] : 0;
    *frac = inner < 0 ? 1.0 : 1.0 - (inner + 1.0) / NB;
    *three = outer_retro && vy0 < 0;
}

static double spread(const snapshot *s)
{
    double lo = 1e300, hi = -1e300;
    for (int i = 0; i < s->nn; i++) {
        lo = fmin(lo, s->rho[i]);
        hi = fmax(hi, s->rho[i]);
    }
    return (hi - lo) / s->rho_star;
}

static double rear(const snapshot *s)
{
    double ymin = 1e300, ymax = -1e300;
    int best = 0;
    for (int i = 0; i < s->nn; i++) {
        ymin = fmin(ymin, s->x[2 * i + 1]);
        ymax = fmax(ymax, s->x[2 * i + 1]);
        if (s->rho[i] > s->rho[best]) best = i;
    }
    return (s->x[2 * best + 1] - 0.5 * (ymin + ymax)) / (0.5 * (ymax - ymin));
}

static int eval(const char *id, double tol, double *m, int *pass, void *ctx)
{
    const fig2a *q = ctx;
    const curve *cs = q->p.cs;
    int nc = q->p.nc;
    const snapshot *lo = &q->lo, *hi = &q->hi;
    if (!strcmp(id, "V_negative")) {
        *m = -1e300;
        for (int k = 0; k < nc; k++)
            for (int i = 0; i < cs[k].n; i++)
                if (cs[k].conv[i]) *m = fmax(*m, cs[k].V[i] + cs[k].Ve[i]);
        *pass = *m < tol;
    } else if (!strcmp(id, "E_flat_low")) {
        *m = 0;
        for (int k = 0; k < nc; k++) *m = fmax(*m, fabs(claims_slope(&cs[k], 0.01, 0.1)));
        *pass = *m < tol;
    } else if (!strcmp(id, "E_powerlaw_high")) {
        double s = 0;
        for (int k = 0; k < nc; k++) s += claims_slope(&cs[k], 10, 100) / nc;
        *m = s;
        *pass = fabs(s + 0.8) <= tol;
    } else if (!strcmp(id, "E_nu_fourfold") || !strcmp(id, "E_alpha_fourfold")) {
        /* every pair of curves of the panel four-fold apart in the one
         * parameter and equal in the other, at every common zeta */
        int by_nu = id[2] == 'n', pairs = 0;
        *m = 1e300;
        for (int a = 0; a < nc; a++)
            for (int b = 0; b < nc; b++) {
                double pa = by_nu ? cs[a].nu : cs[a].alpha, pb = by_nu ? cs[b].nu : cs[b].alpha;
                double qa = by_nu ? cs[a].alpha : cs[a].nu, qb = by_nu ? cs[b].alpha : cs[b].nu;
                if (!(fabs(pb - 4 * pa) < 1e-9 * pb && fabs(qa - qb) < 1e-9)) continue;
                double lo_r = 1e300;
                for (int i = 0; i < cs[a].n && i < cs[b].n; i++)
                    if (cs[a].conv[i] && cs[b].conv[i])
                        lo_r = fmin(lo_r, cs[b].E[i] / cs[a].E[i]);
                printf("  %s: E(%s) / E(%s) >= %.4g over zeta\n", id, cs[b].name,
                       cs[a].name, lo_r);
                *m = fmin(*m, lo_r);
                pairs++;
            }
        if (!pairs) *m = NAN;
        *pass = *m > tol;
    } else if (!strcmp(id, "E_range_ncc") || !strcmp(id, "V_range_ncc")) {
        int isV = id[0] == 'V';
        double lo_b = isV ? 1e-6 : 1e-7, hi_b = isV ? 1e-3 : 1e-4;
        *m = 0;
        double nus[4] = {0.1, 0.2, 0.4, 0.8};
        for (int j = 0; j < 4; j++) {
            int k = need(panel_find(cs, nc, nus[j], 0.5), "nu series alpha 0.5");
            double qk = fabs(claims_at(&cs[k], 0.025, isV, 1));
            double out = qk < lo_b ? log10(lo_b / qk) : qk > hi_b ? log10(qk / hi_b) : 0;
            *m = fmax(*m, out);
        }
        *pass = *m <= tol;
    } else if (!strcmp(id, "two_vortices_low")) {
        double frac;
        int three;
        midline(lo, &frac, &three);
        *m = three ? frac : -frac;
        *pass = three && frac >= tol;
    } else if (!strcmp(id, "edge_layer_high")) {
        double f0, f1;
        int t0, t1;
        midline(lo, &f0, &t0);
        midline(hi, &f1, &t1);
        *m = f1 / f0;
        *pass = *m < tol;
    } else if (!strcmp(id, "speeds_fall")) {
        *m = claims_vc_max(hi) / claims_vc_max(lo);
        *pass = *m < tol;
    } else if (!strcmp(id, "density_gradient_low")) {
        *m = spread(hi) / spread(lo);
        *pass = *m < tol;
    } else if (!strcmp(id, "density_rear")) {
        *m = fmin(rear(lo), rear(hi));
        *pass = *m > tol;
    } else {
        return -1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    static fig2a q;
    claims_args(argc, 3, "claims_fig2a CLAIMS.tsv PANEL.h5");
    claims_open(&q.p, argv[2]);
    int a1 = need(panel_find(q.p.cs, q.p.nc, 0.2, 1.0), "nu 0.2 alpha 1");
    panel_snapshot(q.p.f, argv[2], q.p.cs[a1].name, 0, &q.lo);
    panel_snapshot(q.p.f, argv[2], q.p.cs[a1].name, 1, &q.hi);
    int status = claims_finish(argv[1], eval, &q, claims_unconverged_all(q.p.cs, q.p.nc),
                               " in the panel");
    panel_snapshot_free(&q.lo);
    panel_snapshot_free(&q.hi);
    claims_close(&q.p);
    return status;
}
