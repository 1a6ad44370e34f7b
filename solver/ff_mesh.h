/* ff_mesh: the triangulated cluster (topology and node positions).
 *
 * A mesh is a P1 triangulation of a simply connected domain whose boundary is
 * one closed polygon.  Storage is interleaved: node i sits at
 * (x[2i], x[2i+1]).  Triangles are counter-clockwise.  The boundary loop bnd[]
 * lists the boundary nodes counter-clockwise (domain on the left); boundary
 * edge k joins bnd[k] and bnd[(k+1) % nb].  Meshes are made by gmsh
 * (ff_gmsh.h); their geometry on any node positions is in ff_geom.h. */
#ifndef FF_MESH_H
#define FF_MESH_H

#include "ff_err.h"

typedef struct {
    int nn;      /* number of nodes                                        */
    int nt;      /* number of triangles                                    */
    int nb;      /* number of boundary nodes = number of boundary edges    */
    double *x;   /* 2*nn node coordinates, interleaved                     */
    int *tri;    /* 3*nt node indices, counter-clockwise                   */
    int *bnd;    /* nb boundary node indices, counter-clockwise loop       */
    int *bpos;   /* nn: position of node in bnd[], or -1 if interior       */
} ff_mesh;

/* Release all arrays and zero m. */
void ff_mesh_free(ff_mesh *m);

/* Deep copy. */
int ff_mesh_copy(const ff_mesh *src, ff_mesh *dst, ff_err *err);

/* One side a -> b of triangle t (counter-clockwise in t), its unordered
 * key (lo, hi) and the triangle's third node opp. */
typedef struct {
    int lo, hi, a, b, opp;
} ff_mesh_side;

/* The 3 nt triangle sides sorted by (lo, hi) into a new array *out (the
 * caller frees it): an interior edge is two consecutive sides with the same
 * key, an edge of the boundary one side alone. */
int ff_mesh_sides(const ff_mesh *m, ff_mesh_side **out, ff_err *err);

/* Whether two sides belong to the same edge. */
static inline int ff_mesh_same_edge(const ff_mesh_side *p, const ff_mesh_side *q)
{
    return p->lo == q->lo && p->hi == q->hi;
}

#endif
