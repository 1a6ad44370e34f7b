/* ff_mesh: the triangulated cluster and its geometry.
 *
 * A mesh is a P1 triangulation of a simply connected domain whose boundary is
 * one closed polygon.  Storage is interleaved: node i sits at
 * (x[2i], x[2i+1]).  Triangles are counter-clockwise.  The boundary loop bnd[]
 * lists the boundary nodes counter-clockwise (domain on the left); boundary
 * edge k joins bnd[k] and bnd[(k+1) % nb]. */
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

/* What gmsh is asked to mesh: a disk of radius R centred at the origin with
 * target element size h in the bulk and h_edge on the boundary; the size
 * grows linearly from h_edge at the edge to h at distance `layer` inside
 * (gmsh Distance + Threshold fields).  h_edge >= h or layer <= 0 means a
 * uniform size h.  The boundary is a regular polygon with a vertex at
 * (0, -R). */
typedef struct {
    double R;      /* disk radius                                */
    double h;      /* bulk element size                          */
    double h_edge; /* element size on the boundary               */
    double layer;  /* width of the size transition from the edge */
    int algorithm; /* gmsh Mesh.Algorithm (6 = Frontal-Delaunay) */
    int seed;      /* 0: gmsh's mesh as is; > 0: interior nodes
                      moved pseudo-randomly (see ff_mesh.c)      */
    int mirror;    /* mesh the half x >= 0 and reflect it: exact
                      mirror symmetry about x = 0               */
} ff_mesh_spec;

/* Expected number of nodes of ff_mesh_disk(spec) (within about 20%: the
 * scene's mesh.max_nodes guards against a mesh too fine to build). */
double ff_mesh_node_estimate(const ff_mesh_spec *spec);

/* Mesh a disk through the gmsh C API, in process; fills m (caller frees
 * with ff_mesh_free).  gmsh is initialised and finalised inside. */
int ff_mesh_disk(const ff_mesh_spec *spec, ff_mesh *m, ff_err *err);

void ff_mesh_free(ff_mesh *m);

/* Deep copy. */
int ff_mesh_copy(const ff_mesh *src, ff_mesh *dst, ff_err *err);

/* Signed area of triangle t (positive when counter-clockwise). */
double ff_mesh_tri_area(const ff_mesh *m, int t);

/* Area |Omega| and geometric centre (int x dS / |Omega|). */
double ff_mesh_area(const ff_mesh *m, double centre[2]);

/* Minimum over triangles of the quality 4 sqrt(3) A / (sum of squared edge
 * lengths), 1 for an equilateral triangle, <= 0 for an inverted one. */
double ff_mesh_quality_min(const ff_mesh *m);

/* Extent of the boundary along y: max y - min y over boundary nodes. */
double ff_mesh_extent_y(const ff_mesh *m, double *ymin, double *ymax);

/* Distance of every node to the boundary polygon (nn values; 0 on it):
 * the minimum over boundary segments of the point-segment distance. */
void ff_mesh_edge_distance(const ff_mesh *m, double *d);

/* Mean and maximum boundary edge length. */
void ff_mesh_edge_lengths(const ff_mesh *m, double *hmean, double *hmax);

#endif
