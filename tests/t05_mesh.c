/* t05_mesh: gmsh disk meshes (ff_gmsh_disk) and the mesh geometry helpers. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <string.h>

#include "ff_geom.h"
#include "ff_gmsh.h"

#define PI 3.14159265358979323846

static const ff_gmsh_spec uniform = {0.9, 0.1, 0.1, 0.0, 6, 1, 0};

static int setup(void **state)
{
    static ff_mesh m;
    ff_err err = {0, ""};
    int rc = ff_gmsh_disk(&uniform, &m, &err);
    if (rc) {
        print_error("ff_gmsh_disk: %s\n", err.msg);
        return -1;
    }
    *state = &m;
    return 0;
}

static int teardown(void **state)
{
    ff_mesh_free(*state);
    return 0;
}

static void test_triangles_ccw_and_shaped(void **state)
{
    const ff_mesh *m = *state;
    assert_true(m->nt > 0);
    for (int t = 0; t < m->nt; t++)
        assert_true(ff_geom_tri_area(m, m->x, t) > 0);
    assert_true(ff_geom_quality_min(m, m->x) > 0.5);
}

static void test_boundary_regular_polygon(void **state)
{
    const ff_mesh *m = *state;
    double lmin = HUGE_VAL, lmax = 0;
    assert_true(m->nb >= 8);
    for (int k = 0; k < m->nb; k++) {
        const double *p = m->x + 2 * m->bnd[k];
        const double *q = m->x + 2 * m->bnd[(k + 1) % m->nb];
        double l = hypot(q[0] - p[0], q[1] - p[1]);
        assert_true(fabs(hypot(p[0], p[1]) - uniform.R) < 1e-12);
        if (l < lmin) lmin = l;
        if (l > lmax) lmax = l;
    }
    assert_true(lmax / lmin - 1 < 1e-9);
}

static void test_boundary_loop_consistent(void **state)
{
    const ff_mesh *m = *state;
    int nb = 0;
    for (int i = 0; i < m->nn; i++) {
        if (m->bpos[i] < 0) continue;
        assert_int_equal(m->bnd[m->bpos[i]], i);
        nb++;
    }
    assert_int_equal(nb, m->nb);
    for (int k = 1; k < m->nb; k++)
        assert_true(m->x[2 * m->bnd[k] + 1] >= m->x[2 * m->bnd[0] + 1]);
}

static void test_area_and_centre(void **state)
{
    const ff_mesh *m = *state;
    double c[2], exact = PI * uniform.R * uniform.R;
    double a = ff_geom_area(m, m->x, c);
    assert_true(a < exact);
    assert_true(a > 0.98 * exact);
    assert_true(hypot(c[0], c[1]) < 1e-3);
}

static void test_loop_ccw(void **state)
{
    const ff_mesh *m = *state;
    double twice = 0;
    for (int k = 0; k < m->nb; k++) {
        const double *p = m->x + 2 * m->bnd[k];
        const double *q = m->x + 2 * m->bnd[(k + 1) % m->nb];
        twice += p[0] * q[1] - q[0] * p[1];
    }
    assert_true(twice > 0);
    assert_true(fabs(0.5 * twice - ff_geom_area(m, m->x, NULL)) < 1e-12);
}

static void test_extent_and_edges(void **state)
{
    const ff_mesh *m = *state;
    double ymin, ymax, hmean, hmax;
    double ext = ff_geom_extent_y(m, m->x, &ymin, &ymax);
    assert_true(fabs(ext - 2 * uniform.R) < 1e-12);
    assert_true(fabs(ymin + uniform.R) < 1e-12);
    ff_geom_edge_lengths(m, m->x, &hmean, &hmax);
    assert_true(fabs(hmean - 2 * uniform.R * sin(PI / m->nb)) < 1e-12);
    assert_true(hmax >= hmean);
    assert_true(hmax < uniform.h);
}

static void test_refined_edge(void **state)
{
    ff_gmsh_spec fine = {0.9, 0.15, 0.03, 0.3, 6, 1, 0};
    ff_gmsh_spec coarse = {0.9, 0.15, 0.15, 0.0, 6, 1, 0};
    ff_mesh mf, mc;
    ff_err err = {0, ""};
    double hmean, hmax;
    (void)state;
    assert_int_equal(ff_gmsh_disk(&fine, &mf, &err), 0);
    assert_int_equal(ff_gmsh_disk(&coarse, &mc, &err), 0);
    ff_geom_edge_lengths(&mf, mf.x, &hmean, &hmax);
    assert_true(fabs(hmean / 0.03 - 1) < 0.2);
    assert_true(mf.nt > mc.nt);
    assert_true(ff_geom_quality_min(&mf, mf.x) > 0);
    ff_mesh_free(&mf);
    ff_mesh_free(&mc);
}

static void test_bad_input(void **state)
{
    ff_gmsh_spec s = uniform;
    ff_mesh m;
    ff_err err = {0, ""};
    (void)state;
    s.h = 0;
    assert_int_equal(ff_gmsh_disk(&s, &m, &err), FF_EINPUT);
    assert_int_equal(err.code, FF_EINPUT);
    assert_null(m.x);
    s.h = -0.1;
    assert_int_equal(ff_gmsh_disk(&s, &m, &err), FF_EINPUT);
    s = uniform;
    s.R = 0;
    assert_int_equal(ff_gmsh_disk(&s, &m, &err), FF_EINPUT);
    ff_mesh_free(&m);
    assert_int_equal(m.nn, 0);
}

static void assert_same(const ff_mesh *a, const ff_mesh *b)
{
    assert_int_equal(a->nn, b->nn);
    assert_int_equal(a->nt, b->nt);
    assert_int_equal(a->nb, b->nb);
    assert_memory_equal(a->x, b->x, 2 * (size_t)a->nn * sizeof *a->x);
    assert_memory_equal(a->tri, b->tri, 3 * (size_t)a->nt * sizeof *a->tri);
    assert_memory_equal(a->bnd, b->bnd, (size_t)a->nb * sizeof *a->bnd);
    assert_memory_equal(a->bpos, b->bpos, (size_t)a->nn * sizeof *a->bpos);
}

static void test_reproducible(void **state)
{
    const ff_mesh *m = *state;
    ff_mesh again;
    ff_err err = {0, ""};
    assert_int_equal(ff_gmsh_disk(&uniform, &again, &err), 0);
    assert_same(m, &again);
    ff_mesh_free(&again);
}

/* Mirrored mesh: every node has its image under x -> -x (to roundoff),
 * the edge is the same regular polygon, triangles CCW with quality > 0.5. */
static void test_mirror(void **state)
{
    (void)state;
    ff_gmsh_spec specs[2] = {{0.9, 0.1, 0.1, 0.0, 6, 1, 1},
                             {0.9, 0.15, 0.03, 0.3, 6, 1, 1}};
    for (int k = 0; k < 2; k++) {
        ff_mesh m;
        ff_err err = {0, ""};
        assert_int_equal(ff_gmsh_disk(&specs[k], &m, &err), 0);
        for (int i = 0; i < m.nn; i++) {
            double best = 1e300;
            for (int j = 0; j < m.nn; j++)
                best = fmin(best, hypot(m.x[2 * j] + m.x[2 * i],
                                        m.x[2 * j + 1] - m.x[2 * i + 1]));
            assert_true(best < 1e-14);
        }
        for (int t = 0; t < m.nt; t++) assert_true(ff_geom_tri_area(&m, m.x, t) > 0);
        assert_true(ff_geom_quality_min(&m, m.x) > 0.5);
        double hm, hx;
        ff_geom_edge_lengths(&m, m.x, &hm, &hx);
        assert_true(hx / hm - 1 < 1e-9);
        ff_mesh_free(&m);
    }
}

static void test_copy(void **state)
{
    const ff_mesh *m = *state;
    ff_mesh c;
    ff_err err = {0, ""};
    assert_int_equal(ff_mesh_copy(m, &c, &err), 0);
    assert_same(m, &c);
    assert_ptr_not_equal(c.x, m->x);
    ff_mesh_free(&c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_triangles_ccw_and_shaped),
        cmocka_unit_test(test_boundary_regular_polygon),
        cmocka_unit_test(test_boundary_loop_consistent),
        cmocka_unit_test(test_area_and_centre),
        cmocka_unit_test(test_loop_ccw),
        cmocka_unit_test(test_extent_and_edges),
        cmocka_unit_test(test_refined_edge),
        cmocka_unit_test(test_bad_input),
        cmocka_unit_test(test_reproducible),
        cmocka_unit_test(test_copy),
        cmocka_unit_test(test_mirror),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
