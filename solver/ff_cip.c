/* ff_cip: the interior edges and the CIP edge matrix (the mathematics is
 * in ff_cip.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ff_cip.h"
#include "ff_p1.h"

int ff_cip_init(ff_cip *c, const ff_mesh *m, ff_err *err)
{
    memset(c, 0, sizeof *c);
    ff_mesh_side *h;
    FF_TRY(ff_mesh_sides(m, &h, err));
    c->node = malloc(sizeof *c->node * 4 * (size_t)(3 * m->nt / 2 + 1));
    if (!c->node) {
        free(h);
        return ff_err_set(err, FF_ENOMEM, "ff_cip_init: out of memory");
    }
    for (long i = 0; i + 1 < 3L * m->nt; i++)
        if (ff_mesh_same_edge(h + i, h + i + 1)) {
            int *n = c->node + 4 * c->ne++;
            n[0] = h[i].lo;
            n[1] = h[i].hi;
            n[2] = h[i].opp;
            n[3] = h[i + 1].opp;
            i++;
        }
    free(h);
    return FF_OK;
}

void ff_cip_free(ff_cip *c)
{
    free(c->node);
    memset(c, 0, sizeof *c);
}

int ff_cip_pattern(const ff_cip *c, const ff_mesh *m, ff_csc *D, ff_err *err)
{
    long np = 9L * m->nt + 16L * c->ne, q = 0;
    int *row = malloc(sizeof *row * (size_t)np), *col = malloc(sizeof *col * (size_t)np);
    if (!row || !col) {
        free(row); free(col);
        return ff_err_set(err, FF_ENOMEM, "ff_cip_pattern: out of memory");
    }
    for (int t = 0; t < m->nt; t++)
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++) {
                row[q] = m->tri[3 * t + a];
                col[q++] = m->tri[3 * t + b];
            }
    for (int e = 0; e < c->ne; e++)
        for (int a = 0; a < 4; a++)
            for (int b = 0; b < 4; b++) {
                row[q] = c->node[4 * e + a];
                col[q++] = c->node[4 * e + b];
            }
    int rc = ff_csc_pairs(D, m->nn, q, row, col, err);
    free(row);
    free(col);
    return rc;
}

void ff_cip_edge(const ff_cip *c, int e, const double *x, double K[4][4])
{
    const int *n = c->node + 4 * e;
    double p[4][2];
    for (int k = 0; k < 4; k++)
        for (int d = 0; d < 2; d++)
            p[k][d] = x[2 * n[k] + d];
    double t[2] = {p[1][0] - p[0][0], p[1][1] - p[0][1]}, h = hypot(t[0], t[1]);
    double nr[2] = {t[1] / h, -t[0] / h};
    /* g1: ends and third node of one triangle, g2 of the other (either
     * orientation: the gradients do not depend on it) */
    double g1[3][2], g2[3][2];
    ff_p1_gradients(p[0], p[1], p[2], g1);
    ff_p1_gradients(p[0], p[1], p[3], g2);
    double j[4];
    for (int k = 0; k < 2; k++)
        j[k] = (g1[k][0] - g2[k][0]) * nr[0] + (g1[k][1] - g2[k][1]) * nr[1];
    j[2] = g1[2][0] * nr[0] + g1[2][1] * nr[1];
    j[3] = -(g2[2][0] * nr[0] + g2[2][1] * nr[1]);
    double h3 = h * h * h;
    for (int a = 0; a < 4; a++)
        for (int b = 0; b < 4; b++) K[a][b] = h3 * j[a] * j[b];
}
