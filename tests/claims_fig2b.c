/* claims_fig2b: the published trends of Fig. 2(b) (stick-slip friction),
 * listed in paper/claims_fig2b.tsv.
 *
 *   claims_fig2b CLAIMS.tsv PANEL.h5
 *
 * PANEL: stick-slip curves (any names not starting with "ref"), among them
 * nu0.2 (nu 0.2, alpha 0.5) with its best-E snapshot, and the uniform-law
 * references ref_low (zeta = zeta_slip) and ref_high (zeta = zeta_stick) at
 * the same nu and alpha.  A stick-slip curve with unconverged points (the
 * alpha = 1 trailing-tip failure, see README) is left out of the claims and
 * reported; the claims need at least two complete curves.  Exit status 1 if
 * a CHECK claim fails. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "claims.h"

enum { NU02, REF_LOW, REF_HIGH };
typedef struct {
    claims_panel p;
    int use[MAXC], nuse;  /* the complete stick-slip curves */
    int k[3];             /* curves nu0.2, ref_low, ref_high */
    snapshot best;        /* nu0.2 at its largest E */
} fig2b;

static int argmax(const curve *c, int absV)
{
    int b = 0;
    for (int i = 1; i < c->n; i++)
        if ((absV ? fabs(c->V[i]) : c->E[i]) > (absV ? fabs(c->V[b]) : c->E[b])) b = i;
    return b;
}

/* Mean tangent coefficient over edge nodes and over nodes farther than
 * 0.3 R from the edge (distance to the nearest edge node). */
static void coef_edge_centre(const snapshot *s, double *edge, double *centre)
{
    double se = 0, sc = 0;
    int ne = 0, ncn = 0;
    for (int k = 0; k < s->nb; k++, ne++) se += s->eta_t[s->bnd[k]];
    for (int i = 0; i < s->nn; i++) {
        double d = HUGE_VAL;
        for (int k = 0; k < s->nb; k++)
            d = fmin(d, hypot(s->x[2 * i] - s->x[2 * s->bnd[k]],
                              s->x[2 * i + 1] - s->x[2 * s->bnd[k] + 1]));
        if (d > 0.3) { sc += s->eta_t[i]; ncn++; }
    }
    *edge = se / ne;
    *centre = ncn ? sc / ncn : NAN;
}

static double rel(double a, double b) { return fabs(a / b - 1); }

static int eval(const char *id, double tol, double *m, int *pass, void *ctx)
{
    const fig2b *q = ctx;
    const curve *cs = q->p.cs;
    const int *use = q->use, nuse = q->nuse;
    const curve *c2 = &cs[q->k[NU02]], *lo = &cs[q->k[REF_LOW]], *hi = &cs[q->k[REF_HIGH]];
    if (!strcmp(id, "limit_low") || !strcmp(id, "limit_high")) {
        /* the end of the stick-slip curve against the reference law at the
         * same end (a reference curve holds its one state at both ends) */
        int i = id[6] == 'l' ? 0 : c2->n - 1;
        const curve *r = id[6] == 'l' ? lo : hi;
        int j = id[6] == 'l' ? 0 : r->n - 1;
        *m = fmax(rel(c2->E[i], r->E[j]), rel(c2->V[i], r->V[j]));
        *pass = *m < tol;
    } else if (!strcmp(id, "E_optimum")) {
        *m = HUGE_VAL;
        /* smallest over the curves of E + err(E) at the largest E: the
         * located maximum (ffsweep optimum = E) where the panel has one */
        for (int j = 0; j < nuse; j++) {
            const curve *c = &cs[use[j]];
            int b = argmax(c, 0);
            double e = c->E[b] + c->Ee[b];
            if (c->opt[0].found && c->opt[0].converged)
                e = fmax(e, c->opt[0].E + c->opt[0].Ee);
            printf("  E_optimum: %s: E = %.4f +- %.4f at v* = %.4g%s\n", c->name,
                   c->opt[0].found ? c->opt[0].E : c->E[b],
                   c->opt[0].found ? c->opt[0].Ee : c->Ee[b],
                   c->opt[0].found ? c->opt[0].x : c->x[b],
                   c->opt[0].found ? (c->opt[0].bracketed ? " (located)" : " (search stopped)")
                                   : " (grid point)");
            *m = fmin(*m, e);
        }
        *pass = *m >= tol;
    } else if (!strcmp(id, "E_optimum_gain")) {
        *m = HUGE_VAL;
        for (int j = 0; j < nuse; j++) {
            const curve *c = &cs[use[j]];
            *m = fmin(*m, c->E[argmax(c, 0)] / fmax(c->E[0], c->E[c->n - 1]));
        }
        *pass = *m > tol;
    } else if (!strcmp(id, "V_max_intermediate")) {
        /* smallest ratio of max |V| to the larger |V| of the two limits */
        *m = HUGE_VAL;
        for (int j = 0; j < nuse; j++) {
            const curve *c = &cs[use[j]];
            int b = argmax(c, 1);
            double ends = fmax(fabs(c->V[0]), fabs(c->V[c->n - 1]));
            *m = fmin(*m, b > 0 && b < c->n - 1 ? fabs(c->V[b]) / ends : 0);
        }
        *pass = *m > tol;
    } else if (!strcmp(id, "reversal")) {
        /* smallest V - err(V) at the optimum (max E) and at max |V| */
        *m = HUGE_VAL;
        for (int j = 0; j < nuse; j++) {
            const curve *c = &cs[use[j]];
            int a = argmax(c, 0), b = argmax(c, 1);
            *m = fmin(*m, fmin(c->V[a] - c->Ve[a], c->V[b] - c->Ve[b]));
        }
        *pass = *m > tol;
    } else if (!strcmp(id, "eta_t_edge_low")) {
        double e, ce;
        coef_edge_centre(&q->best, &e, &ce);
        *m = e / ce;
        *pass = *m < tol;
    } else if (!strcmp(id, "optimum_insensitive")) {
        /* spread of log10 E at the optimum across curves over the spread
         * at the low-v* limit */
        double a0 = HUGE_VAL, a1 = -HUGE_VAL, b0 = HUGE_VAL, b1 = -HUGE_VAL;
        for (int j = 0; j < nuse; j++) {
            const curve *c = &cs[use[j]];
            double eo = log10(c->E[argmax(c, 0)]), el = log10(c->E[0]);
            a0 = fmin(a0, eo); a1 = fmax(a1, eo);
            b0 = fmin(b0, el); b1 = fmax(b1, el);
        }
        *m = (a1 - a0) / (b1 - b0);
        *pass = *m < tol;
    } else {
        return -1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    static fig2b q;
    claims_args(argc, 3, "claims_fig2b CLAIMS.tsv PANEL.h5");
    claims_open(&q.p, argv[2]);
    static const char *const names[3] = {"nu0.2", "ref_low", "ref_high"};
    claims_need_all(&q.p, 3, names, q.k);
    const curve *cs = q.p.cs, *nu02 = &cs[q.k[NU02]];
    int unconverged = 0;
    for (int k = 0; k < q.p.nc; k++) {
        int u = claims_unconverged(&cs[k]);
        if (strncmp(cs[k].name, "ref", 3) && !u) q.use[q.nuse++] = k;
        if (u) printf("curve %s: %d unconverged point(s), left out of the claims\n",
                      cs[k].name, u);
        if (u && (k == q.k[NU02] || k == q.k[REF_LOW] || k == q.k[REF_HIGH])) unconverged += u;
    }
    int kb = -1;
    for (int j = 0; j < nu02->n_snap && kb < 0; j++) {
        panel_snapshot(q.p.f, argv[2], nu02->name, j, &q.best);
        if (q.best.best && q.best.eta_t) kb = j;
        else panel_snapshot_free(&q.best);
    }
    if (kb < 0 || q.nuse < 2) {
        fprintf(stderr, "claims_fig2b: %s: needs the best-E snapshot of nu0.2 and two "
                "complete stick-slip curves (has %d)\n", argv[2], q.nuse);
        return 1;
    }
    printf("optimum snapshot of nu0.2 at v* = %g (E = %.3g)\n", q.best.value, q.best.E);
    int status = claims_finish(argv[1], eval, &q, unconverged,
                               " in the curves the claims need");
    panel_snapshot_free(&q.best);
    claims_close(&q.p);
    return status;
}
