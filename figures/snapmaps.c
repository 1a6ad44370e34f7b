/* snapmaps: the snapshot maps of a figure page; see snapmaps.h. */
#include "snapmaps.h"

#include <math.h>
#include <plplot.h>
#include <stdio.h>
#include <stdlib.h>

#include "map.h"
#include "plot.h"

#define GRID 15        /* arrows across a map */
#define SUBDIV 3       /* maps: each triangle drawn as SUBDIV^2 pieces */
#define FONT SNAPMAPS_FONT
#define FONT_SMALL SNAPMAPS_FONT_SMALL

/* Square world window around the snapshot's cluster in the page box
 * (points); centre and half width returned. */
static void map_window(const page *pg, const snapshot *s, const double b[4], double *cx,
                       double *cy, double *r)
{
    double xmin = HUGE_VAL, xmax = -HUGE_VAL, ymin = HUGE_VAL, ymax = -HUGE_VAL;
    for (int i = 0; i < s->nn; i++) {
        xmin = fmin(xmin, s->x[2 * i]); xmax = fmax(xmax, s->x[2 * i]);
        ymin = fmin(ymin, s->x[2 * i + 1]); ymax = fmax(ymax, s->x[2 * i + 1]);
    }
    *cx = 0.5 * (xmin + xmax);
    *cy = 0.5 * (ymin + ymax);
    *r = 0.53 * fmax(xmax - xmin, ymax - ymin);
    page_viewport(pg, b[0], b[1], b[2], b[3]);
    plwind(*cx - *r, *cx + *r, *cy - *r, *cy + *r);
}

static void edge(const page *pg, const snapshot *s)
{
    plcol0(1);
    page_width(pg, 0.8);
    plot_loop(s->nb, s->bnd, s->x);
    page_width(pg, 0.6);
}

/* extent of text below its reference line at the current font */
static double down_of(const page *pg, const char *t)
{
    double w, up, down;
    page_text_extent(pg, t, &w, &up, &down);
    return down;
}

/* One map in the square b: the scalar f on [lo, hi] in the current cmap1
 * (f NULL: none, white), arrows of u in colour col, and above it the line
 * "max |name| = ..." (the longest arrow), clear of the frame.  A field
 * below floor everywhere (roundoff of a rigid motion) gets no arrows,
 * which normalised to the grid would show noise as flow.  Returns the top
 * of that line (points). */
static double draw_map(page *pg, const snapshot *s, const double b[4], const double *f,
                       double lo, double hi, const double *u, int col, const char *name,
                       double floor_u)
{
    double cx, cy, r, um = 0;
    map_window(pg, s, b, &cx, &cy, &r);
    if (f) plot_field_p1(s->nt, s->tri, s->x, f, lo, hi, SUBDIV);
    edge(pg, s);
    for (int i = 0; i < s->nn; i++) um = fmax(um, hypot(u[2 * i], u[2 * i + 1]));
    if (um > floor_u) um = map_grid_arrows(s, u, cx, cy, r, GRID, 0, col, 0.8 * pg->scale);
    page_frame(pg, "map");
    char t[160], num[64];
    page_number(um > floor_u ? um : floor_u, 2, num, sizeof num);
    snprintf(t, sizeof t, um > floor_u ? "max |%s| = %s" : "|%s| < %s: no arrows", name, num);
    plcol0(1);
    page_font(pg, FONT_SMALL);
    double w, up, down, h = page_char_height(pg), disp = (down_of(pg, t) + 1) / h;
    page_text_extent(pg, t, &w, &up, &down);
    page_mtex(pg, "t", disp, 0.5, 0.5, t);
    page_font(pg, FONT);
    return b[3] + disp * h + up;
}

static double *density(const snapshot *s)
{
    double *rn = malloc((size_t)s->nn * sizeof *rn);
    if (!rn) { fprintf(stderr, "snapmaps: out of memory\n"); exit(3); }
    for (int i = 0; i < s->nn; i++) rn[i] = s->rho[i] / s->rho_star;
    return rn;
}

/* the second map's scalar: log10 eta_t or |f_fr| */
static double *second_field(const snapshot *s, int which)
{
    double *g = malloc((size_t)s->nn * sizeof *g);
    if (!g) { fprintf(stderr, "snapmaps: out of memory\n"); exit(3); }
    for (int i = 0; i < s->nn; i++)
        g[i] = which == 1 ? log10(s->eta_t[i]) : hypot(s->f_fr[2 * i], s->f_fr[2 * i + 1]);
    return g;
}

void snapmaps_ranges(int want, const snapshot *s, int ns, snapmaps *m)
{
    double rlo = HUGE_VAL, rhi = -HUGE_VAL, clo = HUGE_VAL, chi = -HUGE_VAL;
    int fric = ns > 0, v0 = ns > 0;
    for (int k = 0; k < ns; k++) {
        fric &= s[k].eta_t && s[k].f_fr;
        v0 &= s[k].v0 != NULL;
        for (int i = 0; i < s[k].nn; i++) {
            rlo = fmin(rlo, s[k].rho[i] / s[k].rho_star);
            rhi = fmax(rhi, s[k].rho[i] / s[k].rho_star);
            if (s[k].eta_t) {
                clo = fmin(clo, log10(s[k].eta_t[i]));
                chi = fmax(chi, log10(s[k].eta_t[i]));
            }
        }
    }
    m->d = fmax(fmax(rhi - 1, 1 - rlo), 1e-6);
    m->second = want == 1 && fric ? 1 : want == 2 && v0 ? 3 : 0;
    m->clo = clo;
    m->chi = chi;
    if (m->second == 1 && !(chi - clo > 1e-3)) { /* a uniform coefficient: its traction */
        m->second = 2;
        m->clo = 0;
        m->chi = -HUGE_VAL;
        for (int k = 0; k < ns; k++) {
            double *g = second_field(&s[k], 2);
            for (int i = 0; i < s[k].nn; i++) m->chi = fmax(m->chi, g[i]);
            free(g);
        }
        if (!(m->chi > 0)) m->chi = 1;
    }
}

/* Heights (points) a row's title lines take over its maps: one line
 * (two maps, room for the whole title) or two, and the line of the
 * arrows' maximum over each map. */
#define LINE(pt) ((0.47 + 0.61 + 0.75 + 0.61) * (pt) + 1.0) /* super- and subscripts */
double snapmaps_row_head(int nm)
{
    return (nm > 1 ? 1 : 2) * LINE(FONT) + LINE(FONT_SMALL) + 1;
}

/* Title lines centred on mid, the lowest clear above y (points). */
static void title_lines(page *pg, double mid, double y, int n, const char *const *t)
{
    for (int k = n - 1; k >= 0; k--) {
        double w, up, down;
        page_text_extent(pg, t[k], &w, &up, &down);
        page_text(pg, mid, y + down + 1, 0.5, t[k]);
        y += down + 1 + up;
    }
}

void snapmaps_row(page *pg, const char *head, const char *pt, const snapshot *s,
                  const snapmaps *m, double x0, double msz, double gap, double y0)
{
    int nm = m->second ? 2 : 1;
    double b[4] = {x0, x0 + msz, y0, y0 + msz};
    double *rn = density(s), *vc = malloc(2 * (size_t)s->nn * sizeof *vc);
    if (!vc) { fprintf(stderr, "snapmaps: out of memory\n"); exit(3); }
    for (int i = 0; i < s->nn; i++) { /* velocity in the cluster's frame */
        vc[2 * i] = s->v[2 * i];
        vc[2 * i + 1] = s->v[2 * i + 1] - s->V;
    }
    plot_diverging();
    /* cluster-frame speeds below 10^-6 |V|: a rigid translation */
    double top = draw_map(pg, s, b, rn, 1 - m->d, 1 + m->d, vc, 1, "v#dc#u", 1e-6 * fabs(s->V));
    if (m->second) {
        b[0] += msz + gap;
        b[1] += msz + gap;
        if (m->second == 3) {
            top = fmax(top, draw_map(pg, s, b, NULL, 0, 0, s->v0, 1, "v#d0#u", 0));
        } else {
            double *g = second_field(s, m->second);
            plot_viridis();
            plscol0(SNAPMAPS_COL_FRIC, 30, 80, 255);
            top = fmax(top, draw_map(pg, s, b, g, m->clo, m->chi, s->f_fr, SNAPMAPS_COL_FRIC, "f#dfr#u",
                                     0));
            free(g);
        }
    }
    /* the curve and the point: one line over two maps, else two */
    char one[400];
    snprintf(one, sizeof one, "%s: %s", head, pt);
    double mid = x0 + 0.5 * (nm * msz + (nm - 1) * gap);
    const char *lines[2] = {head, pt}, *single[1] = {one};
    plcol0(1);
    if (nm > 1) title_lines(pg, mid, top, 1, single);
    else title_lines(pg, mid, top, 2, lines);
    free(rn);
    free(vc);
}


void snapmaps_colorbars(page *pg, const snapmaps *m, double x0, double msz, double gap,
                        double y0, double y1)
{
    plot_diverging();
    axes_colorbar(pg, x0 + 0.1 * msz, x0 + 0.9 * msz, y0, y1, 1 - m->d, 1 + m->d,
                  "#gr/#gr#u*#d");
    if (m->second == 1 || m->second == 2) {
        plot_viridis();
        double bx = x0 + msz + gap;
        axes_colorbar(pg, bx + 0.1 * msz, bx + 0.9 * msz, y0, y1, m->clo, m->chi,
                      m->second == 1 ? "log#d10#u(#gy#dt#u R#u2#d/#gm)" : "|f#dfr#u|");
    }
}
