/* claims_eos: the equation-of-state appendix, paper/claims_eos.tsv.
 *
 *   claims_eos CLAIMS.tsv PANEL.h5
 *
 * PANEL: curves g (exponent 3/2) and g2 (exponent 2), zeta swept from
 * 0.01 to 100 (nu = 0.2, alpha = 1, uniform friction). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "claims.h"

typedef struct {
    claims_panel p;
    int kg[2]; /* curves g and g2 */
} eos;

static int eval(const char *id, double tol, double *m, int *pass, void *ctx)
{
    const eos *q = ctx;
    const curve *cs = q->p.cs;
    const int *kg = q->kg;
    const curve *g = &cs[kg[0]], *g2 = &cs[kg[1]];
    if (!strcmp(id, "same_sign")) {
        *m = -HUGE_VAL;
        for (int j = 0; j < 2; j++)
            for (int i = 0; i < cs[kg[j]].n; i++)
                *m = fmax(*m, cs[kg[j]].V[i] + cs[kg[j]].Ve[i]);
        *pass = *m < tol;
    } else if (!strcmp(id, "plateau_low")) {
        *m = fmax(fabs(claims_slope(g, 0.01, 0.1)), fabs(claims_slope(g2, 0.01, 0.1)));
        *pass = *m < tol;
    } else if (!strcmp(id, "powerlaw_high")) {
        /* largest distance of the slope over [10, 100] from -0.8 */
        *m = fmax(fabs(claims_slope(g, 10, 100) + 0.8), fabs(claims_slope(g2, 10, 100) + 0.8));
        *pass = *m < tol;
    } else if (!strcmp(id, "quantitative_only")) {
        /* largest |log10 E_g2 / E_g| over zeta: differs, by less than a decade */
        *m = 0;
        for (int i = 0; i < g->n; i++) *m = fmax(*m, fabs(log10(g2->E[i] / g->E[i])));
        *pass = *m > 0.01 && *m < tol;
    } else {
        return -1;
    }
    return 0;
}

int main(int argc, char **argv)
{
    static eos q;
    claims_args(argc, 3, "claims_eos CLAIMS.tsv PANEL.h5");
    claims_open(&q.p, argv[2]);
    static const char *const names[2] = {"g", "g2"};
    claims_need_all(&q.p, 2, names, q.kg);
    int status = claims_finish(argv[1], eval, &q, claims_unconverged_all(q.p.cs, q.p.nc), "");
    claims_close(&q.p);
    return status;
}
