/* vtk: VTK XML writers; see vtk.h. */
#include "vtk.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "ff_tmp.h"

/* ff_tmp_fopen, then the XML declaration and the VTKFile element of the
 * given type with its first child element of the same name open
 * (UnstructuredGrid, Collection); NULL and *rc on failure. */
static FILE *open_vtk(const char *path, ff_tmp *t, const char *type, int *rc,
                      ff_err *err)
{
    FILE *f = ff_tmp_fopen(t, path, rc, err);
    if (f)
        fprintf(f, "<?xml version=\"1.0\"?>\n"
                   "<VTKFile type=\"%s\" version=\"0.1\" "
                   "byte_order=\"LittleEndian\">\n  <%s>\n", type, type);
    return f;
}

/* Close f (written without error so far if ok) and rename its temporary
 * into place; on any failure the temporary is removed. */
static int close_rename(FILE *f, int ok, ff_tmp *t, ff_err *err)
{
    int e = errno;
    if (ferror(f)) ok = 0;
    if (fclose(f) != 0 && ok) { ok = 0; e = errno; }
    if (!ok) {
        ff_tmp_discard(t);
        return ff_err_set(err, FF_EIO, "%s: write failed: %s", t->tmp,
                          strerror(e ? e : EIO));
    }
    return ff_tmp_commit(t, err);
}

/* The FieldData element: one tuple per array. */
static void field_data(FILE *f, int nd, const vtk_datum *data)
{
    if (nd <= 0) return;
    fprintf(f, "    <FieldData>\n");
    for (int k = 0; k < nd; k++) {
        const vtk_datum *d = &data[k];
        if (d->str) {
            fprintf(f, "      <DataArray type=\"String\" Name=\"%s\" "
                       "NumberOfTuples=\"1\" format=\"ascii\">\n       ", d->name);
            for (const unsigned char *c = (const unsigned char *)d->str; *c; c++)
                fprintf(f, " %u", *c);
            fprintf(f, " 0\n      </DataArray>\n");
        } else {
            fprintf(f, "      <DataArray type=\"Float64\" Name=\"%s\" "
                       "NumberOfTuples=\"1\" format=\"ascii\">%.17g</DataArray>\n",
                    d->name, d->value);
        }
    }
    fprintf(f, "    </FieldData>\n");
}

int vtk_write_vtu(const char *path, int nn, const double *x, int nt,
                  const int *tri, int nf, const vtk_field *fields, int nd,
                  const vtk_datum *data, ff_err *err)
{
    ff_tmp t;
    int rc;
    FILE *f = open_vtk(path, &t, "UnstructuredGrid", &rc, err);
    if (!f) return rc;
    field_data(f, nd, data);
    fprintf(f, "    <Piece NumberOfPoints=\"%d\" NumberOfCells=\"%d\">\n",
            nn, nt);
    fprintf(f, "      <PointData>\n");
    for (int k = 0; k < nf; k++) {
        const vtk_field *v = &fields[k];
        int nc = v->ncomp == 1 ? 1 : 3;
        fprintf(f, "        <DataArray type=\"Float64\" Name=\"%s\" "
                   "NumberOfComponents=\"%d\" format=\"ascii\">\n", v->name, nc);
        for (int i = 0; i < nn; i++) {
            if (v->ncomp == 1)
                fprintf(f, "%.17g\n", v->a[i]);
            else
                fprintf(f, "%.17g %.17g 0\n", v->a[2 * i], v->a[2 * i + 1]);
        }
        fprintf(f, "        </DataArray>\n");
    }
    fprintf(f, "      </PointData>\n      <Points>\n"
               "        <DataArray type=\"Float64\" NumberOfComponents=\"3\" "
               "format=\"ascii\">\n");
    for (int i = 0; i < nn; i++)
        fprintf(f, "%.17g %.17g 0\n", x[2 * i], x[2 * i + 1]);
    fprintf(f, "        </DataArray>\n      </Points>\n      <Cells>\n"
               "        <DataArray type=\"Int32\" Name=\"connectivity\" "
               "format=\"ascii\">\n");
    for (int t = 0; t < nt; t++)
        fprintf(f, "%d %d %d\n", tri[3 * t], tri[3 * t + 1], tri[3 * t + 2]);
    fprintf(f, "        </DataArray>\n"
               "        <DataArray type=\"Int32\" Name=\"offsets\" "
               "format=\"ascii\">\n");
    for (int t = 0; t < nt; t++) fprintf(f, "%d\n", 3 * (t + 1));
    fprintf(f, "        </DataArray>\n"
               "        <DataArray type=\"UInt8\" Name=\"types\" "
               "format=\"ascii\">\n");
    for (int t = 0; t < nt; t++) fprintf(f, "5\n");
    int ok = fprintf(f, "        </DataArray>\n      </Cells>\n    </Piece>\n"
                        "  </UnstructuredGrid>\n</VTKFile>\n") > 0;
    return close_rename(f, ok, &t, err);
}

int vtk_write_pvd(const char *path, int n, const char *const *files,
                  const double *times, ff_err *err)
{
    ff_tmp t;
    int rc;
    FILE *f = open_vtk(path, &t, "Collection", &rc, err);
    if (!f) return rc;
    for (int k = 0; k < n; k++)
        fprintf(f, "    <DataSet timestep=\"%.17g\" group=\"\" part=\"0\" "
                   "file=\"%s\"/>\n", times[k], files[k]);
    int ok = fprintf(f, "  </Collection>\n</VTKFile>\n") > 0;
    return close_rename(f, ok, &t, err);
}
