/* ffsweep: one curve of a figure panel, steady states by continuation.
 *
 *   ffsweep PANEL.ini --curve NAME -o OUT.h5 [-s section.key=value]...
 *   ffsweep PANEL.ini --curve NAME --check [-s section.key=value]...
 *
 * Every point of every curve of the panel is checked (ff_sweep_validate)
 * before anything is computed; --check stops there.  Exit status as for
 * ffsim (ff_exit_status); SIGINT, SIGTERM and SIGHUP remove the temporary
 * output and exit 128 + N.
 * Runs the curve twice, on the panel's mesh and on a mesh coarsened by
 * sweep.coarsen, and estimates the discretisation error of V and E at every
 * point by Richardson extrapolation with sweep.order:
 *     err(Q) = |Q_h - Q_{c h}| / (c^p - 1).
 * sweep.coarsen = 0: only the panel's mesh, no estimate (V_err = E_err = 0,
 * V_coarse = E_coarse = NaN, wall_coarse = factorizations_coarse = 0).
 * A point that does not converge is kept, flagged (converged = 0) and its
 * reason written; the next point then starts cold from the rest state.
 * Output (one HDF5 file, group named after the curve):
 *   /NAME   attrs label, param, coarsen, order, reasons, nu, alpha, zeta,
 *           F0 (the curve's values; the swept one as at its last point);
 *           datasets value,
 *           V, E, V_coarse, E_coarse, V_err, E_err, converged, steps,
 *           rejected, iterations, factorizations, wall, res_rho, res_shape,
 *           res_V, origin (1-D, one entry per point: the grid in its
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
 *   /NAME/snap_K  fields of the fine solve at snapshot K (ff_snap.h): x,
 *           tri, bnd, v, rho, f_fr, eta_t (tangent friction coefficient),
 *           v0 (self-propulsion velocity, propelled law only); attrs
 *           value, index (in the curve), converged, t, V, E, Yc,
 *           rho_star, best (1 for the snapshot of largest E)
 *   /scene, /provenance as for ffsim. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "ff_adapt.h"
#include "ff_h5.h"
#include "ff_sim.h"
#include "ff_snap.h"
#include "ff_steady.h"
#include "ff_sweep.h"
#include "ff_tmp.h"

enum { C_V, C_E, C_CONV, C_STEPS, C_REJ, C_ITERS, C_FACT, C_WALL, C_RRHO,
       C_RSHAPE, C_RV, NCOL };
static const char *const col_names[NCOL] = {
    "V", "E", "converged", "steps", "rejected", "iterations", "factorizations",
    "wall", "res_rho", "res_shape", "res_V"};

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* Snapshot K of a curve: the fields (ff_snap.h) plus the swept value,
 * whether it converged and whether it is the curve's point of largest E
 * (its index in the sorted curve is written when the curve is complete). */
static int write_snapshot(ff_h5 *h, const char *curve, int k, double value,
                          int converged, int best, ff_sim *sim, ff_err *err)
{
    char g[160];
    snprintf(g, sizeof g, "%s/snap_%d", curve, k);
    FF_TRY(ff_snap_write(h, g, sim, err));
    FF_TRY(ff_h5_attr_real(h, g, "value", value, err));
    FF_TRY(ff_h5_attr_int(h, g, "converged", converged, err));
    return ff_h5_attr_real(h, g, "best", best, err);
}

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
    double res[NCOL][FF_ADAPT_MAX];
    ff_adapt_curve pts;
    int snap_of[FF_ADAPT_MAX]; /* snapshot number of point k, -1: none     */
    int n_snap;
    char *reasons;
    size_t rlen;
    const char *tag;
    ff_h5 *h;          /* snapshots are written when not NULL              */
    double t0;
    int tty, planned;
} pass;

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
    FF_TRY(pass_start(p, x, from, err));
    ff_steady_report rep;
    FF_TRY(ff_steady_solve(&p->sim, &rep, err));
    ff_sim *sim = &p->sim;
    double row[NCOL] = {sim->diag.V, sim->diag.E, rep.converged, rep.steps,
                        rep.rejected, rep.iters, rep.factorizations, rep.wall,
                        rep.res_rho, rep.res_shape, rep.res_V};
    for (int c = 0; c < NCOL; c++) p->res[c][k] = row[c];
    if (!rep.converged) {
        size_t n = strlen(p->reasons);
        snprintf(p->reasons + n, p->rlen - n, "%.8s %.63s = %g: %.255s\n", p->tag,
                 w->param, x, rep.reason);
    }
    FF_TRY(pass_store(p, k, err));
    p->last = k;
    const ff_curve *cv = p->cv;
    int want = p->h && cv->snap_all;
    for (int j = 0; p->h && j < cv->n_snap; j++)
        want |= fabs(cv->snap[j] - x) <= 1e-9 * fabs(cv->snap[j]);
    p->snap_of[k] = -1;
    if (want) {
        p->snap_of[k] = p->n_snap;
        FF_TRY(write_snapshot(p->h, cv->name, p->n_snap++, x, rep.converged, 0,
                              sim, err));
    }
    if (p->tty) {
        double el = now() - p->t0;
        fprintf(stderr, "\rffsweep %s %s: %d points (%d planned), %.0f s   ",
                cv->name, p->tag, k + 1, p->planned, el);
    }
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
    p->snap_of[b] = p->n_snap; /* the index attribute below */
    FF_TRY(write_snapshot(p->h, p->cv->name, p->n_snap++, p->pts.x[b], 1, 1,
                          &p->sim, err));
    return FF_OK;
}

/* The fine pass: the grid, then refinement and the searches for maxima
 * the sweep asks for (ff_adapt.h); mx[0], mx[1]: maxima of E and |V|. */
static int run_fine(pass *p, ff_adapt_max mx[2], ff_err *err)
{
    const ff_sweep *w = p->w;
    p->planned = w->n_values;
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
                    "[-s section.key=value]...\n"
                    "       ffsweep PANEL.ini --curve NAME --check "
                    "[-s section.key=value]...\n"
                    "  --check  only check the panel: every point of every "
                    "curve (exit 0 or 2)\n");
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
    int n_over = 0, check = 0;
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
        else if (argv[i][0] != '-' && !panel) panel = argv[i];
        else return ff_exit_status(usage());
    }
    if (!panel || !curve || (!out && !check)) return ff_exit_status(usage());
    if (out && same_file(panel, out)) {
        fprintf(stderr, "ffsweep: command line: -o %s is the panel file\n", out);
        return ff_exit_status(FF_EINPUT);
    }
    static ff_sweep w;
    ff_scene base, s, last;
    ff_err err = {0, ""};
    int rc = ff_tmp_catch_signals(&err);
    if (rc) {
        fprintf(stderr, "ffsweep: %s\n", err.msg);
        return ff_exit_status(rc);
    }
    rc = ff_sweep_load(&w, &base, panel, &err);
    int k = rc ? -1 : ff_sweep_curve(&w, curve);
    if (!rc && k < 0)
        rc = ff_err_set(&err, FF_EINPUT, "%s:0: no [curve %s]", panel, curve);
    const ff_curve *cv = k >= 0 ? &w.curves[k] : NULL;
    /* every point of every curve, with the command line's overrides,
     * before anything is computed */
    if (!rc) rc = ff_sweep_validate(&w, &base, over, n_over, &err);
    if (!rc) rc = ff_sweep_curve_scene(cv, &base, over, n_over, &s, &err);
    if (!rc) /* the curve's model numbers as at its last point */
        rc = ff_sweep_point(&w, cv, &base, over, n_over, w.n_values - 1, 0,
                            &last, &err);
    /* refinement and searches continue from stored states: not for a swept
     * key that rebuilds the simulation at every point */
    if (!rc && ff_sweep_cold(&w) && (w.refine > 0 || w.optimum))
        rc = ff_err_set(&err, FF_EINPUT, "%s:0: sweep.refine / sweep.optimum: "
                        "%s is swept cold (every point remeshes); adaptive "
                        "sweeps need a continued one", panel, w.param);
    if (check) { /* everything checked, nothing to compute */
        ff_scene_free(&base);
        if (rc) fprintf(stderr, "ffsweep: %s\n", err.msg);
        return ff_exit_status(rc);
    }
    ff_h5 *h = NULL;
    static pass fine, coarse;
    static char reasons[16384];
    ff_adapt_max mx[2] = {{0}, {0}};
    fine = (pass){.w = &w, .cv = cv, .base = &base, .over = over, .n_over = n_over,
                  .reasons = reasons, .rlen = sizeof reasons, .tag = "fine",
                  .t0 = now(), .tty = isatty(2)};
    if (!rc) rc = ff_h5_open(&h, out, &err);
    if (!rc) rc = ff_h5_write_scene(h, &s, &err);
    if (!rc) rc = ff_h5_write_provenance(h, argc, argv, &err);
    fine.h = h;
    /* a curve whose scene does not use the swept key (a reference law) is
     * one steady state: solved once, written at both ends of the sweep */
    static ff_sweep w1;
    int constant = !rc && !ff_scene_uses(&s, w.param) && w.n_values > 1;
    w1 = w;
    if (constant) {
        w1.n_values = 1;
        w1.refine = 0;
        w1.optimum = 0;
        fine.w = &w1;
    }
    if (!rc) rc = run_fine(&fine, mx, &err);
    if (!rc && cv->snap_best) rc = pass_best(&fine, &err);
    if (fine.tty) fprintf(stderr, "\n");
    pass_free(&fine);
    /* the points in order; the coarse pass solves them in that order by
     * continuation */
    int n = fine.pts.n, perm[FF_ADAPT_MAX], rank[FF_ADAPT_MAX + 1];
    static double x[FF_ADAPT_MAX], org[FF_ADAPT_MAX];
    int orgi[FF_ADAPT_MAX];
    /* the grid's own order when nothing was inserted, else increasing
     * (decreasing for a decreasing grid) */
    ff_adapt_order(&fine.pts, perm);
    if (n == fine.w->n_values)
        for (int j = 0; j < n; j++) perm[j] = j;
    else if (w.n_values > 1 && w.values[0] > w.values[w.n_values - 1])
        for (int a = 0, b = n - 1; a < b; a++, b--) {
            int t = perm[a]; perm[a] = perm[b]; perm[b] = t;
        }
    for (int j = 0; j < n; j++) {
        x[j] = fine.pts.x[perm[j]];
        orgi[j] = fine.pts.origin[perm[j]];
        org[j] = orgi[j];
        rank[perm[j]] = j;
    }
    if (!rc && w.coarsen > 0) {
        coarse = (pass){.w = &w, .cv = cv, .base = &base, .over = over,
                        .n_over = n_over, .coarsen = w.coarsen, .reasons = reasons,
                        .rlen = sizeof reasons, .tag = "coarse", .t0 = now(),
                        .tty = isatty(2), .planned = n};
        if (constant) coarse.w = &w1;
        rc = pass_list(&coarse, x, orgi, n, &err);
        if (coarse.tty) fprintf(stderr, "\n");
        pass_free(&coarse);
    }
    if (!rc) {
        double f = pow(w.coarsen, w.order) - 1.0;
        static double col[NCOL][FF_ADAPT_MAX], Vc[FF_ADAPT_MAX], Ec[FF_ADAPT_MAX];
        static double wc[FF_ADAPT_MAX], fc[FF_ADAPT_MAX];
        static double Verr[FF_ADAPT_MAX], Eerr[FF_ADAPT_MAX];
        for (int j = 0; j < n; j++) {
            for (int c = 0; c < NCOL; c++) col[c][j] = fine.res[c][perm[j]];
            if (w.coarsen > 0) {
                Vc[j] = coarse.res[C_V][j];
                Ec[j] = coarse.res[C_E][j];
                wc[j] = coarse.res[C_WALL][j];
                fc[j] = coarse.res[C_FACT][j];
                Verr[j] = fabs(col[C_V][j] - Vc[j]) / f;
                Eerr[j] = fabs(col[C_E][j] - Ec[j]) / f;
                col[C_CONV][j] = col[C_CONV][j] && coarse.res[C_CONV][j];
            } else { /* no estimate */
                Vc[j] = Ec[j] = NAN;
                wc[j] = fc[j] = Verr[j] = Eerr[j] = 0;
            }
        }
        if (constant) { /* the same state at the last value */
            x[1] = w.values[w.n_values - 1];
            for (int c = 0; c < NCOL; c++) col[c][1] = col[c][0];
            Vc[1] = Vc[0]; Ec[1] = Ec[0]; wc[1] = fc[1] = 0;
            Verr[1] = Verr[0]; Eerr[1] = Eerr[0];
            org[0] = org[1] = 3;
            n = 2;
        }
        const char *g = cv->name;
        rc = ff_h5_write_array(h, g, "value", x, n, 1, &err);
        for (int c = 0; !rc && c < NCOL; c++)
            rc = ff_h5_write_array(h, g, col_names[c], col[c], n, 1, &err);
        if (!rc) rc = ff_h5_write_array(h, g, "origin", org, n, 1, &err);
        if (!rc) rc = ff_h5_write_array(h, g, "V_coarse", Vc, n, 1, &err);
        if (!rc) rc = ff_h5_write_array(h, g, "E_coarse", Ec, n, 1, &err);
        if (!rc) rc = ff_h5_write_array(h, g, "V_err", Verr, n, 1, &err);
        if (!rc) rc = ff_h5_write_array(h, g, "E_err", Eerr, n, 1, &err);
        if (!rc) rc = ff_h5_write_array(h, g, "wall_coarse", wc, n, 1, &err);
        if (!rc) rc = ff_h5_write_array(h, g, "factorizations_coarse", fc, n, 1, &err);
        /* snapshots: their place in the sorted curve */
        for (int k = 0; !rc && k < n; k++) {
            if (fine.snap_of[k] < 0) continue;
            char sg[160];
            snprintf(sg, sizeof sg, "%s/snap_%d", g, fine.snap_of[k]);
            rc = ff_h5_attr_int(h, sg, "index", rank[k], &err);
        }
        /* the located maxima, with the estimate at their point */
        for (int which = 0; !rc && which < 2; which++) {
            if (!mx[which].found) continue;
            char og[160];
            snprintf(og, sizeof og, "%s/optimum_%s", g, which ? "V" : "E");
            int j = rank[mx[which].index];
            const char *an[] = {"value", "value_lo", "value_hi", "V", "E", "V_err",
                                "E_err"};
            double av[] = {mx[which].x, mx[which].x_lo, mx[which].x_hi, col[C_V][j],
                           col[C_E][j], Verr[j], Eerr[j]};
            for (int a = 0; !rc && a < 7; a++) rc = ff_h5_attr_real(h, og, an[a], av[a], &err);
            if (!rc) rc = ff_h5_attr_int(h, og, "index", j, &err);
            if (!rc) rc = ff_h5_attr_int(h, og, "evaluations", mx[which].evaluations, &err);
            if (!rc) rc = ff_h5_attr_int(h, og, "bracketed", mx[which].converged, &err);
            if (!rc) rc = ff_h5_attr_int(h, og, "converged", (int)col[C_CONV][j], &err);
        }
        if (!rc) rc = ff_h5_attr_str(h, g, "label", cv->label, &err);
        /* the curve's model numbers (the swept one as at its last point) */
        if (!rc) rc = ff_h5_attr_real(h, g, "nu", last.nu, &err);
        if (!rc) rc = ff_h5_attr_real(h, g, "alpha", last.alpha, &err);
        if (!rc) rc = ff_h5_attr_real(h, g, "zeta", last.zeta, &err);
        if (!rc) rc = ff_h5_attr_real(h, g, "F0", ff_scene_F0(&last), &err);
        if (!rc) rc = ff_h5_attr_str(h, g, "param", w.param, &err);
        if (!rc) rc = ff_h5_attr_real(h, g, "coarsen", w.coarsen, &err);
        if (!rc) rc = ff_h5_attr_real(h, g, "order", w.order, &err);
        if (!rc) rc = ff_h5_attr_str(h, g, "reasons", reasons, &err);
        for (int o = 0; !rc && o < cv->n_over; o++) {
            char name[32];
            snprintf(name, sizeof name, "override_%d", o);
            rc = ff_h5_attr_str(h, g, name, cv->over[o], &err);
        }
    }
    if (!rc) {
        rc = ff_h5_commit(h, &err);
        h = NULL;
    }
    ff_h5_abort(h);
    if (rc) fprintf(stderr, "ffsweep: %s\n", err.msg);
    else if (reasons[0]) fprintf(stderr, "ffsweep: %s: unconverged points:\n%s", out, reasons);
    ff_scene_free(&base);
    return ff_exit_status(rc);
}
