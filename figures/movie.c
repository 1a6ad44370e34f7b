/* movie: frame list, insets and shared ranges of a movie; see movie.h. */
#include "movie.h"

#include "ff_names.h"
#include "fields.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void die(const char *file, const char *what)
{
    fprintf(stderr, "%s: %s\n", file, what);
    exit(3);
}

static void *alloc(const char *file, size_t n)
{
    void *p = calloc(n ? n : 1, 1);
    if (!p) die(file, "out of memory");
    return p;
}

/* Widen the movie's ranges by frame s: rho/rho*, log10 eta_t, the lab
 * bounding box and the half extent about the frame's own centre. */
static void widen(movie *m, const snapshot *s)
{
    for (int i = 0; i < s->nn; i++) {
        double r = s->rho[i] / s->rho_star;
        m->rlo = fmin(m->rlo, r);
        m->rhi = fmax(m->rhi, r);
        if (s->eta_t && s->eta_t[i] > 0) {
            m->clo = fmin(m->clo, log10(s->eta_t[i]));
            m->chi = fmax(m->chi, log10(s->eta_t[i]));
        }
    }
    double b[4];
    fields_bbox(s, b);
    m->box[0] = fmin(m->box[0], b[0]);
    m->box[1] = fmax(m->box[1], b[1]);
    m->box[2] = fmin(m->box[2], b[2]);
    m->box[3] = fmax(m->box[3], b[3]);
    m->half = fmax(m->half, 0.5 * fmax(b[1] - b[0], b[3] - b[2]));
    m->has_v0 |= s->v0 != NULL;
}

/* Room for n frames: their groups, keys, E and V. */
static void alloc_frames(movie *m, int n)
{
    m->group = alloc(m->file, sizeof *m->group * (size_t)n);
    m->key = alloc(m->file, sizeof(double) * (size_t)n);
    m->E = alloc(m->file, sizeof(double) * (size_t)n);
    m->V = alloc(m->file, sizeof(double) * (size_t)n);
}

/* Frames of a transient run and its time series. */
static void open_transient(movie *m)
{
    m->n = panel_frame_count(m->f, m->file);
    if (!m->n)
        die(m->file, "cannot read any frame /frames/frame_KKKK (a transient ffsim "
                     "run with output.snapshot_every > 0 writes them)");
    alloc_frames(m, m->n);
    snprintf(m->param, sizeof m->param, "t");
    for (int k = 0; k < m->n; k++) {
        snapshot s;
        snprintf(m->group[k], sizeof m->group[k], FF_FRAME_GROUP, k);
        panel_fields(m->f, m->file, m->group[k], &s);
        if (!isfinite(s.t) || !isfinite(s.Yc)) die(m->file, "a frame without attribute t or Yc");
        m->key[k] = s.t;
        m->E[k] = s.E;
        m->V[k] = s.V;
        if (k == 0) m->Yc0 = s.Yc;
        widen(m, &s);
        panel_snapshot_free(&s);
    }
    int nt, nv, ny, ne, nx;
    m->cx = panel_series(m->f, m->file, "t", &nt);
    m->cV = panel_series(m->f, m->file, "V", &nv);
    m->cY = panel_series(m->f, m->file, "Yc", &ny);
    m->cE = panel_series(m->f, m->file, "E", &ne);
    double *Xc = panel_series(m->f, m->file, "Xc", &nx);
    if (nv != nt || ny != nt || ne != nt || nx != nt || nt < 1)
        die(m->file, "the time series /series (columns of unequal length)");
    m->Xc0 = Xc[0];
    free(Xc);
    m->nc = nt;
    m->cok = alloc(m->file, sizeof(int) * (size_t)nt);
    for (int i = 0; i < nt; i++) {
        m->cY[i] -= m->Yc0; /* displacement */
        m->cok[i] = 1;
    }
}

/* The converged snapshots of the panel's one curve, and the curve. */
static void open_sweep(movie *m)
{
    curve *cs = alloc(m->file, sizeof(curve) * MAXC);
    if (H5Lexists(m->f, "/frames", H5P_DEFAULT) > 0 || H5Lexists(m->f, "/series", H5P_DEFAULT) > 0)
        die(m->file, "is a transient run (ffsim), not a sweep panel (ffsweep)");
    int ncv = panel_curves(m->f, m->file, cs);
    if (ncv != 1) die(m->file, "a movie panel must have exactly one curve");
    const curve *c = &cs[0];
    char path[80];
    snprintf(path, sizeof path, "/%s", c->name);
    if (panel_attr_str(m->f, path, "param", m->param, sizeof m->param))
        die(m->file, "the curve's attribute param");
    if (!c->n_snap)
        die(m->file, "cannot read any snapshot /CURVE/snap_KKKK (the panel's curve "
                     "needs snapshots = all)");
    alloc_frames(m, c->n_snap);
    for (int k = 0; k < c->n_snap; k++) {
        snapshot s;
        char g[128];
        snprintf(g, sizeof g, FF_SNAP_GROUP, c->name, k);
        panel_fields(m->f, m->file, g, &s);
        if (s.converged) { /* unconverged points are not frames */
            if (!isfinite(s.value)) die(m->file, "a snapshot without attribute value");
            snprintf(m->group[m->n], sizeof m->group[0], "%s", g);
            m->key[m->n] = s.value;
            m->E[m->n] = s.E;
            m->V[m->n] = s.V;
            m->n++;
            widen(m, &s);
        }
        panel_snapshot_free(&s);
    }
    if (!m->n) die(m->file, "no converged snapshot: nothing to show");
    m->cx = alloc(m->file, sizeof(double) * (size_t)c->n);
    m->cE = alloc(m->file, sizeof(double) * (size_t)c->n);
    m->cV = alloc(m->file, sizeof(double) * (size_t)c->n);
    m->cok = alloc(m->file, sizeof(int) * (size_t)c->n);
    m->nc = c->n;
    for (int i = 0; i < c->n; i++) {
        m->cx[i] = c->x[i];
        m->cE[i] = c->E[i];
        m->cV[i] = c->V[i];
        m->cok[i] = c->conv[i] != 0;
    }
    free(cs);
}

void movie_open(movie *m, const char *file, int transient)
{
    memset(m, 0, sizeof *m);
    m->file = file;
    m->transient = transient;
    m->rlo = m->clo = m->box[0] = m->box[2] = HUGE_VAL;
    m->rhi = m->chi = m->box[1] = m->box[3] = -HUGE_VAL;
    m->f = panel_open(file);
    if (transient) open_transient(m);
    else open_sweep(m);
}

void movie_frame(const movie *m, int k, snapshot *s)
{
    panel_fields(m->f, m->file, m->group[k], s);
}

int movie_still_frame(const movie *m)
{
    return m->transient ? m->n - 1 : m->n / 2;
}

void movie_close(movie *m)
{
    if (m->f >= 0) H5Fclose(m->f);
    free(m->group);
    free(m->key);
    free(m->E);
    free(m->V);
    free(m->cx);
    free(m->cE);
    free(m->cV);
    free(m->cY);
    free(m->cok);
    memset(m, 0, sizeof *m);
    m->f = -1;
}
