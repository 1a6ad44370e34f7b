/* ff_sweep: a figure panel's sweep.  A panel file is a scene (the keys
 * shared by all its points) plus
 *   [sweep]        param = section.key swept; values = v1 v2 ... or
 *                  logspace = log10(first) log10(last) count;
 *                  coarsen = mesh factor of the error-estimate solve
 *                  (> 1; 0: no coarse solve and no error estimate);
 *                  order = convergence order used to extrapolate it;
 *                  refine = fraction of the curve's ranges of log10 E and
 *                  of V above which a point is inserted between two
 *                  neighbours (0: no refinement, the default);
 *                  refine_min = smallest spacing refinement makes
 *                  (decades for logspace, else parameter units);
 *                  optimum = E and/or V: locate the interior maximum of E
 *                  and/or of |V| by Brent's method (none: the default);
 *                  optimum_tol = final bracket of that search (same units);
 *                  max_added = points refinement, and each search, may add
 *                  (ff_adapt.h for the algorithm)
 *   [curve NAME]   section.key = value overrides for one curve; label;
 *                  snapshots = values whose fields are written (at most
 *                  FF_SWEEP_MAX_SNAP), and/or the word best: the converged
 *                  point of largest E, and/or the word all: every value
 * Each curve is one continuation: every point starts from the previous
 * steady state. */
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
    char over[FF_SWEEP_MAX_OVER][128]; /* "section.key=value" */
    int n_over;
    double snap[FF_SWEEP_MAX_SNAP];
    int n_snap;
    int snap_best; /* also write the converged point of largest E */
    int snap_all;  /* write every point of the sweep (movies)     */
} ff_curve;

typedef struct {
    char param[64];                    /* "section.key"        */
    double values[FF_SWEEP_MAX_VALUES];
    int n_values;
    double coarsen;                    /* > 1, or 0: no estimate */
    double order;                      /* > 0                  */
    int log;                           /* values from logspace */
    double refine, refine_min;         /* ff_adapt_opts        */
    int optimum;                       /* bit 0: E, bit 1: |V| */
    double optimum_tol;
    int max_added;
    ff_curve curves[FF_SWEEP_MAX_CURVES];
    int n_curves;
} ff_sweep;

/* Read the panel file: the shared scene into s, the sweep into w. */
int ff_sweep_load(ff_sweep *w, ff_scene *s, const char *path, ff_err *err);

/* Index of curve `name`, or -1. */
int ff_sweep_curve(const ff_sweep *w, const char *name);

#endif
