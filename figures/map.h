/* map: what the figure maps and the movie frames draw alike on a
 * snapshot's mesh -- vector fields as arrows on a regular grid (arrows at
 * the mesh nodes would crowd where the mesh is refined, a black rim at the
 * edge). */
#ifndef MAP_H
#define MAP_H

#include "panel.h"

/* Arrows of the P1 vector field u (s->nn x 2) sampled at the centres of a
 * grid x grid regular grid over the square window of half width half
 * centred on (cx, cy), the points outside the mesh left out; the longest
 * arrow is 0.9 grid spacings.  Each is drawn twice: wide (2.2 lw) in
 * cmap0 colour halo, then lw wide in colour col, so that arrows stay
 * visible on dark colours (lw in device units, as plwidth).  Returns the
 * largest |u| on the grid (0: no arrow).  Exits with status 3 when out of
 * memory. */
double map_grid_arrows(const snapshot *s, const double *u, double cx, double cy,
                       double half, int grid, int halo, int col, double lw);

#endif
