/* Newton's method on the step's convex velocity functional (ff_newton.c)
 * for stick-slip friction with contrast eta1/eta2 = 1e4 (zeta 100 / 0.01):
 * the fountain-flow velocity of the rest disk with alpha = 1 switched on,
 * from a zero start, from a start 1e3 times too fast and from a random
 * start.
 *  - stiff cases, corner 0.1 (the scenes' law): v* = 1e-7 (everything
 *    slips), 1e-3 (the corner is crossed inside the cluster), 10
 *    (everything sticks): each start converges to the same minimiser
 *    (1e-9 relative).
 *  - rate, v* = 1e-3: the observed order p = log(r_k+1/r_k) /
 *    log(r_k/r_k-1) on the last triple of full steps above 1e-12 r_0 is at
 *    least 1.5 from every start: above the 1 of a linear rate.  Measured
 *    1.73, 1.79, 1.98: only two or three iterations lie in the quadratic
 *    regime before roundoff, because the Hessian's Lipschitz constant is
 *    ~ eta1 / (0.1 v*) (the slope falls by 1e4 over 0.1 v*); the residual
 *    histories are printed. */
#include "tutil.h"

#include "ff_parts.h"
#include "ff_newton.h"

static const char *ini =
    "[model]\nnu = 0.2\nalpha = 1\nzeta = 1\nfriction = stickslip\n"
    "[friction]\nzeta_stick = 100\nzeta_slip = 0.01\n"
    "[mesh]\nh = 0.08\nh_edge = 0.025\nlayer = 0.3\n"
    "[time]\ndt = 1\nt_end = 1\ntol_step = 1e-13\nsolver = spd\n";

static double run(ff_sim *sim, int start, double *v, double *order)
{
    size_t nn = (size_t)sim->mesh.nn;
    double *g = malloc(nn * sizeof *g), *load = malloc(2 * nn * sizeof *load);
    for (size_t i = 0; i < nn; i++) g[i] = ff_eos_g(&sim->eos, sim->rho[i]);
    ff_edge_load(sim, sim->mesh.x, load);
    srand(7);
    for (size_t i = 0; i < 2 * nn; i++)
        v[i] = start == 0 ? 0.0 : start == 1 ? 10.0 * (i % 2 ? 1 : -0.5)
                                            : 0.1 * (rand() / (double)RAND_MAX - 0.5);
    ff_newton_report rep;
    ff_err err = {0, ""};
    if (ff_newton_velocity(sim, sim->mesh.x, sim->rho, g, load, v, &rep, &err))
        fail_msg("newton: %s", err.msg);
    int n = rep.iters < FF_NEWTON_TRACE ? rep.iters : FF_NEWTON_TRACE;
    printf("    start %d: %d iterations, %d halvings; ||R||:", start, rep.iters,
           rep.halvings);
    for (int k = 0; k < n; k++) printf(" %.1e", rep.res[k]);
    printf("\n");
    *order = 0;
    for (int k = 1; k + 1 < n; k++)
        if (rep.step[k] == 1.0 && rep.step[k - 1] == 1.0 &&
            rep.res[k + 1] > 1e-12 * rep.res[0])
            *order = log(rep.res[k + 1] / rep.res[k]) /
                     log(rep.res[k] / rep.res[k - 1]);
    free(g);
    free(load);
    return rep.iters;
}

static void check(const char *vstar, const char *corner, int rate)
{
    char o[64], c[64];
    snprintf(o, sizeof o, "friction.vstar=%s", vstar);
    snprintf(c, sizeof c, "friction.corner=%s", corner);
    const char *over[] = {o, c, NULL};
    ff_scene s;
    tu_scene(&s, ini, over);
    ff_sim sim;
    tu_init(&sim, &s);
    size_t n = 2 * (size_t)sim.mesh.nn;
    double *v0 = malloc(n * sizeof *v0), *v = malloc(n * sizeof *v);
    printf("  v* = %s, corner %s:\n", vstar, corner);
    double p, pmin = HUGE_VAL, diff = 0, vmax = 0;
    for (int start = 0; start < 3; start++) {
        run(&sim, start, start ? v : v0, &p);
        printf("    observed order %.2f\n", p);
        pmin = fmin(pmin, p);
        for (size_t i = 0; start && i < n; i++) {
            diff = fmax(diff, fabs(v[i] - v0[i]));
            vmax = fmax(vmax, fabs(v0[i]));
        }
    }
    printf("    max|v - v(start 0)| / max|v| = %.1e\n", diff / vmax);
    assert_true(diff <= 1e-9 * vmax);
    if (rate) assert_true(pmin >= 1.5);
    free(v0);
    free(v);
    ff_sim_free(&sim);
    ff_scene_free(&s);
}

static void test_tiny_vstar(void **st) { (void)st; check("1e-7", "0.1", 0); }
static void test_corner(void **st) { (void)st; check("1e-3", "0.1", 1); }
static void test_large_vstar(void **st) { (void)st; check("10", "0.1", 0); }

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_tiny_vstar),
                                       cmocka_unit_test(test_corner),
                                       cmocka_unit_test(test_large_vstar)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
