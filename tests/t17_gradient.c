/* Density gradient for self-propulsion: the recovered nodal gradient
 * (area-weighted average of the element gradients, ff_geom_recover_gradient)
 * against the piecewise-constant element gradient, for the smooth field
 * rho = 1 + 0.1 sin(2x) cos(y) + 0.05 y on disk meshes h = 0.2, 0.1, 0.05.
 * Both errors are the L2 norm over the disk of the difference to the exact
 * gradient (degree-4 quadrature, the recovered field interpolated P1).
 * The recovered field must be the more accurate one on every mesh and
 * converge at an observed order above 1 (the element gradient is order
 * 1). */
#include "tutil.h"
#include "ff_quad.h"

static void exact(double x, double y, double g[2])
{
    g[0] = 0.2 * cos(2 * x) * cos(y);
    g[1] = -0.1 * sin(2 * x) * sin(y) + 0.05;
}

static void errors(double h, double *e_elem, double *e_rec)
{
    char hs[32];
    snprintf(hs, sizeof hs, "mesh.h=%g", h);
    const char *over[] = {hs, NULL};
    ff_scene s;
    tu_scene(&s, "[model]\nnu = 0.2\nalpha = 0\nzeta = 1\n[mesh]\nh = 0.2\n"
                 "[time]\ndt = 1\nt_end = 1\n", over);
    ff_sim sim;
    tu_init(&sim, &s);
    const ff_mesh *m = &sim.mesh;
    double *rho = malloc((size_t)m->nn * sizeof *rho), *G = malloc(3 * (size_t)m->nn * sizeof *G);
    for (int i = 0; i < m->nn; i++) {
        double x = m->x[2 * i], y = m->x[2 * i + 1];
        rho[i] = 1 + 0.1 * sin(2 * x) * cos(y) + 0.05 * y;
    }
    ff_geom_recover_gradient(m, m->x, rho, G, G + 2 * m->nn);
    const ff_quad_tri *q = ff_quad_tri_rule(4);
    double se = 0, sr = 0;
    for (int t = 0; t < m->nt; t++) {
        const int *tn = m->tri + 3 * t;
        double g[3][2];
        double A = ff_p1_gradients(m->x + 2 * tn[0], m->x + 2 * tn[1], m->x + 2 * tn[2], g);
        double ge[2] = {0, 0};
        for (int a = 0; a < 3; a++) {
            ge[0] += rho[tn[a]] * g[a][0];
            ge[1] += rho[tn[a]] * g[a][1];
        }
        for (int k = 0; k < q->n; k++) {
            const double *l = q->l[k];
            double x = 0, y = 0, gr[2] = {0, 0}, ex[2];
            for (int a = 0; a < 3; a++) {
                x += l[a] * m->x[2 * tn[a]];
                y += l[a] * m->x[2 * tn[a] + 1];
                gr[0] += l[a] * G[2 * tn[a]];
                gr[1] += l[a] * G[2 * tn[a] + 1];
            }
            exact(x, y, ex);
            double w = q->w[k] * A;
            se += w * (pow(ge[0] - ex[0], 2) + pow(ge[1] - ex[1], 2));
            sr += w * (pow(gr[0] - ex[0], 2) + pow(gr[1] - ex[1], 2));
        }
    }
    *e_elem = sqrt(se);
    *e_rec = sqrt(sr);
    printf("  h = %.3f (%d nodes): L2 error element %.3e, recovered %.3e\n", h, m->nn,
           *e_elem, *e_rec);
    free(rho);
    free(G);
    ff_sim_free(&sim);
    ff_scene_free(&s);
}

static void test_recovery(void **st)
{
    (void)st;
    double hs[3] = {0.2, 0.1, 0.05}, ee[3], er[3];
    for (int k = 0; k < 3; k++) {
        errors(hs[k], &ee[k], &er[k]);
        assert_true(er[k] < ee[k]);
    }
    double pe = tu_order(ee[1], ee[2], hs[1], hs[2]), pr = tu_order(er[1], er[2], hs[1], hs[2]);
    printf("  observed orders (h 0.1 -> 0.05): element %.2f, recovered %.2f\n", pe, pr);
    assert_true(pr > 1.2);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_recovery)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
