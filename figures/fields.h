/* fields: the scalar and vector fields a map shows, derived from a
 * snapshot's nodal values -- the same in the figures' snapshot maps
 * (snapmaps.c) and the movie frames (ffmovie.c, also written to the
 * frames' .vtu), so that both show one state alike.  Each writes one
 * value (or pair) per node into an array of s->nn (or 2 s->nn) the
 * caller owns; no drawing here. */
#ifndef FIELDS_H
#define FIELDS_H

#include "panel.h"

/* n doubles, or exit with status 3 ("who: out of memory"). */
double *fields_alloc(size_t n, const char *who);

/* rho / rho*: 1 is the rest density of the point's edge. */
void fields_density(const snapshot *s, double *rn);

/* Half width d of the density colours [1 - d, 1 + d] for rho/rho* in
 * [rlo, rhi]: symmetric about 1 so that white is rho* (at least 1e-6). */
double fields_density_range(double rlo, double rhi);

/* The velocity in the cluster's frame, v - V e_y (nn x 2): what moves
 * relative to the migrating cluster. */
void fields_cluster_velocity(const snapshot *s, double *vc);

/* log10 eta_t, the tangent friction coefficient (eta_t <= 0 shown as
 * log10 1e-300); s->eta_t must be present. */
void fields_log_coef(const snapshot *s, double *f);

/* |u| of the vector field u (nn x 2) into mag; returns its maximum. */
double fields_magnitude(int nn, const double *u, double *mag);

/* Bounding box of the nodes: b = xmin, xmax, ymin, ymax. */
void fields_bbox(const snapshot *s, double b[4]);

#endif
