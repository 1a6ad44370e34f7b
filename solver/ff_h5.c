/* ff_h5: the HDF5 result file of one run; layout in ff_h5.h. */
#define _POSIX_C_SOURCE 200809L

#include "ff_h5.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "ff_tmp.h"

#include <cholmod.h>
#include <gmshc.h>
#include <gsl/gsl_version.h>
#include <hdf5.h>

#ifndef FF_GIT_COMMIT
#define FF_GIT_COMMIT "unknown"
#endif

#define FF_STR_(x) #x
#define FF_STR(x) FF_STR_(x)
#define FF_CHOLMOD_VERSION                                   \
    FF_STR(CHOLMOD_MAIN_VERSION) "." FF_STR(CHOLMOD_SUB_VERSION) "." \
    FF_STR(CHOLMOD_SUBSUB_VERSION)

struct ff_h5 {
    hid_t file;     /* -1 once closed                                   */
    hid_t str;      /* variable-length UTF-8 string type                */
    int created;    /* tmp exists on disk and is ours to unlink         */
    char *path;     /* final name                                       */
    char *tmp;      /* name while being written                         */
    char *sgroup;   /* group of the pending series, NULL if none        */
    int ncol;
    char **names;   /* ncol column names                                */
    double *rows;   /* nrow x ncol, row-major                           */
    long nrow, cap; /* rows held and allocated                          */
};

typedef struct {
    const char *inner; /* where HDF5 detected the error */
    const char *outer; /* what the API call reports     */
    int sys_errno;     /* errno of a failed system call, 0: none */
} h5_detail;

/* Notes the innermost and outermost descriptions on the error stack, and
 * the errno that HDF5's file driver prints into its description
 * ("..., errno = 27, error message = ...") when a read or write fails. */
static herr_t detail_cb(unsigned n, const H5E_error2_t *e, void *ctx)
{
    h5_detail *d = ctx;
    const char *at;
    (void)n;
    if (e->desc && e->desc[0]) {
        if (!d->inner) d->inner = e->desc;
        d->outer = e->desc;
        if (!d->sys_errno && (at = strstr(e->desc, "errno = ")))
            d->sys_errno = atoi(at + 8);
    }
    return 0;
}

/* Writes "OUT: OBJ: CALL failed: reason" (before the stack is cleared), on
 * one line: a failed system call as its strerror (e.g. "File too large"),
 * else HDF5's descriptions with their line breaks turned into blanks. */
static int fail(const ff_h5 *h, ff_err *err, const char *obj,
                const char *call)
{
    h5_detail d = {NULL, NULL, 0};
    int two;
    H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, detail_cb, &d);
    two = d.inner && strcmp(d.inner, d.outer);
    if (d.sys_errno)
        ff_err_set(err, FF_ELIB, "%s: %s%s%s failed: %s", h->path,
                   obj ? obj : "", obj ? ": " : "", call,
                   strerror(d.sys_errno));
    else
        ff_err_set(err, FF_ELIB, "%s: %s%s%s failed%s%.300s%s%.300s%s",
                   h->path, obj ? obj : "", obj ? ": " : "", call,
                   d.outer ? ": " : "", d.outer ? d.outer : "",
                   two ? " (" : "", two ? d.inner : "", two ? ")" : "");
    for (char *c = err ? err->msg : NULL; c && *c; c++)
        if (*c == '\n' || *c == '\r') *c = ' ';
    return FF_ELIB;
}

/* Writes "/group/name" into buf, with a single leading slash. */
static void join(char *buf, size_t n, const char *group, const char *name)
{
    while (*group == '/') group++;
    if (!*group)
        snprintf(buf, n, "/%s", name);
    else
        snprintf(buf, n, "/%s/%s", group, name);
}

/* Writes path as a new "/a/b" string: one leading slash, none doubled. */
static char *group_norm(const char *path)
{
    char *p = malloc(strlen(path) + 2), *q = p;
    if (!p) return NULL;
    for (*q++ = '/'; *path; path++)
        if (*path != '/' || q[-1] != '/') *q++ = *path;
    if (q > p + 1 && q[-1] == '/') q--;
    *q = '\0';
    return p;
}

/* Opens group path, creating each missing component. */
static int group_open(ff_h5 *h, const char *path, hid_t *g, ff_err *err)
{
    char *p = group_norm(path), *s;
    int rc = 0;
    *g = -1;
    if (!p) return ff_err_set(err, FF_ENOMEM, "%s: %s: out of memory",
                              h->tmp, path);
    for (s = p + 1; *s && !rc; s++) {
        htri_t ex;
        char c;
        while (*s && *s != '/') s++;
        c = *s;
        *s = '\0';
        ex = H5Lexists(h->file, p, H5P_DEFAULT);
        if (ex < 0) {
            rc = fail(h, err, p, "H5Lexists");
        } else if (!ex) {
            hid_t n = H5Gcreate2(h->file, p, H5P_DEFAULT, H5P_DEFAULT,
                                 H5P_DEFAULT);
            if (n < 0)
                rc = fail(h, err, p, "H5Gcreate2");
            else if (H5Gclose(n) < 0)
                rc = fail(h, err, p, "H5Gclose");
        }
        *s = c;
        if (!c) break;
    }
    if (!rc && (*g = H5Gopen2(h->file, p, H5P_DEFAULT)) < 0)
        rc = fail(h, err, p, "H5Gopen2");
    free(p);
    return rc;
}

/* Closes group g, keeping an earlier failure rc. */
static int group_close(ff_h5 *h, hid_t g, const char *path, int rc,
                       ff_err *err)
{
    if (g >= 0 && H5Gclose(g) < 0 && !rc) rc = fail(h, err, path, "H5Gclose");
    return rc;
}

/* Writes scalar attribute name on loc (at path where), replacing one of the
 * same name. */
static int put_attr(ff_h5 *h, hid_t loc, const char *where, const char *name,
                    hid_t ftype, hid_t mtype, const void *buf, ff_err *err)
{
    char obj[640];
    hid_t sp = -1, a = -1;
    htri_t ex;
    int rc = 0;
    snprintf(obj, sizeof obj, "%s attribute %s", where, name);
    if ((ex = H5Aexists(loc, name)) < 0) return fail(h, err, obj, "H5Aexists");
    if (ex > 0 && H5Adelete(loc, name) < 0)
        return fail(h, err, obj, "H5Adelete");
    if ((sp = H5Screate(H5S_SCALAR)) < 0)
        return fail(h, err, obj, "H5Screate");
    if ((a = H5Acreate2(loc, name, ftype, sp, H5P_DEFAULT, H5P_DEFAULT)) < 0)
        rc = fail(h, err, obj, "H5Acreate2");
    else if (H5Awrite(a, mtype, buf) < 0)
        rc = fail(h, err, obj, "H5Awrite");
    if (a >= 0 && H5Aclose(a) < 0 && !rc) rc = fail(h, err, obj, "H5Aclose");
    if (H5Sclose(sp) < 0 && !rc) rc = fail(h, err, obj, "H5Sclose");
    return rc;
}

/* Writes a float64 scalar attribute. */
static int put_real(ff_h5 *h, hid_t loc, const char *where, const char *name,
                    double v, ff_err *err)
{
    return put_attr(h, loc, where, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE,
                    &v, err);
}

/* Writes an int64 scalar attribute. */
static int put_int(ff_h5 *h, hid_t loc, const char *where, const char *name,
                   long v, ff_err *err)
{
    return put_attr(h, loc, where, name, H5T_STD_I64LE, H5T_NATIVE_LONG, &v,
                    err);
}

/* Writes a variable-length UTF-8 string attribute (NULL as ""). */
static int put_str(ff_h5 *h, hid_t loc, const char *where, const char *name,
                   const char *v, ff_err *err)
{
    if (!v) v = "";
    return put_attr(h, loc, where, name, h->str, h->str, &v, err);
}

/* Writes dataset name in group g (at path group) of the given rank (0 is
 * scalar), replacing one of the same name. */
static int put_dataset(ff_h5 *h, hid_t g, const char *group,
                       const char *name, int rank, const hsize_t *dims,
                       hid_t ftype, hid_t mtype, const void *buf, ff_err *err)
{
    char obj[640];
    hid_t sp = -1, d = -1;
    htri_t ex;
    hsize_t count = 1;
    int i, rc = 0;
    join(obj, sizeof obj, group, name);
    for (i = 0; i < rank; i++) count *= dims[i];
    if ((ex = H5Lexists(g, name, H5P_DEFAULT)) < 0)
        return fail(h, err, obj, "H5Lexists");
    if (ex > 0 && H5Ldelete(g, name, H5P_DEFAULT) < 0)
        return fail(h, err, obj, "H5Ldelete");
    sp = rank ? H5Screate_simple(rank, dims, NULL) : H5Screate(H5S_SCALAR);
    if (sp < 0)
        return fail(h, err, obj, rank ? "H5Screate_simple" : "H5Screate");
    d = H5Dcreate2(g, name, ftype, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (d < 0)
        rc = fail(h, err, obj, "H5Dcreate2");
    else if (count > 0 &&
             H5Dwrite(d, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) < 0)
        rc = fail(h, err, obj, "H5Dwrite");
    if (d >= 0 && H5Dclose(d) < 0 && !rc) rc = fail(h, err, obj, "H5Dclose");
    if (H5Sclose(sp) < 0 && !rc) rc = fail(h, err, obj, "H5Sclose");
    return rc;
}

/* Writes a rows x cols (1-D when cols == 1) array into group. */
static int put_array(ff_h5 *h, const char *group, const char *name,
                     const void *a, long rows, int cols, hid_t ftype,
                     hid_t mtype, ff_err *err)
{
    hsize_t dims[2];
    hid_t g;
    int rc;
    if (!h || !group || !name || rows < 0 || cols < 1 || (rows > 0 && !a))
        return ff_err_set(err, FF_EINPUT, "%s: %s/%s: bad array arguments",
                          h ? h->tmp : "ff_h5", group ? group : "?",
                          name ? name : "?");
    dims[0] = (hsize_t)rows;
    dims[1] = (hsize_t)cols;
    FF_TRY(group_open(h, group, &g, err));
    rc = put_dataset(h, g, group, name, cols > 1 ? 2 : 1, dims, ftype, mtype,
                     a, err);
    return group_close(h, g, group, rc, err);
}

/* Closes the string type and the file. */
static int close_file(ff_h5 *h, ff_err *err)
{
    int rc = 0;
    if (h->str >= 0 && H5Tclose(h->str) < 0)
        rc = fail(h, err, NULL, "H5Tclose");
    h->str = -1;
    if (h->file >= 0 && H5Fclose(h->file) < 0 && !rc)
        rc = fail(h, err, NULL, "H5Fclose");
    h->file = -1;
    return rc;
}

/* Drops the buffered series. */
static void series_free(ff_h5 *h)
{
    int i;
    for (i = 0; h->names && i < h->ncol; i++) free(h->names[i]);
    free(h->names);
    free(h->rows);
    free(h->sgroup);
    h->names = NULL;
    h->rows = NULL;
    h->sgroup = NULL;
    h->ncol = 0;
    h->nrow = h->cap = 0;
}

/* Closes, removes the temporary file if ours, frees h. */
static void discard(ff_h5 *h)
{
    close_file(h, NULL);
    if (h->created) unlink(h->tmp);
    ff_tmp_disarm();
    series_free(h);
    free(h->path);
    free(h->tmp);
    free(h);
}

/* Creates "<path>.tmp.<pid>" with HDF5 error printing off.  The
 * temporary is created here first (O_EXCL), so a bad path fails with the
 * system's reason, as bad input, before any work. */
int ff_h5_open(ff_h5 **hp, const char *path, ff_err *err)
{
    ff_h5 *h;
    struct stat st;
    int n, fd, rc = 0;
    *hp = NULL;
    if (!path || !*path)
        return ff_err_set(err, FF_EINPUT, "ff_h5_open: empty file name");
    if (stat(path, &st) == 0 && S_ISDIR(st.st_mode))
        return ff_err_set(err, FF_EINPUT, "%s: is a directory", path);
    /* A file that cannot be closed (a failed write) stays open inside
     * HDF5, whose exit handler then crashes closing it again: no exit
     * handler (this must precede the first HDF5 call); every file that is
     * closed is closed explicitly anyway. */
    H5dont_atexit();
    if (!(h = calloc(1, sizeof *h)))
        return ff_err_set(err, FF_ENOMEM, "%s: out of memory", path);
    h->file = h->str = -1;
    n = snprintf(NULL, 0, "%s.tmp.%ld", path, (long)getpid());
    h->path = strdup(path);
    h->tmp = malloc((size_t)n + 1);
    if (!h->path || !h->tmp) {
        discard(h);
        return ff_err_set(err, FF_ENOMEM, "%s: out of memory", path);
    }
    snprintf(h->tmp, (size_t)n + 1, "%s.tmp.%ld", path, (long)getpid());
    if ((rc = ff_tmp_arm(h->tmp, err))) {
        discard(h);
        return rc;
    }
    if ((fd = open(h->tmp, O_WRONLY | O_CREAT | O_EXCL, 0666)) < 0) {
        rc = ff_err_set(err, FF_EINPUT, "%s: cannot create %s: %s", path,
                        h->tmp, strerror(errno));
        discard(h);
        return rc;
    }
    h->created = 1;
    if (close(fd) != 0) {
        rc = ff_err_set(err, FF_EIO, "%s: %s: %s", path, h->tmp,
                        strerror(errno));
        discard(h);
        return rc;
    }
    if (H5Eset_auto2(H5E_DEFAULT, NULL, NULL) < 0)
        rc = fail(h, err, NULL, "H5Eset_auto2");
    else if ((h->file = H5Fcreate(h->tmp, H5F_ACC_TRUNC, H5P_DEFAULT,
                                  H5P_DEFAULT)) < 0)
        rc = fail(h, err, NULL, "H5Fcreate");
    if (!rc) {
        if ((h->str = H5Tcopy(H5T_C_S1)) < 0)
            rc = fail(h, err, NULL, "H5Tcopy");
        else if (H5Tset_size(h->str, H5T_VARIABLE) < 0)
            rc = fail(h, err, NULL, "H5Tset_size");
        else if (H5Tset_cset(h->str, H5T_CSET_UTF8) < 0)
            rc = fail(h, err, NULL, "H5Tset_cset");
    }
    if (rc) {
        discard(h);
        return rc;
    }
    *hp = h;
    return 0;
}

typedef struct {
    ff_h5 *h;
    hid_t g;
    ff_err *err;
    int rc;
    char *given; /* comma list of given keys */
    size_t len, cap;
} scene_ctx;

/* Writes one key as attribute "section.key" and notes it if given. */
static int scene_key(const ff_key_view *k, void *vctx)
{
    scene_ctx *c = vctx;
    char name[256];
    int n;
    if (c->rc) return c->rc;
    n = snprintf(name, sizeof name, "%s.%s", k->section, k->name);
    if (n < 0 || (size_t)n >= sizeof name)
        return c->rc = ff_err_set(c->err, FF_EINPUT, "%s: /scene: key %s.%s"
                                  " too long", c->h->tmp, k->section,
                                  k->name);
    switch (k->type) {
    case FF_KEY_REAL:
        c->rc = put_real(c->h, c->g, "/scene", name, k->real, c->err);
        break;
    case FF_KEY_INT:
        c->rc = put_int(c->h, c->g, "/scene", name, k->integer, c->err);
        break;
    case FF_KEY_CHOICE:
        c->rc = put_str(c->h, c->g, "/scene", name, k->str, c->err);
        break;
    default:
        c->rc = ff_err_set(c->err, FF_EINPUT, "%s: /scene: key %s has"
                           " unknown type %d", c->h->tmp, name, (int)k->type);
    }
    if (!c->rc && k->given) {
        size_t need = c->len + (size_t)n + 2;
        if (need > c->cap) {
            size_t cap = need > 2 * c->cap ? need : 2 * c->cap;
            char *p = realloc(c->given, cap);
            if (!p)
                return c->rc = ff_err_set(c->err, FF_ENOMEM,
                                          "%s: /scene: out of memory",
                                          c->h->tmp);
            c->given = p;
            c->cap = cap;
        }
        if (c->len) c->given[c->len++] = ',';
        memcpy(c->given + c->len, name, (size_t)n + 1);
        c->len += (size_t)n;
    }
    return c->rc;
}

/* Writes /scene: every key, given_keys, path and the text dataset. */
int ff_h5_write_scene(ff_h5 *h, const ff_scene *s, ff_err *err)
{
    scene_ctx c = {h, -1, err, 0, NULL, 0, 0};
    const char *text = s->text ? s->text : "";
    int rc;
    FF_TRY(group_open(h, "/scene", &c.g, err));
    rc = ff_scene_foreach(s, scene_key, &c);
    if (c.rc)
        rc = c.rc;
    else if (rc)
        rc = ff_err_set(err, FF_EINPUT, "%s: /scene: ff_scene_foreach"
                        " failed (%d)", h->tmp, rc);
    if (!rc)
        rc = put_str(h, c.g, "/scene", "given_keys", c.given ? c.given : "",
                     err);
    if (!rc) rc = put_str(h, c.g, "/scene", "path", s->path, err);
    if (!rc)
        rc = put_dataset(h, c.g, "/scene", "text", 0, NULL, h->str, h->str,
                         &text, err);
    free(c.given);
    return group_close(h, c.g, "/scene", rc, err);
}

/* Writes /provenance: commit, command line, library versions, UTC date. */
int ff_h5_write_provenance(ff_h5 *h, int argc, char **argv, ff_err *err)
{
    char hdf5[64], date[32], *cmd;
    unsigned maj, min, rel;
    size_t len = 1, at = 0;
    struct tm tm;
    time_t now;
    hid_t g;
    int i, rc = 0;
    if (H5get_libversion(&maj, &min, &rel) < 0)
        return fail(h, err, "/provenance", "H5get_libversion");
    snprintf(hdf5, sizeof hdf5, "%u.%u.%u", maj, min, rel);
    if ((now = time(NULL)) == (time_t)-1 || !gmtime_r(&now, &tm) ||
        !strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", &tm))
        return ff_err_set(err, FF_EIO, "%s: /provenance: cannot read the"
                          " clock", h->tmp);
    for (i = 0; i < argc; i++) len += strlen(argv[i]) + 1;
    if (!(cmd = malloc(len)))
        return ff_err_set(err, FF_ENOMEM, "%s: /provenance: out of memory",
                          h->tmp);
    cmd[0] = '\0';
    for (i = 0; i < argc; i++) {
        size_t n = strlen(argv[i]);
        if (i) cmd[at++] = ' ';
        memcpy(cmd + at, argv[i], n + 1);
        at += n;
    }
    if ((rc = group_open(h, "/provenance", &g, err))) {
        free(cmd);
        return rc;
    }
    rc = put_str(h, g, "/provenance", "git_commit", FF_GIT_COMMIT, err);
    if (!rc) rc = put_str(h, g, "/provenance", "command_line", cmd, err);
    if (!rc)
        rc = put_str(h, g, "/provenance", "gmsh_version", GMSH_API_VERSION,
                     err);
    if (!rc)
        rc = put_str(h, g, "/provenance", "cholmod_version",
                     FF_CHOLMOD_VERSION, err);
    if (!rc) rc = put_str(h, g, "/provenance", "hdf5_version", hdf5, err);
    if (!rc)
        rc = put_str(h, g, "/provenance", "gsl_version", gsl_version, err);
    if (!rc) rc = put_str(h, g, "/provenance", "date", date, err);
    free(cmd);
    return group_close(h, g, "/provenance", rc, err);
}

/* Starts buffering a series of ncol named columns (written at commit). */
int ff_h5_series_begin(ff_h5 *h, const char *group, int ncol,
                       const char *const *names, ff_err *err)
{
    int i, j;
    if (h->sgroup)
        return ff_err_set(err, FF_EINPUT, "%s: %s: series %s is still open",
                          h->tmp, group, h->sgroup);
    if (!group || ncol < 1 || !names)
        return ff_err_set(err, FF_EINPUT, "%s: %s: series needs a group and"
                          " columns", h->tmp, group ? group : "?");
    for (i = 0; i < ncol; i++) {
        if (!names[i] || !names[i][0])
            return ff_err_set(err, FF_EINPUT, "%s: %s: column %d has no"
                              " name", h->tmp, group, i);
        for (j = 0; j < i; j++)
            if (!strcmp(names[i], names[j]))
                return ff_err_set(err, FF_EINPUT, "%s: %s: column %s"
                                  " repeated", h->tmp, group, names[i]);
    }
    h->sgroup = strdup(group);
    h->names = calloc((size_t)ncol, sizeof *h->names);
    if (!h->sgroup || !h->names) goto nomem;
    h->ncol = ncol;
    for (i = 0; i < ncol; i++)
        if (!(h->names[i] = strdup(names[i]))) goto nomem;
    return 0;
nomem:
    series_free(h);
    return ff_err_set(err, FF_ENOMEM, "%s: %s: out of memory", h->tmp, group);
}

/* Buffers one row of ncol values. */
int ff_h5_series_append(ff_h5 *h, const double *row, ff_err *err)
{
    if (!h->sgroup)
        return ff_err_set(err, FF_EINPUT, "%s: no series open", h->tmp);
    if (h->nrow == h->cap) {
        long cap = h->cap ? 2 * h->cap : 64;
        double *p = realloc(h->rows, (size_t)cap * (size_t)h->ncol *
                                         sizeof *p);
        if (!p)
            return ff_err_set(err, FF_ENOMEM, "%s: %s: out of memory",
                              h->tmp, h->sgroup);
        h->rows = p;
        h->cap = cap;
    }
    memcpy(h->rows + h->nrow * h->ncol, row, (size_t)h->ncol * sizeof *row);
    h->nrow++;
    return 0;
}

/* Writes the buffered series: one 1-D float64 dataset per column plus
 * attribute rows; then drops the buffer. */
static int series_write(ff_h5 *h, ff_err *err)
{
    hsize_t dims[1];
    double *col;
    hid_t g;
    long r;
    int j, rc = 0;
    if (!h->sgroup) return 0;
    dims[0] = (hsize_t)h->nrow;
    if (!(col = malloc((size_t)(h->nrow ? h->nrow : 1) * sizeof *col)))
        return ff_err_set(err, FF_ENOMEM, "%s: %s: out of memory", h->tmp,
                          h->sgroup);
    if ((rc = group_open(h, h->sgroup, &g, err))) {
        free(col);
        return rc;
    }
    for (j = 0; j < h->ncol && !rc; j++) {
        for (r = 0; r < h->nrow; r++) col[r] = h->rows[r * h->ncol + j];
        rc = put_dataset(h, g, h->sgroup, h->names[j], 1, dims,
                         H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, col, err);
    }
    if (!rc) rc = put_int(h, g, h->sgroup, "rows", h->nrow, err);
    free(col);
    rc = group_close(h, g, h->sgroup, rc, err);
    if (!rc) series_free(h);
    return rc;
}

/* Writes x (nn x 2), tri (nt x 3), bnd (nb) and attributes nn, nt, nb. */
int ff_h5_write_mesh(ff_h5 *h, const char *group, const ff_mesh *m,
                     ff_err *err)
{
    hid_t g;
    int rc;
    FF_TRY(ff_h5_write_array(h, group, "x", m->x, m->nn, 2, err));
    FF_TRY(ff_h5_write_iarray(h, group, "tri", m->tri, m->nt, 3, err));
    FF_TRY(ff_h5_write_iarray(h, group, "bnd", m->bnd, m->nb, 1, err));
    FF_TRY(group_open(h, group, &g, err));
    rc = put_int(h, g, group, "nn", m->nn, err);
    if (!rc) rc = put_int(h, g, group, "nt", m->nt, err);
    if (!rc) rc = put_int(h, g, group, "nb", m->nb, err);
    return group_close(h, g, group, rc, err);
}

/* Writes a float64 dataset group/name of shape rows x cols. */
int ff_h5_write_array(ff_h5 *h, const char *group, const char *name,
                      const double *a, long rows, int cols, ff_err *err)
{
    return put_array(h, group, name, a, rows, cols, H5T_IEEE_F64LE,
                     H5T_NATIVE_DOUBLE, err);
}

/* Writes an int32 dataset group/name of shape rows x cols. */
int ff_h5_write_iarray(ff_h5 *h, const char *group, const char *name,
                       const int *a, long rows, int cols, ff_err *err)
{
    return put_array(h, group, name, a, rows, cols, H5T_STD_I32LE,
                     H5T_NATIVE_INT, err);
}

/* Writes a float64 attribute on group. */
int ff_h5_attr_real(ff_h5 *h, const char *group, const char *name,
                    double value, ff_err *err)
{
    hid_t g;
    FF_TRY(group_open(h, group, &g, err));
    return group_close(h, g, group, put_real(h, g, group, name, value, err),
                       err);
}

/* Writes an int64 attribute on group. */
int ff_h5_attr_int(ff_h5 *h, const char *group, const char *name,
                   long value, ff_err *err)
{
    hid_t g;
    FF_TRY(group_open(h, group, &g, err));
    return group_close(h, g, group, put_int(h, g, group, name, value, err),
                       err);
}

/* Writes a UTF-8 string attribute on group. */
int ff_h5_attr_str(ff_h5 *h, const char *group, const char *name,
                   const char *value, ff_err *err)
{
    hid_t g;
    FF_TRY(group_open(h, group, &g, err));
    return group_close(h, g, group, put_str(h, g, group, name, value, err),
                       err);
}

/* Writes the pending series, closes and renames to the final path; on
 * failure removes the temporary file.  Frees h either way. */
int ff_h5_commit(ff_h5 *h, ff_err *err)
{
    int rc;
    if (!h) return ff_err_set(err, FF_EINPUT, "ff_h5_commit: no file");
    rc = series_write(h, err);
    if (!rc && H5Fflush(h->file, H5F_SCOPE_GLOBAL) < 0)
        rc = fail(h, err, NULL, "H5Fflush");
    if (!rc) rc = close_file(h, err);
    if (!rc && rename(h->tmp, h->path) != 0) {
        int e = errno;
        rc = ff_err_set(err, FF_EIO, "%s: rename to %s: %s", h->tmp,
                        h->path, strerror(e));
    }
    if (!rc) h->created = 0;
    discard(h);
    return rc;
}

/* Closes and deletes the temporary file, frees h. */
void ff_h5_abort(ff_h5 *h)
{
    if (h) discard(h);
}
