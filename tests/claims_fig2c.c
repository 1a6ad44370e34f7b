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
#include "ff_geom.h"

enum { NU01, NU02, NU04, A1, REF };
typedef struct {
    claims_panel p, ncc;        /* the panel and the neural-crest point */
    int k[5];                   /* curves nu0.1, nu0.2, nu0.4, a1, ref */
    snapshot s_lo, s_hi;        /* curve a1 at its two contrasts */
} fig2c;

static const double band = 0.1; /* friction.band of the panels (params/ci_fig2c.ini) */

/* Share of int |f_fr| dS carried within the band (triangle means; the
 * distance to the edge polygon from the geometry layer). */
static double band_share(const snapshot *s)
{
    ff_mesh msh = claims_mesh(s);
    double *d = malloc((size_t)s->nn * sizeof *d), in = 0, all = 0;
    if (!d) {
        fprintf(stderr, "claims_fig2c: out of memory\n");
        exit(1);
    }
    ff_geom_edge_distance(&msh, msh.x, d);
    for (int t = 0; t < s->nt; t++) {
        const int *n = s->tri + 3 * t;
        double A = fabs(ff_geom_tri_area(&msh, msh.x, t));
        double fm = 0, dm = 0;
        for (int j = 0; j < 3; j++) {
            fm += hypot(s->f_fr[2 * n[j]], s->f_fr[2 * n[j] + 1]) / 3;
            dm += d[n[j]] / 3;
        }
        all += A * fm;
        if (dm < band) in += A * fm;
    }
    free(d);
    claims_mesh_free(&msh);
    return in / all;
}

static double E_at(const curve *c, double z) { return claims_at(c, z, 0, 1); }
static double V_at(const curve *c, double z) { return claims_at(c, z, 1, 1); }

static int eval(const char *id, double tol, double *m, int *pass, void *ctx)
{
    const fig2c *q = ctx;
    const curve *cs = q->p.cs, *ncc = q->ncc.cs;
    int k01 = q->k[NU01], k02 = q->k[NU02], k04 = q->k[NU04], ka1 = q->k[A1], kref = q->k[REF];
    int ks[4] = {k01, k02, k04, ka1};
    if (!strcmp(id, "V_negative")) {
        *m = -HUGE_VAL;
        for (int j = 0; j < 4; j++)
            for (int i = 0; i < cs[ks[j]].n; i++)
                *m = fmax(*m, cs[ks[j]].V[i] + cs[ks[j]].Ve[i]);
        *pass = *m < tol;
    } else if (!strcmp(id, "contrast1_is_uniform")) {
        double c0 = cs[k02].x[0];
        *m = fmax(fabs(E_at(&cs[k02], c0) / E_at(&cs[kref], c0) - 1),
                  fabs(V_at(&cs[k02], c0) / V_at(&cs[kref], c0) - 1));
        *pass = c0 == 1.0 && *m < tol;
    } else if (!strcmp(id, "E_rises")) {
        /* smallest E(contrast 100) / E(contrast 1) over the curves */
        *m = HUGE_VAL;
        for (int j = 0; j < 4; j++) *m = fmin(*m, E_at(&cs[ks[j]], 100) / E_at(&cs[ks[j]], 1));
        *pass = *m > tol;
    } else if (!strcmp(id, "E_plateau")) {
        /* largest |log10 E(1e4) - log10 E(1e3)| */
        *m = 0;
        for (int j = 0; j < 4; j++)
            *m = fmax(*m, fabs(log10(E_at(&cs[ks[j]], 1e4) / E_at(&cs[ks[j]], 1e3))));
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
            lo1 = fmin(lo1, log10(E_at(&cs[ks[j]], 1))); hi1 = fmax(hi1, log10(E_at(&cs[ks[j]], 1)));
            lo3 = fmin(lo3, log10(E_at(&cs[ks[j]], 1e3))); hi3 = fmax(hi3, log10(E_at(&cs[ks[j]], 1e3)));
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
        double v1 = fabs(V_at(&cs[k01], 100)), v2 = fabs(V_at(&cs[k02], 100));
        double v4 = fabs(V_at(&cs[k04], 100)), va = fabs(V_at(&cs[ka1], 100));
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
        *m = band_share(&q->s_hi) / band_share(&q->s_lo);
        *pass = *m > tol;
    } else if (!strcmp(id, "speeds_fall")) {
        *m = claims_vc_max(&q->s_hi) / claims_vc_max(&q->s_lo);
        *pass = *m < tol;
    } else {
        return -1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    static fig2c q;
    claims_args(argc, 4, "claims_fig2c CLAIMS.tsv PANEL.h5 NCC.h5");
    claims_open(&q.p, argv[2]);
    claims_open(&q.ncc, argv[3]);
    static const char *const names[5] = {"nu0.1", "nu0.2", "nu0.4", "a1", "ref"};
    claims_need_all(&q.p, 5, names, q.k);
    const curve *cs = q.p.cs, *a1 = &cs[q.k[A1]];
    if (a1->n_snap < 2) {
        fprintf(stderr, "claims_fig2c: %s: curve a1 needs two snapshots\n", argv[2]);
        return 1;
    }
    panel_snapshot(q.p.f, argv[2], a1->name, 0, &q.s_lo);
    panel_snapshot(q.p.f, argv[2], a1->name, 1, &q.s_hi);
    if (!q.s_lo.f_fr || !q.s_hi.f_fr) {
        fprintf(stderr, "claims_fig2c: %s: snapshots without f_fr\n", argv[2]);
        return 1;
    }
    int unconverged = claims_unconverged(&q.ncc.cs[0]);
    unconverged += claims_unconverged_all(cs, q.p.nc);
    printf("snapshots at contrast %g and %g\n", q.s_lo.value, q.s_hi.value);
    int status = claims_finish(argv[1], eval, &q, unconverged, "");
    panel_snapshot_free(&q.s_lo);
    panel_snapshot_free(&q.s_hi);
    claims_close(&q.p);
    claims_close(&q.ncc);
    return status;
}
