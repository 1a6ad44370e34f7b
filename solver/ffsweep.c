/* ffsweep: one curve of a figure panel, steady states by continuation.
 *
 *   ffsweep PANEL.ini --curve NAME -o OUT.h5 [-s section.key=value]... [-q] [-v]
 *
 * Runs the curve twice, on the panel's mesh and on a mesh coarsened by
 * sweep.coarsen, and estimates the discretisation error of V and E at every
 * point by Richardson extrapolation with sweep.order:
 *     err(Q) = |Q_h - Q_{c h}| / (c^p - 1).
 * sweep.coarsen = 0: only the panel's mesh, no estimate (V_err = E_err = 0,
 * V_coarse = E_coarse = NaN, wall_coarse = factorizations_coarse = 0).
 * A point that does not converge is kept, flagged (converged = 0) and its
 * reason written; the next point then starts cold from the rest state.
 * Progress (ff_monitor.h): one line per point of both passes on stderr
 * (-q: none; -v: also the steady driver's trace of every pseudo-time step).
 * Output (one HDF5 file, group named after the curve):
 *   /NAME   attrs label, param, coarsen, order, reasons, nu, alpha, zeta,
 *           F0 (the curve's values; the swept one NaN: see value);
 *           datasets value,
 *           V, E, V_coarse, E_coarse, V_err, E_err, wall, wall_coarse,
 *           res_rho, res_shape, res_V (float64), converged, steps,
 *           rejected, iterations, factorizations, factorizations_coarse
 *           (int32) (1-D, one entry per value)
 *   /NAME/snap_KKKK  fields of the fine solve at snapshot K (ff_snap.h):
 *           x, tri, bnd, v, rho, f_fr, eta_t, v0 (propelled law only),
 *           view/; attrs param (the swept key), value, index (in the
 *           sweep), converged, best (1 for the snapshot of largest E), and
 *           those of ff_snap.h
 *   /NAME/scene, /NAME/provenance  the curve's own copies of /scene and
 *           /provenance (a merged panel keeps every curve's)
 *   /scene, /provenance as for ffsim.
 * Beside OUT.h5: OUT.xdmf (XDMF sidecar, ff_xdmf.h); while it runs the
 * checkpoint OUT.ckpt.h5 (the points done so far, ff_ckpt.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "ff_ckpt.h"
#include "ff_h5.h"
#include "ff_monitor.h"
#include "ff_names.h"
#include "ff_sim.h"
#include "ff_snap.h"
#include "ff_steady.h"
#include "ff_sweep.h"
#include "ff_xdmf.h"

enum { C_V, C_E, C_CONV, C_STEPS, C_REJ, C_ITERS, C_FACT, C_WALL, C_RRHO,
       C_RSHAPE, C_RV, NCOL };
static const char *const col_names[NCOL] = {
    "V", "E", "converged", "steps", "rejected", "iterations", "factorizations",
    "wall", "res_rho", "res_shape", "res_V"};
/* the counts among them, written as int32 */
static const int col_int[NCOL] = {0, 0, 1, 1, 1, 1, 1, 0, 0, 0, 0};

/* Snapshot K of a curve: the fields (ff_snap.h) plus the swept key and
 * value, its index i in the sweep, whether it converged and whether it is
 * the curve's point of largest E. */
static int write_snapshot(ff_h5 *h, const char *curve, const char *param,
                          int k, int i, double value, int converged, int best,
                          ff_sim *sim, ff_err *err)
{
    char g[160];
    snprintf(g, sizeof g, FF_SNAP_GROUP, curve, k);
    FF_TRY(ff_snap_write(h, g, sim, err));
    FF_TRY(ff_h5_attr_str(h, g, "param", param, err));
    FF_TRY(ff_h5_attr_real(h, g, "value", value, err));
    FF_TRY(ff_h5_attr_int(h, g, "index", i, err));
    FF_TRY(ff_h5_attr_int(h, g, "converged", converged, err));
    return ff_h5_attr_int(h, g, "best", best, err);
}

/* The converged state of largest E met so far along a curve. */
typedef struct {
    int i;          /* its index in the sweep, -1: none yet */
    double E;
    double *x, *v, *rho;
} best_state;

static int best_keep(best_state *b, const ff_sim *sim, int i, ff_err *err)
{
    size_t nn = (size_t)sim->mesh.nn;
    if (!b->x) {
        b->x = malloc(5 * nn * sizeof(double));
        if (!b->x) return ff_err_set(err, FF_ENOMEM, "best snapshot: out of memory");
        b->v = b->x + 2 * nn;
        b->rho = b->v + 2 * nn;
    }
    memcpy(b->x, sim->mesh.x, 2 * nn * sizeof(double));
    memcpy(b->v, sim->v, 2 * nn * sizeof(double));
    memcpy(b->rho, sim->rho, nn * sizeof(double));
    b->i = i;
    b->E = sim->diag.E;
    return FF_OK;
}

/* A curve's results: the two passes' columns, the points done in each,
 * the unconverged points' reasons, and what its group records of the
 * curve's scene before the sweep. */
typedef struct {
    const ff_sweep *w;
    const ff_curve *cv;
    double res[2][NCOL][FF_SWEEP_MAX_VALUES]; /* fine, coarse */
    int done[2];
    char reasons[16384];
    double nu, alpha, zeta, F0; /* NaN for the swept key */
} curve_out;

/* A count column as int32 (exact: counts are small integers). */
static int write_count(ff_h5 *h, const char *g, const char *name,
                       const double *a, int n, ff_err *err)
{
    int iv[FF_SWEEP_MAX_VALUES];
    for (int i = 0; i < n; i++) iv[i] = (int)a[i];
    return ff_h5_write_iarray(h, g, name, iv, n, 1, err);
}

/* The curve group: the columns of the points done (all of them at the end;
 * a checkpoint's fewer), with the error estimate when both passes are
 * complete, and the curve's attributes. */
static int write_curve(ff_h5 *h, const curve_out *o, ff_err *err)
{
    const ff_sweep *w = o->w;
    const ff_curve *cv = o->cv;
    const char *g = cv->name;
    int n = o->done[0], nc = o->done[1], complete = n == w->n_values &&
            (w->coarsen > 0 ? nc == n : 1);
    double f = pow(w->coarsen, w->order) - 1.0;
    double Verr[FF_SWEEP_MAX_VALUES], Eerr[FF_SWEEP_MAX_VALUES];
    double conv[FF_SWEEP_MAX_VALUES], Vc[FF_SWEEP_MAX_VALUES], Ec[FF_SWEEP_MAX_VALUES];
    double wc[FF_SWEEP_MAX_VALUES], fc[FF_SWEEP_MAX_VALUES];
    for (int i = 0; i < n; i++) {
        int have = w->coarsen > 0 && i < nc;
        conv[i] = o->res[0][C_CONV][i] && (!have || o->res[1][C_CONV][i]);
        Vc[i] = have ? o->res[1][C_V][i] : NAN;
        Ec[i] = have ? o->res[1][C_E][i] : NAN;
        wc[i] = have ? o->res[1][C_WALL][i] : 0;
        fc[i] = have ? o->res[1][C_FACT][i] : 0;
        Verr[i] = have ? fabs(o->res[0][C_V][i] - Vc[i]) / f : 0;
        Eerr[i] = have ? fabs(o->res[0][C_E][i] - Ec[i]) / f : 0;
    }
    FF_TRY(ff_h5_write_array(h, g, "value", w->values, n, 1, err));
    for (int c = 0; c < NCOL; c++) {
        const double *a = c == C_CONV ? conv : o->res[0][c];
        FF_TRY(col_int[c] ? write_count(h, g, col_names[c], a, n, err)
                          : ff_h5_write_array(h, g, col_names[c], a, n, 1, err));
    }
    FF_TRY(ff_h5_write_array(h, g, "V_coarse", Vc, n, 1, err));
    FF_TRY(ff_h5_write_array(h, g, "E_coarse", Ec, n, 1, err));
    FF_TRY(ff_h5_write_array(h, g, "V_err", Verr, n, 1, err));
    FF_TRY(ff_h5_write_array(h, g, "E_err", Eerr, n, 1, err));
    FF_TRY(ff_h5_write_array(h, g, "wall_coarse", wc, n, 1, err));
    FF_TRY(write_count(h, g, "factorizations_coarse", fc, n, err));
    FF_TRY(ff_h5_attr_str(h, g, "label", cv->label, err));
    FF_TRY(ff_h5_attr_real(h, g, "nu", o->nu, err));
    FF_TRY(ff_h5_attr_real(h, g, "alpha", o->alpha, err));
    FF_TRY(ff_h5_attr_real(h, g, "zeta", o->zeta, err));
    FF_TRY(ff_h5_attr_real(h, g, "F0", o->F0, err));
    FF_TRY(ff_h5_attr_str(h, g, "param", w->param, err));
    FF_TRY(ff_h5_attr_real(h, g, "coarsen", w->coarsen, err));
    FF_TRY(ff_h5_attr_real(h, g, "order", w->order, err));
    FF_TRY(ff_h5_attr_str(h, g, "reasons", o->reasons, err));
    FF_TRY(ff_h5_attr_int(h, g, "complete", complete, err));
    FF_TRY(ff_h5_attr_int(h, g, "points_fine", n, err));
    FF_TRY(ff_h5_attr_int(h, g, "points_coarse", nc, err));
    for (int k = 0; k < cv->n_over; k++) {
        char name[32];
        snprintf(name, sizeof name, "override_%d", k);
        FF_TRY(ff_h5_attr_str(h, g, name, cv->over[k], err));
    }
    return FF_OK;
}

static int fill_checkpoint(ff_h5 *c, void *ctx, ff_err *err)
{
    return write_curve(c, ctx, err);
}

/* What one pass needs: its index, whether it writes snapshots, the file,
 * the monitor and the checkpoints. */
typedef struct {
    int pass;         /* 0 fine (snapshots), 1 coarse */
    ff_h5 *h;
    ff_monitor *mon;
    ff_ckpt *ck;
    int verbose;
    int last;         /* the run's last pass: no checkpoint after its end */
} pass_ctx;

/* Steady states along the curve into o->res[pass]; snapshots written in
 * the fine pass; a checkpoint after a point when one is due. */
static int run_curve(ff_scene *s, curve_out *o, const pass_ctx *pc, ff_err *err)
{
    const ff_sweep *w = o->w;
    const ff_curve *cv = o->cv;
    ff_sim sim;
    int live = 0, snap = 0, fine = pc->pass == 0;
    best_state best = {-1, -HUGE_VAL, NULL, NULL, NULL};
    for (int i = 0; i < w->n_values; i++) {
        char set[128];
        snprintf(set, sizeof set, "%s=%.17g", w->param, w->values[i]);
        FF_TRY(ff_scene_set(s, set, err));
        if (!live) {
            FF_TRY(ff_sim_init(&sim, s, err));
            live = 1;
        } else {
            FF_TRY(ff_sim_update_model(&sim, err));
        }
        sim.verbose = pc->verbose;
        ff_steady_report rep;
        int rc = ff_steady_solve(&sim, &rep, err);
        if (rc) {
            ff_sim_free(&sim);
            return rc;
        }
        double row[NCOL] = {sim.diag.V, sim.diag.E, rep.converged, rep.steps,
                            rep.rejected, rep.iters, rep.factorizations, rep.wall,
                            rep.res_rho, rep.res_shape, rep.res_V};
        for (int c = 0; c < NCOL; c++) o->res[pc->pass][c][i] = row[c];
        o->done[pc->pass] = i + 1;
        if (!rep.converged) {
            size_t n = strlen(o->reasons);
            snprintf(o->reasons + n, sizeof o->reasons - n, "%s %s = %g: %s\n",
                     fine ? "fine" : "coarse", w->param, w->values[i], rep.reason);
        }
        ff_monitor_point(pc->mon, pc->pass, i, w->param, w->values[i], &rep,
                         sim.diag.V, sim.diag.E);
        int want = fine && cv->snap_all;
        for (int k = 0; fine && k < cv->n_snap; k++)
            want |= fabs(cv->snap[k] - w->values[i]) <= 1e-9 * fabs(cv->snap[k]);
        if (want)
            FF_TRY(write_snapshot(pc->h, cv->name, w->param, snap++, i,
                                  w->values[i], rep.converged, 0, &sim, err));
        if (fine && cv->snap_best && rep.converged && sim.diag.E > best.E)
            FF_TRY(best_keep(&best, &sim, i, err));
        if (!rep.converged) { /* restart the next point from rest */
            ff_sim_free(&sim);
            live = 0;
        }
        long pts = o->done[0] + o->done[1];
        if ((i + 1 < w->n_values || !pc->last) && ff_ckpt_due(pc->ck, pts)) {
            rc = ff_ckpt_write(pc->ck, pc->h, fill_checkpoint, o, err);
            if (!rc && pc->verbose)
                ff_monitor_say(pc->mon, "checkpoint %s after %ld points",
                               pc->ck->path, pts);
            if (rc) {
                if (live) ff_sim_free(&sim);
                free(best.x);
                return rc;
            }
        }
    }
    int rc = FF_OK;
    if (best.i >= 0) { /* the state of largest E back into a live sim */
        char set[128];
        snprintf(set, sizeof set, "%s=%.17g", w->param, w->values[best.i]);
        rc = ff_scene_set(s, set, err);
        if (!rc) rc = live ? ff_sim_update_model(&sim, err) : ff_sim_init(&sim, s, err);
        live = live || !rc;
        if (!rc) {
            size_t nn = (size_t)sim.mesh.nn;
            memcpy(sim.mesh.x, best.x, 2 * nn * sizeof(double));
            memcpy(sim.v, best.v, 2 * nn * sizeof(double));
            memcpy(sim.rho, best.rho, nn * sizeof(double));
            ff_coupled_recentre(&sim);
            ff_diag_compute(&sim, sim.rho, 0.0);
            rc = write_snapshot(pc->h, cv->name, w->param, snap++, best.i,
                                w->values[best.i], 1, 1, &sim, err);
        }
    }
    free(best.x);
    if (live) ff_sim_free(&sim);
    return rc;
}

/* The curve's model numbers as its group records them: the scene's
 * values before the sweep sets its key, NaN for the swept key. */
static void curve_numbers(curve_out *o, const ff_scene *s)
{
    const char *p = o->w->param;
    o->nu = strcmp(p, "model.nu") ? s->nu : NAN;
    o->alpha = strcmp(p, "model.alpha") ? s->alpha : NAN;
    o->zeta = strcmp(p, "model.zeta") ? s->zeta : NAN;
    o->F0 = strcmp(p, "model.F0") && strcmp(p, "model.nu") ? ff_scene_F0(s) : NAN;
}

static int usage(void)
{
    fprintf(stderr, "usage: ffsweep PANEL.ini --curve NAME -o OUT.h5 "
                    "[-s section.key=value]... [-q] [-v]\n");
    return FF_EINPUT;
}

int main(int argc, char **argv)
{
    const char *panel = NULL, *curve = NULL, *out = NULL;
    char *over[32];
    int n_over = 0, quiet = 0, verbose = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--curve") && i + 1 < argc) curve = argv[++i];
        else if (!strcmp(argv[i], "-o") && i + 1 < argc) out = argv[++i];
        else if (!strcmp(argv[i], "-s") && i + 1 < argc && n_over < 32)
            over[n_over++] = argv[++i];
        else if (!strcmp(argv[i], "-q")) quiet = 1;
        else if (!strcmp(argv[i], "-v")) verbose++;
        else if (argv[i][0] != '-' && !panel) panel = argv[i];
        else return usage();
    }
    if (!panel || !curve || !out) return usage();
    static ff_sweep w;
    static curve_out o;
    ff_scene s;
    ff_err err = {0, ""};
    int rc = ff_sweep_load(&w, &s, panel, &err);
    int k = rc ? -1 : ff_sweep_curve(&w, curve);
    if (!rc && k < 0)
        rc = ff_err_set(&err, FF_EINPUT, "%s: no [curve %s]", panel, curve);
    const ff_curve *cv = k >= 0 ? &w.curves[k] : NULL;
    for (int i = 0; !rc && i < cv->n_over; i++) rc = ff_scene_set(&s, cv->over[i], &err);
    for (int i = 0; !rc && i < n_over; i++) rc = ff_scene_set(&s, over[i], &err);
    if (!rc && s.mode != FF_MODE_STEADY) rc = ff_scene_set(&s, "time.mode=steady", &err);
    if (!rc && s.init == FF_INIT_FILE)
        rc = ff_err_set(&err, FF_EINPUT, "%s: time.init = %s: a sweep starts "
                        "from rest (restart one ffsim solve instead)", panel,
                        s.init_file);
    ff_h5 *h = NULL;
    ff_ckpt ck;
    ff_monitor mon;
    char name[400];
    const char *base = strrchr(panel, '/');
    snprintf(name, sizeof name, "ffsweep %s %s", base ? base + 1 : panel, curve);
    ff_monitor_init(&mon, stderr, name, quiet);
    o.w = &w;
    o.cv = cv;
    if (!rc) {
        curve_numbers(&o, &s);
        ff_monitor_sweep(&mon, w.n_values,
                         w.coarsen > 0 ? 1.0 / (w.coarsen * w.coarsen) : 0.0);
        rc = ff_ckpt_init(&ck, out, &s, &err);
    }
    if (!rc) rc = ff_h5_open(&h, out, &err);
    if (!rc) rc = ff_h5_write_scene(h, &s, &err);
    if (!rc) rc = ff_h5_write_provenance(h, argc, argv, &err);
    if (!rc) {
        char g[160];
        snprintf(g, sizeof g, "/%s/scene", cv->name);
        rc = ff_h5_copy(h, "/scene", g, &err);
        snprintf(g, sizeof g, "/%s/provenance", cv->name);
        if (!rc) rc = ff_h5_copy(h, "/provenance", g, &err);
    }
    pass_ctx pc = {0, h, &mon, &ck, verbose, !(w.coarsen > 0)};
    if (!rc) rc = run_curve(&s, &o, &pc, &err);
    if (!rc && w.coarsen > 0) {
        ff_scene sc = s;
        char buf[64];
        snprintf(buf, sizeof buf, "mesh.h=%.17g", s.h * w.coarsen);
        rc = ff_scene_set(&sc, buf, &err);
        snprintf(buf, sizeof buf, "mesh.h_edge=%.17g", s.h_edge * w.coarsen);
        if (!rc) rc = ff_scene_set(&sc, buf, &err);
        pc.pass = 1;
        pc.last = 1;
        if (!rc) rc = run_curve(&sc, &o, &pc, &err);
    }
    ff_monitor_done(&mon);
    if (!rc) rc = write_curve(h, &o, &err);
    if (!rc) {
        rc = ff_h5_commit(h, &err);
        h = NULL;
    }
    if (!rc) rc = ff_xdmf_write(out, &err);
    if (!rc) ff_ckpt_remove(&ck);
    if (!rc) {
        int conv = 0;
        for (int i = 0; i < w.n_values; i++)
            conv += o.res[0][C_CONV][i] && (!(w.coarsen > 0) || o.res[1][C_CONV][i]);
        ff_monitor_say(&mon, "%s: %d of %d points converged on %s", out, conv,
                       w.n_values, w.coarsen > 0 ? "both meshes" : "the mesh");
    }
    ff_h5_abort(h);
    if (rc) fprintf(stderr, "ffsweep: %s\n", err.msg);
    else if (o.reasons[0]) fprintf(stderr, "ffsweep: %s: unconverged points:\n%s", out, o.reasons);
    ff_scene_free(&s);
    return rc;
}
