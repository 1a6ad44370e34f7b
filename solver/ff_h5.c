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
#include <hdf5_hl.h>

#include "ff_units.h"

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
    ff_tmp t;       /* the temporary, its final name, its signal slot  */
    const char *path; /* final name (t.final)                           */
    const char *tmp;  /* name while being written (t.tmp)               */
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

/* A group (or file) creation property list of class cls whose groups
 * track and index the creation order of their links, so that readers can
 * list them in the order written (HDF5 User's Guide, "Link creation
 * order"); -1 on failure. */
static hid_t order_plist(hid_t cls)
{
    hid_t p = H5Pcreate(cls);
    if (p >= 0 && H5Pset_link_creation_order(p, H5P_CRT_ORDER_TRACKED |
                                                    H5P_CRT_ORDER_INDEXED) < 0) {
        H5Pclose(p);
        p = -1;
    }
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
            hid_t cp = order_plist(H5P_GROUP_CREATE), n = -1;
            if (cp < 0)
                rc = fail(h, err, p, "H5Pset_link_creation_order");
            else if ((n = H5Gcreate2(h->file, p, H5P_DEFAULT, cp,
                                     H5P_DEFAULT)) < 0)
                rc = fail(h, err, p, "H5Gcreate2");
            else if (H5Gclose(n) < 0)
                rc = fail(h, err, p, "H5Gclose");
            if (cp >= 0 && H5Pclose(cp) < 0 && !rc)
                rc = fail(h, err, p, "H5Pclose");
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
    ff_tmp_discard(&h->t);
    series_free(h);
    free(h);
}

/* Creates "<path>.tmp.<pid>" with HDF5 error printing off.  The
 * temporary is created here first (ff_tmp_open: O_EXCL | O_NOFOLLOW, and
 * path itself absent or a regular file), so a bad path fails with the
 * system's reason, as bad input, before any work. */
int ff_h5_open(ff_h5 **hp, const char *path, ff_err *err)
{
    ff_h5 *h;
    int rc = 0;
    *hp = NULL;
    if (!path || !*path)
        return ff_err_set(err, FF_EINPUT, "ff_h5_open: empty file name");
    /* A file that cannot be closed (a failed write) stays open inside
     * HDF5, whose exit handler then crashes closing it again: no exit
     * handler (this must precede the first HDF5 call); every file that is
     * closed is closed explicitly anyway. */
    H5dont_atexit();
    if (!(h = calloc(1, sizeof *h)))
        return ff_err_set(err, FF_ENOMEM, "%s: out of memory", path);
    h->file = h->str = -1;
    ff_tmp_init(&h->t);
    h->path = h->t.final;
    h->tmp = h->t.tmp;
    if ((rc = ff_tmp_open(&h->t, path, NULL, err))) {
        discard(h);
        return rc;
    }
    hid_t fcpl = -1;
    if (H5Eset_auto2(H5E_DEFAULT, NULL, NULL) < 0)
        rc = fail(h, err, NULL, "H5Eset_auto2");
    else if ((fcpl = order_plist(H5P_FILE_CREATE)) < 0)
        rc = fail(h, err, NULL, "H5Pset_link_creation_order");
    else if ((h->file = H5Fcreate(h->tmp, H5F_ACC_TRUNC, fcpl,
                                  H5P_DEFAULT)) < 0)
        rc = fail(h, err, NULL, "H5Fcreate");
    if (fcpl >= 0 && H5Pclose(fcpl) < 0 && !rc)
        rc = fail(h, err, NULL, "H5Pclose");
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

/* Writes attribute name on loc as a 1-D array of variable-length UTF-8
 * strings, the items of the comma list (NULL: none). */
static int put_str_list(ff_h5 *h, hid_t loc, const char *where,
                        const char *name, char *list, ff_err *err)
{
    char obj[640];
    hsize_t n = 0;
    const char **item;
    hid_t sp = -1, a = -1;
    htri_t ex;
    int rc = 0;
    snprintf(obj, sizeof obj, "%s attribute %s", where, name);
    for (char *p = list; p && *p; p++) n += *p == ',';
    if (list && *list) n++;
    if (!(item = malloc((size_t)(n ? n : 1) * sizeof *item)))
        return ff_err_set(err, FF_ENOMEM, "%s: %s: out of memory", h->tmp, obj);
    n = 0;
    for (char *p = list && *list ? list : NULL, *q; p; p = q) {
        if ((q = strchr(p, ','))) *q++ = '\0';
        item[n++] = p;
    }
    if ((ex = H5Aexists(loc, name)) < 0)
        rc = fail(h, err, obj, "H5Aexists");
    else if (ex > 0 && H5Adelete(loc, name) < 0)
        rc = fail(h, err, obj, "H5Adelete");
    else if ((sp = H5Screate_simple(1, &n, NULL)) < 0)
        rc = fail(h, err, obj, "H5Screate_simple");
    else if ((a = H5Acreate2(loc, name, h->str, sp, H5P_DEFAULT,
                             H5P_DEFAULT)) < 0)
        rc = fail(h, err, obj, "H5Acreate2");
    else if (n > 0 && H5Awrite(a, h->str, item) < 0)
        rc = fail(h, err, obj, "H5Awrite");
    if (a >= 0 && H5Aclose(a) < 0 && !rc) rc = fail(h, err, obj, "H5Aclose");
    if (sp >= 0 && H5Sclose(sp) < 0 && !rc) rc = fail(h, err, obj, "H5Sclose");
    free(item);
    return rc;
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
    if (!rc) rc = put_str_list(h, c.g, "/scene", "given_keys", c.given, err);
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

static int attach_scale(ff_h5 *h, hid_t g, const char *group,
                        const char *scale, ff_err *err);

/* Writes the series buffered in src into dst: one 1-D float64 dataset per
 * column, the first column a dimension scale of the others, plus
 * attribute rows. */
static int series_put(ff_h5 *dst, const ff_h5 *src, ff_err *err)
{
    hsize_t dims[1];
    double *col;
    hid_t g;
    long r;
    int j, rc = 0;
    if (!src->sgroup) return 0;
    dims[0] = (hsize_t)src->nrow;
    if (!(col = malloc((size_t)(src->nrow ? src->nrow : 1) * sizeof *col)))
        return ff_err_set(err, FF_ENOMEM, "%s: %s: out of memory", dst->tmp,
                          src->sgroup);
    if ((rc = group_open(dst, src->sgroup, &g, err))) {
        free(col);
        return rc;
    }
    for (j = 0; j < src->ncol && !rc; j++) {
        for (r = 0; r < src->nrow; r++) col[r] = src->rows[r * src->ncol + j];
        rc = put_dataset(dst, g, src->sgroup, src->names[j], 1, dims,
                         H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, col, err);
    }
    if (!rc) rc = put_int(dst, g, src->sgroup, "rows", src->nrow, err);
    if (!rc) rc = attach_scale(dst, g, src->sgroup, src->names[0], err);
    free(col);
    return group_close(dst, g, src->sgroup, rc, err);
}

/* Writes the buffered series, then drops the buffer. */
static int series_write(ff_h5 *h, ff_err *err)
{
    int rc = series_put(h, h, err);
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

static int describe(ff_h5 *h, ff_err *err);

/* Writes the pending series, closes and renames to the final path; on
 * failure removes the temporary file.  Frees h either way. */
int ff_h5_commit(ff_h5 *h, ff_err *err)
{
    int rc;
    if (!h) return ff_err_set(err, FF_EINPUT, "ff_h5_commit: no file");
    rc = series_write(h, err);
    if (!rc) rc = describe(h, err);
    if (!rc && H5Fflush(h->file, H5F_SCOPE_GLOBAL) < 0)
        rc = fail(h, err, NULL, "H5Fflush");
    if (!rc) rc = close_file(h, err);
    if (!rc) rc = ff_tmp_commit(&h->t, err);
    discard(h);
    return rc;
}

/* Closes and deletes the temporary file, frees h. */
void ff_h5_abort(ff_h5 *h)
{
    if (h) discard(h);
}

/* ---- dimension scales, units, checkpoints, imports ------------------- */

typedef struct {
    ff_h5 *h;
    hid_t scale;
    hssize_t n;     /* length of the scale */
    const char *group, *sname;
    ff_err *err;
    int rc;
} scale_ctx;

/* Attaches the scale to dataset name of the group if it is 1-D of the
 * scale's length. */
static herr_t scale_one(hid_t g, const char *name, const H5L_info_t *info,
                        void *vctx)
{
    scale_ctx *c = vctx;
    hid_t d, sp;
    (void)info;
    if (!strcmp(name, c->sname)) return 0;
    if ((d = H5Oopen(g, name, H5P_DEFAULT)) < 0) {
        c->rc = fail(c->h, c->err, name, "H5Oopen");
        return -1;
    }
    if (H5Iget_type(d) == H5I_DATASET && (sp = H5Dget_space(d)) >= 0) {
        if (H5Sget_simple_extent_ndims(sp) == 1 &&
            H5Sget_simple_extent_npoints(sp) == c->n &&
            H5DSattach_scale(d, c->scale, 0) < 0)
            c->rc = fail(c->h, c->err, name, "H5DSattach_scale");
        H5Sclose(sp);
    }
    if (H5Oclose(d) < 0 && !c->rc) c->rc = fail(c->h, c->err, name, "H5Oclose");
    return c->rc ? -1 : 0;
}

/* Makes group/scale a dimension scale (HDF5 Dimension Scale Specification
 * 1.0) and attaches it to dimension 0 of every other 1-D dataset of the
 * group of its length: the series' columns against t, a curve's against
 * the swept value. */
static int attach_scale(ff_h5 *h, hid_t g, const char *group,
                        const char *scale, ff_err *err)
{
    char obj[640];
    scale_ctx c = {h, -1, 0, group, scale, err, 0};
    hid_t sp;
    join(obj, sizeof obj, group, scale);
    if ((c.scale = H5Dopen2(g, scale, H5P_DEFAULT)) < 0)
        return fail(h, err, obj, "H5Dopen2");
    if ((sp = H5Dget_space(c.scale)) < 0) {
        c.rc = fail(h, err, obj, "H5Dget_space");
    } else {
        c.n = H5Sget_simple_extent_npoints(sp);
        H5Sclose(sp);
    }
    if (!c.rc && H5DSset_scale(c.scale, scale) < 0)
        c.rc = fail(h, err, obj, "H5DSset_scale");
    if (!c.rc && H5Literate(g, H5_INDEX_NAME, H5_ITER_INC, NULL, scale_one,
                            &c) < 0 && !c.rc)
        c.rc = fail(h, err, group, "H5Literate");
    if (H5Dclose(c.scale) < 0 && !c.rc) c.rc = fail(h, err, obj, "H5Dclose");
    return c.rc;
}

typedef struct {
    ff_h5 *h;
    ff_err *err;
    int rc;
} visit_ctx;

/* Puts units and description (ff_units.h) on the dataset at name. */
static herr_t describe_one(hid_t root, const char *name, const H5L_info_t *info,
                           void *vctx)
{
    visit_ctx *c = vctx;
    char path[640];
    hid_t o;
    (void)info;
    snprintf(path, sizeof path, "/%s", name);
    if ((o = H5Oopen(root, name, H5P_DEFAULT)) < 0) {
        c->rc = fail(c->h, c->err, path, "H5Oopen");
        return -1;
    }
    if (H5Iget_type(o) == H5I_DATASET) {
        const ff_quantity *q = ff_units_of(path);
        if (q) {
            c->rc = put_str(c->h, o, path, "units", q->units, c->err);
            if (!c->rc)
                c->rc = put_str(c->h, o, path, "description", q->description,
                                c->err);
        }
    }
    if (H5Oclose(o) < 0 && !c->rc) c->rc = fail(c->h, c->err, path, "H5Oclose");
    return c->rc ? -1 : 0;
}

/* Units and descriptions on every dataset the table knows. */
static int describe(ff_h5 *h, ff_err *err)
{
    visit_ctx c = {h, err, 0};
    if (H5Lvisit(h->file, H5_INDEX_NAME, H5_ITER_INC, describe_one, &c) < 0 &&
        !c.rc)
        c.rc = fail(h, err, "/", "H5Lvisit");
    return c.rc;
}

typedef struct {
    ff_h5 *dst;
    hid_t src;
    ff_err *err;
    int rc;
} copy_ctx;

/* Copies the top-level object name of the source file into dst. */
static herr_t copy_one(hid_t g, const char *name, const H5L_info_t *info,
                       void *vctx)
{
    copy_ctx *c = vctx;
    (void)info;
    if (H5Ocopy(g, name, c->dst->file, name, H5P_DEFAULT, H5P_DEFAULT) < 0) {
        c->rc = fail(c->dst, c->err, name, "H5Ocopy");
        return -1;
    }
    return 0;
}

int ff_h5_checkpoint(ff_h5 *h, const char *path, ff_h5_fill fill, void *ctx,
                     ff_err *err)
{
    ff_h5 *c;
    FF_TRY(ff_h5_open(&c, path, err));
    copy_ctx cc = {c, h->file, err, 0};
    if (H5Literate(h->file, H5_INDEX_CRT_ORDER, H5_ITER_INC, NULL, copy_one,
                   &cc) < 0 && !cc.rc)
        cc.rc = fail(h, err, "/", "H5Literate");
    if (!cc.rc) cc.rc = series_put(c, h, err);
    if (!cc.rc && fill) cc.rc = fill(c, ctx, err);
    if (cc.rc) {
        ff_h5_abort(c);
        return cc.rc;
    }
    return ff_h5_commit(c, err);
}

int ff_h5_import(ff_h5 *h, const char *src, const char *group, long *members,
                 ff_err *err)
{
    hid_t f, g;
    htri_t ex;
    H5G_info_t gi;
    int rc = 0;
    *members = -1;
    if ((f = H5Fopen(src, H5F_ACC_RDONLY, H5P_DEFAULT)) < 0)
        return ff_err_set(err, FF_EINPUT, "%s: cannot open as HDF5", src);
    if ((ex = H5Lexists(f, group, H5P_DEFAULT)) < 0)
        rc = ff_err_set(err, FF_ELIB, "%s: %s: H5Lexists failed", src, group);
    else if (ex > 0 &&
             H5Ocopy(f, group, h->file, group, H5P_DEFAULT, H5P_DEFAULT) < 0)
        rc = fail(h, err, group, "H5Ocopy");
    else if (ex > 0 && (g = H5Gopen2(f, group, H5P_DEFAULT)) >= 0) {
        if (H5Gget_info(g, &gi) < 0)
            rc = ff_err_set(err, FF_ELIB, "%s: %s: H5Gget_info failed", src, group);
        else
            *members = (long)gi.nlinks;
        H5Gclose(g);
    } else if (ex > 0) {
        rc = ff_err_set(err, FF_EINPUT, "%s: %s: not a group", src, group);
    }
    if (H5Fclose(f) < 0 && !rc)
        rc = ff_err_set(err, FF_ELIB, "%s: H5Fclose failed", src);
    return rc;
}

int ff_h5_copy(ff_h5 *h, const char *from, const char *to, ff_err *err)
{
    char parent[640];
    const char *name = strrchr(to, '/');
    hid_t g;
    int rc = 0;
    if (!name || !name[1])
        return ff_err_set(err, FF_EINPUT, "%s: %s: not a path /GROUP/NAME",
                          h->tmp, to);
    snprintf(parent, sizeof parent, "%.*s", (int)(name - to), to);
    FF_TRY(group_open(h, parent[0] ? parent : "/", &g, err));
    if (H5Ocopy(h->file, from, g, name + 1, H5P_DEFAULT, H5P_DEFAULT) < 0)
        rc = fail(h, err, to, "H5Ocopy");
    return group_close(h, g, parent, rc, err);
}

/* Column j of the open series of h from the source file f into col (n
 * values, n the length of the first column read: *n < 0 before). */
static int read_column(ff_h5 *h, hid_t f, const char *src, int j,
                       double **col, long *n, ff_err *err)
{
    char p[640];
    hid_t d, sp;
    hsize_t dims[1];
    int rc = 0;
    join(p, sizeof p, h->sgroup, h->names[j]);
    if ((d = H5Dopen2(f, p, H5P_DEFAULT)) < 0)
        return ff_err_set(err, FF_EINPUT, "%s: %s: no such column", src, p);
    if ((sp = H5Dget_space(d)) < 0 || H5Sget_simple_extent_ndims(sp) != 1 ||
        H5Sget_simple_extent_dims(sp, dims, NULL) < 0)
        rc = ff_err_set(err, FF_EINPUT, "%s: %s: not a 1-D column", src, p);
    else if (*n >= 0 && (long)dims[0] != *n)
        rc = ff_err_set(err, FF_EINPUT, "%s: %s: %llu rows, the first column "
                        "has %ld", src, p, (unsigned long long)dims[0], *n);
    else if (!(*col = malloc((dims[0] ? dims[0] : 1) * sizeof **col)))
        rc = ff_err_set(err, FF_ENOMEM, "%s: %s: out of memory", src, p);
    else if (dims[0] && H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL,
                                H5P_DEFAULT, *col) < 0)
        rc = ff_err_set(err, FF_ELIB, "%s: %s: H5Dread failed", src, p);
    if (!rc) *n = (long)dims[0];
    if (sp >= 0) H5Sclose(sp);
    H5Dclose(d);
    return rc;
}

int ff_h5_series_import(ff_h5 *h, const char *src, long *rows, ff_err *err)
{
    hid_t f;
    htri_t ex;
    long n = -1;
    int rc = 0;
    *rows = 0;
    if (!h->sgroup)
        return ff_err_set(err, FF_EINPUT, "%s: no series open", h->tmp);
    if ((f = H5Fopen(src, H5F_ACC_RDONLY, H5P_DEFAULT)) < 0)
        return ff_err_set(err, FF_EINPUT, "%s: cannot open as HDF5", src);
    double **cols = calloc((size_t)h->ncol, sizeof *cols);
    double *row = malloc((size_t)h->ncol * sizeof *row);
    if (!cols || !row)
        rc = ff_err_set(err, FF_ENOMEM, "%s: out of memory", src);
    else if ((ex = H5Lexists(f, h->sgroup, H5P_DEFAULT)) < 0)
        rc = ff_err_set(err, FF_ELIB, "%s: %s: H5Lexists failed", src, h->sgroup);
    else if (ex > 0) {
        for (int j = 0; j < h->ncol && !rc; j++)
            rc = read_column(h, f, src, j, &cols[j], &n, err);
        for (long r = 0; r < n && !rc; r++) {
            for (int j = 0; j < h->ncol; j++) row[j] = cols[j][r];
            rc = ff_h5_series_append(h, row, err);
        }
        if (!rc) *rows = n;
    }
    for (int j = 0; cols && j < h->ncol; j++) free(cols[j]);
    free(cols);
    free(row);
    if (H5Fclose(f) < 0 && !rc)
        rc = ff_err_set(err, FF_ELIB, "%s: H5Fclose failed", src);
    return rc;
}

const char *ff_h5_tmp_name(const ff_h5 *h)
{
    return h->tmp;
}
