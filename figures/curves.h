/* curves: the rule both E and V drawings follow -- the figures' curves
 * (ffplot.c) and the movies' insets (ffmovie.c): a curve is drawn through
 * its usable points only (converged, and positive where the axis is
 * logarithmic), joined only between consecutive usable points, so that a
 * line never crosses an unconverged point; the unusable points are marked
 * with PLOT_SYM_BAD (plot.h), where each program says. */
#ifndef CURVES_H
#define CURVES_H

/* The next run of consecutive usable points (use[i] != 0) among the n
 * points of a curve at or after *i: its first point in *first and its
 * length returned (0: no more runs); *i moves past the run. */
int curves_next_run(int n, const int *use, int *i, int *first);

#endif
