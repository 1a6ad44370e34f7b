/* Discrete identities over a 200-step run with alpha = 1: the cell number
 * N = int rho dS is conserved (relative drift < 1e-12); the line-tension
 * edge load sums to zero on the closed polygon at every step (relative to
 * its absolute sum, < 1e-14); hence the total friction force, which equals
 * the sum of the momentum residual rows, vanishes to the accuracy of the
 * step's iteration: |int f_fr dS| / int |f_fr| dS < 10 time.tol_step. */
#include "tutil.h"

#include "ff_parts.h"

static void test_conservation(void **state)
{
    (void)state;
    const char *ini = "[model]\nnu = 0.4\nalpha = 1\nzeta = 0.1\n"
                      "[mesh]\nh = 0.1\n[time]\ndt = 0.05\nt_end = 10\n";
    ff_scene s;
    tu_scene(&s, ini, NULL);
    ff_sim sim;
    tu_init(&sim, &s);
    double N0 = sim.diag.N, drift = 0, ratio = 0, lsum = 0;
    double *load = malloc(sizeof *load * 2 * (size_t)sim.mesh.nn);
    for (int k = 0; k < 200; k++) {
        tu_step(&sim, s.dt);
        drift = fmax(drift, fabs(sim.diag.N - N0) / N0);
        ratio = fmax(ratio, sim.diag.force_ratio);
        ff_edge_load(&sim, sim.mesh.x, load);
        double S[2] = {0, 0}, A = 0;
        for (int i = 0; i < sim.mesh.nn; i++)
            for (int c = 0; c < 2; c++) {
                S[c] += load[2 * i + c];
                A += fabs(load[2 * i + c]);
            }
        lsum = fmax(lsum, hypot(S[0], S[1]) / A);
    }
    free(load);
    printf("  200 steps, %d nodes: max relative N drift %.2e, edge load sum "
           "%.2e, max force ratio %.2e (tol_step %g), V = %.4e\n", sim.mesh.nn,
           drift, lsum, ratio, s.tol_step, sim.diag.V);
    assert_true(drift < 1e-12);
    assert_true(lsum < 1e-14);
    assert_true(ratio < 10 * s.tol_step);
    ff_sim_free(&sim);
    ff_scene_free(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_conservation)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
