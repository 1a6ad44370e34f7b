/* claims_fig3b: the published trends of Fig. 3(b) (self-propulsion of
 * interior cells), listed in paper/claims_fig3b.tsv.
 *
 *   claims_fig3b CLAIMS.tsv PANEL.h5
 *
 * PANEL: curves z0.1, z1, z10 (zeta), beta from 0, curve z1 with snapshots
 * at a small and a large beta (with v0).  Exit status 1 if a CHECK claim
 * fails or a point did not converge. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "claims.h"

typedef struct {
    claims_panel p;
    int kz[3];     /* curves z0.1, z1, z10 */
    snapshot s_hi; /* curve z1 at its large beta */
} fig3b;

static int eval(const char *id, double tol, double *m, int *pass, void *ctx)
{
    const fig3b *q = ctx;
    const curve *cs = q->p.cs;
    const int *kz = q->kz;
    const snapshot *s_hi = &q->s_hi;
    if (!strcmp(id, "interior_polarised")) {
        /* mean v0_y over the mean |v0| at the large-beta snapshot: -1 when
         * every interior cell crawls against the tension gradient (-y) */
        double sy = 0, sa = 0;
        for (int i = 0; i < s_hi->nn; i++) {
            sy += s_hi->v0[2 * i + 1];
            sa += hypot(s_hi->v0[2 * i], s_hi->v0[2 * i + 1]);
        }
        *m = sy / sa;
        *pass = *m < tol;
    } else if (!strcmp(id, "E_approaches_1")) {
        *m = HUGE_VAL;
        /* smallest over zeta of E + err(E) at the largest beta */
        for (int j = 0; j < 3; j++) {
            const curve *c = &cs[kz[j]];
            *m = fmin(*m, c->E[c->n - 1] + c->Ee[c->n - 1]);
        }
        *pass = *m >= tol;
    } else if (!strcmp(id, "E_gain")) {
        *m = HUGE_VAL;
        for (int j = 0; j < 3; j++) {
            const curve *c = &cs[kz[j]];
            *m = fmin(*m, c->E[c->n - 1] / c->E[0]);
        }
        *pass = *m > tol;
    } else if (!strcmp(id, "V_grows")) {
        /* smallest |V(beta_max)| / |V(0)|; |V| must not fall along beta */
        int mono = 1;
        *m = HUGE_VAL;
        for (int j = 0; j < 3; j++) {
            const curve *c = &cs[kz[j]];
            for (int i = 1; i < c->n; i++) mono &= fabs(c->V[i]) >= fabs(c->V[i - 1]);
            *m = fmin(*m, fabs(c->V[c->n - 1] / c->V[0]));
        }
        *pass = mono && *m > tol;
    } else if (!strcmp(id, "V_direction")) {
        *m = -HUGE_VAL;
        for (int j = 0; j < 3; j++)
            for (int i = 0; i < cs[kz[j]].n; i++)
                *m = fmax(*m, cs[kz[j]].V[i] + cs[kz[j]].Ve[i]);
        *pass = *m < tol;
    } else if (!strcmp(id, "E_saturates")) {
        /* largest |log10 E(last) / E(second to last)| */
        *m = 0;
        for (int j = 0; j < 3; j++) {
            const curve *c = &cs[kz[j]];
            *m = fmax(*m, fabs(log10(c->E[c->n - 1] / c->E[c->n - 2])));
        }
        *pass = *m < tol;
    } else {
        return -1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    static fig3b q;
    claims_args(argc, 3, "claims_fig3b CLAIMS.tsv PANEL.h5");
    claims_open(&q.p, argv[2]);
    claims_zeta_series(&q.p, q.kz, "claims_fig3b", "two snapshots");
    panel_snapshot(q.p.f, argv[2], q.p.cs[q.kz[1]].name, 1, &q.s_hi);
    if (!q.s_hi.v0) {
        fprintf(stderr, "claims_fig3b: %s: snapshot without v0\n", argv[2]);
        return 1;
    }
    int unconverged = claims_unconverged_all(q.p.cs, q.p.nc);
    printf("large-beta snapshot at beta = %g\n", q.s_hi.value);
    int status = claims_finish(argv[1], eval, &q, unconverged, "");
    panel_snapshot_free(&q.s_hi);
    claims_close(&q.p);
    return status;
}
