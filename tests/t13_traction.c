/* Pure traction edge (lambda = 1, alpha = 1, F0 = 0.2, zeta = 1): the
 * steady state is a rigid translation.  V matches the net edge force over
 * eta |Omega| on the computed shape, (1/(eta A)) int F n_y ds, to 1e-4, and
 * the disk formula -alpha F0/(eta R) to 1%; max|v_c| / |V| < 1e-3. */
#include "tutil.h"

#include "ff_parts.h"

static void test_traction(void **state)
{
    (void)state;
    const char *ini = "[model]\nnu = 0.2\nalpha = 1\nzeta = 1\nedge = traction\n"
                      "F0 = 0.2\n[mesh]\nh = 0.1\n[time]\ndt = 0.5\nt_end = 300\n";
    ff_scene s;
    tu_scene(&s, ini, NULL);
    ff_sim sim;
    tu_init(&sim, &s);
    tu_run(&sim, s.dt, s.t_end);
    double *load = calloc(2 * (size_t)sim.mesh.nn, sizeof *load);
    ff_edge_load(&sim, sim.mesh.x, load);
    double Fny = 0;
    for (int i = 0; i < sim.mesh.nn; i++) Fny -= load[2 * i + 1];
    double ctr[2], A = ff_geom_area(&sim.mesh, sim.mesh.x, ctr);
    double eta = s.zeta, V = sim.diag.V;
    double V_shape = Fny / (eta * A);
    double R = sqrt(A / M_PI), V_disk = -s.alpha * ff_scene_F0(&s) / (eta * R);
    printf("  V = %.8e, net force / (eta A) = %.8e (rel %.2e), disk formula "
           "%.8e (rel %.2e), max|v_c|/|V| = %.2e\n", V, V_shape,
           fabs(V - V_shape) / fabs(V_shape), V_disk,
           fabs(V - V_disk) / fabs(V_disk), sim.diag.vc_max / fabs(V));
    assert_true(V < 0);
    assert_true(fabs(V - V_shape) < 1e-4 * fabs(V_shape));
    assert_true(fabs(V - V_disk) < 1e-2 * fabs(V_disk));
    assert_true(sim.diag.vc_max < 1e-3 * fabs(V));
    free(load);
    ff_sim_free(&sim);
    ff_scene_free(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_traction)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
