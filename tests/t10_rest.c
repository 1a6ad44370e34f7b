/* alpha = 0.  (a) The disk at R* with rho* settles to a rest state: at three
 * mesh sizes, the radius error against R* (second order expected), the
 * remaining max|v| (spurious current) and |V| < 1e-10.  (b) Relaxation from
 * the stress-free disk (R0, rho0): the final radius error against R*, order
 * at least 1.5. */
#include "tutil.h"

static const char *ini =
    "[model]\nnu = 0.2\nalpha = 0\nzeta = 1\n"
    "[mesh]\nh = 0.2\n[time]\ndt = 0.5\nt_end = 60\n";

typedef struct {
    double h, rad_err, v_max, V;
} rest_result;

static rest_result settle(double h, const char *init)
{
    char hs[64], is[64];
    snprintf(hs, sizeof hs, "mesh.h=%g", h);
    snprintf(is, sizeof is, "time.init=%s", init);
    const char *over[] = {hs, is, NULL};
    ff_scene s;
    tu_scene(&s, ini, over);
    ff_sim sim;
    tu_init(&sim, &s);
    tu_run(&sim, s.dt, s.t_end);
    rest_result r = {tu_hedge(&sim), fabs(sim.diag.radius - sim.R_star) / sim.R_star,
                     sim.diag.v_max, fabs(sim.diag.V)};
    ff_sim_free(&sim);
    ff_scene_free(&s);
    return r;
}

static void convergence(const char *init, double min_order, int check_vmax)
{
    const double hs[3] = {0.2, 0.1, 0.05};
    rest_result r[3];
    for (int k = 0; k < 3; k++) {
        r[k] = settle(hs[k], init);
        printf("  init=%s h_edge = %.4f: |R - R*|/R* = %.3e, max|v| = %.3e, "
               "|V| = %.3e", init, r[k].h, r[k].rad_err, r[k].v_max, r[k].V);
        if (k)
            printf(", orders: radius %.2f", tu_order(r[k - 1].rad_err, r[k].rad_err,
                                                     r[k - 1].h, r[k].h));
        printf("\n");
        assert_true(r[k].V < 1e-10);
    }
    for (int k = 1; k < 3; k++) {
        assert_true(r[k].rad_err < r[k - 1].rad_err);
        assert_true(tu_order(r[k - 1].rad_err, r[k].rad_err, r[k - 1].h, r[k].h) >
                    min_order);
        if (check_vmax) assert_true(r[k].v_max <= r[k - 1].v_max || r[k].v_max < 1e-12);
    }
}

static void test_rest(void **state) { (void)state; convergence("rest", 1.5, 1); }
static void test_relax(void **state) { (void)state; convergence("reference", 1.5, 0); }

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_rest),
                                       cmocka_unit_test(test_relax)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
