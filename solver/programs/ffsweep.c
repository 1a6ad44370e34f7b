/* ffsweep: one curve of a figure panel, steady states by continuation.
 *
 *   ffsweep PANEL.ini --curve NAME -o OUT.h5 [-s section.key=value]... [--cold]
 *           [-q] [-v]
 *   ffsweep PANEL.ini --curve NAME --check [-s section.key=value]...
 *
 * Every point of every curve of the panel is checked (ff_sweep_validate)
 * before anything is computed; --check stops there.  Exit status as for
 * ffsim (ff_exit_status); a terminating signal removes the temporary
 * output and exits 128 + N (ff_tmp.h); an output that is not a regular
 * file, or that another run is writing (OUT.lock), is refused (exit 2).
 * Runs the curve twice, on the panel's mesh and on a mesh coarsened by
 * sweep.coarsen, and estimates the discretisation error of V and E at every
 * point by Richardson extrapolation with sweep.order (or the curve's
 * order), bounded below by the relative floor sweep.err_floor (or the
 * curve's err_floor):
 *     err(Q) = max(|Q_h - Q_{c h}| / (c^p - 1), err_floor |Q_h|).
 * sweep.coarsen = 0: only the panel's mesh, no estimate (V_err = E_err = 0,
 * V_coarse = E_coarse = NaN, wall_coarse = factorizations_coarse = 0).
 * A point that does not converge is kept, flagged (converged = 0) and its
 * reason written; the next point then starts cold from the rest state.
 * --cold (or sweep.start = cold): every point starts cold.
 * Progress (ff_monitor.h): one line per point of both passes on stderr
 * (-q: none; -v: also the steady driver's trace of every pseudo-time step).
 * Output (one HDF5 file, group named after the curve):
 *   /NAME   attrs label, param, coarsen, order, err_floor, reasons, nu, alpha, zeta,
 *           F0 (the curve's values; the swept one NaN: see value),
 *           complete, points_fine, points_coarse (a checkpoint holds the
 *           points done so far); datasets value,
 *           V, E, V_coarse, E_coarse, V_err, E_err, wall, wall_coarse,
 *           res_rho, res_shape, res_V (float64), converged, steps,
 *           rejected, iterations, factorizations, factorizations_coarse,
 *           origin, start (int32; start: 0 cold ramp, 1 continued with
 *           the first step steady.dt0_continue, 2 that step rejected and
 *           the ramp taken, 3 solved again with the ramp, pass_steady;
 *           newton: 0 pseudo-time only, 1 Newton on the steady equations
 *           produced the point, 2 Newton failed and pseudo-time from the
 *           same start did; steady.method) (1-D, one entry per point: the grid in its
 *           order or, when points were inserted, every point in the
 *           grid's direction (increasing or decreasing): with [sweep]
 *           refine or optimum, the
 *           points refinement (origin 1) and the searches for maxima
 *           (origin 2) added, ff_adapt.h; a curve whose scene does not use
 *           the swept key is solved once and written at the sweep's two
 *           ends, origin 3)
 *   /NAME/optimum_E, /NAME/optimum_V  the located maximum of E, of |V|:
 *           attrs value, value_lo, value_hi (final bracket), V, E, V_err,
 *           E_err, index (in the curve), evaluations, bracketed (the
 *           bracket reached optimum_tol), converged
 *   /NAME/snap_KKKK  fields of the fine solve at snapshot K (ff_snap.h):
 *           x, tri, bnd, v, rho, f_fr, eta_t, v0 (propelled law only),
 *           view/; attrs param (the swept key), value, index (in the
 *           curve), converged, best (1 for the snapshot of largest E), and
 *           those of ff_snap.h
 *   /NAME/scene, /NAME/provenance  the curve's own copies of /scene and
 *           /provenance (a merged panel keeps every curve's)
 *   /scene, /provenance as for ffsim.
 * Beside OUT.h5: OUT.xdmf (XDMF sidecar, ff_xdmf.h); while it runs the
 * checkpoint OUT.ckpt.h5 (the points done so far, ff_ckpt.h), every
 * output.checkpoint_every points or output.checkpoint_wall seconds. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "ff_adapt.h"
#include "ff_ckpt.h"
#include "ff_geom.h"
#include "ff_h5.h"
#include "ff_monitor.h"
#include "ff_names.h"
#include "ff_sim.h"
#include "ff_snap.h"
#include "ff_stab.h"
#include "ff_steady.h"
#include "ff_sweep.h"
#include "ff_tmp.h"
#include "ff_xdmf.h"

enum { C_V, C_E, C_CONV, C_STEPS, C_REJ, C_ITERS, C_FACT, C_WALL, C_RRHO,
       C_RSHAPE, C_RV, C_START, C_PRED, C_NEWTON, C_LRE, C_LIM, C_UNST, NCOL };
static const char *const col_names[NCOL] = {
    "V", "E", "converged", "steps", "rejected", "iterations", "factorizations",
    "wall", "res_rho", "res_shape", "res_V", "start", "predicted", "newton",
    "lead_re", "lead_im", "unstable"};
/* the counts and codes among them, written as int32 */
static const int col_int[NCOL] = {0, 0, 1, 1, 1, 1, 1, 0, 0, 0, 0, 1, 1, 1,
                                  0, 0, 1};

/* How a point's steady solve started (column start). */
enum { START_COLD = 0,     /* from rest, the steady.dt0 ramp               */
       START_CONTINUE = 1, /* from a neighbour's steady state, first step
                              steady.dt0_continue                          */
       START_FELL_BACK = 2, /* that step rejected: the ramp went on        */
       START_RESOLVED = 3   /* it did not converge: solved again from the
                              neighbour's state with the ramp              */
};

/* Snapshot K of a curve: the fields (ff_snap.h) plus the swept key and
 * value, whether it converged and whether it is the curve's point of
 * largest E (its index in the ordered curve is written with the curve). */
static int write_snapshot(ff_h5 *h, const char *curve, const char *param,
                          int k, double value, int converged, int best,
                          ff_sim *sim, ff_err *err)
{
    char g[160];
    snprintf(g, sizeof g, FF_SNAP_GROUP, curve, k);
    FF_TRY(ff_snap_write(h, g, sim, err));
    FF_TRY(ff_h5_attr_str(h, g, "param", param, err));
    FF_TRY(ff_h5_attr_real(h, g, "value", value, err));
    FF_TRY(ff_h5_attr_int(h, g, "converged", converged, err));
    return ff_h5_attr_int(h, g, "best", best, err);
}

struct sweep_run;

/* One pass along a curve (the panel's mesh, or the coarse one): the live
 * simulation, the steady state of every point solved, so that a point can
 * continue from any earlier one, and the points' results in solve order. */
typedef struct {
    const ff_sweep *w;
    const ff_curve *cv;
    const ff_scene *base;  /* the panel's scene                            */
    char **over;           /* the command line's overrides                 */
    int n_over;
    double coarsen;        /* 0: the panel's mesh, else sweep.coarsen       */
    ff_scene cur;          /* the scene of the point solved (sim->scene)    */
    ff_sim sim;
    int live;          /* sim is initialised                              */
    int last;          /* the point whose state sim holds, -1: none        */
    double *state[FF_ADAPT_MAX]; /* each point's x, v, rho, Vf            */
    long state_nn[FF_ADAPT_MAX];  /* nodes of its mesh                     */
    int src[FF_ADAPT_MAX];        /* the point it was continued from, -1   */
    double res[NCOL][FF_ADAPT_MAX];
    ff_adapt_curve pts;
    int snap_of[FF_ADAPT_MAX]; /* snapshot number of point k, -1: none     */
    int n_snap;
    int best_k, best_snap; /* the `best` snapshot: its point, number (-1)  */
    int index;         /* 0 the panel's mesh (snapshots), 1 the coarse   */
    struct sweep_run *run;
} pass;

/* A curve's run: its two passes, the maxima located, the file, progress
 * and checkpoints, and what its group records of the curve. */
typedef struct sweep_run {
    const ff_sweep *w;     /* the sweep (w1 for a constant curve)          */
    const ff_sweep *grid;  /* the panel's sweep, for the two ends          */
    const ff_curve *cv;
    pass fine, coarse;
    int fine_done;         /* the fine pass (refinement, maxima) finished  */
    int constant;          /* one state written at both ends (origin 3)    */
    ff_adapt_max mx[2];
    char reasons[16384];
    double nu, alpha, zeta, F0; /* the curve's numbers, NaN for the swept key */
    ff_h5 *h;
    ff_monitor mon;
    ff_ckpt ck;
    long ckpt_points;      /* points in the last checkpoint                */
    int verbose;
} sweep_run;

static int pass_store(pass *p, int k, ff_err *err)
{
    ff_sim *sim = &p->sim;
    size_t nn = (size_t)sim->mesh.nn;
    double *q = malloc((5 * nn + 1) * sizeof *q);
    if (!q) return ff_err_set(err, FF_ENOMEM, "ffsweep: out of memory");
    memcpy(q, sim->mesh.x, 2 * nn * sizeof *q);
    memcpy(q + 2 * nn, sim->v, 2 * nn * sizeof *q);
    memcpy(q + 4 * nn, sim->rho, nn * sizeof *q);
    q[5 * nn] = sim->Vf;
    p->state[k] = q;
    p->state_nn[k] = (long)nn;
    return FF_OK;
}

/* Point k's state into the live sim, which must be on k's mesh. */
static int pass_restore(pass *p, int k, ff_err *err)
{
    ff_sim *sim = &p->sim;
    size_t nn = (size_t)sim->mesh.nn;
    const double *q = p->state[k];
    if (!q || (long)nn != p->state_nn[k])
        return ff_err_set(err, FF_ENUM, "%s: the state of point %d is on a mesh "
                          "of %ld nodes, the simulation's has %ld", p->cv->name,
                          k + 1, p->state_nn[k], (long)nn);
    memcpy(sim->mesh.x, q, 2 * nn * sizeof *q);
    memcpy(sim->v, q + 2 * nn, 2 * nn * sizeof *q);
    memcpy(sim->rho, q + 4 * nn, nn * sizeof *q);
    sim->Vf = q[5 * nn];
    ff_coupled_recentre(sim);
    ff_diag_compute(sim, sim->rho, 0.0);
    p->last = k;
    return FF_OK;
}

/* A grid to extrapolate along in log: made by logspace, or positive
 * values spanning a decade or more. */
static int log_grid(const ff_sweep *w)
{
    if (w->log) return 1;
    double lo = HUGE_VAL, hi = 0;
    for (int i = 0; i < w->n_values; i++) {
        lo = fmin(lo, w->values[i]);
        hi = fmax(hi, w->values[i]);
    }
    return w->n_values > 1 && lo > 0 && hi >= 10 * lo;
}

/* The secant predictor of a continuation to swept value x from point a
 * (the live state), itself continued from point b: with t the swept value
 * (its logarithm on a log grid, log_grid),
 *     q(x) = q_a + c (q_a - q_b),   c = (t(x) - t_a) / (t_a - t_b),
 * for the node positions, velocities, density and frame velocity (both
 * states are comoving, their centroid at the origin, on one mesh), the
 * density then scaled to the cell number N of state a (the steady
 * equations conserve N, and a linear combination of two states of equal
 * N on different meshes does not have it).  Used when both points
 * converged and |c| <= sweep predictor_max (params: steady.predictor_max);
 * a prediction that inverts a triangle or empties a node is discarded and
 * state a kept.  *done: 1 when the live state is the prediction. */
static int pass_predict(pass *p, double x, int a, int *done, ff_err *err)
{
    *done = 0;
    const ff_scene *s = &p->cur;
    ff_sim *sim = &p->sim;
    int b = a >= 0 ? p->src[a] : -1;
    if (b < 0 || !(s->st_predictor_max > 0) || !p->pts.conv[a] ||
        !p->pts.conv[b] || p->state_nn[a] != p->state_nn[b] ||
        p->state_nn[a] != sim->mesh.nn)
        return FF_OK;
    double ta = p->pts.x[a], tb = p->pts.x[b], t = x;
    if (log_grid(p->w)) {
        if (!(ta > 0 && tb > 0 && t > 0)) return FF_OK;
        ta = log(ta); tb = log(tb); t = log(t);
    }
    double c = (t - ta) / (ta - tb);
    if (!isfinite(c) || fabs(c) > s->st_predictor_max) return FF_OK;
    size_t nn = (size_t)sim->mesh.nn, nq = 5 * nn + 1;
    const double *qa = p->state[a], *qb = p->state[b];
    double N_a = sim->diag.N, *q = sim->mesh.x;
    for (size_t i = 0; i < 2 * nn; i++) q[i] = qa[i] + c * (qa[i] - qb[i]);
    for (size_t i = 0; i < 2 * nn; i++)
        sim->v[i] = qa[2 * nn + i] + c * (qa[2 * nn + i] - qb[2 * nn + i]);
    int ok = 1;
    for (size_t i = 0; i < nn; i++) {
        sim->rho[i] = qa[4 * nn + i] + c * (qa[4 * nn + i] - qb[4 * nn + i]);
        ok &= sim->rho[i] > 0;
    }
    sim->Vf = qa[nq - 1] + c * (qa[nq - 1] - qb[nq - 1]);
    for (int tr = 0; ok && tr < sim->mesh.nt; tr++)
        ok = ff_geom_tri_area(&sim->mesh, sim->mesh.x, tr) > 0;
    if (!ok) return pass_restore(p, a, err);
    ff_coupled_recentre(sim);
    ff_diag_compute(sim, sim->rho, 0.0);
    double f = N_a / sim->diag.N;
    for (size_t i = 0; i < nn; i++) sim->rho[i] *= f;
    ff_diag_compute(sim, sim->rho, 0.0);
    *done = 1;
    return FF_OK;
}

/* Makes p->sim the state to solve value x from: a continuation from
 * point `from` (ff_sim_update_model, the stored state restored when sim
 * holds another) or, when from < 0 or the swept key is structural
 * (ff_sweep_cold), a cold start: new mesh, rest state. */
static int pass_start(pass *p, double x, int from, ff_err *err)
{
    int k = p->pts.n;
    FF_TRY(ff_sweep_point_at(p->w, p->cv, p->base, p->over, p->n_over, x,
                             !(p->coarsen > 0) && k < p->w->n_values ? k : -1,
                             p->coarsen, &p->cur, err));
    if (ff_sweep_cold(p->w)) from = -1;
    if (from < 0 && p->live) {
        ff_sim_free(&p->sim);
        p->live = 0;
    }
    if (!p->live) {
        FF_TRY(ff_sim_init(&p->sim, &p->cur, err)); /* frees itself on failure */
        p->live = 1;
        p->last = -1;
    } else {
        FF_TRY(ff_sim_update_model(&p->sim, err));
    }
    if (from >= 0 && from != p->last) FF_TRY(pass_restore(p, from, err));
    return FF_OK;
}

/* A count column as int32 (exact: counts are small integers). */
static int write_count(ff_h5 *h, const char *g, const char *name,
                       const double *a, int n, ff_err *err)
{
    static int iv[FF_ADAPT_MAX];
    for (int i = 0; i < n; i++) iv[i] = (int)a[i];
    return ff_h5_write_iarray(h, g, name, iv, n, 1, err);
}

/* The order in which the curve's points are written: the solve order
 * while only grid points exist, else increasing swept value (decreasing
 * for a decreasing grid).  perm[j] is the solve index of the j-th. */
static void curve_order(const sweep_run *r, int perm[FF_ADAPT_MAX])
{
    const ff_adapt_curve *pts = &r->fine.pts;
    const ff_sweep *g = r->grid;
    int n = pts->n, inserted = 0;
    for (int k = 0; k < n; k++) inserted |= pts->origin[k] != FF_ADAPT_GRID;
    if (!inserted) {
        for (int j = 0; j < n; j++) perm[j] = j;
        return;
    }
    ff_adapt_order(pts, perm);
    if (g->n_values > 1 && g->values[0] > g->values[g->n_values - 1])
        for (int a = 0, b = n - 1; a < b; a++, b--) {
            int t = perm[a]; perm[a] = perm[b]; perm[b] = t;
        }
}

/* The curve group in h: the points done so far in curve order, fine
 * columns with the coarse pass's where it has reached them (the coarse
 * pass solves the points in curve order), the estimate
 *     err(Q) = max(|Q_h - Q_{c h}| / (c^p - 1), err_floor |Q_h|)
 * where both exist, the snapshots' index in the curve, the located maxima
 * once the fine pass is done, and the curve's attributes.  The result file
 * and every checkpoint are written by this one function. */
static int write_curve(ff_h5 *h, const sweep_run *r, ff_err *err)
{
    const ff_sweep *w = r->grid;
    const ff_curve *cv = r->cv;
    const pass *fp = &r->fine, *cp = &r->coarse;
    const char *g = cv->name;
    int n = fp->pts.n, nc = cp->pts.n, est = w->coarsen > 0;
    static int perm[FF_ADAPT_MAX], rank[FF_ADAPT_MAX];
    static double x[FF_ADAPT_MAX + 1], org[FF_ADAPT_MAX + 1];
    static double col[NCOL][FF_ADAPT_MAX + 1], Vc[FF_ADAPT_MAX + 1];
    static double Ec[FF_ADAPT_MAX + 1], wc[FF_ADAPT_MAX + 1], fc[FF_ADAPT_MAX + 1];
    static double Verr[FF_ADAPT_MAX + 1], Eerr[FF_ADAPT_MAX + 1];
    double order = cv->order > 0 ? cv->order : w->order;
    double floor_rel = cv->err_floor >= 0 ? cv->err_floor : w->err_floor;
    double f = pow(w->coarsen, order) - 1.0;
    curve_order(r, perm);
    for (int j = 0; j < n; j++) {
        int k = perm[j], have = est && j < nc;
        rank[k] = j;
        x[j] = fp->pts.x[k];
        org[j] = fp->pts.origin[k];
        for (int c = 0; c < NCOL; c++) col[c][j] = fp->res[c][k];
        Vc[j] = have ? cp->res[C_V][j] : NAN;
        Ec[j] = have ? cp->res[C_E][j] : NAN;
        wc[j] = have ? cp->res[C_WALL][j] : 0;
        fc[j] = have ? cp->res[C_FACT][j] : 0;
        Verr[j] = have ? fmax(fabs(col[C_V][j] - Vc[j]) / f,
                              floor_rel * fabs(col[C_V][j])) : 0;
        Eerr[j] = have ? fmax(fabs(col[C_E][j] - Ec[j]) / f,
                              floor_rel * fabs(col[C_E][j])) : 0;
        if (have) col[C_CONV][j] = col[C_CONV][j] && cp->res[C_CONV][j];
    }
    int complete = r->fine_done && (!est || nc == n);
    if (r->constant && n == 1) { /* the same state at the last value */
        x[1] = w->values[w->n_values - 1];
        for (int c = 0; c < NCOL; c++) col[c][1] = col[c][0];
        Vc[1] = Vc[0]; Ec[1] = Ec[0]; wc[1] = fc[1] = 0;
        Verr[1] = Verr[0]; Eerr[1] = Eerr[0];
        org[0] = org[1] = 3;
        n = 2;
    }
    FF_TRY(ff_h5_write_array(h, g, "value", x, n, 1, err));
    for (int c = 0; c < NCOL; c++)
        FF_TRY(col_int[c] ? write_count(h, g, col_names[c], col[c], n, err)
                          : ff_h5_write_array(h, g, col_names[c], col[c], n, 1, err));
    FF_TRY(write_count(h, g, "origin", org, n, err));
    FF_TRY(ff_h5_write_array(h, g, "V_coarse", Vc, n, 1, err));
    FF_TRY(ff_h5_write_array(h, g, "E_coarse", Ec, n, 1, err));
    FF_TRY(ff_h5_write_array(h, g, "V_err", Verr, n, 1, err));
    FF_TRY(ff_h5_write_array(h, g, "E_err", Eerr, n, 1, err));
    FF_TRY(ff_h5_write_array(h, g, "wall_coarse", wc, n, 1, err));
    FF_TRY(write_count(h, g, "factorizations_coarse", fc, n, err));
    for (int k = 0; k <= fp->pts.n; k++) { /* snapshots: their place */
        int sn = k < fp->pts.n ? fp->snap_of[k] : fp->best_snap;
        int kk = k < fp->pts.n ? k : fp->best_k;
        if (sn < 0) continue;
        char sg[160];
        snprintf(sg, sizeof sg, FF_SNAP_GROUP, g, sn);
        FF_TRY(ff_h5_attr_int(h, sg, "index", rank[kk], err));
    }
    /* the located maxima, with the estimate at their point */
    for (int which = 0; r->fine_done && which < 2; which++) {
        const ff_adapt_max *m = &r->mx[which];
        if (!m->found) continue;
        char og[160];
        snprintf(og, sizeof og, "%s/optimum_%s", g, which ? "V" : "E");
        int j = rank[m->index];
        const char *an[] = {"value", "value_lo", "value_hi", "V", "E", "V_err",
                            "E_err"};
        double av[] = {m->x, m->x_lo, m->x_hi, col[C_V][j], col[C_E][j],
                       Verr[j], Eerr[j]};
        for (int a = 0; a < 7; a++) FF_TRY(ff_h5_attr_real(h, og, an[a], av[a], err));
        FF_TRY(ff_h5_attr_int(h, og, "index", j, err));
        FF_TRY(ff_h5_attr_int(h, og, "evaluations", m->evaluations, err));
        FF_TRY(ff_h5_attr_int(h, og, "bracketed", m->converged, err));
        FF_TRY(ff_h5_attr_int(h, og, "converged", (int)col[C_CONV][j], err));
    }
    FF_TRY(ff_h5_attr_str(h, g, "label", cv->label, err));
    FF_TRY(ff_h5_attr_real(h, g, "nu", r->nu, err));
    FF_TRY(ff_h5_attr_real(h, g, "alpha", r->alpha, err));
    FF_TRY(ff_h5_attr_real(h, g, "zeta", r->zeta, err));
    FF_TRY(ff_h5_attr_real(h, g, "F0", r->F0, err));
    FF_TRY(ff_h5_attr_str(h, g, "param", w->param, err));
    FF_TRY(ff_h5_attr_real(h, g, "coarsen", w->coarsen, err));
    FF_TRY(ff_h5_attr_real(h, g, "order", order, err));
    FF_TRY(ff_h5_attr_real(h, g, "err_floor", est ? floor_rel : 0.0, err));
    FF_TRY(ff_h5_attr_str(h, g, "reasons", r->reasons, err));
    FF_TRY(ff_h5_attr_int(h, g, "complete", complete, err));
    FF_TRY(ff_h5_attr_int(h, g, "points_fine", fp->pts.n, err));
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

/* A checkpoint of the points solved so far when one is due (force: now),
 * at most one per count of points. */
static int run_checkpoint(sweep_run *r, int force, ff_err *err)
{
    long pts = r->fine.pts.n + r->coarse.pts.n;
    if (!pts || pts == r->ckpt_points || (!force && !ff_ckpt_due(&r->ck, pts)))
        return FF_OK;
    FF_TRY(ff_ckpt_write(&r->ck, r->h, fill_checkpoint, r, err));
    r->ckpt_points = pts;
    if (r->verbose)
        ff_monitor_say(&r->mon, "checkpoint %s after %ld points", r->ck.path, pts);
    return FF_OK;
}

/* The steady state of the point pass_start prepared.  A continuation
 * from a neighbour's steady state starts with the step
 * steady.dt0_continue: the state is then an O(change of parameter) guess,
 * and a pseudo-time step that long is a Newton step on the steady
 * equations.  A rejected first step falls back to the ramp
 * (ff_steady_run); a solve that does not converge is repeated from the
 * neighbour's state with the ramp.  A cold start takes the ramp.  The
 * report counts every step, factorisation and second of both attempts;
 * *start says which path gave the state. */
static int pass_steady(pass *p, int from, ff_steady_report *rep, int *start,
                       ff_err *err)
{
    const ff_scene *s = &p->cur;
    int cont = from >= 0 && p->last == from && s->st_dt0_continue > s->st_dt0;
    /* a continuation point is a warm start: steady.method = auto solves
     * it by Newton, pseudo-time from the same state when Newton fails */
    int warm = from >= 0 && p->last == from;
    ff_steady_opts o = {cont ? s->st_dt0_continue : 0, NULL, NULL, warm};
    FF_TRY(ff_steady_run(&p->sim, &o, rep, err));
    *start = !cont ? START_COLD : rep->fell_back ? START_FELL_BACK : START_CONTINUE;
    if (!cont || rep->converged) return FF_OK;
    ff_steady_report first = *rep;
    FF_TRY(pass_restore(p, from, err));
    FF_TRY(ff_steady_run(&p->sim, NULL, rep, err));
    rep->steps += first.steps;
    rep->rejected += first.rejected;
    rep->iters += first.iters;
    rep->factorizations += first.factorizations;
    rep->wall += first.wall;
    rep->newton_failed |= first.newton_failed;
    *start = START_RESOLVED;
    return FF_OK;
}

/* ff_adapt_solve: the steady state at swept value x, continued from point
 * `from` (-1: from the rest state of a fresh simulation). */
static int pass_solve(void *ctx, double x, int from, double *V, double *E,
                      int *converged, ff_err *err)
{
    pass *p = ctx;
    const ff_sweep *w = p->w;
    int k = p->pts.n;
    if (k >= FF_ADAPT_MAX)
        return ff_err_set(err, FF_EINPUT, "curve %s: more than %d points",
                          p->cv->name, FF_ADAPT_MAX);
    FF_TRY(run_checkpoint(p->run, 0, err)); /* the points solved so far */
    FF_TRY(pass_start(p, x, from, err));
    p->sim.verbose = p->run->verbose;
    int cont = from >= 0 && p->last == from, predicted = 0;
    if (cont) FF_TRY(pass_predict(p, x, from, &predicted, err));
    p->src[k] = cont ? from : -1;
    ff_steady_report rep;
    int start;
    FF_TRY(pass_steady(p, from, &rep, &start, err));
    ff_sim *sim = &p->sim;
    double row[NCOL] = {sim->diag.V, sim->diag.E, rep.converged, rep.steps,
                        rep.rejected, rep.iters, rep.factorizations, rep.wall,
                        rep.res_rho, rep.res_shape, rep.res_V, start, predicted,
                        rep.newton ? 1 : rep.newton_failed ? 2 : 0, NAN, NAN, -1};
    const ff_scene *sc = &p->cur;
    if (rep.converged && sc->stab_modes > 0 && sc->solver == FF_SOLVER_COUPLED) {
        ff_stab_result st;
        int rc = ff_stab_compute(sim, &st, err);
        if (!rc) {
            row[C_LRE] = st.re[0];
            row[C_LIM] = st.im[0];
            row[C_UNST] = st.n_unstable;
        }
        ff_stab_free(&st);
        if (rc) return ff_err_prefix(err, "stability");
    }
    for (int c = 0; c < NCOL; c++) p->res[c][k] = row[c];
    sweep_run *r = p->run;
    if (!rep.converged) {
        size_t n = strlen(r->reasons);
        snprintf(r->reasons + n, sizeof r->reasons - n, "%s %.63s = %g: %.255s\n",
                 p->index ? "coarse" : "fine", w->param, x, rep.reason);
    }
    FF_TRY(pass_store(p, k, err));
    p->last = k;
    const ff_curve *cv = p->cv;
    int fine = p->index == 0;
    int want = fine && cv->snap_all;
    for (int j = 0; fine && j < cv->n_snap; j++)
        want |= fabs(cv->snap[j] - x) <= 1e-9 * fabs(cv->snap[j]);
    p->snap_of[k] = -1;
    if (want) {
        p->snap_of[k] = p->n_snap;
        FF_TRY(write_snapshot(r->h, cv->name, w->param, p->n_snap++, x,
                              rep.converged, 0, sim, err));
    }
    if (fine && k + 1 > r->mon.n) /* a point inserted after the grid */
        ff_monitor_sweep(&r->mon, k + 1, r->mon.coarse_guess);
    ff_monitor_point(&r->mon, p->index, k, w->param, x, &rep, sim->diag.V,
                     sim->diag.E);
    *V = sim->diag.V;
    *E = sim->diag.E;
    *converged = rep.converged;
    return FF_OK;
}

static void pass_free(pass *p)
{
    if (p->live) ff_sim_free(&p->sim);
    p->live = 0;
    for (int k = 0; k < FF_ADAPT_MAX; k++) {
        free(p->state[k]);
        p->state[k] = NULL;
    }
}

/* Solve the values x[0..n-1] in order, each continued from the previous
 * one when that converged, else from rest; origins as given. */
static int pass_list(pass *p, const double *x, const int *origin, int n,
                     ff_err *err)
{
    for (int i = 0; i < n; i++) {
        int from = p->pts.n > 0 && p->pts.conv[p->pts.n - 1] ? p->pts.n - 1 : -1;
        FF_TRY(ff_adapt_add(&p->pts, x[i], from, origin ? origin[i] : FF_ADAPT_GRID,
                            pass_solve, p, err));
    }
    return FF_OK;
}

/* The converged point of largest E as snapshot `best`. */
static int pass_best(pass *p, ff_err *err)
{
    int b = -1;
    for (int k = 0; k < p->pts.n; k++)
        if (p->pts.conv[k] && (b < 0 || p->pts.E[k] > p->pts.E[b])) b = k;
    if (b < 0) return FF_OK;
    FF_TRY(pass_start(p, p->pts.x[b], b, err));
    if (p->last != b) FF_TRY(pass_restore(p, b, err)); /* a cold sweep */
    p->best_k = b; /* the index attribute: write_curve */
    p->best_snap = p->n_snap;
    FF_TRY(write_snapshot(p->run->h, p->cv->name, p->w->param, p->n_snap++,
                          p->pts.x[b], 1, 1, &p->sim, err));
    return FF_OK;
}

/* The fine pass: the grid, then refinement and the searches for maxima
 * the sweep asks for (ff_adapt.h); mx[0], mx[1]: maxima of E and |V|. */
static int run_fine(pass *p, ff_adapt_max mx[2], ff_err *err)
{
    const ff_sweep *w = p->w;
    FF_TRY(pass_list(p, w->values, NULL, w->n_values, err));
    ff_adapt_opts o = {w->log, w->refine, w->refine_min, w->optimum_tol,
                       w->max_added};
    int added = 0;
    FF_TRY(ff_adapt_refine(&p->pts, &o, pass_solve, p, &added, err));
    for (int which = 0; which < 2; which++) {
        mx[which].found = 0;
        if (!(w->optimum & (1 << which))) continue;
        o.max_solves = w->max_added;
        FF_TRY(ff_adapt_maximum(&p->pts, which, &o, pass_solve, p, &mx[which], err));
    }
    return FF_OK;
}

static int usage(void)
{
    fprintf(stderr, "usage: ffsweep PANEL.ini --curve NAME -o OUT.h5 "
                    "[-s section.key=value]... [--cold] [-q] [-v]\n"
                    "       ffsweep PANEL.ini --curve NAME --check "
                    "[-s section.key=value]...\n"
                    "  --check  only check the panel: every point of every "
                    "curve (exit 0 or 2)\n"
                    "  --cold   every point from rest (sweep.start = cold)\n");
    return FF_EINPUT;
}

/* The panel file and the output must differ (-o PANEL would replace it). */
static int same_file(const char *a, const char *b)
{
    struct stat sa, sb;
    return stat(a, &sa) == 0 && stat(b, &sb) == 0 && sa.st_dev == sb.st_dev &&
           sa.st_ino == sb.st_ino;
}

int main(int argc, char **argv)
{
    const char *panel = NULL, *curve = NULL, *out = NULL;
    char *over[32];
    int n_over = 0, check = 0, quiet = 0, verbose = 0, cold = 0;
    for (int i = 1; i < argc; i++) {
        const char **opt = !strcmp(argv[i], "--curve") ? &curve
                           : !strcmp(argv[i], "-o")    ? &out : NULL;
        if (opt && i + 1 < argc) {
            if (*opt) {
                fprintf(stderr, "ffsweep: command line: %s given twice\n",
                        argv[i]);
                return ff_exit_status(FF_EINPUT);
            }
            *opt = argv[++i];
        } else if (!strcmp(argv[i], "-s") && i + 1 < argc) {
            if (n_over == 32) {
                fprintf(stderr, "ffsweep: command line: more than 32 -s\n");
                return ff_exit_status(FF_EINPUT);
            }
            over[n_over++] = argv[++i];
        } else if (!strcmp(argv[i], "--check")) check = 1;
        else if (!strcmp(argv[i], "--cold")) cold = 1;
        else if (!strcmp(argv[i], "-q")) quiet = 1;
        else if (!strcmp(argv[i], "-v")) verbose++;
        else if (argv[i][0] != '-' && !panel) panel = argv[i];
        else return ff_exit_status(usage());
    }
    if (!panel || !curve || (!out && !check)) return ff_exit_status(usage());
    if (out && !*out) {
        fprintf(stderr, "ffsweep: command line: -o: empty file name\n");
        return ff_exit_status(FF_EINPUT);
    }
    if (out && same_file(panel, out)) {
        fprintf(stderr, "ffsweep: command line: -o %s is the panel file\n", out);
        return ff_exit_status(FF_EINPUT);
    }
    static ff_sweep w;
    ff_scene base, s;
    ff_err err = {0, ""};
    int rc = ff_tmp_catch_signals(&err);
    if (rc) {
        fprintf(stderr, "ffsweep: %s\n", err.msg);
        return ff_exit_status(rc);
    }
    rc = ff_sweep_load(&w, &base, panel, &err);
    if (!rc && cold) w.start_cold = 1;
    int k = rc ? -1 : ff_sweep_curve(&w, curve);
    if (!rc && k < 0)
        rc = ff_err_set(&err, FF_EINPUT, "%s:0: no [curve %s]", panel, curve);
    const ff_curve *cv = k >= 0 ? &w.curves[k] : NULL;
    /* every point of every curve, with the command line's overrides,
     * before anything is computed */
    if (!rc) rc = ff_sweep_validate(&w, &base, over, n_over, &err);
    if (!rc) rc = ff_sweep_curve_scene(cv, &base, over, n_over, &s, &err);
    /* refinement and searches continue from stored states: not for a swept
     * key that rebuilds the simulation at every point */
    if (!rc && ff_sweep_cold(&w) && (w.refine > 0 || w.optimum))
        rc = ff_err_set(&err, FF_EINPUT, "%s:0: sweep.refine / sweep.optimum: "
                        "%s is swept cold (every point remeshes); adaptive "
                        "sweeps need a continued one", panel, w.param);
    if (!rc && s.init == FF_INIT_FILE)
        rc = ff_err_set(&err, FF_EINPUT, "%s:0: time.init = %s: a sweep starts "
                        "from rest (restart one ffsim solve instead)", panel,
                        s.init_file);
    if (check) { /* everything checked, nothing to compute */
        ff_scene_free(&base);
        if (rc) fprintf(stderr, "ffsweep: %s\n", err.msg);
        return ff_exit_status(rc);
    }
    static sweep_run r;
    static ff_sweep w1;
    char name[400];
    const char *bn = strrchr(panel, '/');
    snprintf(name, sizeof name, "ffsweep %s %s", bn ? bn + 1 : panel, curve);
    r.w = r.grid = &w;
    r.cv = cv;
    r.verbose = verbose;
    ff_monitor_init(&r.mon, stderr, name, quiet);
    if (!rc) { /* the curve's numbers as its group records them */
        const char *q = w.param;
        r.nu = strcmp(q, "model.nu") ? s.nu : NAN;
        r.alpha = strcmp(q, "model.alpha") ? s.alpha : NAN;
        r.zeta = strcmp(q, "model.zeta") ? s.zeta : NAN;
        r.F0 = strcmp(q, "model.F0") && strcmp(q, "model.nu") ? ff_scene_F0(&s) : NAN;
        ff_monitor_sweep(&r.mon, w.n_values,
                         w.coarsen > 0 ? 1.0 / (w.coarsen * w.coarsen) : 0.0);
        rc = ff_ckpt_init(&r.ck, out, &s, &err);
    }
    if (!rc) rc = ff_h5_open(&r.h, out, &err);
    if (!rc) rc = ff_h5_write_scene(r.h, &s, &err);
    if (!rc) rc = ff_h5_write_provenance(r.h, argc, argv, &err);
    if (!rc) {
        char g[160];
        snprintf(g, sizeof g, "/%s/scene", cv->name);
        rc = ff_h5_copy(r.h, "/scene", g, &err);
        snprintf(g, sizeof g, "/%s/provenance", cv->name);
        if (!rc) rc = ff_h5_copy(r.h, "/provenance", g, &err);
    }
    /* a curve whose scene does not use the swept key (a reference law) is
     * one steady state: solved once, written at both ends of the sweep */
    r.constant = !rc && !ff_scene_uses(&s, w.param) && w.n_values > 1;
    w1 = w;
    if (r.constant) {
        w1.n_values = 1;
        w1.refine = 0;
        w1.optimum = 0;
        r.w = &w1;
        ff_monitor_sweep(&r.mon, 1, r.mon.coarse_guess);
    }
    r.fine = (pass){.w = r.w, .cv = cv, .base = &base, .over = over,
                    .n_over = n_over, .index = 0, .run = &r, .best_k = -1,
                    .best_snap = -1};
    if (!rc) rc = run_fine(&r.fine, r.mx, &err);
    if (!rc && cv->snap_best) rc = pass_best(&r.fine, &err);
    pass_free(&r.fine);
    r.fine_done = !rc;
    if (!rc) rc = run_checkpoint(&r, 1, &err);
    /* the coarse pass solves the points in curve order, by continuation */
    int n = r.fine.pts.n, perm[FF_ADAPT_MAX], orgi[FF_ADAPT_MAX];
    static double x[FF_ADAPT_MAX];
    curve_order(&r, perm);
    for (int j = 0; j < n; j++) {
        x[j] = r.fine.pts.x[perm[j]];
        orgi[j] = r.fine.pts.origin[perm[j]];
    }
    if (!rc && w.coarsen > 0) {
        r.coarse = (pass){.w = r.w, .cv = cv, .base = &base, .over = over,
                          .n_over = n_over, .coarsen = w.coarsen, .index = 1,
                          .run = &r, .best_k = -1, .best_snap = -1};
        ff_monitor_sweep(&r.mon, n, r.mon.coarse_guess);
        rc = pass_list(&r.coarse, x, orgi, n, &err);
        pass_free(&r.coarse);
    }
    ff_monitor_done(&r.mon);
    if (!rc) rc = write_curve(r.h, &r, &err);
    if (!rc) {
        rc = ff_h5_commit(r.h, &err);
        r.h = NULL;
    }
    if (!rc) rc = ff_xdmf_write(out, &err);
    if (!rc) ff_ckpt_remove(&r.ck);
    if (!rc) {
        int conv = 0;
        for (int j = 0; j < n; j++)
            conv += r.fine.res[C_CONV][perm[j]] &&
                    (!(w.coarsen > 0) || r.coarse.res[C_CONV][j]);
        ff_monitor_say(&r.mon, "%s: %d of %d points converged on %s", out, conv,
                       n, w.coarsen > 0 ? "both meshes" : "the mesh");
    }
    ff_h5_abort(r.h);
    ff_ckpt_release(&r.ck);
    if (!rc) rc = ff_tmp_std_streams(&err); /* a closed pipe: SIGPIPE ignored */
    if (rc) fprintf(stderr, "ffsweep: %s\n", err.msg);
    else if (r.reasons[0])
        fprintf(stderr, "ffsweep: %s: unconverged points:\n%s", out, r.reasons);
    ff_scene_free(&base);
    return ff_exit_status(rc);
}
