/* ff_xdmf: the XDMF 3 sidecar of a result file; see ff_xdmf.h. */
#define _POSIX_C_SOURCE 200809L

#include "ff_xdmf.h"

#include <errno.h>
#include <hdf5.h>
#include <hdf5_hl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "ff_tmp.h"

typedef struct {
    hid_t f;
    FILE *out;
    const char *h5;   /* the result file as given (messages)          */
    const char *base; /* its base name, the DataItems' file part      */
    int grids;        /* grids written                                */
    ff_err *err;
    int rc;
} xdmf_ctx;

/* A node field of the sidecar: its name, the dataset relative to the
 * snapshot group, a fallback (older files without view/), its type. */
typedef struct {
    const char *name, *path, *fallback;
    int vector;
} field;

static const field fields[] = {
    {"density", "rho", NULL, 0},
    {"density / rho*", "view/density_rel", NULL, 0},
    {"velocity", "view/velocity", "v", 1},
    {"velocity_cluster_frame", "view/velocity_cluster_frame", NULL, 1},
    {"friction_traction", "view/friction_traction", "f_fr", 1},
    {"eta_t", "eta_t", NULL, 0},
    {"v0", "view/v0", "v0", 1},
};

/* Grid-centred attributes copied inline when the group has them. */
static const char *const scalars[] = {"t", "V", "E", "rho_star", "Yc", "value",
                                      "step", "converged", "best"};

int ff_xdmf_name(const char *h5, char *buf, size_t n, ff_err *err)
{
    size_t len = strlen(h5);
    int r = len > 3 && !strcmp(h5 + len - 3, ".h5")
                ? snprintf(buf, n, "%.*s.xdmf", (int)(len - 3), h5)
                : snprintf(buf, n, "%s.xdmf", h5);
    if (r < 0 || (size_t)r >= n)
        return ff_err_set(err, FF_EINPUT, "%s: sidecar name too long", h5);
    return FF_OK;
}

/* Writes s with the XML special characters escaped. */
static void esc(FILE *o, const char *s)
{
    for (; *s; s++) {
        switch (*s) {
        case '&': fputs("&amp;", o); break;
        case '<': fputs("&lt;", o); break;
        case '>': fputs("&gt;", o); break;
        case '"': fputs("&quot;", o); break;
        default: fputc(*s, o);
        }
    }
}

/* The shape (rank 1 or 2) and number type of dataset path; 0 or -1 when
 * it is missing or not a numeric dataset. */
static int shape(hid_t f, const char *path, hsize_t dims[2], int *rank,
                 const char **ntype, int *prec)
{
    H5T_class_t cls;
    size_t sz;
    if (H5Lexists(f, path, H5P_DEFAULT) <= 0) return -1;
    hid_t o = H5Oopen(f, path, H5P_DEFAULT);
    if (o < 0) return -1;
    int is_set = H5Iget_type(o) == H5I_DATASET;
    H5Oclose(o);
    dims[0] = dims[1] = 1;
    if (!is_set || H5LTget_dataset_ndims(f, path, rank) < 0 || *rank < 1 ||
        *rank > 2 || H5LTget_dataset_info(f, path, dims, &cls, &sz) < 0)
        return -1;
    if (cls == H5T_FLOAT) *ntype = "Float";
    else if (cls == H5T_INTEGER) *ntype = "Int";
    else return -1;
    *prec = (int)sz;
    return 0;
}

/* A DataItem naming dataset path, with its dimensions and number type. */
static void data_item(xdmf_ctx *c, const char *path, const hsize_t dims[2],
                      int rank, const char *ntype, int prec, const char *ind)
{
    fprintf(c->out, "%s<DataItem Dimensions=\"%llu", ind,
            (unsigned long long)dims[0]);
    if (rank == 2) fprintf(c->out, " %llu", (unsigned long long)dims[1]);
    fprintf(c->out, "\" NumberType=\"%s\" Precision=\"%d\" Format=\"HDF\">",
            ntype, prec);
    esc(c->out, c->base);
    fputc(':', c->out);
    esc(c->out, path);
    fputs("</DataItem>\n", c->out);
}

/* 1 when group g holds the snapshot layout's mesh (x nn x 2, tri nt x 3). */
static int is_snapshot(hid_t f, const char *g)
{
    char p[640];
    hsize_t d[2];
    int rank, prec;
    const char *nt;
    snprintf(p, sizeof p, "%s/x", g);
    if (shape(f, p, d, &rank, &nt, &prec) || rank != 2 || d[1] != 2) return 0;
    snprintf(p, sizeof p, "%s/tri", g);
    return !shape(f, p, d, &rank, &nt, &prec) && rank == 2 && d[1] == 3;
}

/* A numeric attribute of g; 0, or -1 when absent. */
static int attr_num(hid_t f, const char *g, const char *name, double *x)
{
    if (H5Aexists_by_name(f, g, name, H5P_DEFAULT) <= 0) return -1;
    hid_t a = H5Aopen_by_name(f, g, name, H5P_DEFAULT, H5P_DEFAULT);
    if (a < 0) return -1;
    hid_t t = H5Aget_type(a), sp = H5Aget_space(a);
    int ok = t >= 0 && sp >= 0 && H5Sget_simple_extent_npoints(sp) == 1 &&
             (H5Tget_class(t) == H5T_FLOAT || H5Tget_class(t) == H5T_INTEGER) &&
             H5Aread(a, H5T_NATIVE_DOUBLE, x) >= 0;
    if (t >= 0) H5Tclose(t);
    if (sp >= 0) H5Sclose(sp);
    H5Aclose(a);
    return ok ? 0 : -1;
}

/* A string attribute of g into buf; 0, or -1 when absent. */
static int attr_str(hid_t f, const char *g, const char *name, char *buf,
                    size_t n)
{
    if (H5Aexists_by_name(f, g, name, H5P_DEFAULT) <= 0) return -1;
    hid_t a = H5Aopen_by_name(f, g, name, H5P_DEFAULT, H5P_DEFAULT);
    if (a < 0) return -1;
    hid_t t = H5Tcopy(H5T_C_S1);
    char *s = NULL;
    int ok = t >= 0 && H5Tset_size(t, H5T_VARIABLE) >= 0 &&
             H5Tset_cset(t, H5T_CSET_UTF8) >= 0 && H5Aread(a, t, &s) >= 0;
    if (ok) snprintf(buf, n, "%s", s ? s : "");
    if (s) H5free_memory(s);
    if (t >= 0) H5Tclose(t);
    H5Aclose(a);
    return ok ? 0 : -1;
}

/* One Uniform Grid for the snapshot group g, named name, at time key
 * (attribute of g; none when NULL or absent). */
static void grid(xdmf_ctx *c, const char *g, const char *name,
                 const char *key, const char *ind)
{
    char p[640];
    hsize_t dx[2], dt[2], d[2];
    int rx, rt, r, px, pt, pr;
    const char *nx, *nt, *ny;
    double v;
    snprintf(p, sizeof p, "%s/x", g);
    shape(c->f, p, dx, &rx, &nx, &px);
    snprintf(p, sizeof p, "%s/tri", g);
    shape(c->f, p, dt, &rt, &nt, &pt);
    fprintf(c->out, "%s<Grid Name=\"", ind);
    esc(c->out, name);
    fputs("\" GridType=\"Uniform\">\n", c->out);
    if (key && !attr_num(c->f, g, key, &v))
        fprintf(c->out, "%s  <Time Value=\"%.17g\"/>\n", ind, v);
    fprintf(c->out, "%s  <Information Name=\"group\" Value=\"", ind);
    esc(c->out, g);
    fputs("\"/>\n", c->out);
    fprintf(c->out, "%s  <Topology TopologyType=\"Triangle\" NumberOfElements="
            "\"%llu\" NodesPerElement=\"3\">\n", ind, (unsigned long long)dt[0]);
    snprintf(p, sizeof p, "%s/tri", g);
    char in2[32];
    snprintf(in2, sizeof in2, "%s    ", ind);
    data_item(c, p, dt, rt, nt, pt, in2);
    fprintf(c->out, "%s  </Topology>\n%s  <Geometry GeometryType=\"XY\">\n", ind, ind);
    snprintf(p, sizeof p, "%s/x", g);
    data_item(c, p, dx, rx, nx, px, in2);
    fprintf(c->out, "%s  </Geometry>\n", ind);
    for (size_t k = 0; k < sizeof fields / sizeof fields[0]; k++) {
        const field *fl = &fields[k];
        const char *rel = fl->path;
        snprintf(p, sizeof p, "%s/%s", g, rel);
        if (shape(c->f, p, d, &r, &ny, &pr) && fl->fallback) {
            rel = fl->fallback;
            snprintf(p, sizeof p, "%s/%s", g, rel);
        }
        if (shape(c->f, p, d, &r, &ny, &pr) || d[0] != dx[0]) continue;
        fprintf(c->out, "%s  <Attribute Name=\"", ind);
        esc(c->out, fl->name);
        fprintf(c->out, "\" AttributeType=\"%s\" Center=\"Node\">\n",
                fl->vector ? "Vector" : "Scalar");
        data_item(c, p, d, r, ny, pr, in2);
        fprintf(c->out, "%s  </Attribute>\n", ind);
    }
    for (size_t k = 0; k < sizeof scalars / sizeof scalars[0]; k++) {
        if (attr_num(c->f, g, scalars[k], &v)) continue;
        fprintf(c->out, "%s  <Attribute Name=\"%s\" AttributeType=\"Scalar\" "
                "Center=\"Grid\">\n%s    <DataItem Dimensions=\"1\" NumberType="
                "\"Float\" Precision=\"8\" Format=\"XML\">%.17g</DataItem>\n"
                "%s  </Attribute>\n", ind, scalars[k], ind, v, ind);
    }
    fprintf(c->out, "%s</Grid>\n", ind);
    c->grids++;
}

typedef struct {
    xdmf_ctx *c;
    const char *parent;
    const char *key;    /* time attribute of the members */
    int best_pass;      /* 0: members (best left out), 1: best only */
    int dry;            /* count only */
    int n;
} member_ctx;

/* A member of a collection: a snapshot group child of parent. */
static herr_t member(hid_t g, const char *name, const H5L_info_t *info, void *vctx)
{
    member_ctx *m = vctx;
    char p[640];
    double best = 0;
    (void)g;
    (void)info;
    snprintf(p, sizeof p, "%s/%s", m->parent, name);
    if (!is_snapshot(m->c->f, p)) return 0;
    attr_num(m->c->f, p, "best", &best);
    if ((best != 0) != m->best_pass) return 0;
    m->n++;
    if (m->dry) return 0;
    if (m->best_pass) {
        char nm[700];
        snprintf(nm, sizeof nm, "%s best (%s)", m->parent + 1, name);
        grid(m->c, p, nm, m->key, "      ");
    } else if (!strcmp(m->key, "value")) { /* unique across curves */
        char nm[700];
        snprintf(nm, sizeof nm, "%s %s", m->parent + 1, name);
        grid(m->c, p, nm, m->key, "        ");
    } else {
        grid(m->c, p, name, m->key, "        ");
    }
    return 0;
}

/* Iterates the links of group path in creation order (name order in
 * files that do not track it); -1 when the group cannot be read. */
static int each_link(hid_t f, const char *path, H5L_iterate_t fn, void *ctx)
{
    H5G_info_t gi;
    hid_t g = H5Gopen2(f, path, H5P_DEFAULT);
    if (g < 0) return -1;
    int rc = H5Gget_info(g, &gi) < 0 ? -1 : 0;
    if (!rc && H5Literate(g, gi.max_corder > 0 || !gi.nlinks ? H5_INDEX_CRT_ORDER
                                                             : H5_INDEX_NAME,
                          H5_ITER_INC, NULL, fn, ctx) < 0 &&
        H5Literate(g, H5_INDEX_NAME, H5_ITER_INC, NULL, fn, ctx) < 0)
        rc = -1;
    if (H5Gclose(g) < 0) rc = -1;
    return rc;
}

/* One top-level object: a snapshot (one grid) or a group of snapshots (a
 * temporal collection, and its best snapshot as a grid of its own). */
static herr_t top(hid_t root, const char *name, const H5L_info_t *info,
                  void *vctx)
{
    xdmf_ctx *c = vctx;
    char p[320], param[128] = "";
    (void)root;
    (void)info;
    snprintf(p, sizeof p, "/%s", name);
    if (is_snapshot(c->f, p)) {
        grid(c, p, name, "t", "      ");
        return 0;
    }
    int curve = !attr_str(c->f, p, "param", param, sizeof param);
    member_ctx m = {c, p, curve ? "value" : "t", 0, 1, 0};
    if (each_link(c->f, p, member, &m)) return 0; /* not a group */
    if (m.n) {
        fputs("      <Grid Name=\"", c->out);
        esc(c->out, name);
        if (curve) {
            fputs(": time = ", c->out);
            esc(c->out, param);
        }
        fputs("\" GridType=\"Collection\" CollectionType=\"Temporal\">\n", c->out);
        if (curve) {
            fputs("        <Information Name=\"time\" Value=\"", c->out);
            esc(c->out, param);
            fputs("\"/>\n", c->out);
        }
        m.dry = 0;
        if (each_link(c->f, p, member, &m)) c->rc = -1;
        fputs("      </Grid>\n", c->out);
    }
    member_ctx b = {c, p, m.key, 1, 0, 0};
    if (each_link(c->f, p, member, &b)) c->rc = -1;
    return 0;
}

/* Writes the XML of the open file c->f to c->out; FF_OK or the status of
 * the first failure (messages name tmp). */
static int write_xml(xdmf_ctx *c, const char *tmp, ff_err *err)
{
    fputs("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
          "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
          "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
          "  <Domain>\n    <Grid Name=\"", c->out);
    esc(c->out, c->base);
    fputs("\" GridType=\"Collection\" CollectionType=\"Spatial\">\n", c->out);
    if (each_link(c->f, "/", top, c)) c->rc = -1;
    fputs("    </Grid>\n  </Domain>\n</Xdmf>\n", c->out);
    if (c->rc)
        return ff_err_set(err, FF_ELIB, "%s: cannot list the groups of %s", tmp,
                          c->h5);
    if (fflush(c->out) != 0 || ferror(c->out))
        return ff_err_set(err, FF_EIO, "%s: write failed: %s", tmp, strerror(errno));
    return FF_OK;
}

/* Removes a sidecar xdmf left from an earlier file of the same name (it
 * describes a file that is no longer there); only a regular file. */
static int remove_stale(const char *xdmf, ff_err *err)
{
    struct stat st;
    if (lstat(xdmf, &st) != 0 || !S_ISREG(st.st_mode)) return FF_OK;
    if (unlink(xdmf) != 0 && errno != ENOENT)
        return ff_err_set(err, FF_EIO, "%s: stale sidecar: %s", xdmf,
                          strerror(errno));
    return FF_OK;
}

int ff_xdmf_write(const char *h5, ff_err *err)
{
    char xdmf[4096];
    ff_tmp t;
    FF_TRY(ff_xdmf_name(h5, xdmf, sizeof xdmf, err));
    FF_TRY(ff_tmp_target(xdmf, err)); /* before any work */
    const char *slash = strrchr(h5, '/');
    xdmf_ctx c = {-1, NULL, h5, slash ? slash + 1 : h5, 0, err, 0};
    if (H5Eset_auto2(H5E_DEFAULT, NULL, NULL) < 0)
        return ff_err_set(err, FF_ELIB, "%s: H5Eset_auto2 failed", h5);
    if ((c.f = H5Fopen(h5, H5F_ACC_RDONLY, H5P_DEFAULT)) < 0)
        return ff_err_set(err, FF_ELIB, "%s: cannot open as HDF5 for its "
                          "sidecar", h5);
    int rc = 0;
    if (!(c.out = ff_tmp_fopen(&t, xdmf, &rc, err))) {
        H5Fclose(c.f);
        return rc;
    }
    rc = write_xml(&c, t.tmp, err);
    if (fclose(c.out) != 0 && !rc)
        rc = ff_err_set(err, FF_EIO, "%s: close failed: %s", t.tmp, strerror(errno));
    if (H5Fclose(c.f) < 0 && !rc) rc = ff_err_set(err, FF_ELIB, "%s: H5Fclose failed", h5);
    if (!rc && !c.grids) { /* nothing a viewer can show: no sidecar */
        ff_tmp_discard(&t);
        return remove_stale(xdmf, err);
    }
    if (!rc) return ff_tmp_commit(&t, err);
    ff_tmp_discard(&t);
    return rc;
}
