#include "panel.h"

#include <hdf5_hl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>



static int fail(const char *file, const char *what)
{
    fprintf(stderr, "ffplot: %s: cannot read %s\n", file, what);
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
        snprintf(p, sizeof p, "/%.63s/snap_%d", name, c->n_snap);
        if (H5Lexists(f, p, H5P_DEFAULT) <= 0) break;
    }
    c->has_snap = c->n_snap > 0;
    double *num[4] = {&c->nu, &c->alpha, &c->zeta, &c->F0};
    const char *an[4] = {"nu", "alpha", "zeta", "F0"};
    snprintf(p, sizeof p, "/%.63s", name);
    for (int k = 0; k < 4; k++)
        if (H5Aexists_by_name(f, p, an[k], H5P_DEFAULT) <= 0 ||
            H5LTget_attribute_double(f, p, an[k], num[k]) < 0)
            *num[k] = NAN;
}

static void *read_any(hid_t f, const char *file, const char *path, int is_int, int *rows)
{
    hsize_t dims[2] = {0, 1};
    H5T_class_t cls;
    size_t sz;
    if (H5LTget_dataset_info(f, path, dims, &cls, &sz) < 0) fail(file, path);
    int cols = dims[1] ? (int)dims[1] : 1;
    void *a = malloc((size_t)dims[0] * (size_t)cols * 8);
    if (!a) fail(file, "memory");
    if ((is_int ? H5LTread_dataset_int(f, path, a) : H5LTread_dataset_double(f, path, a)) < 0)
        fail(file, path);
    *rows = (int)dims[0];
    return a;
}

void panel_snapshot(hid_t f, const char *file, const char *curve_name, int k, snapshot *s)
{
    char g[160], p[200];
    snprintf(g, sizeof g, "/%s/snap_%d", curve_name, k);
    snprintf(p, sizeof p, "%s/x", g); s->x = read_any(f, file, p, 0, &s->nn);
    snprintf(p, sizeof p, "%s/v", g); s->v = read_any(f, file, p, 0, &s->nn);
    snprintf(p, sizeof p, "%s/rho", g); s->rho = read_any(f, file, p, 0, &s->nn);
    snprintf(p, sizeof p, "%s/tri", g); s->tri = read_any(f, file, p, 1, &s->nt);
    snprintf(p, sizeof p, "%s/bnd", g); s->bnd = read_any(f, file, p, 1, &s->nb);
    int rows;
    s->f_fr = s->eta_t = s->v0 = NULL;
    snprintf(p, sizeof p, "%s/v0", g);
    if (H5Lexists(f, p, H5P_DEFAULT) > 0) s->v0 = read_any(f, file, p, 0, &rows);
    snprintf(p, sizeof p, "%s/f_fr", g);
    if (H5Lexists(f, p, H5P_DEFAULT) > 0) s->f_fr = read_any(f, file, p, 0, &rows);
    snprintf(p, sizeof p, "%s/eta_t", g);
    if (H5Lexists(f, p, H5P_DEFAULT) > 0) s->eta_t = read_any(f, file, p, 0, &rows);
    double best = 0;
    if (H5LTget_attribute_double(f, g, "value", &s->value) < 0 ||
        H5LTget_attribute_double(f, g, "V", &s->V) < 0 ||
        H5LTget_attribute_double(f, g, "E", &s->E) < 0 ||
        H5LTget_attribute_double(f, g, "rho_star", &s->rho_star) < 0)
        fail(file, g);
    if (H5Aexists_by_name(f, g, "best", H5P_DEFAULT) > 0)
        H5LTget_attribute_double(f, g, "best", &best);
    s->best = best != 0;
}


hid_t panel_open(const char *file)
{
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    hid_t f = H5Fopen(file, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) fail(file, "the file (missing or not HDF5)");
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
