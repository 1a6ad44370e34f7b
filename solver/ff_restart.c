/* ff_restart: the checks of a run before its first step; see ff_restart.h. */
#include "ff_restart.h"

#include <hdf5.h>
#include <hdf5_hl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ff_gmsh.h"
#include "ff_names.h"
#include "ff_parts.h"
#include "ff_state.h"

int ff_restart_may_differ(const char *key)
{
    static const char *const keys[] = {
        "time.t_end", "time.steps_max", "time.init", "mesh.max_nodes",
        "mesh.max_memory", "steady.steps_max", "steady.tol_rho",
        "steady.tol_shape", "steady.tol_V", "steady.V_floor",
        "steady.rate_time", "steady.dt_min"};
    if (!strncmp(key, "output.", 7)) return 1;
    for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++)
        if (!strcmp(key, keys[i])) return 1;
    return 0;
}

double ff_restart_step_time(double nn)
{
    /* measured wall time of one step (meshing included) on this 2-core
     * machine: 1.8 s at 1383 nodes, 4.8 s at 5270, 42 s at 20 806 */
    return 1.4e-5 * pow(nn, 1.5);
}

double ff_restart_memory(double nn)
{
    /* measured peak RSS of one transient step, coupled solver (README
     * "Memory"): 95 MB at 1383 nodes, 200 MB at 5270, 700 MB at 20 806;
     * a fixed 60 MB (libraries, gmsh) and 11.4 kB nn^1.1 (the LU fill
     * grows faster than nn) fit these within 10 % */
    return 60e6 + 11.4e3 * pow(nn, 1.1);
}

/* ---- the saved scene ---------------------------------------------------- */

typedef struct {
    hid_t f;
    const ff_scene *s;
    const char *file;
    char list[700]; /* "key (here X, saved Y), ..." */
    int n;          /* keys that differ */
    ff_err *err;
    int rc;
} cmp_ctx;

/* The saved numeric attribute /scene/name into x; 0, or -1 when absent or
 * not a number. */
static int saved_num(hid_t f, const char *name, double *x)
{
    if (H5Aexists_by_name(f, "/scene", name, H5P_DEFAULT) <= 0) return -1;
    return H5LTget_attribute_double(f, "/scene", name, x) < 0 ? -1 : 0;
}

/* The saved string attribute /scene/name into buf; 0, or -1. */
static int saved_str(hid_t f, const char *name, char *buf, size_t n)
{
    if (H5Aexists_by_name(f, "/scene", name, H5P_DEFAULT) <= 0) return -1;
    hid_t a = H5Aopen_by_name(f, "/scene", name, H5P_DEFAULT, H5P_DEFAULT);
    if (a < 0) return -1;
    hid_t t = H5Tcopy(H5T_C_S1);
    char *v = NULL;
    int ok = t >= 0 && H5Tset_size(t, H5T_VARIABLE) >= 0 &&
             H5Tset_cset(t, H5T_CSET_UTF8) >= 0 && H5Aread(a, t, &v) >= 0;
    if (ok) snprintf(buf, n, "%s", v ? v : "");
    if (v) H5free_memory(v);
    if (t >= 0) H5Tclose(t);
    if (H5Aclose(a) < 0) ok = 0;
    return ok ? 0 : -1;
}

/* Notes key in c->list when its value differs from the saved one (an
 * absent saved key differs). */
static int compare_key(const ff_key_view *k, void *vctx)
{
    cmp_ctx *c = vctx;
    char key[160], here[64], saved[64];
    snprintf(key, sizeof key, "%s.%s", k->section, k->name);
    if (ff_restart_may_differ(key) || !ff_scene_uses(c->s, key)) return FF_OK;
    if (!strcmp(key, "model.F0") && c->s->edge == FF_EDGE_TENSION)
        return FF_OK; /* no traction on a tension edge */
    int differs;
    if (k->type == FF_KEY_CHOICE) {
        snprintf(here, sizeof here, "%s", k->str);
        differs = saved_str(c->f, key, saved, sizeof saved) || strcmp(saved, here);
        if (differs && saved_str(c->f, key, saved, sizeof saved))
            snprintf(saved, sizeof saved, "absent");
    } else {
        double x, v = k->real;
        int absent = saved_num(c->f, key, &x);
        if (!strcmp(key, "model.F0")) { /* -1: nu */
            double nu;
            v = ff_scene_F0(c->s);
            if (!absent && x == -1 && !saved_num(c->f, "model.nu", &nu)) x = nu;
        }
        differs = absent || x != v;
        /* shortest text that shows the difference */
        int digits = 6;
        do {
            snprintf(here, sizeof here, "%.*g", digits, v);
            snprintf(saved, sizeof saved, "%.*g", digits, x);
        } while (differs && !absent && !strcmp(here, saved) && ++digits <= 17);
        if (absent) snprintf(saved, sizeof saved, "absent");
    }
    if (!differs) return FF_OK;
    size_t len = strlen(c->list);
    if (c->n < 8)
        snprintf(c->list + len, sizeof c->list - len, "%s%s = %s (saved %s)",
                 c->n ? ", " : "", key, here, saved);
    else if (c->n == 8)
        snprintf(c->list + len, sizeof c->list - len, ", ...");
    c->n++;
    return FF_OK;
}

/* FF_EINPUT listing the keys in which this scene differs from the saved
 * /scene of f (physics and mesh keys only). */
static int compare_scene(hid_t f, const ff_scene *s, const char *file,
                         ff_err *err)
{
    char w[640];
    if (H5Lexists(f, "/scene", H5P_DEFAULT) <= 0)
        return ff_err_set(err, FF_EINPUT, "%s: no /scene: cannot check that "
                          "time.init was saved by this scene's physics",
                          file);
    cmp_ctx c = {f, s, file, "", 0, err, 0};
    FF_TRY(ff_scene_foreach(s, compare_key, &c));
    if (!c.n) return FF_OK;
    return ff_err_set(err, FF_EINPUT, "%s: the state in %s was saved by "
                      "another scene: %d key%s differ%s: %s (a restart keeps "
                      "the physics and the mesh; only output and stopping "
                      "keys may change)",
                      ff_scene_where(s, "time.init", w, sizeof w), file, c.n,
                      c.n > 1 ? "s" : "", c.n > 1 ? "" : "s", c.list);
}

/* ---- the history a restart takes over ----------------------------------- */

/* The length of 1-D dataset path, or -1. */
static long length_of(hid_t f, const char *path)
{
    hsize_t d[2];
    int rank;
    H5T_class_t cls;
    size_t sz;
    if (H5Lexists(f, path, H5P_DEFAULT) <= 0 ||
        H5LTget_dataset_ndims(f, path, &rank) < 0 || rank != 1 ||
        H5LTget_dataset_info(f, path, d, &cls, &sz) < 0)
        return -1;
    return (long)d[0];
}

/* The series of f: every column of one length *rows >= 1, finite, column
 * t non-decreasing and last t <= t_state (roundoff aside). */
static int check_series(hid_t f, const char *file, double t_state, long *rows,
                        ff_err *err)
{
    H5G_info_t gi;
    hid_t g = H5Gopen2(f, "/series", H5P_DEFAULT);
    *rows = 0;
    if (g < 0)
        return ff_err_set(err, FF_EINPUT, "%s: no /series to take over", file);
    herr_t r = H5Gget_info(g, &gi);
    int rc = FF_OK;
    for (hsize_t i = 0; r >= 0 && !rc && i < gi.nlinks; i++) {
        char name[128], p[160];
        if (H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, i, name,
                               sizeof name, H5P_DEFAULT) < 0) {
            rc = ff_err_set(err, FF_ELIB, "%s: /series: H5Lget_name_by_idx failed", file);
            break;
        }
        snprintf(p, sizeof p, "/series/%s", name);
        long n = length_of(f, p);
        if (n < 1 || (*rows && n != *rows)) {
            rc = ff_err_set(err, FF_EINPUT, "%s: %s: %ld rows, not a column "
                            "of the series' %ld", file, p, n, *rows);
            break;
        }
        *rows = n;
        double *v = malloc((size_t)n * sizeof *v);
        if (!v) { rc = ff_err_set(err, FF_ENOMEM, "%s: out of memory", file); break; }
        if (H5LTread_dataset_double(f, p, v) < 0)
            rc = ff_err_set(err, FF_EINPUT, "%s: %s: cannot read as numbers", file, p);
        for (long k = 0; !rc && k < n; k++) {
            if (!isfinite(v[k]))
                rc = ff_err_set(err, FF_EINPUT, "%s: %s row %ld is %g: a "
                                "restart takes over finite series only", file,
                                p, k, v[k]);
            else if (!strcmp(name, "t") && k && v[k] < v[k - 1])
                rc = ff_err_set(err, FF_EINPUT, "%s: %s row %ld: t = %.17g "
                                "before row %ld's %.17g", file, p, k, v[k],
                                k - 1, v[k - 1]);
            else if (!strcmp(name, "t") && k == n - 1 &&
                     v[k] > t_state + 1e-12 * fabs(t_state))
                rc = ff_err_set(err, FF_EINPUT, "%s: %s: last t = %.17g is "
                                "past the state's t = %.17g", file, p, v[k],
                                t_state);
        }
        free(v);
    }
    if (r < 0 && !rc) rc = ff_err_set(err, FF_ELIB, "%s: /series: H5Gget_info failed", file);
    if (H5Gclose(g) < 0 && !rc) rc = ff_err_set(err, FF_ELIB, "%s: H5Gclose failed", file);
    if (!rc && *rows < 1)
        rc = ff_err_set(err, FF_EINPUT, "%s: /series has no rows", file);
    return rc;
}

/* The frames of f, when present: members frame_0000 .. frame_(n-1), each
 * a group, n equal to attribute /frames count. */
static int check_frames(hid_t f, const char *file, ff_err *err)
{
    H5G_info_t gi;
    double count;
    if (H5Lexists(f, "/frames", H5P_DEFAULT) <= 0) return FF_OK;
    hid_t g = H5Gopen2(f, "/frames", H5P_DEFAULT);
    if (g < 0) return ff_err_set(err, FF_EINPUT, "%s: /frames: not a group", file);
    int rc = H5Gget_info(g, &gi) < 0
                 ? ff_err_set(err, FF_ELIB, "%s: /frames: H5Gget_info failed", file)
                 : FF_OK;
    if (H5Gclose(g) < 0 && !rc) rc = ff_err_set(err, FF_ELIB, "%s: H5Gclose failed", file);
    if (rc) return rc;
    if (H5Aexists_by_name(f, "/frames", "count", H5P_DEFAULT) <= 0 ||
        H5LTget_attribute_double(f, "/frames", "count", &count) < 0 ||
        count != (double)gi.nlinks)
        return ff_err_set(err, FF_EINPUT, "%s: /frames holds %llu frames, not "
                          "its attribute count", file,
                          (unsigned long long)gi.nlinks);
    for (hsize_t k = 0; k < gi.nlinks; k++) {
        char p[64];
        snprintf(p, sizeof p, FF_FRAME_GROUP, (int)k);
        H5O_info_t oi;
        if (H5Lexists(f, p, H5P_DEFAULT) <= 0 ||
            H5Oget_info_by_name(f, p, &oi, H5P_DEFAULT) < 0 || oi.type != H5O_TYPE_GROUP)
            return ff_err_set(err, FF_EINPUT, "%s: %s missing: the frames are "
                              "not contiguous", file, p);
    }
    return FF_OK;
}

/* step consistent with t and, for a history, its series rows: each step
 * advances t by at most dt, and only the last step of a run (which writes
 * a series row) is shorter. */
static int check_step(const ff_scene *s, const ff_state *st, long rows,
                      ff_err *err)
{
    if (s->mode != FF_MODE_TRANSIENT) return FF_OK;
    double lo = floor(st->t / s->dt * (1 - 1e-9));
    double hi = ceil(st->t / s->dt * (1 + 1e-9)) + (rows ? rows : 1);
    if ((double)st->step < lo || (rows && (double)st->step > hi))
        return ff_err_set(err, FF_EINPUT, "%s: %s: step = %ld is not "
                          "consistent with t = %.17g, time.dt = %g and %ld "
                          "series rows", st->file, st->group, st->step, st->t,
                          s->dt, rows);
    return FF_OK;
}

/* The history of the state, when a restart takes it over (/checkpoint,
 * /final). */
static int check_history(const ff_scene *s, const ff_state *st, ff_err *err)
{
    long rows = 0;
    int history = !strcmp(st->group, "/checkpoint") || !strcmp(st->group, "/final");
    int ffsim_group = history || !strncmp(st->group, "/frames/", 8);
    if (!ffsim_group) return FF_OK; /* a sweep snapshot: its own scene */
    hid_t f = H5Fopen(st->file, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0)
        return ff_err_set(err, FF_EINPUT, "%s: cannot open as HDF5 (time.init)",
                          st->file);
    int rc = compare_scene(f, s, st->file, err);
    if (!rc && history) rc = check_series(f, st->file, st->t, &rows, err);
    if (!rc && history && s->mode == FF_MODE_TRANSIENT && s->snapshot_every > 0)
        rc = check_frames(f, st->file, err);
    if (!rc) rc = check_step(s, st, rows, err);
    if (H5Fclose(f) < 0 && !rc)
        rc = ff_err_set(err, FF_ELIB, "%s: H5Fclose failed", st->file);
    return rc;
}

/* t of the state for this scene: a transient restarts before t_end. */
static int check_time(const ff_scene *s, const ff_state *st, ff_err *err)
{
    char w[640];
    if (!(st->t >= 0))
        return ff_err_set(err, FF_EINPUT, "%s: %s: t = %g is negative",
                          st->file, st->group, st->t);
    if (s->mode == FF_MODE_TRANSIENT && !(st->t < s->t_end))
        return ff_err_set(err, FF_EINPUT, "%s: the state in %s:%s is at t = "
                          "%.17g, not before time.t_end = %g: nothing to run",
                          ff_scene_where(s, "time.t_end", w, sizeof w),
                          st->file, st->group, st->t, s->t_end);
    return ff_scene_check_reach(s, st->t, st->step, err);
}

/* ---- size of the run ----------------------------------------------------- */

/* The disk the run meshes: the state's R_ref, else R* (rest, file) or 1
 * (reference); from is the origin for a message. */
static int mesh_radius(const ff_scene *s, const ff_state *st, double *R,
                       char *from, size_t n, ff_err *err)
{
    FF_TRY(ff_rest_radius(s, R, err));
    snprintf(from, n, "the rest radius R* = %.6g", *R);
    if (s->init == FF_INIT_REFERENCE) {
        *R = 1.0;
        snprintf(from, n, "the reference radius 1");
    }
    if (st && isfinite(st->R_ref)) {
        if (!(st->R_ref > 0 && st->R_ref < 1e3))
            return ff_err_set(err, FF_EINPUT, "%s: %s: R_ref = %g is not a "
                              "disk radius in (0, 1e3)", st->file, st->group,
                              st->R_ref);
        *R = st->R_ref;
        snprintf(from, n, "R_ref = %.6g of %s:%s", *R, st->file, st->group);
    }
    return FF_OK;
}

/* The mesh of radius R against mesh.max_nodes and mesh.max_memory. */
static int check_size(const ff_scene *s, double R, const char *from,
                      ff_err *err)
{
    char w[640];
    int rc = ff_scene_check_mesh_size(s, R, err);
    if (rc && strncmp(from, "R_ref", 5) == 0) return ff_err_prefix(err, from);
    if (rc) return rc;
    ff_gmsh_spec spec = {R, s->h, s->h_edge, s->layer, 6, s->mesh_seed, s->mirror};
    double nn = ff_gmsh_node_estimate(&spec), mem = ff_restart_memory(nn);
    if (mem <= s->max_memory * 1e6) return FF_OK;
    return ff_err_set(err, FF_EINPUT, "%s: about %.3g nodes (h = %g, h_edge = "
                      "%g, layer = %g, %s) need about %.0f MB and %.2g s per "
                      "step, more than mesh.max_memory = %g MB: raise it to "
                      "run this mesh",
                      ff_scene_where(s, ff_scene_mesh_culprit(s), w, sizeof w),
                      nn, s->h, s->h_edge, s->layer, from, mem / 1e6,
                      ff_restart_step_time(nn), s->max_memory);
}

int ff_sim_precheck(const ff_scene *s, ff_err *err)
{
    ff_state st, *stp = NULL;
    char from[1024];
    double R;
    int rc = FF_OK;
    if (s->init == FF_INIT_FILE) {
        FF_TRY(ff_state_read(&st, s->init_file, err));
        stp = &st;
        rc = check_time(s, stp, err);
        if (!rc) rc = check_history(s, stp, err);
    }
    if (!rc) rc = mesh_radius(s, stp, &R, from, sizeof from, err);
    if (!rc) rc = check_size(s, R, from, err);
    if (stp) ff_state_free(stp);
    return rc;
}
