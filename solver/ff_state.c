/* ff_state: a saved state read back for a restart; see ff_state.h. */
#include "ff_state.h"

#include <hdf5.h>
#include <hdf5_hl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int ff_state_spec(const char *spec, char *file, size_t nfile, char *group,
                  size_t ngroup, ff_err *err)
{
    const char *colon = strrchr(spec, ':');
    size_t n = colon && colon[1] == '/' ? (size_t)(colon - spec) : strlen(spec);
    const char *g = colon && colon[1] == '/' ? colon + 1 : "";
    if (n == 0 || n >= nfile || strlen(g) >= ngroup)
        return ff_err_set(err, FF_EINPUT, "time.init: '%s': expected FILE.h5 "
                          "or FILE.h5:/GROUP", spec);
    memcpy(file, spec, n);
    file[n] = '\0';
    snprintf(group, ngroup, "%s", g);
    return FF_OK;
}

/* A dataset group/name of exactly rows x cols (cols 1: 1-D) read as double
 * (is_int 0) or int into a new buffer. */
static int read_set(hid_t f, const ff_state *st, const char *name, int is_int,
                    int rows, int cols, void **out, ff_err *err)
{
    char p[320];
    hsize_t dims[2] = {0, 0};
    H5T_class_t cls;
    size_t sz;
    int rank;
    snprintf(p, sizeof p, "%s/%s", st->group, name);
    *out = NULL;
    if (H5Lexists(f, p, H5P_DEFAULT) <= 0)
        return ff_err_set(err, FF_EINPUT, "%s: %s: no such dataset (a saved "
                          "state needs x, tri, bnd, v, rho)", st->file, p);
    if (H5LTget_dataset_ndims(f, p, &rank) < 0 ||
        H5LTget_dataset_info(f, p, dims, &cls, &sz) < 0)
        return ff_err_set(err, FF_ELIB, "%s: %s: cannot read its shape",
                          st->file, p);
    if (rank != (cols > 1 ? 2 : 1) || dims[0] != (hsize_t)rows ||
        (cols > 1 && dims[1] != (hsize_t)cols))
        return ff_err_set(err, FF_EINPUT, "%s: %s: shape %llu x %llu, expected "
                          "%d x %d", st->file, p, (unsigned long long)dims[0],
                          (unsigned long long)(rank > 1 ? dims[1] : 1), rows,
                          cols);
    *out = malloc((size_t)rows * (size_t)cols * (is_int ? sizeof(int) : sizeof(double)) + 1);
    if (!*out) return ff_err_set(err, FF_ENOMEM, "%s: %s: out of memory", st->file, p);
    herr_t r = is_int ? H5LTread_dataset_int(f, p, *out)
                      : H5LTread_dataset_double(f, p, *out);
    if (r < 0) return ff_err_set(err, FF_ELIB, "%s: %s: cannot read", st->file, p);
    return FF_OK;
}

/* The number of rows of group/name, -1 when it cannot be read. */
static int rows_of(hid_t f, const ff_state *st, const char *name)
{
    char p[320];
    hsize_t dims[2] = {0, 0};
    H5T_class_t cls;
    size_t sz;
    snprintf(p, sizeof p, "%s/%s", st->group, name);
    if (H5Lexists(f, p, H5P_DEFAULT) <= 0 ||
        H5LTget_dataset_info(f, p, dims, &cls, &sz) < 0 || dims[0] > 100000000)
        return -1;
    return (int)dims[0];
}

/* A numeric attribute of the group, or def when absent. */
static int read_attr(hid_t f, const ff_state *st, const char *name,
                     double def, double *x, ff_err *err)
{
    htri_t ex = H5Aexists_by_name(f, st->group, name, H5P_DEFAULT);
    *x = def;
    if (ex < 0) return ff_err_set(err, FF_ELIB, "%s: %s: cannot list attributes",
                                  st->file, st->group);
    if (ex && H5LTget_attribute_double(f, st->group, name, x) < 0)
        return ff_err_set(err, FF_EINPUT, "%s: %s: attribute %s is not a number",
                          st->file, st->group, name);
    return FF_OK;
}

static int read_open(hid_t f, ff_state *st, ff_err *err)
{
    if (!st->group[0])
        snprintf(st->group, sizeof st->group, "%s",
                 H5Lexists(f, "/checkpoint", H5P_DEFAULT) > 0 ? "/checkpoint" : "/final");
    htri_t ex = H5Lexists(f, st->group, H5P_DEFAULT);
    if (ex <= 0)
        return ff_err_set(err, FF_EINPUT, "%s: no group %s (a saved state: "
                          "/checkpoint, /final, a frame or a snapshot)",
                          st->file, st->group);
    st->nn = rows_of(f, st, "x");
    st->nt = rows_of(f, st, "tri");
    st->nb = rows_of(f, st, "bnd");
    if (st->nn < 3 || st->nt < 1 || st->nb < 3)
        return ff_err_set(err, FF_EINPUT, "%s: %s: no mesh (x, tri, bnd) in it",
                          st->file, st->group);
    FF_TRY(read_set(f, st, "x", 0, st->nn, 2, (void **)&st->x, err));
    FF_TRY(read_set(f, st, "tri", 1, st->nt, 3, (void **)&st->tri, err));
    FF_TRY(read_set(f, st, "bnd", 1, st->nb, 1, (void **)&st->bnd, err));
    FF_TRY(read_set(f, st, "v", 0, st->nn, 2, (void **)&st->v, err));
    FF_TRY(read_set(f, st, "rho", 0, st->nn, 1, (void **)&st->rho, err));
    double step;
    htri_t has_t = H5Aexists_by_name(f, st->group, "t", H5P_DEFAULT);
    if (has_t <= 0)
        return ff_err_set(err, FF_EINPUT, "%s: %s: no attribute t", st->file, st->group);
    FF_TRY(read_attr(f, st, "t", NAN, &st->t, err));
    if (!isfinite(st->t))
        return ff_err_set(err, FF_EINPUT, "%s: %s: attribute t = %g is not a "
                          "finite number", st->file, st->group, st->t);
    FF_TRY(read_attr(f, st, "step", 0, &step, err));
    /* the step counter: frames and series rows are numbered by it */
    if (!(step >= 0 && step <= 1e9 && step == floor(step)))
        return ff_err_set(err, FF_EINPUT, "%s: %s: attribute step = %g is not "
                          "an integer in [0, 1e9]", st->file, st->group, step);
    st->step = (long)step;
    FF_TRY(read_attr(f, st, "Vf", NAN, &st->Vf, err));
    FF_TRY(read_attr(f, st, "origin_x", NAN, &st->origin[0], err));
    FF_TRY(read_attr(f, st, "origin_y", NAN, &st->origin[1], err));
    FF_TRY(read_attr(f, st, "R_ref", NAN, &st->R_ref, err));
    /* absent: the rest radius (older files); present, it must be one */
    if (!isfinite(st->R_ref) && H5Aexists_by_name(f, st->group, "R_ref", H5P_DEFAULT) > 0)
        return ff_err_set(err, FF_EINPUT, "%s: %s: R_ref = %g is not a disk "
                          "radius in (0, 1e3)", st->file, st->group, st->R_ref);
    FF_TRY(read_attr(f, st, "dt_next", NAN, &st->dt_next, err));
    for (int i = 0; i < 3 * st->nt; i++)
        if (st->tri[i] < 0 || st->tri[i] >= st->nn)
            return ff_err_set(err, FF_EINPUT, "%s: %s/tri: node index %d out of "
                              "range", st->file, st->group, st->tri[i]);
    for (int i = 0; i < st->nn; i++)
        if (!isfinite(st->x[2 * i] + st->x[2 * i + 1] + st->v[2 * i] +
                      st->v[2 * i + 1]) || !(st->rho[i] > 0))
            return ff_err_set(err, FF_EINPUT, "%s: %s: node %d has a non-finite "
                              "position or velocity or a density %g <= 0",
                              st->file, st->group, i, st->rho[i]);
    return FF_OK;
}

int ff_state_read(ff_state *st, const char *spec, ff_err *err)
{
    memset(st, 0, sizeof *st);
    FF_TRY(ff_state_spec(spec, st->file, sizeof st->file, st->group,
                         sizeof st->group, err));
    if (H5Eset_auto2(H5E_DEFAULT, NULL, NULL) < 0)
        return ff_err_set(err, FF_ELIB, "%s: H5Eset_auto2 failed", st->file);
    /* a file being written by another process is never this one: result
     * files appear by rename, complete */
    hid_t f = H5Fopen(st->file, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0)
        return ff_err_set(err, FF_EINPUT, "%s: cannot open as HDF5 (time.init)",
                          st->file);
    int rc = read_open(f, st, err);
    if (H5Fclose(f) < 0 && !rc)
        rc = ff_err_set(err, FF_ELIB, "%s: H5Fclose failed", st->file);
    if (rc) ff_state_free(st);
    return rc;
}

int ff_state_apply(ff_sim *sim, const ff_state *st, ff_err *err)
{
    ff_mesh *m = &sim->mesh;
    const ff_scene *s = sim->scene;
    int same = m->nn == st->nn && m->nt == st->nt && m->nb == st->nb;
    int bad_t = -1, bad_b = -1;
    for (int i = 0; same && i < 3 * m->nt && bad_t < 0; i++)
        if (m->tri[i] != st->tri[i]) bad_t = i / 3;
    for (int k = 0; same && bad_t < 0 && k < m->nb && bad_b < 0; k++)
        if (m->bnd[k] != st->bnd[k]) bad_b = k;
    if (!same || bad_t >= 0 || bad_b >= 0) {
        char what[160];
        if (!same)
            snprintf(what, sizeof what, "%d nodes, %d triangles, %d edge nodes "
                     "against the scene's %d, %d, %d", st->nn, st->nt, st->nb,
                     m->nn, m->nt, m->nb);
        else if (bad_t >= 0)
            snprintf(what, sizeof what, "triangle %d differs", bad_t);
        else
            snprintf(what, sizeof what, "edge node %d differs", bad_b);
        return ff_err_set(err, FF_EINPUT, "%s: %s: the saved mesh is not the "
                          "one the scene makes (%s; mesh.h = %g, h_edge = %g, "
                          "layer = %g, seed = %d, mirror = %d on a disk of radius "
                          "%.17g): a restart needs the [mesh] keys of the run "
                          "that saved it", st->file, st->group, what, s->h,
                          s->h_edge, s->layer, s->mesh_seed, s->mirror, sim->R_ref);
    }
    size_t nn = (size_t)m->nn;
    memcpy(m->x, st->x, 2 * nn * sizeof(double));
    memcpy(sim->v, st->v, 2 * nn * sizeof(double));
    memcpy(sim->rho, st->rho, nn * sizeof(double));
    memcpy(sim->rho_old, st->rho, nn * sizeof(double));
    sim->t = st->t;
    sim->step = st->step;
    if (isfinite(st->origin[0]) && isfinite(st->origin[1])) {
        sim->coupled.c[0] = st->origin[0];
        sim->coupled.c[1] = st->origin[1];
    } else {
        ff_coupled_recentre(sim);
    }
    ff_diag_compute(sim, sim->rho, 0.0);
    sim->Vf = isfinite(st->Vf) ? st->Vf : sim->diag.V;
    sim->dt_resume = isfinite(st->dt_next) ? st->dt_next : 0.0;
    return FF_OK;
}

void ff_state_free(ff_state *st)
{
    free(st->x);
    free(st->v);
    free(st->rho);
    free(st->tri);
    free(st->bnd);
    st->x = st->v = st->rho = NULL;
    st->tri = st->bnd = NULL;
}

int ff_state_checkpoint_name(const char *out, char *buf, size_t n, ff_err *err)
{
    size_t len = strlen(out);
    int r = len > 3 && !strcmp(out + len - 3, ".h5")
                ? snprintf(buf, n, "%.*s.ckpt.h5", (int)(len - 3), out)
                : snprintf(buf, n, "%s.ckpt.h5", out);
    if (r < 0 || (size_t)r >= n)
        return ff_err_set(err, FF_EINPUT, "%s: checkpoint name too long", out);
    return FF_OK;
}
