/* map: one map panel of a snapshot, drawn alike in the figures
 * (snapmaps.c) and the movie frames (ffmovie.c) -- a scalar field in the
 * current colour map (cmap1), the cluster's edge, and a vector field as
 * arrows on a regular grid over the window (arrows at the mesh nodes
 * would crowd where the mesh is refined: a black rim at the edge).  What
 * differs between a printed page and a frame (grid count, line widths,
 * window margin) is the map_style the caller passes; the viewport on the
 * page, titles and colour bars are the caller's too. */
#ifndef MAP_H
#define MAP_H

#include "panel.h"

typedef struct {
    int grid;        /* arrows across the window                          */
    int subdiv;      /* each triangle drawn as subdiv^2 pieces (smooth)    */
    double margin;   /* window half width / half the cluster's larger side */
    double edge_w;   /* edge line width, device units (as plwidth)         */
    double arrow_w;  /* arrow line width, device units                     */
    double base_w;   /* line width left after the edge: the caller's own   */
} map_style;

/* A square world window: centre and half width. */
typedef struct {
    double cx, cy, half;
} map_view;

/* Arrows of the field stay away when its largest nodal magnitude is at
 * most this fraction of |V| (map_velocity_floor): the cluster-frame
 * velocity of a rigid translation is roundoff, and arrows normalised to
 * the grid would show that noise as flow. */
#define MAP_RIGID 1e-6

/* MAP_RIGID |V| of snapshot s. */
double map_velocity_floor(const snapshot *s);

/* The window centred on s's bounding box, of half width st->margin
 * times half (half <= 0: half s's larger side). */
map_view map_fit(const map_style *st, const snapshot *s, double half);

/* One map in the current viewport, world window v: the P1 scalar f on
 * [lo, hi] in the current cmap1 (f NULL: none, white), the edge (black,
 * st->edge_w), and unless max |u| at the nodes is at most floor_u,
 * arrows of the P1 vector field u (s->nn x 2) at the centres of a
 * st->grid x st->grid grid over the window, points outside the mesh left
 * out, the longest 0.9 grid spacings, in colour col on a white halo.
 * Returns the largest |u| on the grid, or at the nodes when no arrow was
 * drawn (compare with floor_u).  Leaves the line width at st->base_w, or
 * at 1 device unit after arrows (PLplot's cairo fills stroke their
 * outlines at the current width, so this fixes how the next map's
 * colours meet its edge: kept as the pages and frames had it).  Exits
 * with status 3 when out of memory. */
double map_draw(const map_style *st, const snapshot *s, const map_view *v, const double *f,
                double lo, double hi, const double *u, int col, double floor_u);

/* The density map: rho/rho* on the diverging map over [1 - d, 1 + d]
 * (white at rho*) with the cluster-frame velocity v - V e_y as black
 * arrows, none when its nodal maximum is at most floor_u (the figures:
 * map_velocity_floor(s), a rigid translation); returns as map_draw. */
double map_density(const map_style *st, const snapshot *s, const map_view *v, double d,
                   double floor_u);

/* A coefficient or magnitude map: f on [lo, hi] in viridis with arrows of
 * u in colour col (none when u is zero); returns as map_draw. */
double map_scalar(const map_style *st, const snapshot *s, const map_view *v, const double *f,
                  double lo, double hi, const double *u, int col);

#endif
