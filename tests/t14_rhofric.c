/* Density-weighted friction -eta rho v: the continuum cluster does not move
 * (V = 0).  In this discretisation the zero is a discrete identity, not
 * only a limit: the centre-of-mass velocity int rho v / N is the total
 * friction force over eta N (both integrals exact for P1 x P1), and the
 * total friction force equals the net edge load, which vanishes for a line
 * tension.  So |V| / max|v_c| must sit at the accuracy of a step's
 * iteration (the momentum residual's sum is the total friction force:
 * below 10 time.tol_step, measured ~1e-12) on every mesh while the
 * fountain flow itself is not small. */
#include "tutil.h"

static double ratio(double h, double *vc)
{
    char hs[64];
    snprintf(hs, sizeof hs, "mesh.h=%g", h);
    const char *over[] = {hs, NULL};
    const char *ini = "[model]\nnu = 0.2\nalpha = 1\nzeta = 1\nfriction = density\n"
                      "[mesh]\nh = 0.1\n[time]\ndt = 0.5\nt_end = 50\n";
    ff_scene s;
    tu_scene(&s, ini, over);
    ff_sim sim;
    tu_init(&sim, &s);
    tu_run(&sim, s.dt, s.t_end);
    double r = fabs(sim.diag.V) / sim.diag.vc_max;
    *vc = sim.diag.vc_max;
    printf("  h = %.3f: V = %.3e, max|v_c| = %.3e, |V|/max|v_c| = %.3e\n", h,
           sim.diag.V, sim.diag.vc_max, r);
    ff_sim_free(&sim);
    ff_scene_free(&s);
    return r;
}

static void test_density_friction(void **state)
{
    (void)state;
    double vc1, vc2, vc3;
    double r1 = ratio(0.2, &vc1), r2 = ratio(0.1, &vc2), r3 = ratio(0.05, &vc3);
    assert_true(r1 < 1e-9 && r2 < 1e-9 && r3 < 1e-9); /* 10 time.tol_step */
    assert_true(vc1 > 1e-3 && vc2 > 1e-3 && vc3 > 1e-3); /* there is a flow */
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_density_friction)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
