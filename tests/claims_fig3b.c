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

static curve cs[MAXC];
static int nc, kz[3];
static snapshot s_hi;

static int eval(const char *id, double tol, double *m, int *pass)
{
    if (!strcmp(id, "interior_polarised")) {
        /* mean v0_y over the mean |v0| at the large-beta snapshot: -1 when
         * every interior cell crawls against the tension gradient (-y) */
        double sy = 0, sa = 0;
        for (int i = 0; i < s_hi.nn; i++) {
            sy += s_hi.v0[2 * i + 1];
            sa += hypot(s_hi.v0[2 * i], s_hi.v0[2 * i + 1]);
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
    if (argc != 3) {
        fprintf(stderr, "usage: claims_fig3b CLAIMS.tsv PANEL.h5\n");
        return 2;
    }
    hid_t f = panel_open(argv[2]);
    nc = panel_curves(f, argv[2], cs);
    const char *names[3] = {"z0.1", "z1", "z10"};
    for (int j = 0; j < 3; j++) kz[j] = claims_need(cs, nc, names[j], argv[2]);
    if (cs[kz[1]].n_snap < 2) {
        fprintf(stderr, "claims_fig3b: %s: curve z1 needs two snapshots\n", argv[2]);
        return 1;
    }
    panel_snapshot(f, argv[2], cs[kz[1]].name, 1, &s_hi);
    if (!s_hi.v0) {
        fprintf(stderr, "claims_fig3b: %s: snapshot without v0\n", argv[2]);
        return 1;
    }
    int unconverged = claims_unconverged_all(cs, nc);
    printf("large-beta snapshot at beta = %g\n", s_hi.value);
    int fails = claims_run(argv[1], eval);
    printf("%d unconverged points; %d claim(s) failed\n", unconverged, fails);
    panel_snapshot_free(&s_hi);
    H5Fclose(f);
    return fails || unconverged ? 1 : 0;
}
