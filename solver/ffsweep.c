/* ffsweep: one curve of a figure panel, steady states by continuation.
 *
 *   ffsweep PANEL.ini --curve NAME -o OUT.h5 [-s section.key=value]...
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
#include <time.h>
#include <unistd.h>

#include "ff_h5.h"
#include "ff_sim.h"
#include "ff_snap.h"
#include "ff_steady.h"
#include "ff_sweep.h"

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

/* Steady states along the curve; res[NCOL][n] filled; snapshots written
 * when h is not NULL. */
static int run_curve(ff_scene *s, const ff_sweep *w, const ff_curve *cv,
                     double res[NCOL][FF_SWEEP_MAX_VALUES], char *reasons,
                     size_t rlen, ff_h5 *h, const char *tag, ff_err *err)
{
    ff_sim sim;
    int live = 0, snap = 0;
    best_state best = {-1, -HUGE_VAL, NULL, NULL, NULL};
    double t0 = now();
    int tty = isatty(2);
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
        ff_steady_report rep;
        int rc = ff_steady_solve(&sim, &rep, err);
        if (rc) {
            ff_sim_free(&sim);
            return rc;
        }
        double row[NCOL] = {sim.diag.V, sim.diag.E, rep.converged, rep.steps,
                            rep.rejected, rep.iters, rep.factorizations, rep.wall,
                            rep.res_rho, rep.res_shape, rep.res_V};
        for (int c = 0; c < NCOL; c++) res[c][i] = row[c];
        if (!rep.converged) {
            size_t n = strlen(reasons);
            snprintf(reasons + n, rlen - n, "%s %s = %g: %s\n", tag, w->param,
                     w->values[i], rep.reason);
        }
        int want = h && cv->snap_all;
        for (int k = 0; h && k < cv->n_snap; k++)
            want |= fabs(cv->snap[k] - w->values[i]) <= 1e-9 * fabs(cv->snap[k]);
        if (want)
            FF_TRY(write_snapshot(h, cv->name, snap++, i, w->values[i],
                                  rep.converged, 0, &sim, err));
        if (h && cv->snap_best && rep.converged && sim.diag.E > best.E)
            FF_TRY(best_keep(&best, &sim, i, err));
        if (tty) {
            double el = now() - t0;
            fprintf(stderr, "\rffsweep %s %s: %d/%d points, %.0f s elapsed, "
                    "~%.0f s left   ", cv->name, tag, i + 1, w->n_values, el,
                    el / (i + 1) * (w->n_values - i - 1));
        }
        if (!rep.converged) { /* restart the next point from rest */
            ff_sim_free(&sim);
            live = 0;
        }
    }
    if (tty) fprintf(stderr, "\n");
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
            rc = write_snapshot(h, cv->name, snap++, best.i, w->values[best.i],
                                1, 1, &sim, err);
        }
    }
    free(best.x);
    if (live) ff_sim_free(&sim);
    return rc;
}

static int usage(void)
{
    fprintf(stderr, "usage: ffsweep PANEL.ini --curve NAME -o OUT.h5 "
                    "[-s section.key=value]...\n");
    return FF_EINPUT;
}

int main(int argc, char **argv)
{
    const char *panel = NULL, *curve = NULL, *out = NULL;
    char *over[32];
    int n_over = 0;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--curve") && i + 1 < argc) curve = argv[++i];
        else if (!strcmp(argv[i], "-o") && i + 1 < argc) out = argv[++i];
        else if (!strcmp(argv[i], "-s") && i + 1 < argc && n_over < 32)
            over[n_over++] = argv[++i];
        else if (argv[i][0] != '-' && !panel) panel = argv[i];
        else return usage();
    }
    if (!panel || !curve || !out) return usage();
    static ff_sweep w;
    ff_scene s;
    ff_err err = {0, ""};
    int rc = ff_sweep_load(&w, &s, panel, &err);
    int k = rc ? -1 : ff_sweep_curve(&w, curve);
    if (!rc && k < 0)
        rc = ff_err_set(&err, FF_EINPUT, "%s: no [curve %s]", panel, curve);
    const ff_curve *cv = k >= 0 ? &w.curves[k] : NULL;
    for (int o = 0; !rc && o < cv->n_over; o++) rc = ff_scene_set(&s, cv->over[o], &err);
    for (int o = 0; !rc && o < n_over; o++) rc = ff_scene_set(&s, over[o], &err);
    if (!rc && s.mode != FF_MODE_STEADY) rc = ff_scene_set(&s, "time.mode=steady", &err);
    ff_h5 *h = NULL;
    static double fine[NCOL][FF_SWEEP_MAX_VALUES], coarse[NCOL][FF_SWEEP_MAX_VALUES];
    static char reasons[16384];
    if (!rc) rc = ff_h5_open(&h, out, &err);
    if (!rc) rc = ff_h5_write_scene(h, &s, &err);
    if (!rc) rc = ff_h5_write_provenance(h, argc, argv, &err);
    if (!rc) rc = run_curve(&s, &w, cv, fine, reasons, sizeof reasons, h, "fine", &err);
    if (!rc && w.coarsen > 0) {
        ff_scene sc = s;
        char buf[64];
        snprintf(buf, sizeof buf, "mesh.h=%.17g", s.h * w.coarsen);
        rc = ff_scene_set(&sc, buf, &err);
        snprintf(buf, sizeof buf, "mesh.h_edge=%.17g", s.h_edge * w.coarsen);
        if (!rc) rc = ff_scene_set(&sc, buf, &err);
        if (!rc) rc = run_curve(&sc, &w, cv, coarse, reasons, sizeof reasons, NULL,
                                "coarse", &err);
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
        /* the curve's model numbers (before the sweep set its parameter) */
        if (!rc) rc = ff_h5_attr_real(h, g, "nu", s.nu, &err);
        if (!rc) rc = ff_h5_attr_real(h, g, "alpha", s.alpha, &err);
        if (!rc) rc = ff_h5_attr_real(h, g, "zeta", s.zeta, &err);
        if (!rc) rc = ff_h5_attr_real(h, g, "F0", ff_scene_F0(&s), &err);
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
    ff_scene_free(&s);
    return rc;
}
