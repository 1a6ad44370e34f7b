/* claims_fig2c: the published trends of Fig. 2(c) (patterned friction),
 * listed in paper/claims_fig2c.tsv, tested on the panel and on the
 * neural-crest point.
 *
 *   claims_fig2c CLAIMS.tsv PANEL.h5 NCC.h5
 *
 * PANEL has curves nu0.1, nu0.2, nu0.4 (alpha 0.5), a1 (nu 0.2, alpha 1,
 * snapshots at two contrasts) and ref (uniform zeta = zeta_i); NCC sweeps
 * nu at zeta_i = 0.025, contrast 100.  Exit status 1 if a CHECK claim
 * fails or a point did not converge. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "claims.h"

static curve cs[MAXC], ncc[MAXC];
static int nc, n_ncc, k01, k02, k04, ka1, kref;
static snapshot s_lo, s_hi;
static double band = 0.1; /* friction.band of the panel (scene attribute) */

static double E_at(int k, double c) { return claims_at(&cs[k], c, 0, 1); }
static double V_at(int k, double c) { return claims_at(&cs[k], c, 1, 1); }

/* Distance of node i to the snapshot's boundary polygon. */
static double edge_distance(const snapshot *s, int i)
{
    const double *p = s->x + 2 * i;
    double best = HUGE_VAL;
    for (int k = 0; k < s->nb; k++) {
        const double *a = s->x + 2 * s->bnd[k], *b = s->x + 2 * s->bnd[(k + 1) % s->nb];
        double e[2] = {b[0] - a[0], b[1] - a[1]}, w[2] = {p[0] - a[0], p[1] - a[1]};
        double t = (w[0] * e[0] + w[1] * e[1]) / (e[0] * e[0] + e[1] * e[1]);
        t = t < 0 ? 0 : t > 1 ? 1 : t;
        best = fmin(best, hypot(w[0] - t * e[0], w[1] - t * e[1]));
    }
    return best;
}

/* Share of int |f_fr| dS carried within the band (triangle means). */
static double band_share(const snapshot *s)
{
    double *d = malloc((size_t)s->nn * sizeof *d), in = 0, all = 0;
    for (int i = 0; i < s->nn; i++) d[i] = edge_distance(s, i);
    for (int t = 0; t < s->nt; t++) {
        const int *n = s->tri + 3 * t;
        const double *a = s->x + 2 * n[0], *b = s->x + 2 * n[1], *c = s->x + 2 * n[2];
        double A = 0.5 * fabs((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]));
        double fm = 0, dm = 0;
        for (int j = 0; j < 3; j++) {
            fm += hypot(s->f_fr[2 * n[j]], s->f_fr[2 * n[j] + 1]) / 3;
            dm += d[n[j]] / 3;
        }
        all += A * fm;
        if (dm < band) in += A * fm;
    }
    free(d);
    return in / all;
}

static int eval(const char *id, double tol, double *m, int *pass)
{
    int ks[4] = {k01, k02, k04, ka1};
    if (!strcmp(id, "V_negative")) {
        *m = -HUGE_VAL;
        for (int j = 0; j < 4; j++)
            for (int i = 0; i < cs[ks[j]].n; i++)
                *m = fmax(*m, cs[ks[j]].V[i] + cs[ks[j]].Ve[i]);
        *pass = *m < tol;
    } else if (!strcmp(id, "contrast1_is_uniform")) {
        double c0 = cs[k02].x[0];
        *m = fmax(fabs(E_at(k02, c0) / E_at(kref, c0) - 1),
                  fabs(V_at(k02, c0) / V_at(kref, c0) - 1));
        *pass = c0 == 1.0 && *m < tol;
    } else if (!strcmp(id, "E_rises")) {
        /* smallest E(contrast 100) / E(contrast 1) over the curves */
        *m = HUGE_VAL;
        for (int j = 0; j < 4; j++) *m = fmin(*m, E_at(ks[j], 100) / E_at(ks[j], 1));
        *pass = *m > tol;
    } else if (!strcmp(id, "E_plateau")) {
        /* largest |log10 E(1e4) - log10 E(1e3)| */
        *m = 0;
        for (int j = 0; j < 4; j++)
            *m = fmax(*m, fabs(log10(E_at(ks[j], 1e4) / E_at(ks[j], 1e3))));
        *pass = *m < tol;
    } else if (!strcmp(id, "E_high")) {
        /* smallest E + err(E) over the curves at the largest contrast */
        *m = HUGE_VAL;
        for (int j = 0; j < 4; j++) {
            const curve *c = &cs[ks[j]];
            *m = fmin(*m, c->E[c->n - 1] + c->Ee[c->n - 1]);
        }
        *pass = *m >= tol;
    } else if (!strcmp(id, "E_mild_dependence")) {
        /* spread of log10 E across curves at contrast 1e3 over that at 1 */
        double lo1 = HUGE_VAL, hi1 = -HUGE_VAL, lo3 = HUGE_VAL, hi3 = -HUGE_VAL;
        for (int j = 0; j < 4; j++) {
            lo1 = fmin(lo1, log10(E_at(ks[j], 1))); hi1 = fmax(hi1, log10(E_at(ks[j], 1)));
            lo3 = fmin(lo3, log10(E_at(ks[j], 1e3))); hi3 = fmax(hi3, log10(E_at(ks[j], 1e3)));
        }
        *m = (hi3 - lo3) / (hi1 - lo1);
        *pass = *m < tol;
    } else if (!strcmp(id, "V_peak_near_100")) {
        /* largest |log10(contrast at max |V|) - 2| over the curves */
        *m = 0;
        for (int j = 0; j < 4; j++) {
            const curve *c = &cs[ks[j]];
            int b = 0;
            for (int i = 1; i < c->n; i++) if (fabs(c->V[i]) > fabs(c->V[b])) b = i;
            *m = fmax(*m, fabs(log10(c->x[b]) - 2));
        }
        *pass = *m <= tol;
    } else if (!strcmp(id, "V_grows_nu_alpha")) {
        /* smallest ratio of |V| at contrast 100 along nu 0.1 -> 0.2 -> 0.4
         * and alpha 0.5 -> 1 */
        double v1 = fabs(V_at(k01, 100)), v2 = fabs(V_at(k02, 100));
        double v4 = fabs(V_at(k04, 100)), va = fabs(V_at(ka1, 100));
        *m = fmin(fmin(v2 / v1, v4 / v2), va / v2);
        *pass = *m > tol;
    } else if (!strcmp(id, "E_ncc")) {
        /* largest distance of [E - err, E + err] outside "0.4 to 0.6" read
         * to its one significant digit, [0.35, 0.65], over nu */
        *m = 0;
        for (int i = 0; i < ncc[0].n; i++) {
            double lo = ncc[0].E[i] - ncc[0].Ee[i], hi = ncc[0].E[i] + ncc[0].Ee[i];
            *m = fmax(*m, hi < 0.35 ? 0.35 - hi : lo > 0.65 ? lo - 0.65 : 0);
        }
        *pass = *m <= tol;
    } else if (!strcmp(id, "V_ncc")) {
        /* the same for V: "2e-2 to 2e-1 um/min" to one significant digit,
         * [1.5e-2, 2.5e-1] um/min, is [0.75e-2, 0.125] in units of
         * R0 k / mu = 2 um/min; distance in decades */
        *m = 0;
        for (int i = 0; i < ncc[0].n; i++) {
            double lo = fabs(ncc[0].V[i]) - ncc[0].Ve[i], hi = fabs(ncc[0].V[i]) + ncc[0].Ve[i];
            *m = fmax(*m, hi < 0.75e-2 ? log10(0.75e-2 / hi) : lo > 0.125 ? log10(lo / 0.125) : 0);
        }
        *pass = *m <= tol;
    } else if (!strcmp(id, "tractions_peripheral")) {
        *m = band_share(&s_hi) / band_share(&s_lo);
        *pass = *m > tol;
    } else if (!strcmp(id, "speeds_fall")) {
        *m = claims_vc_max(&s_hi) / claims_vc_max(&s_lo);
        *pass = *m < tol;
    } else {
        return -1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    if (argc != 4) {
        fprintf(stderr, "usage: claims_fig2c CLAIMS.tsv PANEL.h5 NCC.h5\n");
        return 2;
    }
    hid_t f = panel_open(argv[2]), g = panel_open(argv[3]);
    nc = panel_curves(f, argv[2], cs);
    n_ncc = panel_curves(g, argv[3], ncc);
    k01 = claims_need(cs, nc, "nu0.1", argv[2]);
    k02 = claims_need(cs, nc, "nu0.2", argv[2]);
    k04 = claims_need(cs, nc, "nu0.4", argv[2]);
    ka1 = claims_need(cs, nc, "a1", argv[2]);
    kref = claims_need(cs, nc, "ref", argv[2]);
    if (cs[ka1].n_snap < 2) {
        fprintf(stderr, "claims_fig2c: %s: curve a1 needs two snapshots\n", argv[2]);
        return 1;
    }
    panel_snapshot(f, argv[2], cs[ka1].name, 0, &s_lo);
    panel_snapshot(f, argv[2], cs[ka1].name, 1, &s_hi);
    if (!s_lo.f_fr || !s_hi.f_fr) {
        fprintf(stderr, "claims_fig2c: %s: snapshots without f_fr\n", argv[2]);
        return 1;
    }
    int unconverged = claims_unconverged(&ncc[0]);
    unconverged += claims_unconverged_all(cs, nc);
    printf("snapshots at contrast %g and %g\n", s_lo.value, s_hi.value);
    int fails = claims_run(argv[1], eval);
    printf("%d unconverged points; %d claim(s) failed\n", unconverged, fails);
    panel_snapshot_free(&s_lo);
    panel_snapshot_free(&s_hi);
    H5Fclose(f);
    H5Fclose(g);
    return fails || unconverged ? 1 : 0;
}
