/* Uniform friction, nu = 0.2, alpha = 1, zeta = 1: the cluster migrates
 * against the tension gradient (V < 0); V settles, |dV/dt| / |V| < 1e-6 at
 * the end; the lateral speed stays at the level of the mesh asymmetry,
 * |V_x| < 1e-3 |V|; V from the centre of mass and from the geometric centre
 * agree at the steady state.  Steady consistency: the same steady state
 * with dt and 10 dt gives V and E equal to 1e-6 relative. */
#include "tutil.h"

static const char *ini = "[model]\nnu = 0.2\nalpha = 1\nzeta = 1\n"
                         "[mesh]\nh = 0.1\n[time]\ndt = 0.5\nt_end = 600\n";

static void steady(double dt, double *V, double *E)
{
    char d[64];
    snprintf(d, sizeof d, "time.dt=%g", dt);
    const char *over[] = {d, NULL};
    ff_scene s;
    tu_scene(&s, ini, over);
    ff_sim sim;
    tu_init(&sim, &s);
    double Vx_max = 0;
    while (sim.t < s.t_end * (1 - 1e-12)) {
        tu_step(&sim, s.dt);
        if (sim.t > 50) Vx_max = fmax(Vx_max, fabs(sim.diag.Vx));
    }
    const ff_diag *g = &sim.diag;
    printf("  dt = %g: V = %.10e (geometric centre %.10e), E = %.10e, "
           "|dV/dt|/|V| = %.2e, max|Vx|/|V| = %.2e, res_rho = %.2e, "
           "%ld steps, %ld factorisations\n",
           dt, g->V, g->Vgeo, g->E, g->res_V / fabs(g->V), Vx_max / fabs(g->V),
           g->res_rho, sim.step, ff_sim_factorizations(&sim));
    assert_true(g->V < 0);
    assert_true(g->res_V < 1e-6 * fabs(g->V));
    assert_true(Vx_max < 1e-3 * fabs(g->V));
    assert_true(fabs(g->Vgeo - g->V) < 1e-5 * fabs(g->V));
    *V = g->V;
    *E = g->E;
    ff_sim_free(&sim);
    ff_scene_free(&s);
}

static void test_uniform_steady(void **state)
{
    (void)state;
    double V1, E1, V2, E2;
    steady(0.5, &V1, &E1);
    steady(5.0, &V2, &E2);
    printf("  dt vs 10 dt: relative difference V %.2e, E %.2e\n",
           fabs(V1 - V2) / fabs(V1), fabs(E1 - E2) / E1);
    assert_true(fabs(V1 - V2) < 1e-6 * fabs(V1));
    assert_true(fabs(E1 - E2) < 1e-6 * E1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_uniform_steady)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
