/* axes: frames, colour bars and legends drawn through page.c; see axes.h. */
#include "axes.h"

#include <math.h>
#include <plplot.h>
#include <stdio.h>
#include <string.h>

#include "plot.h"

/* Tick positions and their labels along one axis. */
typedef struct {
    int n;
    double at[64];
    char text[64][40];
    double major;  /* spacing for plbox (0: PLplot's own, log axes) */
    int nsub;
    int p;         /* the axis is labelled in units of 10^p          */
} ticks;

/* Linear axes: the step 1, 2 or 5 x 10^k giving at most nint intervals;
 * log axes: a label at every m-th decade, m making at most six labels. */
static void make_ticks(const axis *a, int nint, ticks *t)
{
    memset(t, 0, sizeof *t);
    double lo = fmin(a->lo, a->hi), hi = fmax(a->lo, a->hi), eps = 1e-9 * (hi - lo);
    if (a->log) {
        int k0 = (int)ceil(lo - 1e-9), k1 = (int)floor(hi + 1e-9);
        int m = (k1 - k0) / 6 + 1;
        t->major = m > 1 ? m : 0;
        t->nsub = m > 1 ? m : 0;
        for (int k = k0; k <= k1 && t->n < 64; k++) {
            if (((k % m) + m) % m) continue; /* decades 10^(j m) */
            t->at[t->n] = k;
            snprintf(t->text[t->n++], sizeof t->text[0], "10#u%d#d", k);
        }
        return;
    }
    double raw = (hi - lo) / nint, mag = pow(10, floor(log10(raw))), f = raw / mag;
    double step = (f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10) * mag;
    double big = fmax(fabs(lo), fabs(hi));
    t->p = big > 0 && (big < 2e-2 || big >= 1e4) ? (int)floor(log10(big)) : 0;
    double unit = pow(10, t->p);
    int dec = (int)fmax(0, -floor(log10(step / unit) + 1e-9));
    t->major = step;
    t->nsub = 0;
    for (double v = ceil((lo - eps) / step) * step; v <= hi + eps && t->n < 64; v += step) {
        double shown = fabs(v) < 0.5 * step ? 0 : v / unit;
        t->at[t->n] = v;
        snprintf(t->text[t->n++], sizeof t->text[0], "%.*f", dec, shown);
    }
}

static void axis_label(const axis *a, const ticks *t, char *buf, size_t n)
{
    const char *u = a->unit ? a->unit : "";
    int simple = !strpbrk(u, " /"); /* one symbol: no parentheses */
    if (t->p && *u) snprintf(buf, n, "%s / (10#u%d#d %s)", a->sym, t->p, u);
    else if (t->p) snprintf(buf, n, "%s / 10#u%d#d", a->sym, t->p);
    else if (*u) snprintf(buf, n, simple ? "%s / %s" : "%s / (%s)", a->sym, u);
    else snprintf(buf, n, "%s", a->sym);
}

void axes_draw(page *pg, double x0, double x1, double y0, double y1, const axis *x,
               const axis *y)
{
    ticks tx, ty;
    make_ticks(x, 5, &tx);
    make_ticks(y, 5, &ty);
    page_viewport(pg, x0, x1, y0, y1);
    plwind(x->lo, x->hi, y->lo, y->hi);
    plcol0(PLOT_FG);
    page_width(pg, 0.6);
    char xo[8] = "bcst", yo[8] = "bcst";
    if (x->log && !tx.major) strcat(xo, "l");
    if (y->log && !ty.major) strcat(yo, "l");
    plbox(xo, tx.major, tx.nsub, yo, ty.major, ty.nsub);
    page_frame(pg, "axes");
    double h = page_char_height(pg), wmax = 0, w, up, down, sup = 0;
    char lab[200];
    /* numbers: under the frame clear of it (a superscript raises them),
     * and right-aligned left of it */
    for (int i = 0; i < tx.n; i++) {
        page_text_extent(pg, tx.text[i], &w, &up, &down);
        sup = fmax(sup, up);
    }
    double dx = (sup + 0.25 * h) / h, below = 0;
    if (x->labels) {
        for (int i = 0; i < tx.n; i++) {
            page_mtex(pg, "b", dx, (tx.at[i] - x->lo) / (x->hi - x->lo), 0.5, tx.text[i]);
            page_text_extent(pg, tx.text[i], &w, &up, &down);
            below = fmax(below, down);
        }
        axis_label(x, &tx, lab, sizeof lab);
        page_text_extent(pg, lab, &w, &up, &down);
        page_mtex(pg, "b", (dx * h + below + 0.3 * h + up) / h, 0.5, 0.5, lab);
    }
    if (y->labels) {
        for (int i = 0; i < ty.n; i++) {
            /* a number at the corner that would touch the x axis's first
             * number is left out (the other one marks the corner) */
            double pos = (ty.at[i] - y->lo) / (y->hi - y->lo), b[4], c[4];
            page_mtex_box(pg, "lv", 0.5, pos, 1.0, ty.text[i], b);
            int clash = 0;
            for (int j = 0; x->labels && j < tx.n && !clash; j++) {
                page_mtex_box(pg, "b", dx, (tx.at[j] - x->lo) / (x->hi - x->lo), 0.5,
                              tx.text[j], c);
                clash = b[0] < c[2] && c[0] < b[2] && b[1] < c[3] && c[1] < b[3];
            }
            if (clash) continue;
            page_mtex(pg, "lv", 0.5, pos, 1.0, ty.text[i]);
            page_text_extent(pg, ty.text[i], &w, &up, &down);
            wmax = fmax(wmax, w);
        }
        axis_label(y, &ty, lab, sizeof lab);
        page_text_extent(pg, lab, &w, &up, &down);
        page_mtex(pg, "l", (0.5 * h + wmax + 0.35 * h + down) / h, 0.5, 0.5, lab);
    }
}

void axes_colorbar(page *pg, double x0, double x1, double y0, double y1, double lo,
                   double hi, const char *label)
{
    page_viewport(pg, x0, x1, y0, y1);
    plwind(lo, hi, 0, 1);
    for (int i = 0; i < 64; i++) { /* the map's colours in 64 steps */
        PLFLT a = lo + (hi - lo) * i / 64.0, b = lo + (hi - lo) * (i + 1) / 64.0;
        PLFLT px[4] = {a, b, b, a}, py[4] = {0, 0, 1, 1};
        plcol1((i + 0.5) / 64.0);
        plfill(4, px, py);
    }
    axis ax = {lo, hi, 0, label, NULL, 1};
    ticks t;
    make_ticks(&ax, 3, &t); /* a short bar: few numbers */
    plcol0(PLOT_FG);
    page_width(pg, 0.6);
    plbox("bcst", t.major, 0, "bc", 0, 0);
    page_frame(pg, "colour bar");
    double h = page_char_height(pg), w, up, down, sup = 0, below = 0;
    for (int i = 0; i < t.n; i++) {
        page_text_extent(pg, t.text[i], &w, &up, &down);
        sup = fmax(sup, up);
        below = fmax(below, down);
    }
    double d = (sup + 0.25 * h) / h;
    for (int i = 0; i < t.n; i++)
        page_mtex(pg, "b", d, (t.at[i] - lo) / (hi - lo), 0.5, t.text[i]);
    char lab[200];
    axis_label(&ax, &t, lab, sizeof lab);
    page_text_extent(pg, lab, &w, &up, &down);
    page_mtex(pg, "b", (d * h + below + 0.3 * h + up) / h, 0.5, 0.5, lab);
}

double axes_legend(page *pg, double x0, double y1, double colw, int ncol, int n,
                   const legend_entry *e)
{
    /* rows as tall as the tallest entry (sub- and superscripts included) */
    double P = pg->text_pt, sample = 2.2 * P, up = 0, down = 0, w, u, d;
    for (int k = 0; k < n; k++) {
        page_text_extent(pg, e[k].text, &w, &u, &d);
        up = fmax(up, u);
        down = fmax(down, d);
    }
    double row = up + down + 0.1 * P, pad = 0.15 * P;
    int rows = (n + ncol - 1) / ncol;
    double hgt = rows * row + 2 * pad;
    pg->group = 1;
    page_viewport(pg, x0, x0 + ncol * colw, y1 - hgt, y1);
    page_frame(pg, "legend");
    for (int k = 0; k < n; k++) {
        double x = x0 + (k / rows) * colw + 0.3 * P;
        double y = y1 - pad - (k % rows) * row - up; /* the entry's reference line */
        plvpor(0, 1, 0, 1);
        plwind(0, pg->w, 0, pg->h); /* world = page points for the samples */
        plcol0(e[k].col);
        page_width(pg, e[k].width);
        if (e[k].style) {
            PLFLT lx[2] = {x, x + sample}, ly[2] = {y, y};
            pllsty(e[k].style);
            plline(2, lx, ly);
            pllsty(1);
        } else {
            PLFLT px = x + 0.5 * sample, py = y;
            plpoin(1, &px, &py, e[k].marker);
        }
        page_width(pg, 0.6);
        plcol0(PLOT_FG);
        page_text(pg, x + sample + 0.4 * P, y, 0, e[k].text);
    }
    pg->group = 0;
    return hgt;
}
