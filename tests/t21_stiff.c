/* Stiff friction cases reach a steady state with finite fields and N
 * conserved (relative drift <= 1e-12), on the CI mesh (h 0.12, h_edge
 * 0.04), nu = 0.2, alpha = 0.5:
 *   stick-slip, contrast 1e4 (zeta 100 / 0.01), v* = 1e-7 (all slip but
 *     the stagnation points) and v* = 10 (all stick);
 *   patterned, contrast 1e4 (zeta_i 0.01, zeta_p 100), transition width
 *     one edge element (0.04);
 * and the fast rows of make stability (uniform friction): zeta = 1e-3 and
 * 1e3, nu = 0.01 and 2 (R* = 0.45, rho up to 3.9), traction edge alone
 * (mixed, lambda = 1).
 * Prints steps, iterations and factorisations per case. */
#include "tutil.h"
#include "ff_steady.h"

static const char *ini =
    "[model]\nnu = 0.2\nalpha = 0.5\nzeta = 0.01\n"
    "[friction]\nzeta_stick = 100\nzeta_slip = 0.01\n"
    "[mesh]\nh = 0.12\nh_edge = 0.04\nlayer = 0.3\n"
    "[time]\ndt = 0.5\nt_end = 1\nmode = steady\n"
    "[steady]\ntol_rho = 1e-6\ntol_shape = 1e-6\ntol_V = 1e-6\n";

static void run(const char *const *over)
{
    ff_scene s;
    tu_scene(&s, ini, over);
    ff_sim sim;
    ff_steady_report rep;
    ff_err err = {0, ""};
    tu_init(&sim, &s);
    double N0 = sim.diag.N;
    assert_int_equal(ff_steady_solve(&sim, &rep, &err), 0);
    int finite = 1;
    for (int i = 0; i < sim.mesh.nn; i++)
        finite &= isfinite(sim.v[2 * i]) && isfinite(sim.v[2 * i + 1]) &&
                  isfinite(sim.rho[i]) && sim.rho[i] > 0;
    double drift = fabs(sim.diag.N - N0) / N0;
    printf("  %s %s %s %s: %s, V = %.4e, E = %.4e, %ld steps, %ld iterations, "
           "%ld factorisations, N drift %.1e, residuals %.1e %.1e %.1e\n",
           over[0], over[1] ? over[1] : "", over[1] && over[2] ? over[2] : "",
           over[1] && over[2] && over[3] ? over[3] : "",
           rep.converged ? "converged" : rep.reason, sim.diag.V, sim.diag.E,
           rep.steps, rep.iters, rep.factorizations, drift, rep.res_rho,
           rep.res_shape, rep.res_V);
    assert_true(finite);
    assert_true(rep.converged);
    assert_true(drift <= 1e-12);
    ff_sim_free(&sim);
    ff_scene_free(&s);
}

static void test_stickslip_tiny(void **st)
{
    (void)st;
    const char *o[] = {"model.friction=stickslip", "friction.vstar=1e-7", NULL};
    run(o);
}

static void test_stickslip_large(void **st)
{
    (void)st;
    const char *o[] = {"model.friction=stickslip", "friction.vstar=10", NULL};
    run(o);
}

static void test_patterned_sharp(void **st)
{
    (void)st;
    const char *o[] = {"model.friction=patterned", "friction.contrast=1e4",
                       "friction.transition=0.04", NULL};
    run(o);
}

static void test_zeta_small(void **st)
{
    (void)st;
    const char *o[] = {"model.zeta=1e-3", NULL};
    run(o);
}

static void test_zeta_large(void **st)
{
    (void)st;
    const char *o[] = {"model.zeta=1e3", NULL};
    run(o);
}

static void test_nu_small(void **st)
{
    (void)st;
    const char *o[] = {"model.nu=0.01", "model.zeta=1", NULL};
    run(o);
}

static void test_nu_large(void **st)
{
    (void)st;
    const char *o[] = {"model.nu=2", "model.zeta=1", NULL};
    run(o);
}

static void test_traction_only(void **st)
{
    (void)st;
    const char *o[] = {"model.edge=mixed", "model.lambda=1", "model.zeta=1", NULL};
    run(o);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_stickslip_tiny),
                                       cmocka_unit_test(test_stickslip_large),
                                       cmocka_unit_test(test_patterned_sharp),
                                       cmocka_unit_test(test_zeta_small),
                                       cmocka_unit_test(test_zeta_large),
                                       cmocka_unit_test(test_nu_small),
                                       cmocka_unit_test(test_nu_large),
                                       cmocka_unit_test(test_traction_only)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
