/* workprec: the work-precision diagram; see workprec.h. */
#include "workprec.h"

#include <hdf5.h>
#include <hdf5_hl.h>
#include <math.h>
#include <plplot.h>
#include <stdlib.h>
#include <string.h>

#include "axes.h"
#include "page.h"
#include "plot.h"

#define MAXZ 8   /* frictions */
#define MAXL 16  /* levels */

typedef struct {
    double zeta;
    int nl;
    double wall[MAXL], ev[MAXL], ee[MAXL];
} study;

typedef struct {
    int n;
    study z[MAXZ];
    const char *file;
    int bad;
} studies;

/* one dataset of group g, at most MAXL values; its length */
static int read_level(hid_t f, const char *g, const char *name, double *out, studies *st)
{
    char p[160];
    hsize_t d[1] = {0};
    H5T_class_t cls;
    size_t sz;
    int rank = 0;
    snprintf(p, sizeof p, "/%s/%s", g, name);
    if (H5LTget_dataset_ndims(f, p, &rank) < 0 || rank != 1 ||
        H5LTget_dataset_info(f, p, d, &cls, &sz) < 0 || d[0] < 2 || d[0] > MAXL ||
        H5LTread_dataset_double(f, p, out) < 0) {
        fprintf(stderr, "%s: cannot read %s\n", st->file, p);
        st->bad = 1;
        return 0;
    }
    return (int)d[0];
}

static herr_t collect(hid_t f, const char *name, const H5L_info_t *info, void *data)
{
    (void)info;
    studies *st = data;
    double zeta;
    if (sscanf(name, "zeta_%lf", &zeta) != 1 || st->n >= MAXZ) return 0;
    study *s = &st->z[st->n];
    s->zeta = zeta;
    s->nl = read_level(f, name, "wall", s->wall, st);
    if (read_level(f, name, "err_V", s->ev, st) != s->nl ||
        read_level(f, name, "err_E", s->ee, st) != s->nl) {
        st->bad = 1;
        return 0;
    }
    st->n++;
    return 0;
}

int workprec_render(const char *file, const char *dev, const char *out, FILE *boxes,
                    int show)
{
    studies st = {0};
    st.file = file;
    hid_t f = H5Fopen(file, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) { fprintf(stderr, "%s: cannot read the file\n", file); return 3; }
    if (H5Literate(f, H5_INDEX_NAME, H5_ITER_INC, NULL, collect, &st) < 0) st.bad = 1;
    H5Fclose(f);
    if (st.bad || st.n == 0) {
        fprintf(stderr, "%s: cannot read a convergence study (groups zeta_Z)\n", file);
        return 3;
    }
    /* ranges over the levels below the finest (its error is zero) */
    double wlo = HUGE_VAL, whi = -HUGE_VAL, elo = HUGE_VAL, ehi = -HUGE_VAL;
    for (int z = 0; z < st.n; z++)
        for (int l = 0; l < st.z[z].nl - 1; l++) {
            wlo = fmin(wlo, st.z[z].wall[l]);
            whi = fmax(whi, st.z[z].wall[l]);
            double e[2] = {st.z[z].ev[l], st.z[z].ee[l]};
            for (int k = 0; k < 2; k++)
                if (e[k] > 0) { elo = fmin(elo, e[k]); ehi = fmax(ehi, e[k]); }
        }
    if (!(whi > 0) || !(ehi > 0)) {
        fprintf(stderr, "%s: no positive wall time or error\n", file);
        return 3;
    }
    page pg;
    page_open(&pg, dev, out, 3.4, 2.9, 200, boxes);
    pg.show = show;
    plscmap0n(PLOT_CURVE + MAXZ); /* one colour slot per friction */
    /* legend: one colour per friction, then the line style of V and E */
    static char lab[MAXZ][64];
    legend_entry e[MAXZ + 2];
    int ne = 0;
    for (int z = 0; z < st.n; z++) {
        plot_okabe_ito(PLOT_CURVE + z, z);
        char num[48];
        page_number(st.z[z].zeta, 3, num, sizeof num);
        snprintf(lab[z], sizeof lab[z], "#gz = %s", num);
        e[ne++] = (legend_entry){PLOT_CURVE + z, 1, 1.2, 0, lab[z]};
    }
    e[ne++] = (legend_entry){PLOT_FG, 1, 1.0, 0, "V (solid)"};
    e[ne++] = (legend_entry){PLOT_FG, 2, 1.0, 0, "#fiE#fn (dashed)"};
    double lh = axes_legend(&pg, 4, pg.h - 3, (pg.w - 8) / 2, 2, ne, e);
    axis ax = {floor(log10(wlo)), ceil(log10(whi)), 1, "wall time per steady state", "s", 1};
    axis ay = {floor(log10(elo)), ceil(log10(ehi)), 1, "error / finest level", NULL, 1};
    axes_draw(&pg, 46, pg.w - 8, 36, pg.h - 3 - lh - 9, &ax, &ay);
    for (int z = 0; z < st.n; z++) {
        const study *s = &st.z[z];
        for (int q = 0; q < 2; q++) { /* V, then E */
            PLFLT x[MAXL], y[MAXL];
            int m = 0;
            for (int l = 0; l < s->nl - 1; l++) {
                double err = q ? s->ee[l] : s->ev[l];
                if (!(err > 0) || !(s->wall[l] > 0)) continue;
                x[m] = log10(s->wall[l]);
                y[m++] = log10(err);
            }
            plcol0(PLOT_CURVE + z);
            page_width(&pg, 1.2);
            pllsty(q ? 2 : 1);
            if (m > 1) plline(m, x, y);
            pllsty(1);
            plssym(0, q ? 0.6 : 1.0);
            if (m > 0) plpoin(m, x, y, q ? 16 : 4); /* square, circle */
            plssym(0, 1.0);
        }
    }
    return page_close(&pg) ? 6 : 0;
}
