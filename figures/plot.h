/* plot: the few drawing operations the figures and movie frames share,
 * on top of PLplot (cairo drivers: vector PDF, PNG, and in-memory RGB).
 * World coordinates are those of the current viewport (plwind). */
#ifndef PLOT_H
#define PLOT_H

/* Open a page of w x h pixels (PNG) or points (PDF) on device dev
 * ("pdfcairo", "pngcairo", "memcairo") writing to file (NULL for mem).
 * memcairo draws into mem, w x h RGB pixels (3 bytes each, rows from the
 * top), which plot_open clears to white. */
void plot_open(const char *dev, const char *file, int w, int h,
               unsigned char *mem);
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

/* Filled P1 field on triangles, colour of each triangle its mean value
 * mapped linearly from [lo, hi]. */
void plot_field(int nt, const int *tri, const double *x, const double *f,
                double lo, double hi);

/* Arrows from (x, y) along (u, v) * scale, every stride-th point, head
 * length head (world units). */
void plot_arrows(int n, const double *xy, const double *uv, double scale,
                 int stride, double head);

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
