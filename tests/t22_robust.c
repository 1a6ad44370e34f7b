/* Regressions of the steady driver at the points that failed before the
 * edge nodes moved on rays with the kinematic condition on the new edge
 * (issue 10), each a cold start from the alpha = 0 rest state on the CI
 * mesh (h 0.12, h_edge 0.04, layer 0.3), nu 0.2, alpha 1, steady
 * tolerances 1e-6, no cap on the pseudo-time step:
 *   uniform friction, zeta = 1 and 0.01;
 *   stick-slip 100 / 0.01 next to the optimum: v* = 2e-3 along the
 *   continuation from v* = 1e-3 that Fig. 2(b) uses, and v* = 3e-3 and
 *   1e-2 cold on the figure mesh (h 0.08, h_edge 0.025);
 *   self-propulsion v0 = -grad rho on every cell (beta = 1, zeta = 1);
 *   self-propulsion in the interior (Fig. 3(b): band 0.1, recovered
 *   gradient) at zeta = 10 with the fixed growth: beta = 0.6 on the CI
 *   mesh, within 1e-6 of V of the state converged to 1e-10 (the mid-step
 *   density flux made those steps wander), and beta = 0.2 on the figure
 *   mesh (its residuals stalled near 1e-5 before the CIP density step).
 * Each must converge; steps, iterations and factorisations are printed,
 * and the run must conserve N: the identity sum_a D_ab = int phi_b holds
 * exactly, so the drift is the density solve's roundoff, which grows with
 * the condition of M - dt C at pseudo-time steps of 1e4 (measured 3e-12
 * over the 29 steps of the self-propelled run, <= 6e-15 for the others):
 * relative drift < 1e-11. */
#include "ff_steady.h"
#include "tutil.h"

static const char *ini =
    "[model]\nnu = 0.2\nalpha = 1\nzeta = 1\n"
    "[friction]\nzeta_stick = 100\nzeta_slip = 0.01\n"
    "[mesh]\nh = 0.12\nh_edge = 0.04\nlayer = 0.3\n"
    "[time]\ndt = 0.5\nt_end = 1\nmode = steady\n"
    "[steady]\ndt0 = 0.5\ngrowth = 2\nsteps_max = 400\n"
    "tol_rho = 1e-6\ntol_shape = 1e-6\ntol_V = 1e-6\n";

static double point(const char *name, const char *const *over)
{
    ff_scene s;
    tu_scene(&s, ini, over);
    ff_sim sim;
    tu_init(&sim, &s);
    double N0 = sim.diag.N;
    ff_steady_report rep;
    ff_err err = {0, ""};
    if (ff_steady_solve(&sim, &rep, &err)) fail_msg("%s: %s", name, err.msg);
    printf("  %-22s converged %d: %3ld steps, %4ld rejected, %5ld iterations "
           "(%.1f per step), %3ld factorisations, %.1f s; V = %.6e, E = %.6e\n",
           name, rep.converged, rep.steps, rep.rejected, rep.iters,
           (double)rep.iters / (double)(rep.steps > 0 ? rep.steps : 1),
           rep.factorizations, rep.wall, sim.diag.V, sim.diag.E);
    if (!rep.converged) printf("    reason: %s\n", rep.reason);
    assert_true(rep.converged);
    printf("    N drift %.2e\n", fabs(sim.diag.N - N0) / N0);
    assert_true(fabs(sim.diag.N - N0) < 1e-11 * N0);
    double V = sim.diag.V;
    ff_sim_free(&sim);
    ff_scene_free(&s);
    return V;
}

static void test_uniform(void **state)
{
    (void)state;
    const char *z1[] = {NULL};
    const char *z001[] = {"model.zeta=0.01", NULL};
    point("uniform zeta 1", z1);
    point("uniform zeta 0.01", z001);
}

/* along the Fig. 2(b) continuation: v* = 1e-3, 2e-3, 3e-3, 1e-2, each
 * point from the previous steady state */
static void test_stickslip(void **state)
{
    (void)state;
    const char *over[] = {"model.friction=stickslip", "friction.vstar=1e-3", NULL};
    ff_scene s;
    tu_scene(&s, ini, over);
    ff_sim sim;
    tu_init(&sim, &s);
    const char *vs[] = {"friction.vstar=1e-3", "friction.vstar=2e-3"};
    for (int k = 0; k < 2; k++) {
        ff_err err = {0, ""};
        ff_steady_report rep;
        if (ff_scene_set(&s, vs[k], &err) || ff_sim_update_model(&sim, &err))
            fail_msg("%s", err.msg);
        if (ff_steady_solve(&sim, &rep, &err)) fail_msg("%s", err.msg);
        printf("  stick-slip %-18s converged %d: %3ld steps, %4ld rejected, %5ld "
               "iterations (%.1f per step), %3ld factorisations, %.1f s; V = %.6e, "
               "E = %.6e\n", vs[k] + 9, rep.converged, rep.steps, rep.rejected,
               rep.iters, (double)rep.iters / (double)(rep.steps > 0 ? rep.steps : 1),
               rep.factorizations, rep.wall, sim.diag.V, sim.diag.E);
        if (!rep.converged) printf("    reason: %s\n", rep.reason);
        assert_true(rep.converged);
    }
    ff_sim_free(&sim);
    ff_scene_free(&s);
    /* cold starts on the figure mesh (h 0.08, h_edge 0.025): on the CI mesh
     * v* = 3e-3 drains the rear stagnation point (README, weak points) */
    const char *a[] = {"model.friction=stickslip", "friction.vstar=3e-3",
                       "mesh.h=0.08", "mesh.h_edge=0.025", NULL};
    const char *b[] = {"model.friction=stickslip", "friction.vstar=1e-2",
                       "mesh.h=0.08", "mesh.h_edge=0.025", NULL};
    point("stick-slip 3e-3 fine", a);
    point("stick-slip 1e-2 fine", b);
}

static void test_propelled(void **state)
{
    (void)state;
    const char *p[] = {"model.friction=propelled", "friction.beta=1",
                       "friction.band=1e-6", "friction.transition=1e-6",
                       "friction.recover=0", NULL};
    point("propelled everywhere", p);
    /* in the band at zeta = 10 with the fixed growth: with the density flux
     * on the mid-step mesh the large steps did not contract (V wandering by
     * 1e-3 from step to step, a stop on a dip of res_shape 3.8e-4 away,
     * README); now the point converges, and to the state of tolerances
     * 1e-10 within 1e-6 of V */
    const char *q[] = {"model.friction=propelled", "friction.beta=0.6",
                       "model.zeta=10", NULL};
    const char *qt[] = {"model.friction=propelled", "friction.beta=0.6",
                        "model.zeta=10", "steady.tol_rho=1e-10",
                        "steady.tol_shape=1e-10", "steady.tol_V=1e-10", NULL};
    double V = point("band z10 beta 0.6", q), Vt = point("  same, tol 1e-10", qt);
    printf("    |V - V(tol 1e-10)| / |V| = %.2e\n", fabs(V - Vt) / fabs(Vt));
    assert_true(fabs(V - Vt) < 1e-6 * fabs(Vt));
    const char *r[] = {"model.friction=propelled", "friction.beta=0.2",
                       "model.zeta=10", "mesh.h=0.08", "mesh.h_edge=0.025", NULL};
    point("band z10 beta 0.2 fine", r);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_uniform),
                                       cmocka_unit_test(test_stickslip),
                                       cmocka_unit_test(test_propelled)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
