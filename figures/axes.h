/* axes: frames with tick labels chosen here (so that every label is
 * drawn, and recorded, by page.c), colour bars and legends.  Positions in
 * page points from the lower left corner. */
#ifndef AXES_H
#define AXES_H

#include "page.h"

typedef struct {
    double lo, hi; /* world range (log10 of the value when log) */
    int log;       /* 1: labels 10^k at decades                  */
    const char *sym, *unit; /* label "sym / (unit)"; a linear axis whose
                               numbers are all below 10^-2 or above 10^4 is
                               shown in units of 10^p: "sym / (10^p unit)" */
    int labels;    /* 0: ticks only (shared axis)                 */
} axis;

/* Frame (x0, x1, y0, y1) with axes x and y, world window set to their
 * ranges afterwards (the frame is the current viewport). */
void axes_draw(page *pg, double x0, double x1, double y0, double y1, const axis *x,
               const axis *y);

/* Colour bar of the current cmap1 over [lo, hi], a horizontal bar in the
 * box (x0, x1, y0, y1) with its numbers and label below. */
void axes_colorbar(page *pg, double x0, double x1, double y0, double y1, double lo,
                   double hi, const char *label);

typedef struct {
    int col, style;   /* cmap0 colour, PLplot line style (0: a marker)  */
    double width;     /* points                                         */
    int marker;       /* PLplot symbol code when style is 0             */
    const char *text;
} legend_entry;

/* Legend of n entries in ncol columns of width colw, its top left corner
 * at (x0, y1); returns the height used (points). */
double axes_legend(page *pg, double x0, double y1, double colw, int ncol, int n,
                   const legend_entry *e);

#endif
