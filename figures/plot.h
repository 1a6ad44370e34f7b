/* plot: the PLplot primitives under the figures (page.c, axes.c,
 * snapmaps.c), the movie frames (ffmovie.c) and the heat maps (ffheat.c):
 * opening a page on a cairo device (vector PDF, PNG, in-memory RGB), the
 * colour slots and colour maps every picture uses, P1 fields on
 * triangles, arrows, the edge loop and PLplot's own colour bars.  World
 * coordinates are those of the current viewport (plwind). */
#ifndef PLOT_H
#define PLOT_H

#include "ff_tmp.h"

/* cmap0 slots, the same in every picture (plot_open sets them): a named
 * colour is drawn alike in a figure and in a movie frame.  Slots from
 * PLOT_CURVE on are the programs' own (one per curve). */
enum {
    PLOT_BG = 0,    /* white: background, the arrows' halo          */
    PLOT_FG = 1,    /* black: axes, text, edges, velocity arrows    */
    PLOT_MARK = 2,  /* red: the current frame in the movie insets   */
    PLOT_FRIC = 3,  /* blue: friction traction arrows               */
    PLOT_REF = 4,   /* grey: references, unconverged marks (movies) */
    PLOT_BOX = 5,   /* green: outlines of recorded frames (page.c)  */
    PLOT_CURVE = 8  /* first slot of the per-curve colours          */
};

/* PLplot symbol codes of the marks on E and V curves, shared by the
 * figures' curves and the movies' insets. */
enum {
    PLOT_SYM_OPT = 4,  /* a located maximum: dot in a circle */
    PLOT_SYM_BAD = 5,  /* an unconverged point: a cross      */
    PLOT_SYM_NOW = 17  /* the movie's current frame: a dot   */
};

/* Open a page of w x h pixels (PNG) or points (PDF) on device dev
 * ("pdfcairo", "pngcairo", "memcairo") writing to file (NULL for mem).
 * memcairo draws into mem, w x h RGB pixels (3 bytes each, rows from the
 * top), which plot_open clears to white. */
void plot_open(const char *dev, const char *file, int w, int h,
               unsigned char *mem);
/* Commit a picture PLplot drew into t->tmp (created by ff_tmp_open):
 * FF_EIO "TMP: PLplot wrote nothing" (temporary removed) when the file is
 * empty, else ff_tmp_commit. */
int plot_commit(ff_tmp *t, ff_err *err);

/* Colour slot `slot` set to the j-th colour (mod 6) of Okabe and Ito's
 * colour-blind safe set: blue, vermillion, bluish green, reddish purple,
 * sky blue, orange. */
void plot_okabe_ito(int slot, int j);
void plot_close(void);

/* Axes box in viewport (normalised page coordinates) with world window;
 * logx/logy take log10 world coordinates. */
void plot_axes(double vx0, double vx1, double vy0, double vy1, double x0,
               double x1, double y0, double y1, int logx, int logy,
               const char *xlabel, const char *ylabel, const char *title);

/* Perceptually uniform colour map (viridis control points) on cmap1. */
void plot_viridis(void);

/* Diverging map on cmap1: blue - white (middle) - red. */
void plot_diverging(void);

/* Filled P1 field on triangles, each triangle cut into n^2 similar ones
 * coloured by the P1 interpolant at their centroids (mapped linearly from
 * [lo, hi]): a smooth picture without interpolating colours. */
void plot_field_p1(int nt, const int *tri, const double *x, const double *f,
                   double lo, double hi, int n);

/* Arrows centred on the points xy along uv * scale (world units), heads
 * of length head, filled, or only their outline with the shaft (outline:
 * drawn wide in the background colour first, a halo; arrows shorter than
 * 1.5 head get none); zero vectors skipped. */
void plot_quiver(int n, const double *xy, const double *uv, double scale,
                 double head, int outline);

/* Horizontal colour bar for [lo, hi] below the current viewport, offset
 * (normalised viewport units) under it. */
void plot_colorbar_below(double lo, double hi, const char *label, double offset);

/* Closed polyline through the nodes listed in loop. */
void plot_loop(int n, const int *loop, const double *x);

/* Colour bar beside the current viewport for the range [lo, hi]. */
void plot_colorbar(double lo, double hi, const char *label);

#endif
