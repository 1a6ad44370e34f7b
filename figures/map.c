/* map: one map panel of a snapshot; see map.h. */
#include "map.h"

#include <math.h>
#include <plplot.h>
#include <stdio.h>
#include <stdlib.h>

#include "fields.h"
#include "plot.h"
#include "sample.h"

double map_velocity_floor(const snapshot *s) { return MAP_RIGID * fabs(s->V); }

map_view map_fit(const map_style *st, const snapshot *s, double half)
{
    double b[4];
    fields_bbox(s, b);
    map_view v = {0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0};
    v.half = st->margin * (half > 0 ? half : 0.5 * fmax(b[1] - b[0], b[3] - b[2]));
    return v;
}

/* Arrows of u sampled on the grid over the window, each drawn twice:
 * wide (2.2 arrow_w) in the background colour, a halo that keeps them
 * visible on dark colours, then arrow_w wide in colour col.  Returns the
 * largest |u| on the grid (0: no arrow). */
static double grid_arrows(const map_style *st, const snapshot *s, const map_view *v,
                          const double *u, int col)
{
    int max = st->grid * st->grid;
    double *p = fields_alloc(2 * (size_t)max, "map"), *uv = fields_alloc(2 * (size_t)max, "map");
    sample_loc *loc = malloc((size_t)max * sizeof *loc);
    if (!loc) { fprintf(stderr, "map: out of memory\n"); exit(3); }
    double d = 2 * v->half / st->grid, umax = 0;
    int n = sample_grid(s->nt, s->tri, s->x, v->cx - v->half, v->cx + v->half,
                        v->cy - v->half, v->cy + v->half, d, max, p, loc);
    sample_eval(n, loc, s->tri, u, 2, uv);
    for (int i = 0; i < n; i++) umax = fmax(umax, hypot(uv[2 * i], uv[2 * i + 1]));
    if (umax > 0) { /* the halo first, then the arrows on it */
        plcol0(PLOT_BG);
        plwidth(2.2 * st->arrow_w);
        plot_quiver(n, p, uv, 0.9 * d / umax, 0.32 * d, 1);
        plcol0(col);
        plwidth(st->arrow_w);
        plot_quiver(n, p, uv, 0.9 * d / umax, 0.32 * d, 0);
    }
    free(p);
    free(uv);
    free(loc);
    return umax;
}

double map_draw(const map_style *st, const snapshot *s, const map_view *v, const double *f,
                double lo, double hi, const double *u, int col, double floor_u)
{
    plwind(v->cx - v->half, v->cx + v->half, v->cy - v->half, v->cy + v->half);
    if (f) plot_field_p1(s->nt, s->tri, s->x, f, lo, hi, st->subdiv);
    plcol0(PLOT_FG);
    plwidth(st->edge_w);
    plot_loop(s->nb, s->bnd, s->x);
    plwidth(st->base_w);
    double um = 0;
    for (int i = 0; i < s->nn; i++) um = fmax(um, hypot(u[2 * i], u[2 * i + 1]));
    if (um > floor_u) {
        um = grid_arrows(st, s, v, u, col);
        plwidth(1.0);
    }
    return um;
}

double map_density(const map_style *st, const snapshot *s, const map_view *v, double d,
                   double floor_u)
{
    double *rn = fields_alloc((size_t)s->nn, "map"), *vc = fields_alloc(2 * (size_t)s->nn, "map");
    fields_density(s, rn);
    fields_cluster_velocity(s, vc);
    plot_diverging();
    double um = map_draw(st, s, v, rn, 1 - d, 1 + d, vc, PLOT_FG, floor_u);
    free(rn);
    free(vc);
    return um;
}

double map_scalar(const map_style *st, const snapshot *s, const map_view *v, const double *f,
                  double lo, double hi, const double *u, int col)
{
    plot_viridis();
    return map_draw(st, s, v, f, lo, hi, u, col, 0);
}
