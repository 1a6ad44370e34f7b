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

static curve cs[MAXC];
static int nc, kg[2];

static double slope(const curve *c, double z0, double z1)
{
    return log(claims_at(c, z1, 0, 1) / claims_at(c, z0, 0, 1)) / log(z1 / z0);
}

static int eval(const char *id, double tol, double *m, int *pass)
{
    const curve *g = &cs[kg[0]], *g2 = &cs[kg[1]];
    if (!strcmp(id, "same_sign")) {
        *m = -HUGE_VAL;
        for (int j = 0; j < 2; j++)
            for (int i = 0; i < cs[kg[j]].n; i++)
                *m = fmax(*m, cs[kg[j]].V[i] + cs[kg[j]].Ve[i]);
        *pass = *m < tol;
    } else if (!strcmp(id, "plateau_low")) {
        *m = fmax(fabs(slope(g, 0.01, 0.1)), fabs(slope(g2, 0.01, 0.1)));
        *pass = *m < tol;
    } else if (!strcmp(id, "powerlaw_high")) {
        /* largest distance of the slope over [10, 100] from -0.8 */
        *m = fmax(fabs(slope(g, 10, 100) + 0.8), fabs(slope(g2, 10, 100) + 0.8));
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
    if (argc != 3) {
        fprintf(stderr, "usage: claims_eos CLAIMS.tsv PANEL.h5\n");
        return 2;
    }
    hid_t f = panel_open(argv[2]);
    nc = panel_curves(f, argv[2], cs);
    kg[0] = claims_need(cs, nc, "g", argv[2]);
    kg[1] = claims_need(cs, nc, "g2", argv[2]);
    int unconverged = claims_unconverged_all(cs, nc);
    int fails = claims_run(argv[1], eval);
    printf("%d unconverged points; %d claim(s) failed\n", unconverged, fails);
    H5Fclose(f);
    return fails || unconverged ? 1 : 0;
}
