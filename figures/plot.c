/* plot: PLplot primitives; see plot.h. */
#include "plot.h"

#include <math.h>
#include <plplot.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

void plot_open(const char *dev, const char *file, int w, int h,
               unsigned char *mem)
{
    char geom[64];
    snprintf(geom, sizeof geom, "%dx%d", w, h);
    plsdev(dev);
    if (file) plsfnam(file);
    plsetopt("geometry", geom);
    plscolbg(255, 255, 255);
    if (mem) { /* memcairo starts from the buffer's content: a white page */
        memset(mem, 255, (size_t)w * (size_t)h * 3);
        plsmem(w, h, mem);
    }
    plinit();
    plfontld(1);
    pladv(0);
    plscol0(PLOT_FG, 0, 0, 0);
    plscol0(PLOT_MARK, 215, 25, 28);
    plscol0(PLOT_FRIC, 30, 80, 255);
    plscol0(PLOT_REF, 120, 120, 120);
    plscol0(PLOT_BOX, 0, 255, 0);
}

int plot_commit(ff_tmp *t, ff_err *err)
{
    struct stat st;
    if (lstat(t->tmp, &st) != 0 || !S_ISREG(st.st_mode) || st.st_size == 0) {
        ff_tmp_discard(t);
        return ff_err_set(err, FF_EIO, "%s: PLplot wrote nothing", t->tmp);
    }
    return ff_tmp_commit(t, err);
}

void plot_okabe_ito(int slot, int j)
{
    static const int oi[][3] = {{0, 114, 178}, {213, 94, 0}, {0, 158, 115},
                                {204, 121, 167}, {86, 180, 233}, {230, 159, 0}};
    plscol0(slot, oi[j % 6][0], oi[j % 6][1], oi[j % 6][2]);
}

void plot_close(void) { plend(); }

void plot_axes(double vx0, double vx1, double vy0, double vy1, double x0,
               double x1, double y0, double y1, int logx, int logy,
               const char *xlabel, const char *ylabel, const char *title)
{
    plvpor(vx0, vx1, vy0, vy1);
    plwind(x0, x1, y0, y1);
    plcol0(PLOT_FG);
    plwidth(1.0);
    plbox(logx ? "bcnstl" : "bcnst", 0, 0, logy ? "bcnstvl" : "bcnstv", 0, 0);
    pllab(xlabel, ylabel, title);
}

void plot_viridis(void)
{
    /* viridis at 0, .25, .5, .75, 1 (matplotlib's table) */
    PLFLT pos[5] = {0, 0.25, 0.5, 0.75, 1};
    PLFLT r[5] = {0.267, 0.231, 0.128, 0.369, 0.993};
    PLFLT g[5] = {0.005, 0.322, 0.567, 0.789, 0.906};
    PLFLT b[5] = {0.329, 0.546, 0.551, 0.383, 0.144};
    plscmap1n(256);
    plscmap1l(1, 5, pos, r, g, b, NULL);
}

void plot_diverging(void)
{
    PLFLT pos[3] = {0, 0.5, 1}, r[3] = {0.23, 1, 0.71}, g[3] = {0.30, 1, 0.02},
          b[3] = {0.75, 1, 0.15};
    plscmap1n(256);
    plscmap1l(1, 3, pos, r, g, b, NULL);
}

void plot_loop(int n, const int *loop, const double *x)
{
    PLFLT *px = malloc(sizeof(PLFLT) * (size_t)(n + 1));
    PLFLT *py = malloc(sizeof(PLFLT) * (size_t)(n + 1));
    if (!px || !py) { free(px); free(py); return; }
    for (int k = 0; k <= n; k++) {
        px[k] = x[2 * loop[k % n]];
        py[k] = x[2 * loop[k % n] + 1];
    }
    plline(n + 1, px, py);
    free(px);
    free(py);
}

/* A gradient colour bar of the current cmap1 for [lo, hi] (64 samples):
 * placement (pos, x, y, w, h) and label side as plcolorbar takes them,
 * axis the options of its value axis, tick its spacing (0: PLplot's). */
static void colorbar(double lo, double hi, const char *label, PLINT label_side,
                     PLINT pos, double x, double y, double w, double h,
                     const char *axis_opt, double tick)
{
    PLFLT cw, ch;
    PLINT nvals[1] = {64};
    PLFLT vals[64];
    PLFLT *values[1] = {vals};
    for (int i = 0; i < 64; i++) vals[i] = lo + (hi - lo) * i / 63.0;
    const char *labels[1] = {label};
    PLINT lopt[1] = {label_side};
    const char *axis[1] = {axis_opt};
    PLFLT ticks[1] = {tick};
    PLINT subt[1] = {0};
    plcol0(PLOT_FG);
    plcolorbar(&cw, &ch, PL_COLORBAR_GRADIENT | (label_side == PL_COLORBAR_LABEL_BOTTOM ? label_side : 0),
               pos, x, y, w, h, 0, 1, 0, 0.0, 0.0, 0, 1.0, 1, lopt, labels, 1, axis,
               ticks, subt, nvals, (const PLFLT *const *)values);
}

void plot_colorbar(double lo, double hi, const char *label)
{
    colorbar(lo, hi, label, PL_COLORBAR_LABEL_RIGHT, PL_POSITION_RIGHT, 0.03, 0.0,
             0.03, 0.85, "bcvtm", 0);
}

void plot_quiver(int n, const double *xy, const double *uv, double scale,
                 double head, int outline)
{
    for (int i = 0; i < n; i++) {
        double dx = uv[2 * i] * scale, dy = uv[2 * i + 1] * scale;
        double L = hypot(dx, dy);
        if (!(L > 1e-12) || (outline && L < 1.5 * head)) continue;
        double x0 = xy[2 * i] - 0.5 * dx, y0 = xy[2 * i + 1] - 0.5 * dy;
        double hl = fmin(head, 0.6 * L), ux = dx / L, uy = dy / L;
        /* shaft to the base of the head, then the head: a triangle of
         * length hl and half width 0.4 hl */
        PLFLT lx[2] = {x0, x0 + dx - 0.8 * hl * ux}, ly[2] = {y0, y0 + dy - 0.8 * hl * uy};
        plline(2, lx, ly);
        PLFLT hx[4] = {x0 + dx, x0 + dx - hl * ux + 0.4 * hl * uy,
                       x0 + dx - hl * ux - 0.4 * hl * uy, x0 + dx};
        PLFLT hy[4] = {y0 + dy, y0 + dy - hl * uy - 0.4 * hl * ux,
                       y0 + dy - hl * uy + 0.4 * hl * ux, y0 + dy};
        if (outline) plline(4, hx, hy);
        else plfill(3, hx, hy);
    }
}

void plot_colorbar_below(double lo, double hi, const char *label, double offset)
{
    /* labels every 1, 2 or 5 x 10^k, the smallest such step giving at most
     * five intervals (narrow bars stay legible) */
    double span = hi - lo, step = span > 0 ? pow(10, floor(log10(span / 5))) : 0;
    if (step > 0) step *= span / step <= 5 ? 1 : span / step <= 10 ? 2 : span / step <= 25 ? 5 : 10;
    colorbar(lo, hi, label, PL_COLORBAR_LABEL_BOTTOM,
             PL_POSITION_BOTTOM | PL_POSITION_OUTSIDE, 0.0, offset, 0.8, 0.035, "bcnt", step);
}

void plot_field_p1(int nt, const int *tri, const double *x, const double *f,
                   double lo, double hi, int n)
{
    for (int t = 0; t < nt; t++) {
        const int *c = tri + 3 * t;
        double x0 = x[2 * c[0]], y0 = x[2 * c[0] + 1], f0 = f[c[0]];
        double ax = x[2 * c[1]] - x0, ay = x[2 * c[1] + 1] - y0, af = f[c[1]] - f0;
        double bx = x[2 * c[2]] - x0, by = x[2 * c[2] + 1] - y0, bf = f[c[2]] - f0;
        /* sub-triangle with vertices at (a, b) = (i, j)/n + the offsets */
        for (int i = 0; i < n; i++)
            for (int j = 0; i + j < n; j++)
                for (int down = 0; down < 2 && (down == 0 || i + j < n - 1); down++) {
                    static const double up_o[3][2] = {{0, 0}, {1, 0}, {0, 1}};
                    static const double dn_o[3][2] = {{1, 0}, {1, 1}, {0, 1}};
                    const double (*o)[2] = down ? dn_o : up_o;
                    PLFLT px[3], py[3];
                    double ca = 0, cb = 0;
                    for (int v = 0; v < 3; v++) {
                        double a = (i + o[v][0]) / n, b = (j + o[v][1]) / n;
                        px[v] = x0 + a * ax + b * bx;
                        py[v] = y0 + a * ay + b * by;
                        ca += a / 3;
                        cb += b / 3;
                    }
                    double m = f0 + ca * af + cb * bf; /* P1 value at its centroid */
                    double cc = hi > lo ? (m - lo) / (hi - lo) : 0.5;
                    plcol1(cc < 0 ? 0 : cc > 1 ? 1 : cc);
                    plfill(3, px, py);
                }
    }
}
