/* snapmaps: the snapshot maps of a figure page; see snapmaps.h. */
#include "snapmaps.h"

#include <math.h>
#include <plplot.h>
#include <stdio.h>
#include <stdlib.h>

#include "fields.h"
#include "map.h"
#include "plot.h"

#define FONT SNAPMAPS_FONT
#define FONT_SMALL SNAPMAPS_FONT_SMALL

/* A printed map: 15 arrows across (the movie frames, four times the
 * area, take 19), edge and arrows 0.8 pt, the page's 0.6 pt lines after
 * them, the window 6 % wider than the cluster. */
static map_style style(const page *pg)
{
    return (map_style){15, 3, 1.06, 0.8 * pg->scale, 0.8 * pg->scale, 0.6 * pg->scale};
}

/* extent of text below its reference line at the current font */
static double down_of(const page *pg, const char *t)
{
    double w, up, down;
    page_text_extent(pg, t, &w, &up, &down);
    return down;
}

/* Above the map in the square b, clear of its frame, the line "max
 * |name| = ..." (the longest arrow, um), or "|name| < floor: no arrows";
 * returns the top of that line (points). */
static double arrow_line(page *pg, const double b[4], double um, double floor_u,
                         const char *name)
{
    char t[160], num[64];
    page_number(um > floor_u ? um : floor_u, 2, num, sizeof num);
    snprintf(t, sizeof t, um > floor_u ? "max |%s| = %s" : "|%s| < %s: no arrows", name, num);
    plcol0(PLOT_FG);
    page_font(pg, FONT_SMALL);
    double w, up, down, h = page_char_height(pg), disp = (down_of(pg, t) + 1) / h;
    page_text_extent(pg, t, &w, &up, &down);
    page_mtex(pg, "t", disp, 0.5, 0.5, t);
    page_font(pg, FONT);
    return b[3] + disp * h + up;
}

/* the second map's scalar: log10 eta_t or |f_fr| */
static double *second_field(const snapshot *s, int which)
{
    double *g = fields_alloc((size_t)s->nn, "snapmaps");
    if (which == 1) fields_log_coef(s, g);
    else fields_magnitude(s->nn, s->f_fr, g);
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
    m->d = fields_density_range(rlo, rhi);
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

/* The map square b on the page: its viewport, and the window around s. */
static map_view square(const page *pg, const map_style *st, const snapshot *s,
                       const double b[4])
{
    page_viewport(pg, b[0], b[1], b[2], b[3]);
    return map_fit(st, s, 0);
}

void snapmaps_row(page *pg, const char *head, const char *pt, const snapshot *s,
                  const snapmaps *m, double x0, double msz, double gap, double y0)
{
    int nm = m->second ? 2 : 1;
    double b[4] = {x0, x0 + msz, y0, y0 + msz};
    map_style st = style(pg);
    map_view v = square(pg, &st, s, b);
    double floor_u = map_velocity_floor(s); /* no arrows for a rigid translation */
    double um = map_density(&st, s, &v, m->d, floor_u);
    page_frame(pg, "map");
    double top = arrow_line(pg, b, um, floor_u, "v#dc#u");
    if (m->second) {
        b[0] += msz + gap;
        b[1] += msz + gap;
        v = square(pg, &st, s, b);
        if (m->second == 3) { /* v0 arrows on white */
            um = map_draw(&st, s, &v, NULL, 0, 0, s->v0, PLOT_FG, 0);
            page_frame(pg, "map");
            top = fmax(top, arrow_line(pg, b, um, 0, "v#d0#u"));
        } else {
            double *g = second_field(s, m->second);
            um = map_scalar(&st, s, &v, g, m->clo, m->chi, s->f_fr, PLOT_FRIC);
            page_frame(pg, "map");
            top = fmax(top, arrow_line(pg, b, um, 0, "f#dfr#u"));
            free(g);
        }
    }
    /* the curve and the point: one line over two maps, else two */
    char one[400];
    snprintf(one, sizeof one, "%s: %s", head, pt);
    double mid = x0 + 0.5 * (nm * msz + (nm - 1) * gap);
    const char *lines[2] = {head, pt}, *single[1] = {one};
    plcol0(PLOT_FG);
    if (nm > 1) title_lines(pg, mid, top, 1, single);
    else title_lines(pg, mid, top, 2, lines);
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
