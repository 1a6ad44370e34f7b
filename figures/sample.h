/* sample: P1 fields on a triangle mesh evaluated at arbitrary points, for
 * arrows on a regular grid (a node-based arrow field crowds where the mesh
 * is refined).  A point p in triangle (a, b, c) has barycentric
 * coordinates l with p = l_a x_a + l_b x_b + l_c x_c, sum l = 1, and a P1
 * field there is sum l_i f_i. */
#ifndef SAMPLE_H
#define SAMPLE_H

typedef struct {
    int tri;      /* containing triangle, -1: outside the mesh */
    double l[3];  /* barycentric coordinates in it             */
} sample_loc;

/* Locate np points p (np x 2) in the mesh (nt triangles tri on nodes x):
 * the first triangle with every l >= -1e-12 (brute force, O(np nt)). */
void sample_locate(int nt, const int *tri, const double *x, int np,
                   const double *p, sample_loc *loc);

/* out (np x ncomp) = the P1 field f (nn x ncomp) at the located points;
 * points outside get 0. */
void sample_eval(int np, const sample_loc *loc, const int *tri,
                 const double *f, int ncomp, double *out);

/* Regular grid of spacing d over [x0, x1] x [y0, y1] (cell centres, so a
 * symmetric window gives a symmetric grid), keeping the points inside the
 * mesh: writes at most max points into p, their locations into loc, and
 * returns their number. */
int sample_grid(int nt, const int *tri, const double *x, double x0, double x1,
                double y0, double y1, double d, int max, double *p,
                sample_loc *loc);

#endif
