/* ff_gmsh: the initial mesh, a disk triangulated by gmsh (C API, in
 * process), with an optional refined layer at the edge, a pseudo-random
 * jiggle of the interior nodes and an exact mirror symmetry. */
#ifndef FF_GMSH_H
#define FF_GMSH_H

#include "ff_err.h"
#include "ff_mesh.h"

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
                      moved pseudo-randomly (see ff_gmsh.c)      */
    int mirror;    /* mesh the half x >= 0 and reflect it: exact
                      mirror symmetry about x = 0               */
} ff_gmsh_spec;

/* Expected number of nodes of ff_gmsh_disk(spec) (within about 20%: the
 * scene's mesh.max_nodes guards against a mesh too fine to build). */
double ff_gmsh_node_estimate(const ff_gmsh_spec *spec);

/* Mesh a disk through the gmsh C API, in process; fills m (caller frees
 * with ff_mesh_free).  gmsh is initialised and finalised inside. */
int ff_gmsh_disk(const ff_gmsh_spec *spec, ff_mesh *m, ff_err *err);

#endif
