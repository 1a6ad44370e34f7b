/* ffmovie: the paper's six movies, rendered headless from the solver's
 * HDF5 results (re-rendering never re-runs the solver).
 *
 *   ffmovie count MOVIE IN.h5            print "FRAMES FPS"
 *   ffmovie frame MOVIE IN.h5 K OUTDIR   OUTDIR/frame_KKKK.ppm (P6, drawn by
 *                                        PLplot's memcairo device) and
 *                                        OUTDIR/frame_KKKK.vtu (VTK XML)
 *   ffmovie index MOVIE IN.h5 OUTDIR     OUTDIR/MOVIE.pvd: the .vtu series
 *                                        with each frame's time or value
 *   ffmovie still MOVIE IN.h5 OUT.png    one frame as PNG (pngcairo)
 *
 * MOVIE is movie1 ... movie6 (table kinds[]).  movie1 reads the frames of a
 * transient ffsim run; the others read the converged snapshots of a sweep
 * panel with one curve (ffsweep with snapshots = all), one frame per swept
 * value.  A frame: the density rho/rho* (diverging map, white at rho*)
 * with the cluster-frame velocity v - V e_y as black arrows; for the
 * friction movies the friction traction f_fr as blue arrows over the
 * tangent friction coefficient log10 eta_t (viridis: zeta itself for
 * uniform friction, eta(x) when patterned, d|f|/d|v| for stick-slip) or
 * over |f_fr|; for self-propulsion also v0 over |v0|; insets of E and V
 * against the swept value (or of V and the displacement against t) with
 * the current frame marked.  Colour ranges and windows are shared by all
 * frames of a movie; arrows are scaled per frame (longest = 0.9 grid
 * spacing) and their largest magnitude is printed above the panel.
 * Every output file is written under a temporary name and renamed
 * (ff_tmp.h: an existing output that is not a regular file is refused,
 * exit 2; a signal removes the temporaries).
 * Exit status: 0, 2 bad usage, 3 bad input (message names the file),
 * 6 output failure. */
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <plplot.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "curves.h"
#include "fields.h"
#include "map.h"
#include "movie.h"
#include "page.h"
#include "plot.h"
#include "ppm.h"
#include "vtk.h"

#define W 1280
#define H 720

/* A frame's maps (map.c, as the figures' snapshot maps): 19 arrows
 * across, each triangle in 9 pieces, the window 8 % wider than the
 * largest frame; lines in pixels: edge 1.8, arrows 1.6, then 1. */
static const map_style map_st = {19, 3, 1.08, 1.8, 1.6, 1.0};

typedef enum { MAP_NONE, MAP_COEF, MAP_FMAG } map_kind;

/* A scene key shown in the heading: its symbol (PLplot escapes). */
typedef struct {
    const char *sym, *key;
} shown_key;

/* What distinguishes the movies. */
typedef struct {
    const char *name;
    int transient;          /* frames of a transient run, else a sweep      */
    const char *title;      /* heading                                      */
    shown_key keys[4];      /* scene keys printed after the heading         */
    const char *param;      /* the swept key a sweep movie needs            */
    const char *sym;        /* its symbol                                   */
    int xlog;               /* insets: log axis for the swept value         */
    map_kind fric;          /* map under the friction arrows (NONE: no panel) */
    int v0_panel;           /* a panel of v0 arrows when the data have v0   */
    int fps;
} movie_kind;

#define NU {"#gn", "model.nu"}
#define ALPHA {"#ga", "model.alpha"}
#define ZETA {"#gz", "model.zeta"}
static const movie_kind kinds[] = {
    {"movie1", 1, "Movie 1: from rest to the steady state, uniform friction",
     {NU, ALPHA, ZETA}, "t", "t", 0, MAP_NONE, 0, 10},
    {"movie2", 0, "Movie 2: steady states, uniform friction, across #gz",
     {NU, ALPHA}, "model.zeta", "#gz", 1, MAP_COEF, 0, 4},
    {"movie3", 0, "Movie 3: steady states, stick-slip friction, across v#u*#d",
     {NU, ALPHA, {"#gz#d1#u", "friction.zeta_stick"}, {"#gz#d2#u", "friction.zeta_slip"}},
     "friction.vstar", "v#u*#d", 1, MAP_COEF, 0, 4},
    {"movie4", 0, "Movie 4: steady states, friction band at the edge, across #gy#dp#u/#gy#di#u",
     {NU, ALPHA, {"#gz#di#u", "model.zeta"}}, "friction.contrast", "#gy#dp#u/#gy#di#u", 1,
     MAP_COEF, 0, 4},
    {"movie5", 0, "Movie 5: steady states, (1-#gl) tension + #gl traction, across #gl",
     {NU, ALPHA, {"F#d0#u", "model.F0"}, ZETA}, "model.lambda", "#gl", 0, MAP_FMAG, 0, 4},
    {"movie6", 0, "Movie 6: steady states, self-propulsion v#d0#u = -#gb #(2266)#gr, across #gb",
     {NU, ALPHA, ZETA}, "friction.beta", "#gb", 0, MAP_FMAG, 1, 4},
};

static const movie_kind *find_kind(const char *name)
{
    for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++)
        if (!strcmp(kinds[k].name, name)) return &kinds[k];
    return NULL;
}

/* ---- drawing -------------------------------------------------------- */

/* Page heading: the movie, the scene's fixed parameters, the frame. */
static void heading(const movie_kind *mk, const movie *m, int k, const snapshot *s)
{
    char line[512], buf[128];
    int n = 0;
    line[0] = 0;
    for (int j = 0; j < 4 && mk->keys[j].sym; j++) {
        snprintf(buf, sizeof buf, "%s%s = %g", j ? ", " : "", mk->keys[j].sym,
                 panel_scene_real(m->f, m->file, mk->keys[j].key));
        n += snprintf(line + n, sizeof line - (size_t)n, "%s", buf);
    }
    plvpor(0, 1, 0, 1);
    plwind(0, 1, 0, 1);
    plcol0(PLOT_FG);
    plschr(0, 1.0);
    plptex(0.015, 0.955, 1, 0, 0, mk->title);
    plschr(0, 0.85);
    plptex(0.985, 0.955, 1, 0, 1.0, line);
    char v[64], e[64], p[64]; /* numbers as 1.8x10^-3 (page.c) */
    page_number(s->V, 4, v, sizeof v);
    page_number(s->E, 4, e, sizeof e);
    if (mk->transient)
        snprintf(line, sizeof line, "t = %.1f #gm/k      V = %s R#d0#uk/#gm      "
                 "#fiE#fn = %s", s->t, v, e);
    else {
        page_number(s->value, 3, p, sizeof p);
        snprintf(line, sizeof line, "%s = %s      V = %s R#d0#uk/#gm      "
                 "#fiE#fn = %s", mk->sym, p, v, e);
    }
    plschr(0, 0.9);
    plptex(0.015, 0.905, 1, 0, 0, line);
    snprintf(line, sizeof line, "frame %d of %d", k + 1, m->n);
    plschr(0, 0.75);
    plcol0(PLOT_REF);
    plptex(0.985, 0.905, 1, 0, 1.0, line);
}

/* The two lines above a map: what it shows, and the arrows' maximum. */
static void map_lines(const char *what, const char *arrows)
{
    plcol0(PLOT_FG);
    plschr(0, 0.75);
    plmtex("t", 2.3, 0.5, 0.5, what);
    plmtex("t", 0.8, 0.5, 0.5, arrows);
}

/* Density rho/rho* with cluster-frame velocity arrows (map.c) in the
 * square viewport in box, world window v; its colour bar bar_offset
 * below. */
static void panel_density(const movie *m, const snapshot *s, const double box[4],
                          const map_view *v, double bar_offset)
{
    double d = fields_density_range(m->rlo, m->rhi);
    plvpas(box[0], box[1], box[2], box[3], 1.0);
    /* a rigid translation gets no arrows, as in the figures: its
     * cluster-frame velocity is roundoff, shown as flow once normalised */
    double floor_u = map_velocity_floor(s);
    double vmax = map_density(&map_st, s, v, d, floor_u);
    int none = floor_u > 0 && !(vmax > floor_u);
    char t[128];
    char num[64];
    page_number(none ? floor_u : vmax, 3, num, sizeof num);
    snprintf(t, sizeof t, none ? "|v - V e#dy#u| < %s: no arrows"
                               : "arrows: max |v - V e#dy#u| = %s", num);
    map_lines("density, cluster-frame velocity", t);
    plot_colorbar_below(1 - d, 1 + d, "#gr/#gr#u*#d", bar_offset);
}

/* A scalar map (viridis) of f on [lo, hi] with arrows of u (colour col). */
static void panel_map(const snapshot *s, const double *f, double lo, double hi,
                      const double *u, int col, const char *what, const char *label,
                      const double box[4], const map_view *v)
{
    if (!(hi > lo)) { lo -= 0.5; hi += 0.5; } /* a uniform field */
    plvpas(box[0], box[1], box[2], box[3], 1.0);
    double umax = map_scalar(&map_st, s, v, f, lo, hi, u, col);
    char t[160];
    char num[64];
    page_number(umax, 3, num, sizeof num);
    snprintf(t, sizeof t, "arrows: max %s", num);
    map_lines(what, t);
    plot_colorbar_below(lo, hi, label, 0.04);
}

/* Tick labels of a log axis (PLplot label callback): 10^k at every
 * *data-th decade, none in between. */
static void decade_label(PLINT axis, PLFLT value, char *label, PLINT len, PLPointer data)
{
    int every = *(const int *)data, k = (int)lround(value);
    (void)axis;
    if (fabs(value - k) > 1e-6 || k % every) label[0] = 0;
    else snprintf(label, (size_t)len, "10#u%d#d", k);
}

/* One inset: y against x (world: log10 where logx/logy) through the
 * points with ok[i] (and finite there), joined only between consecutive
 * such points (curves.h); the others (unconverged) as grey crosses on the
 * lower axis; the frame's point (x0, y0) marked with a dashed vertical
 * line and a red dot. */
static int inset(const double vp[4], int n, const double *x, const double *y,
                 const int *ok, int logx, int logy, double x0, double y0,
                 const char *xlabel, const char *ylabel)
{
    double xlo = HUGE_VAL, xhi = -HUGE_VAL, ylo = HUGE_VAL, yhi = -HUGE_VAL;
    int bad = 0;
    double sc = 1; /* a linear y axis is drawn in units of 10^k (label) */
#define WX(v) (logx ? log10(v) : (v))
#define WY(v) (logy ? log10(v) : (v) * sc)
#define USABLE(i) (ok[i] && isfinite(WY(y[i])) && isfinite(WX(x[i])))
    for (int i = 0; i < n; i++) {
        if (!isfinite(WX(x[i]))) continue;
        xlo = fmin(xlo, WX(x[i]));
        xhi = fmax(xhi, WX(x[i]));
        if (!USABLE(i)) { bad++; continue; }
        ylo = fmin(ylo, WY(y[i]));
        yhi = fmax(yhi, WY(y[i]));
    }
    if (!(yhi >= ylo)) return bad;
    if (!logy) { ylo = fmin(ylo, 0); yhi = fmax(yhi, 0); }
    /* PLplot prints its own "(x10^k)" beside the ticks of a linear axis
     * with small numbers (movie 4: |V| up to 0.072 got "(x10^-2)"),
     * crowding the axis label.  Here PLplot draws the ticks, unlike the
     * figures' axes.c, so axes.c's threshold (2e-2) does not apply: below
     * 0.1 (and from 1000 up) the power goes into the label instead,
     * V / (10^k R0k/mu). */
    char ylab[128];
    snprintf(ylab, sizeof ylab, "%s", ylabel);
    double big = fmax(fabs(ylo), fabs(yhi));
    int k = !logy && big > 0 ? (int)floor(log10(big)) : 0;
    if (k < -1 || k > 2) {
        sc = pow(10.0, -k);
        ylo *= sc;
        yhi *= sc;
        const char *cut = strstr(ylabel, "/ (");
        if (cut)
            snprintf(ylab, sizeof ylab, "%.*s10#u%d#d %s", (int)(cut - ylabel + 3),
                     ylabel, k, cut + 3);
        else
            snprintf(ylab, sizeof ylab, "%s / 10#u%d#d", ylabel, k);
    }
    if (!(xhi > xlo)) { xlo -= 0.5; xhi += 0.5; }
    if (!(yhi > ylo)) { ylo -= 0.5; yhi += 0.5; }
    double pad = 0.08 * (yhi - ylo), y_lo = ylo - pad, y_hi = yhi + pad;
    plschr(0, 0.7);
    plvpor(vp[0], vp[1], vp[2], vp[3]);
    plwind(xlo, xhi, y_lo, y_hi);
    plcol0(PLOT_FG);
    /* a log x axis spanning many decades: a label every second decade */
    int every = 2;
    int sparse = logx && xhi - xlo > 4.5;
    if (sparse) plslabelfunc(decade_label, &every);
    plbox(logx ? (sparse ? "bcnstlo" : "bcnstl") : "bcnst", 0, 0,
          logy ? "bcnstvl" : "bcnstv", 0, 0);
    if (sparse) plslabelfunc(NULL, NULL);
    pllab(xlabel, ylab, "");
    plwidth(1.8);
    int *use = malloc((size_t)(n ? n : 1) * sizeof *use);
    if (!use) { fprintf(stderr, "ffmovie: out of memory\n"); exit(3); }
    for (int i = 0; i < n; i++) use[i] = USABLE(i);
    for (int i = 0, first, len; (len = curves_next_run(n, use, &i, &first)) > 0;)
        for (int j = first; j + 1 < first + len; j++) { /* segment by segment */
            PLFLT sx[2] = {WX(x[j]), WX(x[j + 1])}, sy[2] = {WY(y[j]), WY(y[j + 1])};
            plline(2, sx, sy);
        }
    plwidth(1.0);
    if (!logy) { /* zero line */
        PLFLT zx[2] = {xlo, xhi}, zy[2] = {0, 0};
        plcol0(PLOT_REF); pllsty(2); plline(2, zx, zy); pllsty(1);
    }
    if (bad) { /* unconverged points */
        plcol0(PLOT_REF);
        for (int i = 0; i < n; i++)
            if (!use[i] && isfinite(WX(x[i]))) {
                PLFLT px = WX(x[i]), py = y_lo + 0.06 * (y_hi - y_lo);
                plpoin(1, &px, &py, PLOT_SYM_BAD);
            }
    }
    free(use);
    PLFLT mx = WX(x0), my = WY(y0);
    if (isfinite(mx)) {
        PLFLT lx[2] = {mx, mx}, ly[2] = {y_lo, y_hi};
        plcol0(PLOT_MARK); pllsty(2); plline(2, lx, ly); pllsty(1);
        if (isfinite(my)) {
            plssym(0, 1.6);
            plpoin(1, &mx, &my, PLOT_SYM_NOW);
            plssym(0, 1.0);
        }
    }
#undef WX
#undef WY
#undef USABLE
    return bad;
}

/* Movie 1: the cluster in the lab frame with its initial centre and edge
 * as references, the displacement of its centre as text; insets V(t) and
 * the displacement Yc(t) - Yc(0). */
static void draw_transient(const movie *m, const snapshot *s)
{
    snapshot s0;
    movie_frame(m, 0, &s0);
    /* the lab frame: one window holding every frame */
    double cx = 0.5 * (m->box[0] + m->box[1]), cy = 0.5 * (m->box[2] + m->box[3]);
    double half = 0.55 * fmax(m->box[1] - m->box[0], m->box[3] - m->box[2]);
    const map_view v = {cx, cy, half};
    const double box[4] = {0.03, 0.60, 0.21, 0.79};
    panel_density(m, s, box, &v, 0.11);
    /* references: the first frame's edge (dashed grey), the initial centre
     * (grey cross and dashed horizontal line); the centre now (red dot) */
    plcol0(PLOT_REF);
    pllsty(2);
    plot_loop(s0.nb, s0.bnd, s0.x);
    PLFLT hx[2] = {cx - half, cx + half}, hy[2] = {m->Yc0, m->Yc0};
    plline(2, hx, hy);
    pllsty(1);
    plwidth(2.0);
    double a = 0.05 * half;
    PLFLT c1x[2] = {m->Xc0 - a, m->Xc0 + a}, c1y[2] = {m->Yc0, m->Yc0};
    PLFLT c2x[2] = {m->Xc0, m->Xc0}, c2y[2] = {m->Yc0 - a, m->Yc0 + a};
    plline(2, c1x, c1y);
    plline(2, c2x, c2y);
    plwidth(1.0);
    plcol0(PLOT_MARK);
    PLFLT px = m->Xc0, py = s->Yc;
    plssym(0, 1.4);
    plpoin(1, &px, &py, PLOT_SYM_NOW);
    plssym(0, 1.0);
    plcol0(PLOT_FG);
    plschr(0, 0.7);
    plbox("bcnst", 0, 0, "bcnstv", 0, 0);
    char t[200];
    snprintf(t, sizeof t, "Y#dc#u(t) - Y#dc#u(0) = %+.4f R#d0#u", s->Yc - m->Yc0);
    plvpor(0, 1, 0, 1);
    plwind(0, 1, 0, 1);
    plschr(0, 0.8);
    plcol0(PLOT_MARK);
    plptex(0.64, 0.85, 1, 0, 0, "centre displacement");
    plptex(0.64, 0.81, 1, 0, 0, t);
    plcol0(PLOT_REF);
    plschr(0, 0.7);
    plptex(0.64, 0.77, 1, 0, 0, "grey: initial edge and centre; red dot: centre now");
    const double v1[4] = {0.72, 0.97, 0.45, 0.68}, v2[4] = {0.72, 0.97, 0.12, 0.35};
    inset(v1, m->nc, m->cx, m->cV, m->cok, 0, 0, s->t, s->V, "", "V / (R#d0#uk/#gm)");
    inset(v2, m->nc, m->cx, m->cY, m->cok, 0, 0, s->t, s->Yc - m->Yc0, "t / (#gm/k)",
          "Y#dc#u - Y#dc#u(0)");
    panel_snapshot_free(&s0);
}

/* Movies 2-6: density and velocity, then friction (and v0) panels, in the
 * cluster's own frame; insets E and V against the swept value. */
static void draw_sweep(const movie_kind *mk, const movie *m, const snapshot *s)
{
    int np = 1 + (mk->fric != MAP_NONE && s->f_fr) + (mk->v0_panel && s->v0);
    double x0 = 0.01, x1 = 0.76, w = (x1 - x0) / np;
    /* the frame's own centre, one size for every frame */
    map_view v = map_fit(&map_st, s, m->half);
    int p = 0;
    double box[4] = {x0 + 0.01, x0 + w - 0.01, 0.19, 0.79};
    panel_density(m, s, box, &v, 0.04);
    p++;
    double *f = fields_alloc((size_t)s->nn, "ffmovie");
    if (mk->v0_panel && s->v0) {
        box[0] = x0 + p * w + 0.01; box[1] = x0 + (p + 1) * w - 0.01;
        double mx = fields_magnitude(s->nn, s->v0, f);
        panel_map(s, f, 0, mx, s->v0, PLOT_FG, "self-propulsion v#d0#u",
                  "|v#d0#u| / (R#d0#uk/#gm)", box, &v);
        p++;
    }
    if (mk->fric != MAP_NONE && s->f_fr) {
        box[0] = x0 + p * w + 0.01; box[1] = x0 + (p + 1) * w - 0.01;
        if (mk->fric == MAP_COEF && s->eta_t) {
            fields_log_coef(s, f);
            panel_map(s, f, m->clo, m->chi, s->f_fr, PLOT_FRIC, "friction traction",
                      "log#d10#u #gy#dt#u R#d0#u#u2#d/#gm", box, &v);
        } else {
            double mx = fields_magnitude(s->nn, s->f_fr, f);
            panel_map(s, f, 0, mx, s->f_fr, PLOT_FRIC, "friction traction",
                      "|f#dfr#u| / (k/R#d0#u)", box, &v);
        }
    }
    free(f);
    const double v1[4] = {0.82, 0.97, 0.56, 0.84}, v2[4] = {0.82, 0.97, 0.16, 0.44};
    char xl[64];
    snprintf(xl, sizeof xl, "%s", mk->sym);
    inset(v1, m->nc, m->cx, m->cE, m->cok, mk->xlog, 1, s->value, s->E, "", "#fiE");
    if (inset(v2, m->nc, m->cx, m->cV, m->cok, mk->xlog, 0, s->value, s->V, xl,
              "V / (R#d0#uk/#gm)")) {
        plvpor(0, 1, 0, 1);
        plwind(0, 1, 0, 1);
        plcol0(PLOT_REF);
        plschr(0, 0.7);
        plptex(0.985, 0.03, 1, 0, 1.0, "x: not converged (no frame)");
    }
}

/* Draw frame k on the open page. */
static void draw(const movie_kind *mk, const movie *m, int k, const snapshot *s)
{
    heading(mk, m, k, s);
    if (mk->transient) draw_transient(m, s);
    else draw_sweep(mk, m, s);
}

/* ---- commands ------------------------------------------------------- */

/* Exit status of a failed write (README "Exit status"): 2 when the path
 * itself is bad (missing or unwritable directory: bad command line), 3
 * for a system failure (disk full, file too large, out of memory). */
static int out_fail(const char *path)
{
    int e = errno;
    fprintf(stderr, "ffmovie: %s: %s\n", path, strerror(e));
    return e == ENOENT || e == ENOTDIR || e == EACCES || e == EISDIR ||
           e == EROFS || e == ENAMETOOLONG ? 2 : 3;
}

/* Exit status and one line of a failure recorded in e (ff_exit_status:
 * 2 for a bad path, 3 for a system failure). */
static int out_err(const ff_err *e)
{
    fprintf(stderr, "ffmovie: %s\n", e->msg);
    return ff_exit_status(e->code);
}

/* 0 when files can be created in the directory of path (dir_of = 1) or in
 * path itself, else out_fail's status: found before anything is drawn (a
 * missing directory would otherwise show as PLplot's errors). */
static int out_dir_ok(const char *path, int dir_of)
{
    char dir[4096];
    snprintf(dir, sizeof dir, "%s", path);
    if (dir_of) {
        char *slash = strrchr(dir, '/');
        if (!slash) snprintf(dir, sizeof dir, ".");
        else if (slash == dir) slash[1] = '\0';
        else *slash = '\0';
    }
    struct stat st;
    if (stat(dir, &st) != 0) return out_fail(dir);
    if (!S_ISDIR(st.st_mode)) {
        errno = ENOTDIR;
        return out_fail(dir);
    }
    if (access(dir, W_OK | X_OK) != 0) return out_fail(dir);
    return 0;
}

/* The .vtu of frame s: point data density, density / rho*, velocity,
 * cluster-frame velocity, friction traction, and eta_t and v0 when
 * present (the names of the XDMF sidecar, solver/ff_xdmf.h); field data
 * TimeValue (the movie's key: t, or the swept value), t, param (the swept
 * key, "t" for a transient run), value, V, E, rho_star. */
static int write_vtu(const char *path, const movie *m, int k, const snapshot *s)
{
    double *vc = malloc(3 * (size_t)s->nn * sizeof *vc), *rel = vc + 2 * s->nn;
    if (!vc) { errno = ENOMEM; return out_fail(path); }
    fields_cluster_velocity(s, vc); /* the fields the maps show */
    fields_density(s, rel);
    vtk_field fl[7];
    int nf = 0;
    fl[nf++] = (vtk_field){"density", 1, s->rho};
    fl[nf++] = (vtk_field){"density / rho*", 1, rel};
    fl[nf++] = (vtk_field){"velocity", 2, s->v};
    fl[nf++] = (vtk_field){"velocity_cluster_frame", 2, vc};
    if (s->f_fr) fl[nf++] = (vtk_field){"friction_traction", 2, s->f_fr};
    if (s->eta_t) fl[nf++] = (vtk_field){"eta_t", 1, s->eta_t};
    if (s->v0) fl[nf++] = (vtk_field){"v0", 2, s->v0};
    vtk_datum fd[] = {
        {"TimeValue", m->key[k], NULL},
        {"t", s->t, NULL},
        {"param", 0, m->param},
        {"value", m->key[k], NULL},
        {"V", s->V, NULL},
        {"E", s->E, NULL},
        {"rho_star", s->rho_star, NULL},
    };
    int nd = 0; /* the numbers the file has */
    for (size_t j = 0; j < sizeof fd / sizeof fd[0]; j++)
        if (fd[j].str || isfinite(fd[j].value)) fd[nd++] = fd[j];
    ff_err e = {0, ""};
    int rc = vtk_write_vtu(path, s->nn, s->x, s->nt, s->tri, nf, fl, nd, fd, &e);
    free(vc);
    return rc ? out_err(&e) : 0;
}

/* The two files of frame k in dir (4096 bytes each). */
static void frame_names(const char *dir, long k, char *ppm, char *vtu)
{
    snprintf(ppm, 4096, "%s/frame_%04ld.ppm", dir, k);
    snprintf(vtu, 4096, "%s/frame_%04ld.vtu", dir, k);
}

/* 0 when the files command cmd writes may be written (ff_tmp_check: each
 * absent or a regular file, its temporary's name free), else one line and
 * exit status 2: checked before the input is read. */
static int out_files_ok(const char *cmd, const movie_kind *mk, const char *out,
                        long k)
{
    char a[4096], b[4096];
    ff_err e = {0, ""};
    int rc = 0;
    if (!strcmp(cmd, "still")) rc = ff_tmp_check(out, &e);
    else if (!strcmp(cmd, "frame")) {
        frame_names(out, k, a, b);
        rc = ff_tmp_check(a, &e);
        if (!rc) rc = ff_tmp_check(b, &e);
    } else if (!strcmp(cmd, "index")) {
        snprintf(a, sizeof a, "%s/%s.pvd", out, mk->name);
        rc = ff_tmp_check(a, &e);
    }
    return rc ? out_err(&e) : 0;
}

static int cmd_frame(const movie_kind *mk, const movie *m, int k, const char *dir)
{
    if (k < 0 || k >= m->n) {
        fprintf(stderr, "ffmovie: %s: frame %d out of range (%d frames)\n", m->file, k, m->n);
        return 2;
    }
    char ppm[4096], vtu[4096];
    ff_err e = {0, ""};
    frame_names(dir, k, ppm, vtu);
    snapshot s;
    movie_frame(m, k, &s);
    unsigned char *rgb = malloc((size_t)W * H * 3);
    if (!rgb) {
        panel_snapshot_free(&s);
        fprintf(stderr, "ffmovie: out of memory\n");
        return 3;
    }
    plot_open("memcairo", NULL, W, H, rgb);
    draw(mk, m, k, &s);
    plot_close();
    ff_tmp_id id;
    int rc = ppm_write(ppm, W, H, rgb, &e) ? out_err(&e) : 0;
    ff_tmp_identify(ppm, &id);
    if (!rc) rc = write_vtu(vtu, m, k, &s);
    if (rc) ff_tmp_remove(ppm, &id); /* a frame is its picture and its data */
    free(rgb);
    panel_snapshot_free(&s);
    return rc;
}

static int cmd_still(const movie_kind *mk, const movie *m, const char *png)
{
    ff_tmp t;
    ff_err e = {0, ""};
    if (ff_tmp_open(&t, png, NULL, &e)) return out_err(&e);
    int k = movie_still_frame(m);
    snapshot s;
    movie_frame(m, k, &s);
    plot_open("pngcairo", t.tmp, W, H, NULL);
    draw(mk, m, k, &s);
    plot_close();
    panel_snapshot_free(&s);
    return plot_commit(&t, &e) ? out_err(&e) : 0;
}

static int cmd_index(const movie_kind *mk, const movie *m, const char *dir)
{
    char pvd[4096];
    snprintf(pvd, sizeof pvd, "%s/%s.pvd", dir, mk->name);
    char (*names)[32] = calloc((size_t)m->n, sizeof *names);
    const char **files = calloc((size_t)m->n, sizeof *files);
    if (!names || !files) { free(names); free(files); errno = ENOMEM; return out_fail(pvd); }
    for (int k = 0; k < m->n; k++) {
        snprintf(names[k], sizeof names[k], "frame_%04d.vtu", k);
        files[k] = names[k];
    }
    ff_err e = {0, ""};
    int rc = vtk_write_pvd(pvd, m->n, files, m->key, &e) ? out_err(&e) : 0;
    free(names);
    free(files);
    return rc;
}

static int usage(void)
{
    fprintf(stderr, "usage: ffmovie count MOVIE IN.h5\n"
                    "       ffmovie frame MOVIE IN.h5 K OUTDIR\n"
                    "       ffmovie index MOVIE IN.h5 OUTDIR\n"
                    "       ffmovie still MOVIE IN.h5 OUT.png\n"
                    "  MOVIE: movie1 ... movie6\n");
    return 2;
}

int main(int argc, char **argv)
{
    if (argc < 4) return usage();
    const char *cmd = argv[1], *file = argv[3];
    const movie_kind *mk = find_kind(argv[2]);
    if (!mk) return usage();
    int need = !strcmp(cmd, "count") ? 4 : !strcmp(cmd, "frame") ? 6
             : !strcmp(cmd, "index") || !strcmp(cmd, "still") ? 5 : 0;
    if (!need || argc != need) return usage();
    ff_err e = {0, ""};
    if (ff_tmp_catch_signals(&e)) return out_err(&e);
    long k = 0;
    if (!strcmp(cmd, "frame")) {
        char *end;
        errno = 0;
        k = strtol(argv[4], &end, 10);
        if (*end || end == argv[4]) return usage();
        if (errno == ERANGE || k < 0 || k > INT_MAX) { /* (int)k would wrap */
            fprintf(stderr, "ffmovie: frame '%s' out of range\n", argv[4]);
            return 2;
        }
    }
    const char *out = !strcmp(cmd, "frame") ? argv[5]
                    : strcmp(cmd, "count") ? argv[4] : NULL;
    int bad = out ? out_dir_ok(out, !strcmp(cmd, "still")) : 0;
    if (!bad && out) bad = out_files_ok(cmd, mk, out, k);
    if (bad) return bad;
    movie m;
    movie_open(&m, file, mk->transient);
    if (!mk->transient && strcmp(m.param, mk->param)) {
        fprintf(stderr, "%s: sweeps %s, but %s sweeps %s\n", file, m.param, mk->name,
                mk->param);
        movie_close(&m);
        return 3;
    }
    int rc = 0;
    if (!strcmp(cmd, "count")) printf("%d %d\n", m.n, mk->fps);
    else if (!strcmp(cmd, "frame")) rc = cmd_frame(mk, &m, (int)k, argv[5]);
    else if (!strcmp(cmd, "index")) rc = cmd_index(mk, &m, argv[4]);
    else rc = cmd_still(mk, &m, argv[4]);
    movie_close(&m);
    if (!rc && ff_tmp_std_streams(&e)) rc = out_err(&e); /* count | closed pipe */
    return rc;
}
