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

#endif
