/* ffplot: render a figure panel from its HDF5 file (headless, PLplot with
 * the cairo drivers: vector PDF and PNG), sized for print.
 *
 *   ffplot KIND PANEL.h5 OUTBASE [--boxes FILE]
 *                                     -> OUTBASE.pdf, OUTBASE.png; FILE: the
 *                                        text and frame boxes (page.h)
 *   ffplot convergence STUDY.h5 OUTBASE [--boxes FILE]
 *                                     the work-precision diagram (workprec.c)
 *   ffplot ink KIND PANEL.h5          check that the drawn text lies in the
 *                                     recorded boxes (ink())
 *   ffplot stats PANEL.h5             cost and error estimates per curve
 *
 * Every kind: E (log) and signed V (linear) against the swept parameter,
 * one line per curve with the error estimate as bars, unconverged points
 * as crosses (never joined), the legend above; and up to two snapshots,
 * one per row: the normalised density rho/rho* (white at rho*, blue
 * below, red above) with cluster-frame velocity arrows and, for the
 * friction panels, the tangent friction coefficient (log10, viridis; its
 * magnitude |f_fr| where the coefficient is uniform) with the friction
 * traction as blue arrows, or the self-propulsion velocity v0 as arrows.
 * Arrows sit on a regular grid (map.c, as in the movie frames).  A page
 * with maps is 7 in wide (two columns), one without 3.4 in (one column);
 * text is 7 pt or more at that size.  Colours: Okabe-Ito's colour-blind
 * safe set, by nu (or by curve), line style by alpha.
 * The kinds (table kinds[]) differ in the parameter and the maps.
 * Outputs are written under temporary names and renamed (ff_tmp.h: an
 * existing output that is not a regular file is refused, exit 2; a
 * signal removes the temporaries). */
#include <hdf5.h>
#include <hdf5_hl.h>
#include <math.h>
#include <plplot.h>
#include <stdio.h>
#include <stdlib.h>
#include <errno.h>
#include <string.h>
#include <unistd.h>

#include "axes.h"
#include "curves.h"
#include "page.h"
#include "panel.h"
#include "plot.h"
#include "snapmaps.h"
#include "workprec.h"

/* What distinguishes the panels: the swept parameter and the maps. */
typedef struct {
    const char *name;
    const char *xsym, *xunit;  /* PLplot escapes */
    const char *sym;           /* the parameter in snapshot titles */
    int xlog;
    int second_map;      /* 1: friction coefficient with friction arrows;
                            2: v0 arrows; 0: none */
    int best_only;       /* snapshots: only those at each curve's best E */
    int zeta_V;          /* plot zeta V (and the line -lambda alpha F0) */
} panel_kind;

static const panel_kind kinds[] = {
    {"fig2a", "#gz", "R#u2#d#gy/#gm", "#gz", 1, 0, 0, 0},
    {"fig2b", "v#u*#d", "R k/#gm", "v#u*#d", 1, 1, 1, 0},
    {"fig2c", "#gy#dp#u/#gy#di#u", NULL, "#gy#dp#u/#gy#di#u", 1, 1, 0, 0},
    {"fig2c_band", "band width", "R#d0#u", "band", 0, 0, 0, 0},
    {"fig3a", "#gl", NULL, "#gl", 0, 1, 0, 1},
    {"fig3b", "#gb", "R#u2#d k/(#gr#d0#u#gm)", "#gb", 0, 2, 0, 0},
    {"eos", "#gz", "R#u2#d#gy/#gm", "#gz", 1, 0, 0, 0},
};

/* cmap0 slots: plot.h's named colours, then one per curve from
 * PLOT_CURVE on */

#define X(v) (pk->xlog ? log10(v) : (v))
#define FONT SNAPMAPS_FONT /* points: numbers, labels, legend */

/* Colour and line style of curve k.  "nu = A, alpha = B": colour by nu
 * (Okabe-Ito blue, vermillion, bluish green, reddish purple, sky blue),
 * line style by alpha (0.25 long dashes, 0.5 solid, 1 short dashes);
 * "reference: ...": black or grey, dashed differently each; any other
 * label the next Okabe-Ito colour, solid. */
static void curve_style(const curve *cs, int k, int *col, int *style)
{
    const curve *c = &cs[k];
    double nu, al;
    *col = PLOT_CURVE + k;
    if (!strncmp(c->label, "reference", 9)) {
        int r = 0;
        for (int j = 0; j < k; j++) r += !strncmp(cs[j].label, "reference", 9);
        int grey = r % 2 ? 0 : 110;
        plscol0(*col, grey, grey, grey);
        *style = r % 2 ? 2 : 4;
        return;
    }
    if (sscanf(c->label, "nu = %lf, alpha = %lf", &nu, &al) == 2) {
        plot_okabe_ito(*col, nu < 0.15 ? 4 : nu < 0.3 ? 0 : nu < 0.6 ? 1 : 2);
        *style = al < 0.4 ? 3 : al < 0.75 ? 1 : 2;
        return;
    }
    int j = 0;
    for (int i = 0; i < k; i++) j += strncmp(cs[i].label, "reference", 9) != 0;
    plot_okabe_ito(*col, j);
    *style = 1;
}

/* factor of V on the velocity plot: zeta for the traction-blend panel */
static double vscale(const panel_kind *pk, const curve *c)
{
    return pk->zeta_V && isfinite(c->zeta) ? c->zeta : 1.0;
}

/* Ranges of the swept parameter (world: log10 when logarithmic), of
 * log10 E and of (zeta) V over all curves, error bars included. */
static void ranges(const panel_kind *pk, const curve *cs, int nc, double xr[2],
                   double er[2], double vr[2])
{
    double elo = HUGE_VAL, ehi = -HUGE_VAL;
    xr[0] = vr[0] = HUGE_VAL;
    xr[1] = vr[1] = -HUGE_VAL;
    for (int k = 0; k < nc; k++)
        for (int i = 0; i < cs[k].n; i++) {
            double sc = vscale(pk, &cs[k]), v = sc * cs[k].V[i], e = sc * cs[k].Ve[i];
            xr[0] = fmin(xr[0], X(cs[k].x[i]));
            xr[1] = fmax(xr[1], X(cs[k].x[i]));
            if (!cs[k].conv[i]) continue;
            vr[0] = fmin(vr[0], v - e);
            vr[1] = fmax(vr[1], v + e);
            if (cs[k].E[i] > 0) {
                elo = fmin(elo, cs[k].E[i]);
                ehi = fmax(ehi, cs[k].E[i] + cs[k].Ee[i]);
            }
        }
    if (!(xr[1] > xr[0])) { xr[0] -= 0.5; xr[1] += 0.5; }
    if (!(elo < HUGE_VAL)) { elo = 1e-3; ehi = 1; }
    er[0] = floor(log10(elo));
    er[1] = ceil(log10(ehi) - 0.02); /* E <= 1: an error bar just above stays out */
    if (er[1] - er[0] < 1) er[1] = er[0] + 1;
    if (!(vr[0] < HUGE_VAL)) { vr[0] = -1; vr[1] = 1; }
    vr[1] = fmax(vr[1], 0);
    vr[0] = fmin(vr[0], 0);
    double pad = 0.06 * (vr[1] - vr[0]);
    if (!(pad > 0)) pad = 1;
    vr[0] -= pad;
    vr[1] += pad;
}

/* The curves of one plot (which: 0 E, 1 V) in the current window. */
static void draw_curves(const page *pg, const panel_kind *pk, const curve *cs, int nc,
                        int which, const double xr[2])
{
    /* solid curves first, dashed and dotted ones over them: a dashed curve
     * that coincides with a solid one stays visible */
    for (int pass = 0; pass < 2; pass++)
    for (int k = 0; k < nc; k++) {
        const curve *c = &cs[k];
        int col, st;
        curve_style(cs, k, &col, &st);
        if ((st != 1) != pass) continue;
        PLFLT x[MAXN], y[MAXN], lo[MAXN], hi[MAXN];
        double sc = which ? vscale(pk, c) : 1;
        int use[MAXN];
        for (int i = 0; i < c->n; i++)
            use[i] = c->conv[i] && (which || c->E[i] > 0);
        /* each run of usable points one line with its error bars
         * (curves.h: an unconverged point breaks the curve) */
        for (int i = 0, first, m; (m = curves_next_run(c->n, use, &i, &first)) > 0;) {
            for (int j = 0; j < m; j++) {
                int p = first + j;
                double val = sc * (which ? c->V[p] : c->E[p]), e = sc * (which ? c->Ve[p] : c->Ee[p]);
                x[j] = X(c->x[p]);
                y[j] = which ? val : log10(val);
                lo[j] = which ? val - e : log10(fmax(val - e, 1e-300 + 0.01 * val));
                hi[j] = which ? val + e : log10(val + e);
            }
            plcol0(col);
            pllsty(st);
            page_width(pg, 1.2);
            if (m > 1) plline(m, x, y);
            pllsty(1);
            page_width(pg, 0.6);
            plerry(m, x, lo, hi);
        }
        if (c->opt[which].found && c->opt[which].converged) {
            /* the located maximum: a dot in a circle, in the curve's colour */
            PLFLT px = X(c->opt[which].x);
            PLFLT py = which ? sc * c->opt[which].V : log10(c->opt[which].E);
            plcol0(col);
            page_width(pg, 0.8);
            plpoin(1, &px, &py, PLOT_SYM_OPT);
        }
        for (int i = 0; i < c->n; i++)
            if (!c->conv[i]) { /* unconverged: a cross, not joined */
                plcol0(PLOT_FG);
                page_width(pg, 0.8);
                PLFLT px = X(c->x[i]);
                PLFLT py = which ? sc * c->V[i] : log10(fmax(c->E[i], 1e-300));
                plpoin(1, &px, &py, PLOT_SYM_BAD);
            }
    }
    page_width(pg, 0.6);
    if (which) { /* zero line */
        PLFLT zx[2] = {xr[0], xr[1]}, zy[2] = {0, 0};
        plcol0(PLOT_FG); pllsty(2); plline(2, zx, zy); pllsty(1);
    }
    if (which && pk->zeta_V && nc > 0 && isfinite(cs[0].alpha) && isfinite(cs[0].F0)) {
        /* small-deformation estimate zeta V = -lambda alpha F0/k (black,
         * long dashes), lambda the swept parameter (linear axis) */
        PLFLT lx[2] = {xr[0], xr[1]};
        PLFLT ly[2] = {-xr[0] * cs[0].alpha * cs[0].F0, -xr[1] * cs[0].alpha * cs[0].F0};
        plcol0(PLOT_FG); pllsty(3); page_width(pg, 1.0); plline(2, lx, ly); pllsty(1);
        page_width(pg, 0.6);
    }
}

/* "nu = 0.2, alpha = 1" -> "#gn=0.2, #ga=1" (PLplot Greek) */
static void short_label(const char *in, char *out, size_t n)
{
    static const char *from[] = {"reference: ", "nu = ", "alpha = ", "zeta = ", "zeta_i = "};
    static const char *to[] = {"", "#gn=", "#ga=", "#gz=", "#gz#di#u="};
    size_t k = 0;
    while (*in && k + 12 < n) {
        size_t j, m = sizeof from / sizeof from[0];
        for (j = 0; j < m; j++)
            if (!strncmp(in, from[j], strlen(from[j]))) break;
        if (j < m) {
            k += (size_t)snprintf(out + k, n - k, "%s", to[j]);
            in += strlen(from[j]);
        } else {
            out[k++] = *in++;
        }
    }
    out[k] = 0;
}

/* The legend: one entry per curve, the small-deformation line, the
 * located maxima and unconverged points when there are any; as many
 * columns as fit in width w from x0, top at y1.  Returns its height. */
static double draw_legend(page *pg, const panel_kind *pk, const curve *cs, int nc,
                          double x0, double w, double y1)
{
    static char shorts[MAXC][160];
    legend_entry e[MAXC + 3];
    int n = 0, any_opt = 0, any_bad = 0;
    for (int k = 0; k < nc; k++) {
        int col, st;
        curve_style(cs, k, &col, &st);
        short_label(cs[k].label, shorts[k], sizeof shorts[k]);
        e[n++] = (legend_entry){col, st, 1.2, 0, shorts[k]};
        any_opt |= (cs[k].opt[0].found && cs[k].opt[0].converged) ||
                   (cs[k].opt[1].found && cs[k].opt[1].converged);
        for (int i = 0; i < cs[k].n; i++) any_bad |= !cs[k].conv[i];
    }
    if (pk->zeta_V) e[n++] = (legend_entry){PLOT_FG, 3, 1.0, 0, "-#gl#gaF#d0#u (small #gl)"};
    if (any_opt) e[n++] = (legend_entry){PLOT_FG, 0, 0.8, PLOT_SYM_OPT, "located maximum"};
    if (any_bad) e[n++] = (legend_entry){PLOT_FG, 0, 0.8, PLOT_SYM_BAD, "not converged"};
    double colw = 0, tw, up, dn;
    for (int k = 0; k < n; k++) {
        page_text_extent(pg, e[k].text, &tw, &up, &dn);
        colw = fmax(colw, tw + 3.6 * pg->text_pt);
    }
    int ncol = (int)fmax(1, floor(w / colw));
    if (ncol > n) ncol = n;
    colw = fmin(w / ncol, 1.4 * colw);
    return axes_legend(pg, x0, y1, colw, ncol, n, e);
}

/* How a page is drawn: to a file (dev, out) or into memory (mem, cap
 * bytes; its pixel size returned in wpx, hpx), with the box record, the
 * outlines of the boxes, without its text. */
typedef struct {
    const char *dev, *out;
    unsigned char *mem;
    size_t cap;
    int wpx, hpx;
    FILE *boxes;
    int show, no_text;
} render_opts;

static int render(const panel_kind *pk, hid_t f, const char *file, render_opts *o)
{
    static curve cs[MAXC];
    int nc = panel_curves(f, file, cs);
    /* at most two snapshots, one per row */
    snapshot s[2];
    const char *lab[2];
    int ns = 0;
    for (int k = 0; k < nc && ns < 2; k++)
        for (int j = 0; j < cs[k].n_snap && ns < 2; j++) {
            panel_snapshot(f, file, cs[k].name, j, &s[ns]);
            lab[ns] = cs[k].label;
            if (pk->best_only && !s[ns].best) panel_snapshot_free(&s[ns]);
            else ns++;
        }
    snapmaps mr;
    snapmaps_ranges(pk->second_map, s, ns, &mr);
    int nm = ns ? (mr.second ? 2 : 1) : 0;
    /* page (points): curves on the left, maps on the right, one row per
     * snapshot under its title lines, colour bars at the bottom */
    double W = ns ? 504 : 245, H = ns ? 302 : 300, top = 3, gap = 14, bars = 44;
    double rowhead = snapmaps_row_head(nm);
    double msz = ns ? fmin((H - top - bars - ns * rowhead - (ns - 1) * 4) / ns, 118) : 0;
    /* a single map column is at least as wide as its title lines */
    double colw = nm == 1 ? fmax(msz, 112) : msz;
    double right = ns ? nm * colw + (nm - 1) * gap + 22 : 0;
    page pg;
    if (!o->mem) page_open(&pg, o->dev, o->out, W / 72, H / 72, 200, o->boxes);
    else if (page_open_mem(&pg, W / 72, H / 72, 200, o->mem, o->cap, &o->wpx, &o->hpx,
                           o->boxes)) {
        fprintf(stderr, "ffplot: the page does not fit the ink check's buffer\n");
        exit(3);
    }
    pg.show = o->show;
    pg.no_text = o->no_text;
    plscmap0n(PLOT_CURVE + MAXC + 1);
    page_font(&pg, FONT);
    /* curves: legend on top, E above V sharing the parameter axis; room
     * for half a tick label between the frames and the legend */
    double lx0 = 4, lx1 = W - right - 6;
    double lh = draw_legend(&pg, pk, cs, nc, lx0, lx1 - lx0, H - top);
    double fx0 = lx0 + 46, fx1 = lx1 - 6, fy0 = 38, fy1 = H - top - lh - 9;
    double fh = 0.5 * (fy1 - fy0 - 14);
    double xr[2], er[2], vr[2];
    ranges(pk, cs, nc, xr, er, vr);
    axis ax = {xr[0], xr[1], pk->xlog, pk->xsym, pk->xunit, 1};
    axis ax_top = ax;
    ax_top.labels = 0;
    axis ae = {er[0], er[1], 1, "Lighthill efficiency #fiE#fn", NULL, 1};
    axis av = {vr[0], vr[1], 0, pk->zeta_V ? "#gzV" : "V", pk->zeta_V ? "k R/#gm" : "R k/#gm", 1};
    axes_draw(&pg, fx0, fx1, fy1 - fh, fy1, &ax_top, &ae);
    draw_curves(&pg, pk, cs, nc, 0, xr);
    axes_draw(&pg, fx0, fx1, fy0, fy0 + fh, &ax, &av);
    draw_curves(&pg, pk, cs, nc, 1, xr);
    /* maps */
    double mx0 = W - right + 10 + 0.5 * (colw - msz);
    for (int k = 0; k < ns; k++) {
        double y1 = H - top - k * (msz + rowhead + 4);
        char head[160], pt[200], v[64], e[64];
        short_label(lab[k], head, sizeof head);
        page_number(s[k].value, 3, v, sizeof v);
        page_number(s[k].E, 2, e, sizeof e);
        snprintf(pt, sizeof pt, "%s = %s, #fiE#fn = %s", pk->sym, v, e);
        snapmaps_row(&pg, head, pt, &s[k], &mr, mx0, msz, gap, y1 - rowhead - msz);
    }
    if (ns) snapmaps_colorbars(&pg, &mr, mx0, msz, gap, 34, 39); /* shared by the rows */
    for (int k = 0; k < ns; k++) panel_snapshot_free(&s[k]);
    return page_close(&pg);
}

/* 1 when curve group /name says complete = 1 (both passes run: the error
 * estimates exist); 0 when it says 0 or cannot be read. */
static int curve_complete(hid_t f, const char *name)
{
    char g[300];
    int v = 0;
    snprintf(g, sizeof g, "/%.256s", name);
    if (H5Aexists_by_name(f, g, "complete", H5P_DEFAULT) <= 0 ||
        H5LTget_attribute_int(f, g, "complete", &v) < 0)
        return 0;
    return v == 1;
}

/* Cost and accuracy of a panel: per curve, points converged, mean steps
 * and factorisations per steady state, solver time, largest relative
 * error estimates of E and V. */
static int stats(const char *file)
{
    static curve cs[MAXC];
    hid_t f = panel_open(file);
    int nc = panel_curves(f, file, cs);
    double tf = 0, tw = 0, np = 0, worst_E = 0, worst_V = 0;
    int missing = 0; /* curves without error estimates */
    printf("%-8s %6s %6s %8s %8s %9s %10s %10s\n", "curve", "points", "conv", "steps",
           "factor", "wall/s", "max dE/E", "max dV/V");
    for (int k = 0; k < nc; k++) {
        const curve *c = &cs[k];
        double st = 0, fa = 0, w = 0, eE = 0, eV = 0;
        int cv = 0;
        for (int i = 0; i < c->n; i++) {
            st += c->steps[i] / c->n;
            fa += c->fact[i] / c->n;
            w += c->wall[i] + c->wall_coarse[i];
            cv += c->conv[i] != 0;
            eE = fmax(eE, c->Ee[i] / fabs(c->E[i]));
            eV = fmax(eV, c->Ve[i] / fabs(c->V[i]));
        }
        if (!curve_complete(f, c->name)) {
            printf("%-8s %6d %6d %8.1f %8.1f %9.1f %10s %10s\n", c->name, c->n, cv, st, fa,
                   w, "missing", "missing");
            missing++;
        } else
            printf("%-8s %6d %6d %8.1f %8.1f %9.1f %10.2e %10.2e\n", c->name, c->n, cv,
                   st, fa, w, eE, eV);
        tf += fa * c->n;
        np += c->n;
        tw += w;
        worst_E = fmax(worst_E, eE);
        worst_V = fmax(worst_V, eV);
    }
    if (missing)
        printf("panel: %.0f points, %.1f factorisations per steady state (fine mesh), "
               "%.1f s solver time; error estimates missing: %d curve%s incomplete "
               "(a checkpoint: the coarse pass has not run)\n", np, tf / np, tw,
               missing, missing > 1 ? "s" : "");
    else
        printf("panel: %.0f points, %.1f factorisations per steady state (fine mesh), "
               "%.1f s solver time, worst error estimate E %.2e, V %.2e\n", np, tf / np,
               tw, worst_E, worst_V);
    H5Fclose(f);
    return 0;
}

/* ffplot ink KIND PANEL.h5: the page drawn in memory twice, with and
 * without its text; every pixel that differs is text ink, and must lie in
 * a recorded text box (within 0.5 pt): the estimated boxes the layout
 * check relies on hold the text actually drawn.  Prints the count of ink
 * pixels and of those outside every box; exit 1 if any is outside. */
static int ink(const panel_kind *pk, const char *file)
{
    size_t cap = (size_t)1600 * 1000 * 3; /* 8 x 5 in at 200 dpi */
    unsigned char *a = malloc(cap), *b = malloc(cap);
    FILE *bx = tmpfile();
    if (!a || !b || !bx) { fprintf(stderr, "ffplot: out of memory\n"); return 3; }
    hid_t f = panel_open(file);
    render_opts with = {NULL, NULL, a, cap, 0, 0, bx, 0, 0};
    render_opts without = {NULL, NULL, b, cap, 0, 0, NULL, 0, 1};
    if (render(pk, f, file, &with) || render(pk, f, file, &without)) return 3;
    H5Fclose(f);
    /* the text boxes, points from the lower left */
    static double box[4096][4];
    int nb = 0;
    double W = 0, H = 0;
    char line[1024];
    rewind(bx);
    while (fgets(line, sizeof line, bx)) {
        char k;
        int g;
        double q[4];
        if (sscanf(line, "%c %d %lf %lf %lf %lf", &k, &g, &q[0], &q[1], &q[2], &q[3]) != 6) continue;
        if (k == 'P') { W = q[2]; H = q[3]; }
        if (k == 'T' && nb < 4096) memcpy(box[nb++], q, sizeof q);
    }
    fclose(bx);
    double sc = with.wpx / W, tol = 0.5;
    long inked = 0, outside = 0;
    double worst[2] = {0, 0};
    for (int j = 0; j < with.hpx; j++)
        for (int i = 0; i < with.wpx; i++) {
            const unsigned char *p = a + 3 * ((size_t)j * with.wpx + i);
            const unsigned char *q = b + 3 * ((size_t)j * with.wpx + i);
            int d = abs(p[0] - q[0]) + abs(p[1] - q[1]) + abs(p[2] - q[2]);
            if (d < 96) continue; /* faint anti-aliasing fringes do not count */
            inked++;
            double x = (i + 0.5) / sc, y = H - (j + 0.5) / sc;
            int in = 0;
            for (int k = 0; k < nb && !in; k++)
                in = x >= box[k][0] - tol && x <= box[k][2] + tol && y >= box[k][1] - tol &&
                     y <= box[k][3] + tol;
            if (!in && outside++ == 0) { worst[0] = x; worst[1] = y; }
        }
    printf("ink %s: %ld text pixels, %ld outside the text boxes", pk->name, inked, outside);
    if (outside) printf(" (first at %.1f, %.1f pt)", worst[0], worst[1]);
    printf("\n");
    free(a);
    free(b);
    return outside ? 1 : 0;
}

/* Draws one page on device dev into file tmp, recording its text boxes
 * in boxes when not NULL; 0 or the program's exit status. */
typedef int (*draw_fn)(const char *dev, const char *tmp, FILE *boxes, void *ctx);

/* Fails with e's one line and exit status (ff_exit_status). */
static int out_err(const ff_err *e)
{
    fprintf(stderr, "ffplot: %s\n", e->msg);
    return ff_exit_status(e->code);
}

/* 0 when OUTBASE.pdf, OUTBASE.png and the boxes record (when set) may
 * be written (ff_tmp_check: each absent or a regular file, its temporary's
 * name free), else one line and exit status 2: before anything is read. */
static int check_pages(const char *base, const char *boxes)
{
    char out[540];
    const char *ext[2] = {"pdf", "png"};
    ff_err e = {0, ""};
    for (int k = 0; k < 2; k++) {
        snprintf(out, sizeof out, "%s.%s", base, ext[k]);
        if (ff_tmp_check(out, &e)) return out_err(&e);
    }
    if (boxes && ff_tmp_check(boxes, &e)) return out_err(&e);
    return 0;
}

/* OUTBASE.pdf and OUTBASE.png drawn by draw, and the boxes record of the
 * PDF page when boxes is set.  Every output is checked before drawing
 * (check_pages), drawn into its temporary (O_EXCL | O_NOFOLLOW) and
 * renamed into place; on any failure no temporary is left (outputs
 * renamed before stay). */
static int write_pages(const char *base, const char *boxes, draw_fn draw,
                       void *ctx)
{
    char out[2][540];
    const char *devs[2] = {"pdfcairo", "pngcairo"}, *ext[2] = {"pdf", "png"};
    ff_err e = {0, ""};
    int rc = check_pages(base, boxes);
    if (rc) return rc;
    for (int k = 0; k < 2; k++) snprintf(out[k], sizeof out[k], "%s.%s", base, ext[k]);
    ff_tmp bt;
    FILE *bf = NULL;
    ff_tmp_init(&bt);
    if (boxes && !(bf = ff_tmp_fopen(&bt, boxes, &rc, &e))) return out_err(&e);
    for (int k = 0; k < 2 && !rc; k++) {
        ff_tmp t;
        if (ff_tmp_open(&t, out[k], NULL, &e)) rc = out_err(&e);
        else if ((rc = draw(devs[k], t.tmp, k ? NULL : bf, ctx)))
            ff_tmp_discard(&t);
        else if (plot_commit(&t, &e)) rc = out_err(&e);
    }
    if (bf && fclose(bf) != 0 && !rc) {
        ff_err_set(&e, FF_EIO, "%s: write failed: %s", bt.tmp, strerror(errno));
        rc = out_err(&e);
    }
    if (bf && !rc && ff_tmp_commit(&bt, &e)) rc = out_err(&e);
    ff_tmp_discard(&bt);
    return rc;
}

typedef struct {
    const char *study;
    int show;
} conv_ctx;

static int draw_convergence(const char *dev, const char *tmp, FILE *boxes,
                            void *vctx)
{
    const conv_ctx *c = vctx;
    return workprec_render(c->study, dev, tmp, boxes, c->show);
}

/* ffplot convergence STUDY.h5 OUTBASE [--boxes FILE]: the work-precision
 * diagram (workprec.c) as PDF and PNG. */
static int convergence(int argc, char **argv)
{
    const char *boxes = NULL;
    int show = 0;
    for (int a = 4; a < argc; a++) {
        if (!strcmp(argv[a], "--boxes") && a + 1 < argc) boxes = argv[++a];
        else if (!strcmp(argv[a], "--show-boxes")) show = 1;
        else { fprintf(stderr, "ffplot convergence: unknown option %s\n", argv[a]); return 2; }
    }
    int rc = check_pages(argv[3], boxes); /* before the study is read */
    if (rc) return rc;
    conv_ctx c = {argv[2], show};
    return write_pages(argv[3], boxes, draw_convergence, &c);
}

typedef struct {
    const panel_kind *pk;
    hid_t f;
    const char *file, *boxes;
    int show;
} page_ctx;

static int draw_panel(const char *dev, const char *tmp, FILE *boxes, void *vctx)
{
    const page_ctx *c = vctx;
    render_opts o = {dev, tmp, NULL, 0, 0, 0, boxes, c->show, 0};
    if (render(c->pk, c->f, c->file, &o)) {
        fprintf(stderr, "ffplot: %s: cannot write the record\n", c->boxes); /* only the record fails */
        return 6;
    }
    return 0;
}

int main(int argc, char **argv)
{
    ff_err e = {0, ""};
    if (ff_tmp_catch_signals(&e)) return out_err(&e);
    if (argc == 3 && !strcmp(argv[1], "stats")) return stats(argv[2]);
    if (argc >= 4 && !strcmp(argv[1], "convergence")) return convergence(argc, argv);
    if (argc == 4 && !strcmp(argv[1], "ink"))
        for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++)
            if (!strcmp(argv[2], kinds[k].name)) return ink(&kinds[k], argv[3]);
    const panel_kind *pk = NULL;
    const char *boxes = NULL;
    int show = 0, ok = argc >= 4;
    for (int a = 4; a < argc; a++) {
        if (!strcmp(argv[a], "--boxes") && a + 1 < argc) boxes = argv[++a];
        else if (!strcmp(argv[a], "--show-boxes")) show = 1;
        else ok = 0;
    }
    for (size_t k = 0; ok && k < sizeof kinds / sizeof kinds[0]; k++)
        if (!strcmp(argv[1], kinds[k].name)) pk = &kinds[k];
    if (!pk) {
        fprintf(stderr, "usage: ffplot KIND PANEL.h5 OUTBASE [--boxes FILE] [--show-boxes]\n"
                        "       ffplot convergence STUDY.h5 OUTBASE [--boxes FILE]\n"
                        "       ffplot ink KIND PANEL.h5   (text ink inside its boxes)\n"
                        "       ffplot stats PANEL.h5\n"
                        "  KIND: fig2a fig2b fig2c fig2c_band fig3a fig3b eos\n");
        return 2;
    }
    /* the output's directory first: PLplot would report a missing one
     * only as a page of its own errors */
    char dir[512];
    snprintf(dir, sizeof dir, "%s", argv[3]);
    char *slash = strrchr(dir, '/');
    if (slash) *slash = '\0';
    if (access(slash ? (dir[0] ? dir : "/") : ".", W_OK | X_OK) != 0) {
        fprintf(stderr, "ffplot: %s: %s\n", slash ? dir : ".", strerror(errno));
        return 2;
    }
    int rc = check_pages(argv[3], boxes); /* before the panel is read */
    if (rc) return rc;
    hid_t f = panel_open(argv[2]);
    page_ctx c = {pk, f, argv[2], boxes, show};
    rc = write_pages(argv[3], boxes, draw_panel, &c);
    if (rc) return rc;
    H5Fclose(f);
    return 0;
}
