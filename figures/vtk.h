/* vtk: VTK XML files for ParaView -- one UnstructuredGrid (.vtu) per frame
 * of P1 fields on triangles, and the collection (.pvd) that makes a series
 * of them one animated dataset.  Format: VTK XML file formats, version 0.1,
 * ASCII data arrays (exact: %.17g), points with z = 0, cells of type 5
 * (VTK_TRIANGLE), 2-vectors written with a zero third component. */
#ifndef VTK_H
#define VTK_H

/* A point-data array: ncomp = 1 (scalar) or 2 (vector in the plane). */
typedef struct {
    const char *name;
    int ncomp;
    const double *a; /* nn x ncomp */
} vtk_field;

/* Write the mesh (nn nodes x, nt triangles tri, 0-based) and fields to
 * path (temporary name, renamed at the end).  Returns 0 or -1 with errno. */
int vtk_write_vtu(const char *path, int nn, const double *x, int nt,
                  const int *tri, int nf, const vtk_field *fields);

/* Write the collection path listing files[k] (relative to the .pvd) at
 * timestep times[k], k < n.  Returns 0 or -1 with errno. */
int vtk_write_pvd(const char *path, int n, const char *const *files,
                  const double *times);

#endif
