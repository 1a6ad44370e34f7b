/* Steady states do not depend on how they are reached: the point nu = 0.2,
 * alpha = 0.5, zeta = 1 from a cold start, by continuation from zeta =
 * 0.316, and with a small (0.05, growth 1.5) and a large (8, growth 4)
 * first pseudo-time step agree far below the discretisation error estimate
 * (difference to the coarser mesh, extrapolated at order 1).  Also reports
 * the cost: steps and factorisations. */
#include "tutil.h"
#include "ff_steady.h"

static const char *ini =
    "[model]\nnu = 0.2\nalpha = 0.5\nzeta = 1\n"
    "[mesh]\nh = 0.12\n[time]\ndt = 0.5\nt_end = 1\nmode = steady\n"
    "[steady]\ntol_rho = 1e-7\ntol_shape = 1e-7\ntol_V = 1e-7\n";

static void steady(const char *const *over, double pre_zeta, double *V, double *E)
{
    ff_scene s;
    tu_scene(&s, ini, over);
    ff_sim sim;
    ff_steady_report rep;
    ff_err err = {0, ""};
    if (pre_zeta > 0) {
        char z[64];
        snprintf(z, sizeof z, "model.zeta=%g", pre_zeta);
        assert_int_equal(ff_scene_set(&s, z, &err), 0);
    }
    tu_init(&sim, &s);
    if (pre_zeta > 0) {
        assert_int_equal(ff_steady_solve(&sim, &rep, &err), 0);
        assert_true(rep.converged);
        assert_int_equal(ff_scene_set(&s, "model.zeta=1", &err), 0);
        assert_int_equal(ff_sim_update_model(&sim, &err), 0);
    }
    assert_int_equal(ff_steady_solve(&sim, &rep, &err), 0);
    if (!rep.converged) fail_msg("not converged: %s", rep.reason);
    printf("  %-40s V = %.9e E = %.9e, %ld steps, %ld factorisations, %.2f s\n",
           pre_zeta > 0 ? "continuation from zeta = 0.316" : (over && over[0] ? over[0] : "cold start"),
           sim.diag.V, sim.diag.E, rep.steps, rep.factorizations, rep.wall);
    *V = sim.diag.V;
    *E = sim.diag.E;
    ff_sim_free(&sim);
    ff_scene_free(&s);
}

static void test_path_independence(void **state)
{
    (void)state;
    double V0, E0, V[3], E[3], Vc, Ec;
    steady(NULL, 0, &V0, &E0);
    steady(NULL, 0.316, &V[0], &E[0]);
    const char *small[] = {"steady.dt0=0.05", "steady.growth=1.5", NULL};
    steady(small, 0, &V[1], &E[1]);
    const char *large[] = {"steady.dt0=8", "steady.growth=4", NULL};
    steady(large, 0, &V[2], &E[2]);
    const char *coarse[] = {"mesh.h=0.16970562748477142", NULL};
    steady(coarse, 0, &Vc, &Ec);
    double eV = fabs(V0 - Vc) / (sqrt(2.0) - 1), eE = fabs(E0 - Ec) / (sqrt(2.0) - 1);
    printf("  error estimates: V %.2e, E %.2e (relative %.2e, %.2e)\n", eV, eE,
           eV / fabs(V0), eE / E0);
    for (int k = 0; k < 3; k++) {
        printf("  path %d: |dV| = %.2e (%.1e of the estimate), |dE| = %.2e (%.1e)\n", k,
               fabs(V[k] - V0), fabs(V[k] - V0) / eV, fabs(E[k] - E0), fabs(E[k] - E0) / eE);
        assert_true(fabs(V[k] - V0) < 0.01 * eV);
        assert_true(fabs(E[k] - E0) < 0.01 * eE);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_path_independence)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
