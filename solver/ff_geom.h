/* ff_geom: geometry of a mesh's topology on node positions x.
 *
 * Every function takes the topology (triangles, boundary loop) from m and
 * the coordinates from x (2 nn, interleaved as in ff_mesh), so the same
 * mesh can be measured on the current, the new, the mid-step or a
 * perturbed set of positions without copying it.  Pass m->x for the
 * mesh's own positions.  Used by the assembly, the mesh motion, the time
 * step, the observables and the gmsh meshing. */
#ifndef FF_GEOM_H
#define FF_GEOM_H

#include "ff_mesh.h"

/* Signed area of triangle t (positive when counter-clockwise). */
double ff_geom_tri_area(const ff_mesh *m, const double *x, int t);

/* Area |Omega| and geometric centre (int x dS / |Omega|); centre may be
 * NULL. */
double ff_geom_area(const ff_mesh *m, const double *x, double centre[2]);

/* Minimum over triangles of the quality 4 sqrt(3) A / (sum of squared edge
 * lengths), 1 for an equilateral triangle, <= 0 for an inverted one. */
double ff_geom_quality_min(const ff_mesh *m, const double *x);

/* Extent of the boundary along y: max y - min y over boundary nodes
 * (ymin, ymax may be NULL). */
double ff_geom_extent_y(const ff_mesh *m, const double *x, double *ymin,
                        double *ymax);

/* Distance of every node to the boundary polygon (nn values; 0 on it):
 * the minimum over boundary segments of the point-segment distance. */
void ff_geom_edge_distance(const ff_mesh *m, const double *x, double *d);

/* Mean and maximum boundary edge length (either may be NULL). */
void ff_geom_edge_lengths(const ff_mesh *m, const double *x, double *hmean,
                          double *hmax);

/* Outward unit vertex normal n of the edge loop at edge node k: the chord
 * from node k-1 to node k+1 turned by -90 degrees, normalised; and all nb
 * of them (2 nb). */
void ff_geom_vertex_normal(const ff_mesh *m, const double *x, int k,
                           double n[2]);
void ff_geom_vertex_normals(const ff_mesh *m, const double *x, double *nrm);

/* Recovered nodal gradient of the P1 field rho (nn values) on positions x:
 * G_i = sum_{T ni i} |T| grad rho|_T / sum_{T ni i} |T| (2 nn); wsum (nn)
 * is scratch and returns the denominators. */
void ff_geom_recover_gradient(const ff_mesh *m, const double *x,
                              const double *rho, double *G, double *wsum);

#endif
