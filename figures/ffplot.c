/* ffplot: render a figure panel from its HDF5 file (headless, PLplot with
 * the cairo drivers: vector PDF and PNG).
 *
 *   ffplot KIND PANEL.h5 OUTBASE      -> OUTBASE.pdf, OUTBASE.png
 *   ffplot stats PANEL.h5             cost and error estimates per curve
 *
 * Every kind: E (log) and signed V (linear) against the swept parameter,
 * one line per curve with the error estimate as bars, unconverged points
 * as red crosses (never joined), and up to two snapshots: normalised
 * density rho/rho* (white at rho*, blue below, red above) with cluster-
 * frame velocity arrows and, for the friction panels, the tangent friction
 * coefficient (log10, viridis) with the friction traction as blue arrows.
 * The kinds (table kinds[]) differ in the parameter and the maps. */
#include <hdf5.h>
#include <hdf5_hl.h>
#include <math.h>
#include <plplot.h>
#include <stdio.h>
#include <stdlib.h>
#include <errno.h>
#include <string.h>
#include <unistd.h>

#include "panel.h"
#include "plot.h"

/* What distinguishes the panels: the swept parameter and the maps. */
typedef struct {
    const char *name;
    const char *xlabel;  /* PLplot escapes */
    const char *sym;     /* the parameter in snapshot titles */
    int xlog;
    int second_map;      /* 1: friction coefficient with friction arrows;
                            2: v0 and friction arrows; 0: none */
    int best_only;       /* snapshots: only those at each curve's best E */
    int zeta_V;          /* plot zeta V (and the line -lambda alpha F0) */
} panel_kind;

static const panel_kind kinds[] = {
    {"fig2a", "#gz = R#u2#d#gy/#gm", "#gz", 1, 0, 0, 0},
    {"fig2b", "v#u*#d / (R k/#gm)", "v#u*#d", 1, 1, 1, 0},
    {"fig2c", "#gy#dp#u/#gy#di#u", "#gy#dp#u/#gy#di#u", 1, 1, 0, 0},
    {"fig2c_band", "band width / R#d0#u", "band", 0, 0, 0, 0},
    {"fig3a", "#gl (weight of the edge traction)", "#gl", 0, 1, 0, 1},
    {"fig3b", "#gb #gr#d0#u#gm/(R#u2#d k)", "#gb", 0, 2, 0, 0},
    {"eos", "#gz = R#u2#d#gy/#gm", "#gz", 1, 0, 0, 0},
};

/* Viewport and square world window around the snapshot's cluster; r the
 * half width of the window. */
static void frame_window(const snapshot *s, double vx0, double vx1, double vy0,
                         double vy1, double *r)
{
    double xmin = HUGE_VAL, xmax = -HUGE_VAL, ymin = HUGE_VAL, ymax = -HUGE_VAL;
    for (int i = 0; i < s->nn; i++) {
        xmin = fmin(xmin, s->x[2 * i]); xmax = fmax(xmax, s->x[2 * i]);
        ymin = fmin(ymin, s->x[2 * i + 1]); ymax = fmax(ymax, s->x[2 * i + 1]);
    }
    double cx = 0.5 * (xmin + xmax), cy = 0.5 * (ymin + ymax);
    *r = 0.55 * fmax(xmax - xmin, ymax - ymin);
    plvpas(vx0, vx1, vy0, vy1, 1.0);
    plwind(cx - *r, cx + *r, cy - *r, cy + *r);
}

/* colours of the curves: nu from light to dark blue, alpha variants red */
/* Curves labelled "nu = A, alpha = B": blue shade by nu, line style by
 * alpha; others (zeta, exponent, transition curves) a distinct colour by
 * their index k. */
static void curve_style(const curve *c, int k, int *col, int *style)
{
    double nu = 0.2, al = 0.5;
    if (!strncmp(c->label, "reference", 9)) { /* grey, dash-dotted */
        plscol0(2, 130, 130, 130);
        *col = 2;
        *style = 4;
        return;
    }
    if (sscanf(c->label, "nu = %lf, alpha = %lf", &nu, &al) != 2) {
        static const int pal[][3] = {{0, 114, 178}, {213, 94, 0}, {0, 158, 115},
                                     {204, 121, 167}, {86, 180, 233}, {230, 159, 0}};
        const int *q = pal[k % 6];
        plscol0(2, q[0], q[1], q[2]);
        *col = 2;
        *style = 1;
        return;
    }
    static const int rgb[][3] = {{120, 170, 230}, {30, 100, 200}, {20, 60, 140}, {0, 20, 70}};
    int j = nu < 0.15 ? 0 : nu < 0.3 ? 1 : nu < 0.6 ? 2 : 3;
    plscol0(2, rgb[j][0], rgb[j][1], rgb[j][2]);
    *col = 2;
    *style = al < 0.4 ? 2 : al < 0.75 ? 1 : 3; /* dashed, solid, dotted */
}

#define X(v) (pk->xlog ? log10(v) : (v))

/* factor of V on the velocity plot: zeta for the traction-blend panel */
static double vscale(const panel_kind *pk, const curve *c)
{
    return pk->zeta_V && isfinite(c->zeta) ? c->zeta : 1.0;
}

static void draw_curves(const panel_kind *pk, const curve *cs, int nc, int which,
                        double vx0, double vx1, double vy0, double vy1)
{
    double ylo = HUGE_VAL, yhi = -HUGE_VAL, xlo = HUGE_VAL, xhi = -HUGE_VAL;
    for (int k = 0; k < nc; k++)
        for (int i = 0; i < cs[k].n; i++) {
            double sc = which ? vscale(pk, &cs[k]) : 1;
            double y = sc * (which ? cs[k].V[i] : cs[k].E[i]), e = sc * (which ? cs[k].Ve[i] : cs[k].Ee[i]);
            xlo = fmin(xlo, cs[k].x[i]);
            xhi = fmax(xhi, cs[k].x[i]);
            if (which) { ylo = fmin(ylo, y - e); yhi = fmax(yhi, y + e); }
            else if (y > 0) { ylo = fmin(ylo, y); yhi = fmax(yhi, y + e); }
        }
    if (which) {
        yhi = fmax(yhi, 0);
        double pad = 0.05 * (yhi - ylo);
        plot_axes(vx0, vx1, vy0, vy1, X(xlo), X(xhi), ylo - pad, yhi + pad, pk->xlog, 0,
                  pk->xlabel, pk->zeta_V ? "#gz V / (R k/#gm)" : "V / (R k/#gm)", "");
    } else {
        plot_axes(vx0, vx1, vy0, vy1, X(xlo), X(xhi), floor(log10(ylo)) - 1.5, /* legend room */
                  ceil(log10(yhi)), pk->xlog, 1, "", "Lighthill efficiency #fiE", "");
    }
    for (int k = 0; k < nc; k++) {
        const curve *c = &cs[k];
        int col, st;
        curve_style(c, k, &col, &st);
        PLFLT x[MAXN], y[MAXN], lo[MAXN], hi[MAXN];
        double sc = which ? vscale(pk, c) : 1;
        /* runs of consecutive converged points, each drawn as one line:
         * an unconverged point breaks the curve */
        for (int i = 0; i < c->n;) {
            int m = 0;
            for (; i < c->n; i++) {
                double val = sc * (which ? c->V[i] : c->E[i]), e = sc * (which ? c->Ve[i] : c->Ee[i]);
                if (!c->conv[i] || (!which && !(val > 0))) { i++; break; }
                x[m] = X(c->x[i]);
                y[m] = which ? val : log10(val);
                lo[m] = which ? val - e : log10(fmax(val - e, 1e-300 + 0.01 * val));
                hi[m] = which ? val + e : log10(val + e);
                m++;
            }
            plcol0(col);
            pllsty(st);
            plwidth(2.0);
            if (m > 1) plline(m, x, y);
            pllsty(1);
            plwidth(1.0);
            if (m > 0) plerry(m, x, lo, hi);
        }
        if (c->opt[which].found && c->opt[which].converged) {
            /* the located maximum: a dot in a circle, in the curve's colour */
            PLFLT px = X(c->opt[which].x);
            PLFLT py = which ? sc * c->opt[which].V : log10(c->opt[which].E);
            plcol0(col);
            plssym(0, 0.8);
            plpoin(1, &px, &py, 17);
            plssym(0, 1.0);
            plpoin(1, &px, &py, 4);
            plssym(0, 1.0);
        }
        for (int i = 0; i < c->n; i++)
            if (!c->conv[i]) { /* unconverged: red cross, not joined */
                plcol0(3);
                PLFLT px = X(c->x[i]);
                PLFLT py = which ? sc * c->V[i] : log10(fmax(c->E[i], 1e-300));
                plpoin(1, &px, &py, 5);
            }
    }
    if (which) { /* zero line */
        PLFLT zx[2] = {X(xlo), X(xhi)}, zy[2] = {0, 0};
        plcol0(1); pllsty(2); plline(2, zx, zy); pllsty(1);
    }
    if (which && pk->zeta_V && nc > 0 && isfinite(cs[0].alpha) && isfinite(cs[0].F0)) {
        /* small-deformation estimate zeta V = -lambda alpha F0/k (black,
         * dashed), lambda the swept parameter */
        PLFLT lx[2] = {xlo, xhi};
        PLFLT ly[2] = {-xlo * cs[0].alpha * cs[0].F0, -xhi * cs[0].alpha * cs[0].F0};
        plcol0(1); pllsty(2); plwidth(2.0); plline(2, lx, ly); plwidth(1.0); pllsty(1);
    }
}

/* "nu = 0.2, alpha = 1" -> "#gn=0.2, #ga=1" (PLplot Greek), so the legend
 * fits beside the curves */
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

static void draw_legend(const curve *cs, int nc)
{
    static char shorts[MAXC][160];
    PLINT opt[MAXC], lc[MAXC], ls[MAXC], tc[MAXC];
    PLFLT lw[MAXC];
    const char *text[MAXC];
    for (int k = 0; k < nc; k++) {
        int col, st;
        curve_style(&cs[k], k, &col, &st);
        PLINT r, g, b; PLFLT a;
        plgcol0a(2, &r, &g, &b, &a);
        plscol0(4 + k, r, g, b);
        opt[k] = PL_LEGEND_LINE;
        lc[k] = 4 + k;
        ls[k] = st;
        lw[k] = 2.0;
        tc[k] = 1;
        short_label(cs[k].label, shorts[k], sizeof shorts[k]);
        text[k] = shorts[k];
    }
    PLFLT w, h;
    pllegend(&w, &h, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX, PL_POSITION_LEFT | PL_POSITION_BOTTOM,
             0.01, 0.01, 0.04, 0, 1, 1, (nc + 2) / 3, 3, nc, opt, 0.8, 0.55, 1.6, 0.0, tc, text,
             NULL, NULL, NULL, NULL, lc, ls, lw, NULL, NULL, NULL, NULL);
}

/* Density rho/rho* (diverging, white at rho*) with cluster-frame velocity
 * arrows. */
static void draw_density(const panel_kind *pk, const char *label, const snapshot *s,
                         double vx0, double vx1, double vy0, double vy1, double rlo,
                         double rhi)
{
    double vmax = 0, r;
    double *rn = malloc((size_t)s->nn * sizeof *rn), *vc = malloc(2 * (size_t)s->nn * sizeof *vc);
    for (int i = 0; i < s->nn; i++) {
        rn[i] = s->rho[i] / s->rho_star;
        vc[2 * i] = s->v[2 * i];
        vc[2 * i + 1] = s->v[2 * i + 1] - s->V;
        vmax = fmax(vmax, hypot(vc[2 * i], vc[2 * i + 1]));
    }
    char title[320], head[160];
    short_label(label, head, sizeof head);
    snprintf(title, sizeof title, "%s = %.3g, #fiE#fn = %.2g, max|v#dc#u| = %.2e",
             pk->sym, s->value, s->E, vmax);
    frame_window(s, vx0, vx1, vy0, vy1, &r);
    plot_diverging();
    plot_field(s->nt, s->tri, s->x, rn, rlo, rhi);
    plcol0(1);
    plot_loop(s->nb, s->bnd, s->x);
    plot_arrows(s->nn, s->x, vc, vmax > 0 ? 0.12 * r / vmax : 0, 3, 0.025 * r);
    plcol0(1);
    plmtex("t", 2.4, 0.5, 0.5, head);
    plmtex("t", 1.0, 0.5, 0.5, title);
    plot_colorbar(rlo, rhi, "#gr/#gr#u*#d");
    free(rn);
    free(vc);
}

/* log10 of the tangent friction coefficient (viridis) with the friction
 * traction f_fr as blue arrows. */
static void draw_coef(const snapshot *s, double vx0, double vx1, double vy0,
                      double vy1, double clo, double chi)
{
    double fm = 0, r;
    double *lc = malloc((size_t)s->nn * sizeof *lc);
    for (int i = 0; i < s->nn; i++) {
        lc[i] = log10(s->eta_t[i]);
        fm = fmax(fm, hypot(s->f_fr[2 * i], s->f_fr[2 * i + 1]));
    }
    frame_window(s, vx0, vx1, vy0, vy1, &r);
    plot_viridis();
    plot_field(s->nt, s->tri, s->x, lc, clo, chi);
    plcol0(1);
    plot_loop(s->nb, s->bnd, s->x);
    plscol0(5, 40, 90, 255);
    plcol0(5);
    plot_arrows(s->nn, s->x, s->f_fr, fm > 0 ? 0.12 * r / fm : 0, 3, 0.025 * r);
    plcol0(1);
    char title[96];
    snprintf(title, sizeof title, "friction: max|f#dfr#u| = %.2e", fm);
    plmtex("t", 1.0, 0.5, 0.5, title);
    plot_colorbar(clo, chi, "log#d10#u #gy#dt#u R#u2#d/#gm");
    free(lc);
}

/* Self-propulsion v0 (black) and friction traction (blue) arrows on the
 * white cluster. */
static void draw_v0(const snapshot *s, double vx0, double vx1, double vy0, double vy1)
{
    double fm = 0, vm = 0, r;
    for (int i = 0; i < s->nn; i++) {
        fm = fmax(fm, hypot(s->f_fr[2 * i], s->f_fr[2 * i + 1]));
        vm = fmax(vm, hypot(s->v0[2 * i], s->v0[2 * i + 1]));
    }
    frame_window(s, vx0, vx1, vy0, vy1, &r);
    plcol0(1);
    plot_loop(s->nb, s->bnd, s->x);
    plot_arrows(s->nn, s->x, s->v0, vm > 0 ? 0.12 * r / vm : 0, 3, 0.025 * r);
    plscol0(5, 40, 90, 255);
    plcol0(5);
    plot_arrows(s->nn, s->x, s->f_fr, fm > 0 ? 0.12 * r / fm : 0, 3, 0.025 * r);
    plcol0(1);
    char t1[64], t2[64];
    snprintf(t1, sizeof t1, "v#d0#u (black): max %.2e", vm);
    snprintf(t2, sizeof t2, "f#dfr#u (blue): max %.2e", fm);
    plmtex("t", 2.4, 0.5, 0.5, t1);
    plmtex("t", 1.0, 0.5, 0.5, t2);
}

static void render(const panel_kind *pk, hid_t f, const char *file, const char *dev,
                   const char *out)
{
    static curve cs[MAXC];
    int nc = panel_curves(f, file, cs);
    plot_open(dev, out, 1400, 800, NULL);
    plschr(0, 0.65);
    plscol0(3, 220, 20, 20);
    draw_curves(pk, cs, nc, 0, 0.10, 0.50, 0.56, 0.95);
    draw_legend(cs, nc); /* small, in the empty low-E corner */
    draw_curves(pk, cs, nc, 1, 0.10, 0.50, 0.10, 0.47);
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
    double rlo = HUGE_VAL, rhi = -HUGE_VAL, clo = HUGE_VAL, chi = -HUGE_VAL;
    for (int k = 0; k < ns; k++)
        for (int i = 0; i < s[k].nn; i++) {
            rlo = fmin(rlo, s[k].rho[i] / s[k].rho_star);
            rhi = fmax(rhi, s[k].rho[i] / s[k].rho_star);
            if (s[k].eta_t) {
                clo = fmin(clo, log10(s[k].eta_t[i]));
                chi = fmax(chi, log10(s[k].eta_t[i]));
            }
        }
    if (chi - clo < 1e-3) { clo -= 0.5; chi += 0.5; } /* uniform coefficient */
    double d = fmax(rhi - 1, 1 - rlo); /* white-centred range around rho* */
    for (int k = 0; k < ns; k++) {
        double y0 = k ? 0.08 : 0.53, y1 = k ? 0.46 : 0.91;
        if (pk->second_map == 1 && s[k].eta_t && s[k].f_fr) {
            draw_density(pk, lab[k], &s[k], 0.55, 0.72, y0, y1, 1 - d, 1 + d);
            draw_coef(&s[k], 0.80, 0.95, y0, y1, clo, chi);
        } else if (pk->second_map == 2 && s[k].v0 && s[k].f_fr) {
            draw_density(pk, lab[k], &s[k], 0.55, 0.72, y0, y1, 1 - d, 1 + d);
            draw_v0(&s[k], 0.81, 0.97, y0, y1);
        } else {
            draw_density(pk, lab[k], &s[k], 0.58, 0.90, y0, y1, 1 - d, 1 + d);
        }
        panel_snapshot_free(&s[k]);
    }
    plot_close();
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
        printf("%-8s %6d %6d %8.1f %8.1f %9.1f %10.2e %10.2e\n", c->name, c->n, cv, st, fa,
               w, eE, eV);
        tf += fa * c->n;
        np += c->n;
        tw += w;
        worst_E = fmax(worst_E, eE);
        worst_V = fmax(worst_V, eV);
    }
    printf("panel: %.0f points, %.1f factorisations per steady state (fine mesh), "
           "%.1f s solver time, worst error estimate E %.2e, V %.2e\n", np, tf / np, tw,
           worst_E, worst_V);
    H5Fclose(f);
    return 0;
}

int main(int argc, char **argv)
{
    if (argc == 3 && !strcmp(argv[1], "stats")) return stats(argv[2]);
    const panel_kind *pk = NULL;
    for (size_t k = 0; argc == 4 && k < sizeof kinds / sizeof kinds[0]; k++)
        if (!strcmp(argv[1], kinds[k].name)) pk = &kinds[k];
    if (!pk) {
        fprintf(stderr, "usage: ffplot KIND PANEL.h5 OUTBASE | ffplot stats PANEL.h5\n"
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
    hid_t f = panel_open(argv[2]);
    char pdf[512], png[512], tmp[540];
    snprintf(pdf, sizeof pdf, "%s.pdf", argv[3]);
    snprintf(png, sizeof png, "%s.png", argv[3]);
    const char *devs[2] = {"pdfcairo", "pngcairo"}, *outs[2] = {pdf, png};
    for (int k = 0; k < 2; k++) {
        snprintf(tmp, sizeof tmp, "%s.tmp", outs[k]);
        render(pk, f, argv[2], devs[k], tmp);
        if (rename(tmp, outs[k])) { perror(outs[k]); return 3; }
    }
    H5Fclose(f);
    return 0;
}
