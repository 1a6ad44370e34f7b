/* ff_h5: the HDF5 result file of one run.
 *
 * The file is created under a temporary name next to its final path and
 * renamed only by ff_h5_commit, so a failed run never leaves a partial file
 * under the final name.  Layout (documented in README.md):
 *   /scene            attributes: every scene key (value used), plus
 *                     dataset "text" (the scene file verbatim) and
 *                     attribute "given_keys" (1-D array of strings: the
 *                     keys set in the file or on the command line)
 *   /provenance       attributes: git_commit, command_line, gmsh_version,
 *                     cholmod_version, hdf5_version, gsl_version, date
 *   /<series group>   one 1-D float64 dataset per column, equal lengths,
 *                     the first column a dimension scale of the others
 *   /<field group>    arrays: x (nn x 2), tri (nt x 3, int32), bnd (nb,
 *                     int32) and any named node fields (nn x ncomp)
 *   attributes on any group via ff_h5_attr_real / ff_h5_attr_str
 * Every group tracks the creation order of its links; at commit every
 * dataset the table of ff_units.h knows gets attributes units and
 * description. */
#ifndef FF_H5_H
#define FF_H5_H

#include "ff_err.h"
#include "ff_mesh.h"
#include "ff_scene.h"

typedef struct ff_h5 ff_h5;

/* Create the temporary file for final path `path`. */
int ff_h5_open(ff_h5 **h, const char *path, ff_err *err);

int ff_h5_write_scene(ff_h5 *h, const ff_scene *s, ff_err *err);

/* Provenance; argv is the command line to record. */
int ff_h5_write_provenance(ff_h5 *h, int argc, char **argv, ff_err *err);

/* A time series: ncol named float64 columns, rows appended in memory and
 * written at ff_h5_commit (or by ff_h5_series_flush). */
int ff_h5_series_begin(ff_h5 *h, const char *group, int ncol,
                       const char *const *names, ff_err *err);
int ff_h5_series_append(ff_h5 *h, const double *row, ff_err *err);

/* Mesh (x, tri, bnd) into group (created if missing). */
int ff_h5_write_mesh(ff_h5 *h, const char *group, const ff_mesh *m,
                     ff_err *err);

/* Float64 array of shape rows x cols (cols = 1 writes a 1-D dataset). */
int ff_h5_write_array(ff_h5 *h, const char *group, const char *name,
                      const double *a, long rows, int cols, ff_err *err);

/* Int32 array of shape rows x cols (cols = 1 writes a 1-D dataset). */
int ff_h5_write_iarray(ff_h5 *h, const char *group, const char *name,
                       const int *a, long rows, int cols, ff_err *err);

/* Scalar attributes on group (created if missing; "/" is the root). */
int ff_h5_attr_real(ff_h5 *h, const char *group, const char *name,
                    double value, ff_err *err);
int ff_h5_attr_int(ff_h5 *h, const char *group, const char *name,
                   long value, ff_err *err);
int ff_h5_attr_str(ff_h5 *h, const char *group, const char *name,
                   const char *value, ff_err *err);

/* What a checkpoint adds to the copy of the file so far (its state). */
typedef int (*ff_h5_fill)(ff_h5 *c, void *ctx, ff_err *err);

/* A complete, committed file at path (temporary name, renamed into place)
 * holding everything h holds so far: a copy of every object written, the
 * series buffered up to now, then what fill(c, ctx) writes (fill may be
 * NULL).  h is left open and unchanged. */
int ff_h5_checkpoint(ff_h5 *h, const char *path, ff_h5_fill fill, void *ctx,
                     ff_err *err);

/* Copy the group at path group of file src into h under the same path;
 * *members = its number of links, or -1 and nothing copied when src has
 * no such group. */
int ff_h5_import(ff_h5 *h, const char *src, const char *group, long *members,
                 ff_err *err);

/* Copy the object at path from to path to, within the file. */
int ff_h5_copy(ff_h5 *h, const char *from, const char *to, ff_err *err);

/* Append the rows of the open series' group in file src (same columns) to
 * the buffered series; *rows = 0 when src has no such group. */
int ff_h5_series_import(ff_h5 *h, const char *src, long *rows, ff_err *err);

/* The temporary name h is written under (for messages). */
const char *ff_h5_tmp_name(const ff_h5 *h);

/* Write pending series, close, rename to the final path; frees h. */
int ff_h5_commit(ff_h5 *h, ff_err *err);

/* Close and delete the temporary file; frees h.  Safe on NULL. */
void ff_h5_abort(ff_h5 *h);

#endif
