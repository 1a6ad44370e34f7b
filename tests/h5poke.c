/* h5poke: hand-edit an HDF5 result file the way a careless or hostile user
 * would, for tests/robust.sh (issue 26: mutated checkpoints).
 *
 *   h5poke FILE attr OBJECT NAME VALUE   set numeric attribute NAME of
 *                                        OBJECT to VALUE (a double; "nan"
 *                                        accepted), replacing it
 *   h5poke FILE elem DATASET INDEX VALUE set element INDEX of a 1-D double
 *                                        dataset
 *   h5poke FILE unlink PATH              remove the link PATH
 *
 * Exit 0 when done, 1 on any failure (with one line on stderr). */
#include <hdf5.h>
#include <hdf5_hl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Replace attribute name of obj by the scalar double v. */
static int set_attr(hid_t f, const char *obj, const char *name, double v)
{
    if (H5Aexists_by_name(f, obj, name, H5P_DEFAULT) > 0 &&
        H5Adelete_by_name(f, obj, name, H5P_DEFAULT) < 0)
        return -1;
    return H5LTset_attribute_double(f, obj, name, &v, 1) < 0 ? -1 : 0;
}

/* Element k of the 1-D double dataset path set to v. */
static int set_elem(hid_t f, const char *path, long k, double v)
{
    hid_t d = H5Dopen2(f, path, H5P_DEFAULT);
    if (d < 0) return -1;
    hid_t sp = H5Dget_space(d), mem = -1;
    hsize_t at = (hsize_t)k, one = 1;
    int rc = sp < 0 ||
             H5Sselect_hyperslab(sp, H5S_SELECT_SET, &at, NULL, &one, NULL) < 0 ||
             (mem = H5Screate_simple(1, &one, NULL)) < 0 ||
             H5Dwrite(d, H5T_NATIVE_DOUBLE, mem, sp, H5P_DEFAULT, &v) < 0;
    if (mem >= 0) H5Sclose(mem);
    if (sp >= 0) H5Sclose(sp);
    if (H5Dclose(d) < 0) rc = 1;
    return rc ? -1 : 0;
}

int main(int argc, char **argv)
{
    if (argc < 4) {
        fprintf(stderr, "usage: h5poke FILE attr OBJ NAME VALUE | elem DSET K VALUE "
                        "| unlink PATH\n");
        return 1;
    }
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    hid_t f = H5Fopen(argv[1], H5F_ACC_RDWR, H5P_DEFAULT);
    if (f < 0) {
        fprintf(stderr, "h5poke: %s: cannot open\n", argv[1]);
        return 1;
    }
    int rc = -1;
    if (!strcmp(argv[2], "attr") && argc == 6)
        rc = set_attr(f, argv[3], argv[4], strtod(argv[5], NULL));
    else if (!strcmp(argv[2], "elem") && argc == 6)
        rc = set_elem(f, argv[3], strtol(argv[4], NULL, 10), strtod(argv[5], NULL));
    else if (!strcmp(argv[2], "unlink") && argc == 4)
        rc = H5Ldelete(f, argv[3], H5P_DEFAULT) < 0 ? -1 : 0;
    if (H5Fclose(f) < 0) rc = -1;
    if (rc) fprintf(stderr, "h5poke: %s: %s failed\n", argv[1], argv[2]);
    return rc ? 1 : 0;
}
