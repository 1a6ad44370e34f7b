/* snapmaps: the snapshot maps of a figure page (ffplot): one row per
 * snapshot, the density rho/rho* (diverging, white at rho*) with the
 * cluster-frame velocity v - V e_y, and a second map -- the tangent
 * friction coefficient log10 eta_t (viridis) or, where it is uniform, the
 * friction traction's magnitude |f_fr|, with the friction traction; or the
 * self-propulsion velocity v0 -- each drawn by map.c as the movie frames
 * draw theirs (arrows on a regular grid), the longest arrow's magnitude
 * above each map, the row's title above, and colour bars shared by the
 * rows.  Positions in page points. */
#ifndef SNAPMAPS_H
#define SNAPMAPS_H

#include "axes.h"
#include "page.h"
#include "panel.h"

#define SNAPMAPS_FONT 8.0       /* points: titles, colour bars */
#define SNAPMAPS_FONT_SMALL 7.0 /* points: the line above each map */

/* What the rows of a page share: colour ranges and the second map. */
typedef struct {
    double d;          /* density colours: rho/rho* in [1 - d, 1 + d]    */
    double clo, chi;   /* the second map's colours                       */
    int second;        /* 0 none, 1 log10 eta_t, 2 |f_fr|, 3 v0 arrows    */
} snapmaps;

/* The shared ranges of ns snapshots; want: 1 the friction coefficient
 * (|f_fr| when uniform), 2 v0, 0 no second map (also when the snapshots
 * lack the fields). */
void snapmaps_ranges(int want, const snapshot *s, int ns, snapmaps *m);

/* Height (points) of a row's title lines: one line over two maps, two
 * over one, and the line over each map. */
double snapmaps_row_head(int nm);

/* The maps of snapshot s in the row whose maps start at (x0, y0), squares
 * of msz with gap between, titled head and pt (PLplot escapes) above. */
void snapmaps_row(page *pg, const char *head, const char *pt, const snapshot *s,
                  const snapmaps *m, double x0, double msz, double gap, double y0);

/* The colour bars under the map columns, between y0 and y1. */
void snapmaps_colorbars(page *pg, const snapmaps *m, double x0, double msz, double gap,
                        double y0, double y1);

#endif
