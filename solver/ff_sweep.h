/* ff_sweep: a figure panel's sweep.  A panel file is a scene (the keys
 * shared by all its points) plus
 *   [sweep]        param = section.key swept; values = v1 v2 ... or
 *                  logspace = log10(first) log10(last) count;
 *                  coarsen = mesh factor of the error-estimate solve
 *                  (> 1; 0: no coarse solve and no error estimate);
 *                  order = convergence order used to extrapolate it;
 *                  err_floor = relative floor of the estimate (>= 0, 0
 *                  the default): err(Q) >= err_floor |Q|, the irregular
 *                  part of the error that the unstructured meshes show
 *                  (figures/orders.py rule);
 *                  refine = fraction of the curve's ranges of log10 E and
 *                  of V above which a point is inserted between two
 *                  neighbours (0: no refinement, the default);
 *                  refine_min = smallest spacing refinement makes
 *                  (decades for logspace, else parameter units);
 *                  optimum = E and/or V: locate the interior maximum of E
 *                  and/or of |V| by Brent's method (none: the default);
 *                  optimum_tol = final bracket of that search (same units);
 *                  max_added = points refinement, and each search, may add
 *                  (ff_adapt.h for the algorithm);
 *                  start = continue (the default) or cold: every point
 *                  from its own mesh and rest state (ff_sweep_cold)
 *   [curve NAME]   section.key = value overrides for one curve; label;
 *                  order = the convergence order of this curve's error
 *                  estimate, where it differs from sweep.order;
 *                  err_floor = this curve's floor, where it differs from
 *                  sweep.err_floor;
 *                  snapshots = values whose fields are written (at most
 *                  FF_SWEEP_MAX_SNAP), and/or the word best: the converged
 *                  point of largest E, and/or the word all: every value
 * Each curve is one continuation: every point starts from the previous
 * steady state, unless the swept key is structural (ff_sweep_cold): a
 * mesh key, for one, remeshes and starts every point from rest. */
#ifndef FF_SWEEP_H
#define FF_SWEEP_H

#include "ff_scene.h"

#define FF_SWEEP_MAX_VALUES 128
#define FF_SWEEP_MAX_CURVES 32
#define FF_SWEEP_MAX_OVER 16
#define FF_SWEEP_MAX_SNAP 8

typedef struct {
    char name[64];
    char label[128];
    char over[FF_SWEEP_MAX_OVER][256]; /* "section.key=value" (a whole
                                          scene line always fits)     */
    int over_line[FF_SWEEP_MAX_OVER];  /* its line in the panel file */
    int n_over;
    double snap[FF_SWEEP_MAX_SNAP];
    int n_snap;
    int snap_best; /* also write the converged point of largest E */
    int snap_all;  /* write every point of the sweep (movies)     */
    double order;  /* order of its error estimate; 0: sweep.order */
    double err_floor; /* floor of its estimate; < 0: sweep.err_floor */
} ff_curve;

typedef struct {
    char param[64];                    /* "section.key"        */
    int param_line, values_line;       /* lines in the panel file */
    double values[FF_SWEEP_MAX_VALUES];
    int n_values;
    double coarsen;                    /* > 1, or 0: no estimate */
    int coarsen_line;
    double order;                      /* > 0                  */
    double err_floor;                  /* >= 0, relative       */
    int log;                           /* values from logspace */
    double refine, refine_min;         /* ff_adapt_opts        */
    int optimum;                       /* bit 0: E, bit 1: |V| */
    double optimum_tol;
    int max_added;
    int start_cold;                    /* sweep.start = cold    */
    ff_curve curves[FF_SWEEP_MAX_CURVES];
    int n_curves;
} ff_sweep;

/* Read the panel file: the shared scene into s, the sweep into w. */
int ff_sweep_load(ff_sweep *w, ff_scene *s, const char *path, ff_err *err);

/* Index of curve `name`, or -1. */
int ff_sweep_curve(const ff_sweep *w, const char *name);

/* The scene of curve cv without its swept key: the panel's scene, the
 * curve's overrides, then the command line's (over[n_over]), in steady
 * mode; each key range-checked, the cross-key rules only per point (the
 * swept value may be what makes them hold).  out shares base's text: free
 * only base. */
int ff_sweep_curve_scene(const ff_curve *cv, const ff_scene *base,
                         char **over, int n_over, ff_scene *out, ff_err *err);

/* The scene of point i of a curve: the curve scene (above) with the swept
 * key set to values[i], checked; with coarsen > 0 the mesh sizes h and
 * h_edge of that point are multiplied by coarsen (the error-estimate
 * solve).  Errors name the panel file, the line of the value at fault and
 * the key, and say which point of which curve. */
int ff_sweep_point(const ff_sweep *w, const ff_curve *cv, const ff_scene *base,
                   char **over, int n_over, int i, double coarsen,
                   ff_scene *out, ff_err *err);

/* The same at any value of the swept key (i: its index in values, or -1
 * for a point the adaptive sweep inserted, for the messages). */
int ff_sweep_point_at(const ff_sweep *w, const ff_curve *cv, const ff_scene *base,
                      char **over, int n_over, double value, int i, double coarsen,
                      ff_scene *out, ff_err *err);

/* Every point of every curve, fine and coarse, through ff_sweep_point:
 * the whole panel is checked before anything is computed. */
int ff_sweep_validate(const ff_sweep *w, const ff_scene *base, char **over,
                      int n_over, ff_err *err);

/* 1 when the swept key changes what ff_sim_init builds (the mesh, the
 * solver, the initial state, any choice or integer key), or when the panel
 * asks for it (sweep.start = cold): each point then
 * starts cold from its own mesh and rest state instead of continuing from
 * the previous point. */
int ff_sweep_cold(const ff_sweep *w);

#endif
