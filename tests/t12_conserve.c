/* Discrete identities over a 200-step run with alpha = 1: the cell number
 * N = int rho dS is conserved (relative drift < 1e-12) and, for the line-
 * tension edge, the total friction force vanishes at every step,
 * |int f_fr dS| / int |f_fr| dS < 1e-12 (the edge load sums to zero on a
 * closed curve). */
#include "tutil.h"

static void test_conservation(void **state)
{
    (void)state;
    const char *ini = "[model]\nnu = 0.4\nalpha = 1\nzeta = 0.1\n"
                      "[mesh]\nh = 0.1\n[time]\ndt = 0.05\nt_end = 10\n";
    ff_scene s;
    tu_scene(&s, ini, NULL);
    ff_sim sim;
    tu_init(&sim, &s);
    double N0 = sim.diag.N, drift = 0, ratio = 0;
    for (int k = 0; k < 200; k++) {
        tu_step(&sim, s.dt);
        drift = fmax(drift, fabs(sim.diag.N - N0) / N0);
        ratio = fmax(ratio, sim.diag.force_ratio);
    }
    printf("  200 steps, %d nodes: max relative N drift %.2e, max force ratio "
           "%.2e, V = %.4e\n", sim.mesh.nn, drift, ratio, sim.diag.V);
    assert_true(drift < 1e-12);
    assert_true(ratio < 1e-12);
    ff_sim_free(&sim);
    ff_scene_free(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_conservation)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
