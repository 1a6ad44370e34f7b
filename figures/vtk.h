/* vtk: VTK XML files for ParaView -- one UnstructuredGrid (.vtu) per frame
 * of P1 fields on triangles, and the collection (.pvd) that makes a series
 * of them one animated dataset.  Format: VTK XML file formats, version 0.1,
 * ASCII data arrays (exact: %.17g), points with z = 0, cells of type 5
 * (VTK_TRIANGLE), 2-vectors written with a zero third component.  Field
 * data (one tuple per array, the dataset's own numbers: ParaView shows
 * them in its information panel and spreadsheet) in a FieldData element
 * of the UnstructuredGrid: Float64 arrays, and String arrays written the
 * way VTK's XML writer writes them in ASCII (each character's code, every
 * string ended by a 0). */
#ifndef VTK_H
#define VTK_H

#include "ff_err.h"

/* A point-data array: ncomp = 1 (scalar) or 2 (vector in the plane). */
typedef struct {
    const char *name;
    int ncomp;
    const double *a; /* nn x ncomp */
} vtk_field;

/* A field-data array of one tuple: a number, or a string when str is set. */
typedef struct {
    const char *name;
    double value;
    const char *str;
} vtk_datum;

/* Write the mesh (nn nodes x, nt triangles tri, 0-based), the point
 * fields and nd field-data arrays to path (temporary name, renamed at the
 * end: ff_tmp.h).  Returns FF_OK or the ff_err status with its reason. */
int vtk_write_vtu(const char *path, int nn, const double *x, int nt,
                  const int *tri, int nf, const vtk_field *fields, int nd,
                  const vtk_datum *data, ff_err *err);

/* Write the collection path listing files[k] (relative to the .pvd) at
 * timestep times[k], k < n.  Returns FF_OK or the ff_err status. */
int vtk_write_pvd(const char *path, int n, const char *const *files,
                  const double *times, ff_err *err);

#endif
