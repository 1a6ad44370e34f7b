#include "panel.h"

#include "ff_names.h"

#include <errno.h>
#include <hdf5_hl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>



static int fail(const char *file, const char *what)
{
    fprintf(stderr, "%s: cannot read %s\n", file, what);
    exit(3);
}

static void read_vec(hid_t f, const char *file, const char *path, double *a, int *n)
{
    hsize_t dims[2] = {0, 0};
    H5T_class_t cls;
    size_t sz;
    if (H5LTget_dataset_info(f, path, dims, &cls, &sz) < 0 || dims[0] > MAXN)
        fail(file, path);
    if (H5LTread_dataset_double(f, path, a) < 0) fail(file, path);
    *n = (int)dims[0];
}

/* A variable-length string attribute of object path into buf. */
static int read_attr_str(hid_t f, const char *path, const char *name, char *buf, size_t n)
{
    hid_t a = H5Aopen_by_name(f, path, name, H5P_DEFAULT, H5P_DEFAULT);
    if (a < 0) return -1;
    hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, H5T_VARIABLE);
    H5Tset_cset(t, H5T_CSET_UTF8);
    char *s = NULL;
    int rc = H5Aread(a, t, &s) < 0 ? -1 : 0;
    if (!rc) snprintf(buf, n, "%s", s ? s : "");
    if (s) H5free_memory(s);
    H5Tclose(t);
    H5Aclose(a);
    return rc;
}

static herr_t collect(hid_t g, const char *name, const H5L_info_t *info, void *op)
{
    (void)g; (void)info;
    char (*names)[64] = op;
    if (strlen(name) >= 64) return 0;
    if (!strcmp(name, "scene") || !strcmp(name, "provenance")) return 0;
    for (int k = 0; k < MAXC; k++)
        if (!names[k][0]) { snprintf(names[k], 64, "%s", name); return 0; }
    return 0;
}

static void read_curve(hid_t f, const char *file, const char *name, curve *c)
{
    char p[200];
    int n;
    memset(c, 0, sizeof *c);
    snprintf(c->name, sizeof c->name, "%.63s", name);
    snprintf(p, sizeof p, "/%.63s", name);
    if (read_attr_str(f, p, "label", c->label, sizeof c->label)) snprintf(c->label, 128, "%.63s", name);
#define RD(field, ds) do { snprintf(p, sizeof p, "/%.63s/" ds, name); read_vec(f, file, p, c->field, &n); } while (0)
    RD(x, "value"); c->n = n;
    RD(V, "V"); RD(E, "E"); RD(Ve, "V_err"); RD(Ee, "E_err"); RD(conv, "converged");
    RD(fact, "factorizations"); RD(wall, "wall"); RD(steps, "steps"); RD(wall_coarse, "wall_coarse");
    for (c->n_snap = 0;; c->n_snap++) {
        snprintf(p, sizeof p, FF_SNAP_GROUP, name, c->n_snap);
        if (H5Lexists(f, p, H5P_DEFAULT) <= 0) break;
    }
    c->has_snap = c->n_snap > 0;
    snprintf(p, sizeof p, "/%.63s/origin", name);
    if (H5Lexists(f, p, H5P_DEFAULT) > 0) RD(origin, "origin");
    for (int w = 0; w < 2; w++) {
        snprintf(p, sizeof p, "/%.63s/optimum_%s", name, w ? "V" : "E");
        if (H5Lexists(f, p, H5P_DEFAULT) <= 0) continue;
        const char *an[7] = {"value", "value_lo", "value_hi", "V", "E", "V_err", "E_err"};
        double *av[7] = {&c->opt[w].x, &c->opt[w].x_lo, &c->opt[w].x_hi, &c->opt[w].V,
                         &c->opt[w].E, &c->opt[w].Ve, &c->opt[w].Ee};
        const char *ai[3] = {"bracketed", "converged", "index"};
        int *iv[3] = {&c->opt[w].bracketed, &c->opt[w].converged, &c->opt[w].index};
        for (int k = 0; k < 7; k++)
            if (H5LTget_attribute_double(f, p, an[k], av[k]) < 0) fail(file, p);
        for (int k = 0; k < 3; k++)
            if (H5LTget_attribute_int(f, p, ai[k], iv[k]) < 0) fail(file, p);
        c->opt[w].found = 1;
    }
    double *num[4] = {&c->nu, &c->alpha, &c->zeta, &c->F0};
    const char *an[4] = {"nu", "alpha", "zeta", "F0"};
    snprintf(p, sizeof p, "/%.63s", name);
    for (int k = 0; k < 4; k++)
        if (H5Aexists_by_name(f, p, an[k], H5P_DEFAULT) <= 0 ||
            H5LTget_attribute_double(f, p, an[k], num[k]) < 0)
            *num[k] = NAN;
}

/* A dataset of rank 1 or 2 (rows x cols, cols = 1 for rank 1) read as
 * double or int (malloc'd). */
static void *read_any(hid_t f, const char *file, const char *path, int is_int, int *rows,
                      int *cols)
{
    hsize_t dims[2] = {0, 1};
    H5T_class_t cls;
    size_t sz;
    int rank;
    if (H5LTget_dataset_ndims(f, path, &rank) < 0 || rank < 1 || rank > 2 ||
        H5LTget_dataset_info(f, path, dims, &cls, &sz) < 0 || dims[0] > 100000000 ||
        dims[1] > 16)
        fail(file, path);
    *cols = rank == 2 ? (int)dims[1] : 1;
    void *a = malloc(((size_t)dims[0] * (size_t)*cols + 1) * 8);
    if (!a) fail(file, "memory");
    if ((is_int ? H5LTread_dataset_int(f, path, a) : H5LTread_dataset_double(f, path, a)) < 0)
        fail(file, path);
    *rows = (int)dims[0];
    return a;
}

/* Check that the 2-D dataset read as rows x cols has the expected shape. */
static void need_shape(const char *file, const char *path, int rows, int cols,
                       int want_rows, int want_cols)
{
    if (rows != want_rows || cols != want_cols) {
        char what[400];
        snprintf(what, sizeof what, "%s (shape %d x %d, expected %d x %d)",
                 path, rows, cols, want_rows, want_cols);
        fail(file, what);
    }
}

/* A float64 node field group/name of ncomp components, or NULL when absent
 * and optional. */
static double *node_field(hid_t f, const char *file, const char *g, const char *name,
                          int nn, int ncomp, int optional)
{
    char p[240];
    int rows, cols;
    snprintf(p, sizeof p, "%s/%s", g, name);
    if (optional && H5Lexists(f, p, H5P_DEFAULT) <= 0) return NULL;
    double *a = read_any(f, file, p, 0, &rows, &cols);
    need_shape(file, p, rows, cols, nn, ncomp);
    return a;
}

/* A float64 attribute of g, or def when absent and optional. */
static double attr_real(hid_t f, const char *file, const char *g, const char *name,
                        int optional, double def)
{
    double x = def;
    htri_t ex = H5Aexists_by_name(f, g, name, H5P_DEFAULT);
    if (ex <= 0 && optional) return def;
    if (ex <= 0 || H5LTget_attribute_double(f, g, name, &x) < 0) {
        char what[300];
        snprintf(what, sizeof what, "attribute %s of %s", name, g);
        fail(file, what);
    }
    return x;
}

void panel_fields(hid_t f, const char *file, const char *g, snapshot *s)
{
    char p[240];
    int cols;
    memset(s, 0, sizeof *s);
    snprintf(p, sizeof p, "%s/x", g);
    s->x = read_any(f, file, p, 0, &s->nn, &cols);
    need_shape(file, p, s->nn, cols, s->nn, 2);
    snprintf(p, sizeof p, "%s/tri", g);
    s->tri = read_any(f, file, p, 1, &s->nt, &cols);
    need_shape(file, p, s->nt, cols, s->nt, 3);
    snprintf(p, sizeof p, "%s/bnd", g);
    s->bnd = read_any(f, file, p, 1, &s->nb, &cols);
    need_shape(file, p, s->nb, cols, s->nb, 1);
    for (int k = 0; k < 3 * s->nt; k++)
        if (s->tri[k] < 0 || s->tri[k] >= s->nn) fail(file, "a triangle (node index out of range)");
    for (int k = 0; k < s->nb; k++)
        if (s->bnd[k] < 0 || s->bnd[k] >= s->nn) fail(file, "the edge loop (node index out of range)");
    s->v = node_field(f, file, g, "v", s->nn, 2, 0);
    s->rho = node_field(f, file, g, "rho", s->nn, 1, 0);
    s->f_fr = node_field(f, file, g, "f_fr", s->nn, 2, 1);
    s->eta_t = node_field(f, file, g, "eta_t", s->nn, 1, 1);
    s->v0 = node_field(f, file, g, "v0", s->nn, 2, 1);
    s->V = attr_real(f, file, g, "V", 0, 0);
    s->E = attr_real(f, file, g, "E", 0, 0);
    s->rho_star = attr_real(f, file, g, "rho_star", 0, 0);
    s->value = attr_real(f, file, g, "value", 1, NAN);
    s->t = attr_real(f, file, g, "t", 1, NAN);
    s->Yc = attr_real(f, file, g, "Yc", 1, NAN);
    s->best = attr_real(f, file, g, "best", 1, 0) != 0;
    /* converged is an int64 attribute; H5LT converts it */
    s->converged = attr_real(f, file, g, "converged", 1, 1) != 0;
}

void panel_snapshot(hid_t f, const char *file, const char *curve_name, int k, snapshot *s)
{
    char g[160];
    snprintf(g, sizeof g, FF_SNAP_GROUP, curve_name, k);
    panel_fields(f, file, g, s);
}

int panel_frame_count(hid_t f, const char *file)
{
    char p[64];
    int n = 0;
    (void)file;
    if (H5Lexists(f, "/frames", H5P_DEFAULT) <= 0) return 0;
    for (;; n++) {
        snprintf(p, sizeof p, FF_FRAME_GROUP, n);
        if (H5Lexists(f, p, H5P_DEFAULT) <= 0) break;
    }
    return n;
}

void panel_frame(hid_t f, const char *file, int k, snapshot *s)
{
    char g[64];
    snprintf(g, sizeof g, FF_FRAME_GROUP, k);
    panel_fields(f, file, g, s);
}

double *panel_series(hid_t f, const char *file, const char *name, int *n)
{
    char p[160];
    int cols;
    snprintf(p, sizeof p, "/series/%s", name);
    double *a = read_any(f, file, p, 0, n, &cols);
    need_shape(file, p, *n, cols, *n, 1);
    return a;
}

int panel_attr_str(hid_t f, const char *path, const char *name, char *buf, size_t n)
{
    return read_attr_str(f, path, name, buf, n);
}

double panel_scene_real(hid_t f, const char *file, const char *key)
{
    return attr_real(f, file, "/scene", key, 0, 0);
}

hid_t panel_open(const char *file)
{
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    if (access(file, R_OK) != 0) {
        char what[160];
        snprintf(what, sizeof what, "the file (%s)", strerror(errno));
        fail(file, what);
    }
    hid_t f = H5Fopen(file, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) fail(file, "the file (not HDF5, or truncated or corrupt)");
    return f;
}

int panel_curves(hid_t f, const char *file, curve *cs)
{
    static char names[MAXC][64];
    memset(names, 0, sizeof names);
    H5Literate(f, H5_INDEX_NAME, H5_ITER_INC, NULL, collect, names);
    int nc = 0;
    for (int k = 0; k < MAXC && names[k][0]; k++) read_curve(f, file, names[k], &cs[nc++]);
    if (!nc) fail(file, "any curve");
    return nc;
}

void panel_snapshot_free(snapshot *s)
{
    free(s->x); free(s->v); free(s->rho); free(s->tri); free(s->bnd);
    free(s->f_fr); free(s->eta_t); free(s->v0);
}

int panel_find(const curve *cs, int nc, double nu, double alpha)
{
    for (int k = 0; k < nc; k++) {
        double a, b;
        if (sscanf(cs[k].label, "nu = %lf, alpha = %lf", &a, &b) == 2 &&
            fabs(a - nu) < 1e-9 && fabs(b - alpha) < 1e-9)
            return k;
    }
    return -1;
}
