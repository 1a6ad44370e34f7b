/* ff_adapt: adaptive refinement of a one-parameter curve and location of
 * its interior maxima, independent of what a point costs.
 *
 * A curve is a set of points (parameter x, V, E, converged), kept in the
 * order they were solved; u(x) = log10 x for a log-spaced sweep, x
 * otherwise, is the coordinate in which spacing is measured.
 *
 * Refinement: while two neighbours (in x) are both converged, more than
 * 2 min_step apart in u, and differ in log10 E by more than refine times
 * the range of log10 E over the curve, or in V by more than refine times
 * max |V| over the curve, a point is solved at the midpoint in u (the
 * widest such pair first), continued from the left one.  The curve is then
 * resolved to a fraction refine of its ranges wherever the spacing allows.
 *
 * Maxima: each interior maximum of E (or of |V|) over the converged points
 * (a point above both its converged neighbours) is bracketed by them and
 * located by Brent's method (gsl_min_fminimizer_brent) on -log E(u) (or
 * -log |V|), every evaluation continued from the converged point nearest
 * in u, until the bracket is narrower than xtol in u.  The reported
 * maximum is the best point found, its parameter error half the final
 * bracket (in u). */
#ifndef FF_ADAPT_H
#define FF_ADAPT_H

#include "ff_err.h"

#define FF_ADAPT_MAX 256

enum { FF_ADAPT_GRID = 0, FF_ADAPT_REFINED = 1, FF_ADAPT_SEARCH = 2 };

typedef struct {
    int n;
    double x[FF_ADAPT_MAX], V[FF_ADAPT_MAX], E[FF_ADAPT_MAX];
    int conv[FF_ADAPT_MAX];
    int origin[FF_ADAPT_MAX]; /* FF_ADAPT_GRID, _REFINED or _SEARCH */
} ff_adapt_curve;

/* Solve the point at parameter x continuing from point `from` (an index
 * into the curve, or -1: from rest); it becomes point c->n.  Returns an
 * error code only for failures that must stop the sweep (an unconverged
 * point is not one: it is stored with converged = 0). */
typedef int (*ff_adapt_solve)(void *ctx, double x, int from, double *V,
                              double *E, int *converged, ff_err *err);

typedef struct {
    int log;           /* spacing in log10 x                          */
    double refine;     /* fraction of the ranges that asks for a point (0: off) */
    double min_step;   /* smallest spacing refinement makes, in u     */
    double xtol;       /* bracket width at which a search stops, in u */
    int max_solves;    /* solves refinement and searches may add       */
} ff_adapt_opts;

typedef struct {
    int found;         /* 0: no interior maximum among converged points */
    int index;         /* the point of the maximum                      */
    double x, x_lo, x_hi; /* its parameter and the final bracket        */
    double value;      /* E or |V| there                                */
    int evaluations;   /* solves the search made                        */
    int converged;     /* 1: the bracket reached xtol                   */
} ff_adapt_max;

/* Solve the point at x continued from point `from` (-1: from rest) and
 * append it to c with origin org (FF_ADAPT_GRID for a grid point); it
 * counts as converged when the solve converged with finite V and E. */
int ff_adapt_add(ff_adapt_curve *c, double x, int from, int org,
                 ff_adapt_solve f, void *ctx, ff_err *err);

/* Refine c (see above); returns the number of points added in *added.
 * Only points with E > 0 take part (refinement and maxima of E work on
 * log E). */
int ff_adapt_refine(ff_adapt_curve *c, const ff_adapt_opts *o, ff_adapt_solve f,
                    void *ctx, int *added, ff_err *err);

/* Locate the largest interior maximum of E (which = 0) or of |V|
 * (which = 1); the search's points are added to c. */
int ff_adapt_maximum(ff_adapt_curve *c, int which, const ff_adapt_opts *o,
                     ff_adapt_solve f, void *ctx, ff_adapt_max *m, ff_err *err);

/* The points of c in increasing x: perm[k] is the index of the k-th. */
void ff_adapt_order(const ff_adapt_curve *c, int *perm);

#endif
