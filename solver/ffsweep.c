/* ffsweep: one curve of a figure panel, steady states by continuation.
 *
 *   ffsweep PANEL.ini --curve NAME -o OUT.h5 [-s section.key=value]...
 *   ffsweep PANEL.ini --curve NAME --check [-s section.key=value]...
 *
 * Every point of every curve of the panel is checked (ff_sweep_validate)
 * before anything is computed; --check stops there.  Exit status as for
 * ffsim (ff_exit_status); SIGINT, SIGTERM and SIGHUP remove the temporary
 * output and exit 128 + N.
 *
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
 *           res_V (1-D, one entry per value)
 *   /NAME/snap_K  fields of the fine solve at snapshot K (ff_snap.h): x,
 *           tri, bnd, v, rho, f_fr, eta_t (tangent friction coefficient),
 *           v0 (self-propulsion velocity, propelled law only); attrs
 *           value, index (in the sweep), converged, t, V, E, Yc,
 *           rho_star, best (1 for the snapshot of largest E)
 *   /scene, /provenance as for ffsim. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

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

/* Snapshot K of a curve: the fields (ff_snap.h) plus the swept value, its
 * index i in the sweep, whether it converged and whether it is the curve's
 * point of largest E. */
static int write_snapshot(ff_h5 *h, const char *curve, int k, int i,
                          double value, int converged, int best, ff_sim *sim,
                          ff_err *err)
{
    char g[160];
    snprintf(g, sizeof g, "%s/snap_%d", curve, k);
    FF_TRY(ff_snap_write(h, g, sim, err));
    FF_TRY(ff_h5_attr_real(h, g, "value", value, err));
    FF_TRY(ff_h5_attr_int(h, g, "index", i, err));
    FF_TRY(ff_h5_attr_int(h, g, "converged", converged, err));
    return ff_h5_attr_real(h, g, "best", best, err);
}

/* The converged state of largest E met so far along a curve. */
typedef struct {
    int i;          /* its index in the sweep, -1: none yet */
    double E;
    long nn;        /* nodes of its mesh */
    double *x, *v, *rho;
} best_state;

static int best_keep(best_state *b, const ff_sim *sim, int i, ff_err *err)
{
    size_t nn = (size_t)sim->mesh.nn;
    if (b->x && (long)nn != b->nn) { /* a cold sweep: another mesh */
        free(b->x);
        b->x = NULL;
    }
    if (!b->x) {
        b->nn = (long)nn;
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

/* What one run along a curve needs: the sweep, the curve, the panel's
 * scene and the command line's overrides, and the mesh factor (0: the
 * panel's mesh, else sweep.coarsen). */
typedef struct {
    const ff_sweep *w;
    const ff_curve *cv;
    const ff_scene *base;
    char **over;
    int n_over;
    double coarsen;
    const char *tag; /* "fine" or "coarse", for messages */
} curve_run;

/* The live simulation of a curve: sim->scene points at cur, the scene of
 * the point being solved. */
typedef struct {
    ff_scene cur;
    ff_sim sim;
    int live;
} curve_state;

/* Makes st the state for point i: a warm continuation from the previous
 * steady state (ff_sim_update_model) or, when there is none or the swept
 * key is structural (ff_sweep_cold), a cold start: new mesh, rest state. */
static int point_start(const curve_run *r, curve_state *st, int i, ff_err *err)
{
    FF_TRY(ff_sweep_point(r->w, r->cv, r->base, r->over, r->n_over, i,
                          r->coarsen, &st->cur, err));
    if (st->live && ff_sweep_cold(r->w)) {
        ff_sim_free(&st->sim);
        st->live = 0;
    }
    if (st->live) return ff_sim_update_model(&st->sim, err);
    FF_TRY(ff_sim_init(&st->sim, &st->cur, err)); /* frees itself on failure */
    st->live = 1;
    return FF_OK;
}

/* The kept state of largest E back into a live sim (started for its point,
 * so on its mesh) and written as the curve's best snapshot. */
static int write_best(const curve_run *r, curve_state *st, const best_state *b,
                      int snap, ff_h5 *h, ff_err *err)
{
    FF_TRY(point_start(r, st, b->i, err));
    ff_sim *sim = &st->sim;
    size_t nn = (size_t)sim->mesh.nn;
    if ((long)nn != b->nn)
        return ff_err_set(err, FF_ENUM, "%s: best snapshot: the mesh of point "
                          "%d has %ld nodes, the kept state %ld", r->cv->name,
                          b->i + 1, (long)nn, b->nn);
    memcpy(sim->mesh.x, b->x, 2 * nn * sizeof(double));
    memcpy(sim->v, b->v, 2 * nn * sizeof(double));
    memcpy(sim->rho, b->rho, nn * sizeof(double));
    ff_coupled_recentre(sim);
    ff_diag_compute(sim, sim->rho, 0.0);
    return write_snapshot(h, r->cv->name, snap, b->i, r->w->values[b->i], 1, 1,
                          sim, err);
}

/* Steady states along the curve; res[NCOL][n] filled; snapshots written
 * when h is not NULL.  Every exit frees the simulation and the kept best
 * state. */
static int run_curve(const curve_run *r, double res[NCOL][FF_SWEEP_MAX_VALUES],
                     char *reasons, size_t rlen, ff_h5 *h, ff_err *err)
{
    const ff_sweep *w = r->w;
    const ff_curve *cv = r->cv;
    curve_state st;
    st.live = 0;
    int snap = 0, rc = FF_OK;
    best_state best = {-1, -HUGE_VAL, 0, NULL, NULL, NULL};
    double t0 = now();
    int tty = isatty(2);
    for (int i = 0; !rc && i < w->n_values; i++) {
        ff_steady_report rep;
        rc = point_start(r, &st, i, err);
        if (!rc) rc = ff_steady_solve(&st.sim, &rep, err);
        if (rc) break;
        ff_sim *sim = &st.sim;
        double row[NCOL] = {sim->diag.V, sim->diag.E, rep.converged, rep.steps,
                            rep.rejected, rep.iters, rep.factorizations, rep.wall,
                            rep.res_rho, rep.res_shape, rep.res_V};
        for (int c = 0; c < NCOL; c++) res[c][i] = row[c];
        if (!rep.converged) {
            size_t n = strlen(reasons);
            snprintf(reasons + n, rlen - n, "%.8s %.63s = %g: %.255s\n", r->tag, w->param,
                     w->values[i], rep.reason);
        }
        int want = h && cv->snap_all;
        for (int k = 0; h && k < cv->n_snap; k++)
            want |= fabs(cv->snap[k] - w->values[i]) <= 1e-9 * fabs(cv->snap[k]);
        if (want)
            rc = write_snapshot(h, cv->name, snap++, i, w->values[i],
                                rep.converged, 0, sim, err);
        if (!rc && h && cv->snap_best && rep.converged && sim->diag.E > best.E)
            rc = best_keep(&best, sim, i, err);
        if (tty) {
            double el = now() - t0;
            fprintf(stderr, "\rffsweep %s %s: %d/%d points, %.0f s elapsed, "
                    "~%.0f s left   ", cv->name, r->tag, i + 1, w->n_values, el,
                    el / (i + 1) * (w->n_values - i - 1));
        }
        if (!rep.converged) { /* restart the next point from rest */
            ff_sim_free(sim);
            st.live = 0;
        }
    }
    if (tty) fprintf(stderr, "\n");
    if (!rc && best.i >= 0) rc = write_best(r, &st, &best, snap++, h, err);
    free(best.x);
    if (st.live) ff_sim_free(&st.sim);
    return rc;
}

/* The panel file and the output must differ (-o PANEL would replace it). */
static int same_file(const char *a, const char *b)
{
    struct stat sa, sb;
    return stat(a, &sa) == 0 && stat(b, &sb) == 0 && sa.st_dev == sb.st_dev &&
           sa.st_ino == sb.st_ino;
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
    if (check) { /* everything checked, nothing to compute */
        ff_scene_free(&base);
        if (rc) fprintf(stderr, "ffsweep: %s\n", err.msg);
        return ff_exit_status(rc);
    }
    ff_h5 *h = NULL;
    static double fine[NCOL][FF_SWEEP_MAX_VALUES], coarse[NCOL][FF_SWEEP_MAX_VALUES];
    static char reasons[16384];
    curve_run run = {&w, cv, &base, over, n_over, 0, "fine"};
    if (!rc) rc = ff_h5_open(&h, out, &err);
    if (!rc) rc = ff_h5_write_scene(h, &s, &err);
    if (!rc) rc = ff_h5_write_provenance(h, argc, argv, &err);
    if (!rc) rc = run_curve(&run, fine, reasons, sizeof reasons, h, &err);
    if (!rc && w.coarsen > 0) {
        run.coarsen = w.coarsen;
        run.tag = "coarse";
        rc = run_curve(&run, coarse, reasons, sizeof reasons, NULL, &err);
    }
    if (!rc) {
        int n = w.n_values;
        double f = pow(w.coarsen, w.order) - 1.0;
        double Verr[FF_SWEEP_MAX_VALUES], Eerr[FF_SWEEP_MAX_VALUES];
        for (int i = 0; i < n && w.coarsen > 0; i++) {
            Verr[i] = fabs(fine[C_V][i] - coarse[C_V][i]) / f;
            Eerr[i] = fabs(fine[C_E][i] - coarse[C_E][i]) / f;
            fine[C_CONV][i] = fine[C_CONV][i] && coarse[C_CONV][i];
        }
        for (int i = 0; i < n && !(w.coarsen > 0); i++) { /* no estimate */
            Verr[i] = Eerr[i] = 0;
            coarse[C_V][i] = coarse[C_E][i] = NAN;
            coarse[C_WALL][i] = coarse[C_FACT][i] = 0;
        }
        const char *g = cv->name;
        rc = ff_h5_write_array(h, g, "value", w.values, n, 1, &err);
        for (int c = 0; !rc && c < NCOL; c++)
            rc = ff_h5_write_array(h, g, col_names[c], fine[c], n, 1, &err);
        if (!rc) rc = ff_h5_write_array(h, g, "V_coarse", coarse[C_V], n, 1, &err);
        if (!rc) rc = ff_h5_write_array(h, g, "E_coarse", coarse[C_E], n, 1, &err);
        if (!rc) rc = ff_h5_write_array(h, g, "V_err", Verr, n, 1, &err);
        if (!rc) rc = ff_h5_write_array(h, g, "E_err", Eerr, n, 1, &err);
        if (!rc) rc = ff_h5_write_array(h, g, "wall_coarse", coarse[C_WALL], n, 1, &err);
        if (!rc) rc = ff_h5_write_array(h, g, "factorizations_coarse",
                                        coarse[C_FACT], n, 1, &err);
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
