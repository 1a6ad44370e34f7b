/* map: arrows on a regular grid; see map.h. */
#include "map.h"

#include <math.h>
#include <plplot.h>
#include <stdio.h>
#include <stdlib.h>

#include "plot.h"
#include "sample.h"

double map_grid_arrows(const snapshot *s, const double *u, double cx, double cy,
                       double half, int grid, int halo, int col, double lw)
{
    int max = grid * grid;
    double *p = malloc(2 * (size_t)max * sizeof *p), *uv = malloc(2 * (size_t)max * sizeof *uv);
    sample_loc *loc = malloc((size_t)max * sizeof *loc);
    if (!p || !uv || !loc) { fprintf(stderr, "map: out of memory\n"); exit(3); }
    double d = 2 * half / grid, umax = 0;
    int n = sample_grid(s->nt, s->tri, s->x, cx - half, cx + half, cy - half, cy + half, d,
                        max, p, loc);
    sample_eval(n, loc, s->tri, u, 2, uv);
    for (int i = 0; i < n; i++) umax = fmax(umax, hypot(uv[2 * i], uv[2 * i + 1]));
    if (umax > 0) { /* the halo first, then the arrows on it */
        plcol0(halo);
        plwidth(2.2 * lw);
        plot_quiver(n, p, uv, 0.9 * d / umax, 0.32 * d, 1);
        plcol0(col);
        plwidth(lw);
        plot_quiver(n, p, uv, 0.9 * d / umax, 0.32 * d, 0);
    }
    plwidth(1.0);
    free(p);
    free(uv);
    free(loc);
    return umax;
}
