/* ffheat: a 2-D map of a panel whose curves differ in one model number.
 *
 *   ffheat PANEL.h5 OUTBASE      -> OUTBASE.pdf, OUTBASE.png, OUTBASE.txt
 *
 * A panel (ffsweep curves gathered by figures/merge.sh) is a map when every
 * curve sweeps the same key over the same values and the curves differ in
 * exactly one of the model numbers the curve groups record (nu, alpha,
 * zeta, F0): that number is the map's second axis.  Drawn: log10 E and
 * log10 |V| as cells centred on the points (edges half-way between
 * neighbours, in log10 for a swept range of two decades or more), a white
 * cell with a grey cross where a point did not converge, and on each row
 * the point of largest E among the converged ones (a black dot).  The
 * table OUTBASE.txt: per row, that point, its E with the
 * error estimate, and how many of the row's points converged.
 *
 * Read with HDF5 directly, any number of curves and points (the study is
 * meant to grow on a cluster).  A missing or malformed panel, curves on
 * different grids, or no single varying number: a message naming the file
 * and curve, exit status 3, nothing written.  Each output is written
 * under OUT.tmp.PID and renamed (ff_tmp.h: an existing output that is not
 * a regular file, or a bad output directory, is refused with exit 2; a
 * signal removes the temporaries). */
#define _POSIX_C_SOURCE 200809L

#include <errno.h>
#include <hdf5.h>
#include <math.h>
#include <plplot.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "plot.h"

typedef struct {
    char name[128];
    double row;          /* the varying model number                     */
    double num[4];       /* nu, alpha, zeta, F0 (NaN: swept or absent)   */
    int n;
    double *x, *V, *E, *Ee;
    int *conv;
} row;

static const char *const num_names[4] = {"nu", "alpha", "zeta", "F0"};
static const char *const num_labels[4] = {"#gn", "#ga", "#gz", "F#d0#u"};

static void die(const char *file, const char *what)
{
    fprintf(stderr, "ffheat: %s: %s\n", file, what);
    exit(3);
}

static void *xmalloc(size_t n)
{
    void *p = malloc(n ? n : 1);
    if (!p) {
        fprintf(stderr, "ffheat: out of memory\n");
        exit(3);
    }
    return p;
}

/* A 1-D dataset g/name of n entries as doubles (n from the first read). */
static double *read_vec(hid_t f, const char *file, const char *g,
                        const char *name, int *n)
{
    char path[300], what[400];
    snprintf(path, sizeof path, "/%s/%s", g, name);
    snprintf(what, sizeof what, "cannot read %s (1-D)", path);
    hid_t d = H5Dopen2(f, path, H5P_DEFAULT);
    if (d < 0) die(file, what);
    hid_t s = H5Dget_space(d);
    hsize_t dim[2];
    if (s < 0 || H5Sget_simple_extent_ndims(s) != 1 ||
        H5Sget_simple_extent_dims(s, dim, NULL) != 1 || dim[0] < 1 ||
        dim[0] > 1000000)
        die(file, what);
    if (*n >= 0 && (hsize_t)*n != dim[0]) {
        snprintf(what, sizeof what, "%s has %llu entries, the curve's value %d",
                 path, (unsigned long long)dim[0], *n);
        die(file, what);
    }
    *n = (int)dim[0];
    double *v = xmalloc(sizeof *v * dim[0]);
    if (H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v) < 0)
        die(file, what);
    H5Sclose(s);
    H5Dclose(d);
    return v;
}

/* A numeric attribute of group g, NaN when absent. */
static double attr_num(hid_t f, const char *g, const char *name)
{
    double v = NAN;
    if (H5Aexists_by_name(f, g, name, H5P_DEFAULT) <= 0) return NAN;
    hid_t a = H5Aopen_by_name(f, g, name, H5P_DEFAULT, H5P_DEFAULT);
    if (a < 0) return NAN;
    if (H5Aread(a, H5T_NATIVE_DOUBLE, &v) < 0) v = NAN;
    H5Aclose(a);
    return v;
}

/* A string attribute of group g into buf ("" when absent or unreadable). */
static void attr_str(hid_t f, const char *g, const char *name, char *buf,
                     size_t n)
{
    buf[0] = '\0';
    if (H5Aexists_by_name(f, g, name, H5P_DEFAULT) <= 0) return;
    hid_t a = H5Aopen_by_name(f, g, name, H5P_DEFAULT, H5P_DEFAULT);
    hid_t t = a < 0 ? -1 : H5Aget_type(a);
    if (t >= 0 && H5Tget_class(t) == H5T_STRING) {
        if (H5Tis_variable_str(t) > 0) {
            char *s = NULL;
            hid_t mt = H5Tcopy(H5T_C_S1);
            H5Tset_size(mt, H5T_VARIABLE);
            H5Tset_cset(mt, H5Tget_cset(t));
            if (H5Aread(a, mt, &s) >= 0 && s) snprintf(buf, n, "%s", s);
            H5free_memory(s);
            H5Tclose(mt);
        } else {
            size_t sz = H5Tget_size(t);
            char *s = xmalloc(sz + 1);
            if (H5Aread(a, t, s) >= 0) {
                s[sz] = '\0';
                snprintf(buf, n, "%s", s);
            }
            free(s);
        }
    }
    if (t >= 0) H5Tclose(t);
    if (a >= 0) H5Aclose(a);
}

typedef struct {
    char (*names)[128];
    int n, cap;
} name_list;

/* The root's groups other than scene and provenance: the curves. */
static herr_t list_curve(hid_t g, const char *name, const H5L_info_t *info,
                         void *ctx)
{
    (void)info;
    name_list *l = ctx;
    if (!strcmp(name, "scene") || !strcmp(name, "provenance")) return 0;
    hid_t o = H5Oopen(g, name, H5P_DEFAULT);
    if (o < 0) return -1;
    int group = H5Iget_type(o) == H5I_GROUP;
    if (H5Oclose(o) < 0) return -1;
    if (!group) return 0;
    if (strlen(name) >= sizeof l->names[0]) return -1;
    if (l->n == l->cap) {
        l->cap = l->cap ? 2 * l->cap : 16;
        void *p = realloc(l->names, sizeof l->names[0] * (size_t)l->cap);
        if (!p) return -1;
        l->names = p;
    }
    snprintf(l->names[l->n++], sizeof l->names[0], "%s", name);
    return 0;
}

static int by_row(const void *a, const void *b)
{
    double x = ((const row *)a)->row, y = ((const row *)b)->row;
    return (x > y) - (x < y);
}

/* Cell edges of centres c[0..n-1] (increasing): half-way between
 * neighbours, the end cells as wide as their neighbour's half-step (a
 * single centre: width 1). */
static void edges(const double *c, int n, double *e)
{
    for (int i = 1; i < n; i++) e[i] = 0.5 * (c[i - 1] + c[i]);
    double h0 = n > 1 ? c[1] - c[0] : 1, h1 = n > 1 ? c[n - 1] - c[n - 2] : 1;
    e[0] = c[0] - 0.5 * h0;
    e[n] = c[n - 1] + 0.5 * h1;
}

typedef struct {
    row *r;
    int nr, nx, logx, iy;
    double *cx, *ex, *ey; /* cell centres (plot coords) and edges          */
    char param[128], file[512];
} map;

/* One map: q = 0 log10 E, 1 log10 |V|, cells over the viewport given. */
static void draw_map(const map *m, int q, double vx0, double vx1, double vy0,
                     double vy1)
{
    double lo = INFINITY, hi = -INFINITY;
    for (int j = 0; j < m->nr; j++)
        for (int i = 0; i < m->nx; i++) {
            double v = q ? fabs(m->r[j].V[i]) : m->r[j].E[i];
            if (m->r[j].conv[i] && v > 0) {
                lo = fmin(lo, log10(v));
                hi = fmax(hi, log10(v));
            }
        }
    if (!(hi > lo)) { lo = isfinite(lo) ? lo - 1 : -1; hi = lo + 2; }
    const char *xl = !strcmp(m->param, "model.zeta") ? "#gz = R#u2#d#gy/#gm"
                                                    : m->param;
    plot_axes(vx0, vx1, vy0, vy1, m->ex[0], m->ex[m->nx], m->ey[0], m->ey[m->nr],
              m->logx, 0, "", num_labels[m->iy],
              q ? "log#d10#u |V| (steady velocity)" : "log#d10#u E (Lighthill efficiency); dots: largest E of the row");
    plmtex("b", 3.0, 0.5, 0.5, xl);
    plot_viridis();
    for (int j = 0; j < m->nr; j++)
        for (int i = 0; i < m->nx; i++) {
            PLFLT px[4] = {m->ex[i], m->ex[i + 1], m->ex[i + 1], m->ex[i]};
            PLFLT py[4] = {m->ey[j], m->ey[j], m->ey[j + 1], m->ey[j + 1]};
            double v = q ? fabs(m->r[j].V[i]) : m->r[j].E[i];
            if (m->r[j].conv[i] && v > 0) {
                plcol1((log10(v) - lo) / (hi - lo));
                plfill(4, px, py);
            } else { /* unconverged: a grey cross on white */
                plscol0(PLOT_CURVE, 150, 150, 150); /* lighter than PLOT_REF */
                plcol0(PLOT_CURVE);
                PLFLT ax[2] = {px[0], px[1]}, ay[2] = {py[0], py[2]};
                PLFLT bx[2] = {px[0], px[1]}, by[2] = {py[2], py[0]};
                plline(2, ax, ay);
                plline(2, bx, by);
            }
        }
    /* on the E map, the largest E of each row among its converged points */
    plcol0(PLOT_FG);
    for (int j = 0; q == 0 && j < m->nr; j++) {
        int b = -1;
        for (int i = 0; i < m->nx; i++)
            if (m->r[j].conv[i] && (b < 0 || m->r[j].E[i] > m->r[j].E[b])) b = i;
        if (b < 0) continue;
        PLFLT x = m->cx[b], y = m->r[j].row;
        plpoin(1, &x, &y, 17);
    }
    plot_axes(vx0, vx1, vy0, vy1, m->ex[0], m->ex[m->nx], m->ey[0], m->ey[m->nr],
              m->logx, 0, "", "", ""); /* the box again, over the cells */
    plot_colorbar(lo, hi, q ? "log#d10#u |V|" : "log#d10#u E");
}

static void render(const map *m, const char *dev, const char *out)
{
    plot_open(dev, out, 1400, 620, NULL);
    plschr(0, 0.7);
    draw_map(m, 0, 0.07, 0.40, 0.14, 0.90);
    draw_map(m, 1, 0.56, 0.89, 0.14, 0.90);
    plot_close();
}

/* Fails with e's one line and its exit status (ff_exit_status: 2 for a
 * refused output path, 3 for a failed write). */
static int out_err(const ff_err *e)
{
    fprintf(stderr, "ffheat: %s\n", e->msg);
    return ff_exit_status(e->code);
}

/* The table: per row the converged point of largest E (see the top). */
static void write_table(FILE *t, const map *m, const char *file)
{
    fprintf(t, "# %s: the largest E of each row (converged points)\n", file);
    fprintf(t, "%-8s %-10s %-12s %-12s %s\n", num_names[m->iy], "argmax", "E max",
            "E_err", "converged");
    for (int j = 0; j < m->nr; j++) {
        const row *r = &m->r[j];
        int b = -1, nconv = 0;
        for (int i = 0; i < m->nx; i++) {
            nconv += r->conv[i];
            if (r->conv[i] && (b < 0 || r->E[i] > r->E[b])) b = i;
        }
        if (b < 0) fprintf(t, "%-8g %-10s %-12s %-12s 0/%d\n", r->row, "-", "-", "-", m->nx);
        else fprintf(t, "%-8g %-10.4g %-12.5e %-12.3e %d/%d%s\n", r->row, r->x[b],
                     r->E[b], r->Ee[b], nconv, m->nx,
                     b == 0 || b == m->nx - 1 ? "  (at an end of the sweep)" : "");
    }
}

/* The outputs OUTBASE.pdf, .png and .txt into out. */
static void output_names(const char *base, char out[3][1100])
{
    snprintf(out[0], 1100, "%s.pdf", base);
    snprintf(out[1], 1100, "%s.png", base);
    snprintf(out[2], 1100, "%s.txt", base);
}

/* 0 when every output may be written (ff_tmp_check: absent or a regular
 * file, its temporary's name free), else one line and exit status 2. */
static int check_outputs(const char *base)
{
    char out[3][1100];
    ff_err e = {0, ""};
    output_names(base, out);
    for (int k = 0; k < 3; k++)
        if (ff_tmp_check(out[k], &e)) return out_err(&e);
    return 0;
}

/* OUTBASE.pdf, .png and .txt: every output checked again, each written
 * under its temporary (O_EXCL | O_NOFOLLOW) and renamed; 0 or the exit
 * status, no temporary left. */
static int write_outputs(const map *m, const char *file, const char *base)
{
    char out[3][1100];
    const char *devs[2] = {"pdfcairo", "pngcairo"};
    ff_err e = {0, ""};
    int bad = check_outputs(base);
    if (bad) return bad;
    output_names(base, out);
    for (int k = 0; k < 2; k++) {
        ff_tmp t;
        if (ff_tmp_open(&t, out[k], NULL, &e)) return out_err(&e);
        render(m, devs[k], t.tmp);
        if (plot_commit(&t, &e)) return out_err(&e);
    }
    ff_tmp t;
    int rc;
    FILE *f = ff_tmp_fopen(&t, out[2], &rc, &e);
    if (!f) return out_err(&e);
    write_table(f, m, file);
    if (ferror(f) | fclose(f)) {
        ff_err_set(&e, FF_EIO, "%s: write failed: %s", t.tmp, strerror(errno));
        ff_tmp_discard(&t);
        return out_err(&e);
    }
    return ff_tmp_commit(&t, &e) ? out_err(&e) : 0;
}

int main(int argc, char **argv)
{
    if (argc != 3 || strlen(argv[2]) > 1000) {
        fprintf(stderr, "usage: ffheat PANEL.h5 OUTBASE  (OUTBASE.pdf, .png, .txt; OUTBASE at most 1000 bytes)\n");
        return 2;
    }
    const char *file = argv[1], *base = argv[2];
    ff_err se = {0, ""};
    if (ff_tmp_catch_signals(&se)) return out_err(&se);
    int bad = check_outputs(base); /* before the panel is read */
    if (bad) return bad;
    char what[1024];
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    if (access(file, R_OK) != 0) die(file, strerror(errno));
    hid_t f = H5Fopen(file, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) die(file, "cannot read the file (not HDF5, or truncated)");
    name_list l = {NULL, 0, 0};
    if (H5Literate(f, H5_INDEX_NAME, H5_ITER_INC, NULL, list_curve, &l) < 0)
        die(file, "cannot list the curve groups");
    if (l.n < 2) die(file, "a map needs at least two curves");
    map m = {0};
    snprintf(m.file, sizeof m.file, "%s", file);
    m.nr = l.n;
    m.r = xmalloc(sizeof *m.r * (size_t)l.n);
    for (int j = 0; j < l.n; j++) {
        row *r = &m.r[j];
        char g[160], p[128];
        snprintf(r->name, sizeof r->name, "%s", l.names[j]);
        snprintf(g, sizeof g, "/%s", r->name);
        attr_str(f, g, "param", p, sizeof p);
        if (!p[0]) {
            snprintf(what, sizeof what, "curve %s: no attribute param (not a sweep)", r->name);
            die(file, what);
        }
        if (j == 0) snprintf(m.param, sizeof m.param, "%s", p);
        else if (strcmp(p, m.param)) {
            snprintf(what, sizeof what, "curve %s sweeps %s, curve %s %s", r->name,
                     p, m.r[0].name, m.param);
            die(file, what);
        }
        for (int k = 0; k < 4; k++) r->num[k] = attr_num(f, g, num_names[k]);
        r->n = -1;
        r->x = read_vec(f, file, r->name, "value", &r->n);
        r->V = read_vec(f, file, r->name, "V", &r->n);
        r->E = read_vec(f, file, r->name, "E", &r->n);
        r->Ee = read_vec(f, file, r->name, "E_err", &r->n);
        double *c = read_vec(f, file, r->name, "converged", &r->n);
        r->conv = xmalloc(sizeof *r->conv * (size_t)r->n);
        for (int i = 0; i < r->n; i++) r->conv[i] = c[i] != 0 && isfinite(r->E[i]);
        free(c);
        /* one grid for the whole map: the first curve's */
        if (j > 0) {
            int same = r->n == m.r[0].n;
            for (int i = 0; same && i < r->n; i++)
                same = fabs(r->x[i] - m.r[0].x[i]) <= 1e-9 * fabs(m.r[0].x[i]);
            if (!same) {
                snprintf(what, sizeof what, "curve %s: its %s values differ from "
                         "curve %s's (a map needs one grid)", r->name, m.param,
                         m.r[0].name);
                die(file, what);
            }
        }
    }
    H5Fclose(f);
    free(l.names);
    /* the second axis: the one recorded number that varies */
    m.iy = -1;
    for (int k = 0; k < 4; k++) {
        int varies = 0, finite = 1;
        for (int j = 0; j < m.nr; j++) {
            finite &= isfinite(m.r[j].num[k]);
            varies |= fabs(m.r[j].num[k] - m.r[0].num[k]) > 1e-12;
        }
        if (!finite || !varies) continue;
        if (m.iy >= 0) {
            snprintf(what, sizeof what, "the curves differ in both %s and %s "
                     "(a map varies one)", num_names[m.iy], num_names[k]);
            die(file, what);
        }
        m.iy = k;
    }
    if (m.iy < 0) die(file, "no model number (nu, alpha, zeta, F0) varies between the curves");
    for (int j = 0; j < m.nr; j++) m.r[j].row = m.r[j].num[m.iy];
    qsort(m.r, (size_t)m.nr, sizeof *m.r, by_row);
    for (int j = 1; j < m.nr; j++)
        if (!(m.r[j].row > m.r[j - 1].row)) {
            snprintf(what, sizeof what, "curves %s and %s have the same %s",
                     m.r[j - 1].name, m.r[j].name, num_names[m.iy]);
            die(file, what);
        }
    /* the swept axis: log10 when positive over two decades or more */
    m.nx = m.r[0].n;
    const double *x = m.r[0].x;
    int up = m.nx < 2 || x[m.nx - 1] > x[0];
    for (int i = 1; i < m.nx; i++)
        if (up ? !(x[i] > x[i - 1]) : !(x[i] < x[i - 1]))
            die(file, "the swept values are not monotone");
    double xmin = fmin(x[0], x[m.nx - 1]), xmax = fmax(x[0], x[m.nx - 1]);
    m.logx = xmin > 0 && xmax >= 100 * xmin;
    if (!up) /* draw increasing: reverse every row */
        for (int j = 0; j < m.nr; j++)
            for (int a = 0, b = m.nx - 1; a < b; a++, b--) {
                row *r = &m.r[j];
                double t;
                int ti;
                t = r->x[a]; r->x[a] = r->x[b]; r->x[b] = t;
                t = r->V[a]; r->V[a] = r->V[b]; r->V[b] = t;
                t = r->E[a]; r->E[a] = r->E[b]; r->E[b] = t;
                t = r->Ee[a]; r->Ee[a] = r->Ee[b]; r->Ee[b] = t;
                ti = r->conv[a]; r->conv[a] = r->conv[b]; r->conv[b] = ti;
            }
    m.cx = xmalloc(sizeof *m.cx * (size_t)m.nx);
    m.ex = xmalloc(sizeof *m.ex * (size_t)(m.nx + 1));
    m.ey = xmalloc(sizeof *m.ey * (size_t)(m.nr + 1));
    double *cy = xmalloc(sizeof *cy * (size_t)m.nr);
    for (int i = 0; i < m.nx; i++) m.cx[i] = m.logx ? log10(m.r[0].x[i]) : m.r[0].x[i];
    for (int j = 0; j < m.nr; j++) cy[j] = m.r[j].row;
    edges(m.cx, m.nx, m.ex);
    edges(cy, m.nr, m.ey);
    /* everything read: the pictures, then the table */
    return write_outputs(&m, file, base);
}
