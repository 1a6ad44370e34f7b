/* t06_h5: ff_h5 writes the documented layout atomically; read back with the
 * HDF5 C API.  Set FF_T06_KEEP=1 to keep the scratch directory. */
#define _POSIX_C_SOURCE 200809L

#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <hdf5.h>

#include "../solver/ff_h5.h"

static char dir[64];

/* Stub of the scene table: one key of each type. */
int ff_scene_foreach(const ff_scene *s,
                     int (*fn)(const ff_key_view *k, void *ctx), void *ctx)
{
    ff_key_view k[3] = {
        {"model", "zeta", "friction", FF_KEY_REAL, s->zeta, 0, NULL, 1},
        {"time", "steps_max", "step cap", FF_KEY_INT, s->steps_max,
         s->steps_max, NULL, 0},
        {"model", "edge", "edge kind", FF_KEY_CHOICE, 1.0, 1, "traction", 1},
    };
    int i, rc;
    for (i = 0; i < 3; i++)
        if ((rc = fn(&k[i], ctx))) return rc;
    return 0;
}

static int exists(const char *p)
{
    return access(p, F_OK) == 0;
}

static void names(const char *base, char path[256], char tmp[300])
{
    snprintf(path, 256, "%s/%s", dir, base);
    snprintf(tmp, 300, "%s.tmp.%ld", path, (long)getpid());
}

static double attr_real(hid_t f, const char *obj, const char *name)
{
    double v = -1;
    hid_t a = H5Aopen_by_name(f, obj, name, H5P_DEFAULT, H5P_DEFAULT);
    hid_t t = H5Aget_type(a);
    assert_true(a >= 0);
    assert_int_equal(H5Tget_class(t), H5T_FLOAT);
    assert_int_equal(H5Tget_size(t), 8);
    assert_true(H5Aread(a, H5T_NATIVE_DOUBLE, &v) >= 0);
    H5Tclose(t);
    H5Aclose(a);
    return v;
}

static long attr_int(hid_t f, const char *obj, const char *name)
{
    long v = -1;
    hid_t a = H5Aopen_by_name(f, obj, name, H5P_DEFAULT, H5P_DEFAULT);
    hid_t t = H5Aget_type(a);
    assert_true(a >= 0);
    assert_int_equal(H5Tget_class(t), H5T_INTEGER);
    assert_int_equal(H5Tget_size(t), 8);
    assert_true(H5Aread(a, H5T_NATIVE_LONG, &v) >= 0);
    H5Tclose(t);
    H5Aclose(a);
    return v;
}

/* Checks a variable-length UTF-8 string attribute or scalar dataset. */
static void check_str(hid_t f, const char *obj, const char *name,
                      const char *want)
{
    char *s = NULL;
    hid_t o, t, m = H5Tcopy(H5T_C_S1);
    H5Tset_size(m, H5T_VARIABLE);
    H5Tset_cset(m, H5T_CSET_UTF8);
    if (name) {
        o = H5Aopen_by_name(f, obj, name, H5P_DEFAULT, H5P_DEFAULT);
        assert_true(o >= 0);
        t = H5Aget_type(o);
        assert_true(H5Aread(o, m, &s) >= 0);
    } else {
        o = H5Dopen2(f, obj, H5P_DEFAULT);
        assert_true(o >= 0);
        t = H5Dget_type(o);
        assert_true(H5Dread(o, m, H5S_ALL, H5S_ALL, H5P_DEFAULT, &s) >= 0);
    }
    assert_int_equal(H5Tget_class(t), H5T_STRING);
    assert_true(H5Tis_variable_str(t) > 0);
    assert_int_equal(H5Tget_cset(t), H5T_CSET_UTF8);
    assert_non_null(s);
    if (want) assert_string_equal(s, want);
    H5free_memory(s);
    H5Tclose(t);
    H5Tclose(m);
    if (name)
        H5Aclose(o);
    else
        H5Dclose(o);
}

/* Checks that attribute name of obj is a 1-D array of variable-length
 * UTF-8 strings equal to want[0 .. n). */
static void check_str_list(hid_t f, const char *obj, const char *name,
                           const char *const *want, int n)
{
    char *s[8] = {NULL};
    hid_t o = H5Aopen_by_name(f, obj, name, H5P_DEFAULT, H5P_DEFAULT);
    assert_true(o >= 0);
    hid_t t = H5Aget_type(o), sp = H5Aget_space(o), m = H5Tcopy(H5T_C_S1);
    H5Tset_size(m, H5T_VARIABLE);
    H5Tset_cset(m, H5T_CSET_UTF8);
    assert_int_equal(H5Tget_class(t), H5T_STRING);
    assert_true(H5Tis_variable_str(t) > 0);
    assert_int_equal(H5Sget_simple_extent_ndims(sp), 1);
    assert_int_equal(H5Sget_simple_extent_npoints(sp), n);
    assert_true(n <= 8 && H5Aread(o, m, s) >= 0);
    for (int i = 0; i < n; i++) {
        assert_string_equal(s[i], want[i]);
        H5free_memory(s[i]);
    }
    H5Tclose(m);
    H5Sclose(sp);
    H5Tclose(t);
    H5Aclose(o);
}

/* Reads dataset obj into buf as mtype, checking its rank and shape. */
static void read_ds(hid_t f, const char *obj, hid_t mtype, void *buf,
                    int rank, hsize_t d0, hsize_t d1)
{
    hsize_t dims[2] = {0, 0};
    hid_t d = H5Dopen2(f, obj, H5P_DEFAULT), s;
    assert_true(d >= 0);
    s = H5Dget_space(d);
    assert_int_equal(H5Sget_simple_extent_ndims(s), rank);
    H5Sget_simple_extent_dims(s, dims, NULL);
    assert_int_equal(dims[0], d0);
    if (rank == 2) assert_int_equal(dims[1], d1);
    assert_true(H5Dread(d, mtype, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) >= 0);
    H5Sclose(s);
    H5Dclose(d);
}

static void test_write_commit(void **state)
{
    char path[256], tmp[300];
    ff_err err = {0, ""};
    ff_scene s;
    ff_h5 *h;
    const char *cols[3] = {"t", "E", "area"};
    char *argv[3] = {"fluidfront", "-s", "scene.ini"};
    double x[8] = {0, 0, 1, 0, 1, 1, 0, 1}, u[8], row[3], v[5], xb[8];
    int tri[6] = {0, 1, 2, 0, 2, 3}, bnd[4] = {0, 1, 2, 3}, tb[6], bb[4];
    int flags[3] = {7, 8, 9}, fb[3];
    ff_mesh m = {4, 2, 4, x, tri, bnd, NULL};
    hid_t f;
    int i, j;
    (void)state;

    memset(&s, 0, sizeof s);
    s.zeta = 2.5;
    s.steps_max = 1000;
    snprintf(s.path, sizeof s.path, "params/disk.ini");
    s.text = "[model]\n# \xce\xb6 friction\nzeta = 2.5\n";
    for (i = 0; i < 8; i++) u[i] = 0.5 * i;

    names("run.h5", path, tmp);
    assert_int_equal(ff_h5_open(&h, path, &err), 0);
    assert_int_equal(ff_h5_write_scene(h, &s, &err), 0);
    assert_int_equal(ff_h5_write_provenance(h, 3, argv, &err), 0);
    assert_int_equal(ff_h5_series_begin(h, "/series", 3, cols, &err), 0);
    for (i = 0; i < 5; i++) {
        for (j = 0; j < 3; j++) row[j] = 10.0 * i + j;
        assert_int_equal(ff_h5_series_append(h, row, &err), 0);
    }
    assert_int_equal(ff_h5_series_begin(h, "/other", 3, cols, &err),
                     FF_EINPUT);
    assert_int_equal(ff_h5_write_mesh(h, "/mesh", &m, &err), 0);
    assert_int_equal(ff_h5_write_array(h, "/fields", "u", u, 4, 2, &err), 0);
    assert_int_equal(ff_h5_write_iarray(h, "fields/", "flags", flags, 3, 1,
                                        &err), 0);
    assert_int_equal(ff_h5_attr_real(h, "/curves/nu0.2", "nu", 0.2, &err), 0);
    assert_int_equal(ff_h5_attr_real(h, "/curves/nu0.2", "nu", 0.25, &err),
                     0);
    assert_int_equal(ff_h5_attr_str(h, "/curves/nu0.2", "label", "a b",
                                    &err), 0);
    assert_int_equal(ff_h5_attr_int(h, "/", "format", 1, &err), 0);

    /* a group below a dataset: an HDF5 failure naming file (the output's
     * name, not the temporary's), object, call, on one line */
    assert_int_equal(ff_h5_attr_int(h, "/mesh/x/sub", "n", 1, &err), FF_ELIB);
    assert_non_null(strstr(err.msg, path));
    assert_null(strstr(err.msg, ".tmp."));
    assert_null(strchr(err.msg, '\n'));
    assert_non_null(strstr(err.msg, "/mesh/x"));
    assert_non_null(strstr(err.msg, "failed"));
    print_message("expected error: %s\n", err.msg);

    assert_true(exists(tmp));
    assert_false(exists(path));
    assert_int_equal(ff_h5_commit(h, &err), 0);
    assert_true(exists(path));
    assert_false(exists(tmp));

    f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
    assert_true(f >= 0);

    assert_true(attr_real(f, "/scene", "model.zeta") == 2.5);
    assert_int_equal(attr_int(f, "/scene", "time.steps_max"), 1000);
    check_str(f, "/scene", "model.edge", "traction");
    const char *given[2] = {"model.zeta", "model.edge"};
    check_str_list(f, "/scene", "given_keys", given, 2);
    check_str(f, "/scene", "path", "params/disk.ini");
    check_str(f, "/scene/text", NULL, s.text);

    check_str(f, "/provenance", "command_line", "fluidfront -s scene.ini");
    check_str(f, "/provenance", "git_commit", NULL);
    check_str(f, "/provenance", "gmsh_version", NULL);
    check_str(f, "/provenance", "cholmod_version", NULL);
    check_str(f, "/provenance", "hdf5_version", NULL);
    check_str(f, "/provenance", "gsl_version", NULL);
    check_str(f, "/provenance", "date", NULL);

    assert_int_equal(attr_int(f, "/series", "rows"), 5);
    for (j = 0; j < 3; j++) {
        char obj[64];
        snprintf(obj, sizeof obj, "/series/%s", cols[j]);
        read_ds(f, obj, H5T_NATIVE_DOUBLE, v, 1, 5, 0);
        for (i = 0; i < 5; i++) assert_true(v[i] == 10.0 * i + j);
    }

    read_ds(f, "/mesh/x", H5T_NATIVE_DOUBLE, xb, 2, 4, 2);
    assert_memory_equal(xb, x, sizeof x);
    read_ds(f, "/mesh/tri", H5T_NATIVE_INT, tb, 2, 2, 3);
    assert_memory_equal(tb, tri, sizeof tri);
    read_ds(f, "/mesh/bnd", H5T_NATIVE_INT, bb, 1, 4, 0);
    assert_memory_equal(bb, bnd, sizeof bnd);
    assert_int_equal(attr_int(f, "/mesh", "nn"), 4);
    assert_int_equal(attr_int(f, "/mesh", "nt"), 2);
    assert_int_equal(attr_int(f, "/mesh", "nb"), 4);

    read_ds(f, "/fields/u", H5T_NATIVE_DOUBLE, xb, 2, 4, 2);
    assert_memory_equal(xb, u, sizeof u);
    read_ds(f, "/fields/flags", H5T_NATIVE_INT, fb, 1, 3, 0);
    assert_memory_equal(fb, flags, sizeof flags);

    assert_true(attr_real(f, "/curves/nu0.2", "nu") == 0.25);
    check_str(f, "/curves/nu0.2", "label", "a b");
    assert_int_equal(attr_int(f, "/", "format"), 1);
    assert_true(H5Fclose(f) >= 0);
}

static void test_abort(void **state)
{
    char path[256], tmp[300];
    double a[3] = {1, 2, 3};
    ff_err err = {0, ""};
    ff_h5 *h;
    (void)state;
    names("aborted.h5", path, tmp);
    assert_int_equal(ff_h5_open(&h, path, &err), 0);
    assert_int_equal(ff_h5_write_array(h, "/a", "v", a, 3, 1, &err), 0);
    assert_true(exists(tmp));
    ff_h5_abort(h);
    assert_false(exists(tmp));
    assert_false(exists(path));
    ff_h5_abort(NULL);
}

static void test_bad_directory(void **state)
{
    char path[256], tmp[300];
    ff_err err = {0, ""};
    ff_h5 *h = (ff_h5 *)&err;
    int rc;
    (void)state;
    names("missing/run.h5", path, tmp);
    rc = ff_h5_open(&h, path, &err);
    /* a bad -o is bad input, found before any work, with the reason */
    assert_int_equal(rc, FF_EINPUT);
    assert_int_equal(err.code, rc);
    assert_null(h);
    assert_non_null(strstr(err.msg, path));
    assert_non_null(strstr(err.msg, "No such file or directory"));
    assert_false(exists(tmp));
    print_message("expected error: %s\n", err.msg);
    /* a directory as the output path */
    rc = ff_h5_open(&h, dir, &err);
    assert_int_equal(rc, FF_EINPUT);
    assert_null(h);
    assert_non_null(strstr(err.msg, "is a directory"));
}

static int setup(void **state)
{
    (void)state;
    snprintf(dir, sizeof dir, "/tmp/ff_t06_XXXXXX");
    return mkdtemp(dir) ? 0 : -1;
}

static int teardown(void **state)
{
    char p[256];
    (void)state;
    if (getenv("FF_T06_KEEP")) {
        print_message("kept %s\n", dir);
        return 0;
    }
    snprintf(p, sizeof p, "%s/run.h5", dir);
    unlink(p);
    return rmdir(dir);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_write_commit),
        cmocka_unit_test(test_abort),
        cmocka_unit_test(test_bad_directory),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
