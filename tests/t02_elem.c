/* Element kernels: P1 gradients reproduce linear functions; the viscous
 * matrix gives zero energy for rigid motions (translations, rotation) and
 * the exact energy 2 |T| eps:eps for a linear field; the edge load of a
 * line tension sums to zero on a closed polygon; the CIP edge matrix
 * annihilates 1, x and y and penalises a kink by h^3 [d_n f]^2. */
#include "tutil.h"

#include "ff_parts.h"

static const double X[3][2] = {{0.1, -0.2}, {1.3, 0.25}, {0.4, 0.9}};

static void test_gradients(void **state)
{
    (void)state;
    double g[3][2];
    double A = ff_p1_gradients(X[0], X[1], X[2], g);
    double exact = 0.5 * ((X[1][0] - X[0][0]) * (X[2][1] - X[0][1]) -
                          (X[2][0] - X[0][0]) * (X[1][1] - X[0][1]));
    assert_true(fabs(A - exact) < 1e-15);
    for (int c = 0; c < 2; c++) {
        /* grad of the interpolant of x_c is e_c; sum of gradients is 0 */
        double gx = 0, gy = 0, sx = 0, sy = 0;
        for (int a = 0; a < 3; a++) {
            gx += g[a][0] * X[a][c];
            gy += g[a][1] * X[a][c];
            sx += g[a][0];
            sy += g[a][1];
        }
        assert_true(fabs(gx - (c == 0)) < 1e-14 && fabs(gy - (c == 1)) < 1e-14);
        assert_true(fabs(sx) < 1e-14 && fabs(sy) < 1e-14);
    }
}

static double energy(double Ke[6][6], const double *v)
{
    double e = 0;
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++) e += v[i] * Ke[i][j] * v[j];
    return e;
}

static void test_viscous(void **state)
{
    (void)state;
    double g[3][2], Ke[6][6], v[6];
    double A = ff_p1_gradients(X[0], X[1], X[2], g);
    ff_p1_viscous(A, g, Ke);
    /* symmetric */
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++) assert_true(fabs(Ke[i][j] - Ke[j][i]) < 1e-13);
    /* rigid motions: (1,0), (0,1), (-y, x) */
    for (int mode = 0; mode < 3; mode++) {
        for (int a = 0; a < 3; a++) {
            v[2 * a] = mode == 0 ? 1 : mode == 2 ? -X[a][1] : 0;
            v[2 * a + 1] = mode == 1 ? 1 : mode == 2 ? X[a][0] : 0;
        }
        assert_true(fabs(energy(Ke, v)) < 1e-13);
    }
    /* linear field v = G x + b: energy 2 |T| eps:eps, eps = sym(G) */
    double G[2][2] = {{0.3, -1.1}, {0.7, 0.2}}, b[2] = {0.5, -0.4};
    for (int a = 0; a < 3; a++)
        for (int c = 0; c < 2; c++)
            v[2 * a + c] = G[c][0] * X[a][0] + G[c][1] * X[a][1] + b[c];
    double e01 = 0.5 * (G[0][1] + G[1][0]);
    double exact = 2 * A * (G[0][0] * G[0][0] + G[1][1] * G[1][1] + 2 * e01 * e01);
    printf("  viscous energy of a linear field: %.15g (exact %.15g)\n",
           energy(Ke, v), exact);
    assert_true(fabs(energy(Ke, v) - exact) < 1e-13 * exact);
}

static void test_edge_load_closed(void **state)
{
    (void)state;
    ff_scene s;
    const char *ini = "[model]\nnu = 0.3\nalpha = 0.8\nzeta = 1\n"
                      "[mesh]\nh = 0.2\n[time]\ndt = 0.1\nt_end = 1\n";
    tu_scene(&s, ini, NULL);
    ff_sim sim;
    tu_init(&sim, &s);
    /* distort the edge so the identity is not a symmetry accident */
    for (int i = 0; i < sim.mesh.nn; i++) {
        double x = sim.mesh.x[2 * i], y = sim.mesh.x[2 * i + 1];
        sim.mesh.x[2 * i] = x + 0.05 * y * y;
        sim.mesh.x[2 * i + 1] = y + 0.03 * x;
    }
    double *load = calloc(2 * (size_t)sim.mesh.nn, sizeof *load);
    ff_edge_load(&sim, sim.mesh.x, load);
    double sx = 0, sy = 0, mag = 0;
    for (int i = 0; i < sim.mesh.nn; i++) {
        sx += load[2 * i];
        sy += load[2 * i + 1];
        mag += hypot(load[2 * i], load[2 * i + 1]);
    }
    printf("  net tension load on a closed polygon: %.2e of %.2e\n",
           hypot(sx, sy), mag);
    assert_true(hypot(sx, sy) < 1e-14 * mag);
    free(load);
    ff_sim_free(&sim);
    ff_scene_free(&s);
}

/* The CIP edge matrix (ff_cip.h) on a distorted patch of two triangles:
 * constants and the coordinates x, y have no normal-derivative jump, so
 * K 1 = K x = K y = 0 (N and the first moment of rho untouched); a field
 * with a kink across the edge is penalised, K >= 0 with f^T K f =
 * h^3 [d_n f]^2. */
static void test_cip_edge(void **state)
{
    (void)state;
    /* nodes: edge ends 0, 1; third nodes 2 (one side), 3 (the other) */
    double x[8] = {0.1, -0.2, 0.9, 0.15, 0.3, 0.8, 0.7, -0.9};
    int tri[6] = {0, 1, 2, 1, 0, 3};
    ff_mesh m = {.nn = 4, .nt = 2, .x = x, .tri = tri};
    ff_cip c;
    ff_err err = {0};
    assert_int_equal(ff_cip_init(&c, &m, &err), FF_OK);
    assert_int_equal(c.ne, 1);
    double K[4][4];
    ff_cip_edge(&c, 0, x, K);
    double worst = 0, scale = 0;
    for (int a = 0; a < 4; a++)
        for (int b = 0; b < 4; b++) scale = fmax(scale, fabs(K[a][b]));
    for (int a = 0; a < 4; a++) {
        double s1 = 0, sx = 0, sy = 0;
        for (int b = 0; b < 4; b++) {
            int nb = c.node[4 * 0 + b];
            s1 += K[a][b];
            sx += K[a][b] * x[2 * nb];
            sy += K[a][b] * x[2 * nb + 1];
        }
        worst = fmax(worst, fmax(fabs(s1), fmax(fabs(sx), fabs(sy))));
    }
    printf("  CIP edge: max |K 1|, |K x|, |K y| = %.2e (entries up to %.2e)\n",
           worst, scale);
    assert_true(worst < 1e-12 * scale);
    /* f = |distance to the edge's line| on one side only: jump 1 in d_n f */
    const double *pa = x + 2 * c.node[0], *pb = x + 2 * c.node[1];
    double t[2] = {pb[0] - pa[0], pb[1] - pa[1]}, h = hypot(t[0], t[1]);
    double n[2] = {t[1] / h, -t[0] / h}, f[4], q = 0;
    for (int k = 0; k < 4; k++) {
        const double *p = x + 2 * c.node[k];
        double d = (p[0] - pa[0]) * n[0] + (p[1] - pa[1]) * n[1];
        f[k] = d > 0 ? d : 0;
    }
    for (int a = 0; a < 4; a++)
        for (int b = 0; b < 4; b++) q += f[a] * K[a][b] * f[b];
    printf("  CIP edge: f^T K f = %.6e, h^3 = %.6e\n", q, h * h * h);
    assert_true(fabs(q - h * h * h) < 1e-12 * h * h * h);
    ff_cip_free(&c);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_gradients),
                                       cmocka_unit_test(test_viscous),
                                       cmocka_unit_test(test_edge_load_closed),
                                       cmocka_unit_test(test_cip_edge)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
