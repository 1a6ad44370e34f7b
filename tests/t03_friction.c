/* Friction laws: the tangent K = -df/dv returned by each law matches
 * central finite differences of f, and is symmetric. */
#include "tutil.h"

static void check_law(const char *name)
{
    char ini[256];
    snprintf(ini, sizeof ini, "[model]\nnu = 0.2\nalpha = 0.5\nzeta = 3.7\n"
             "friction = %s\n[mesh]\nh = 0.2\n[time]\ndt = 0.1\nt_end = 1\n", name);
    ff_scene s;
    tu_scene(&s, ini, NULL);
    ff_friction fr;
    ff_err err;
    assert_int_equal(ff_friction_init(&fr, &s, &err), 0);
    const double vs[][2] = {{0.3, -0.2}, {1e-6, 2e-6}, {-4, 1}};
    ff_fpoint p = {0.2, -0.3, 1.17};
    double worst = 0;
    for (size_t k = 0; k < sizeof vs / sizeof vs[0]; k++) {
        double f[2], K[4];
        fr.eval(&fr, &p, vs[k], f, K);
        assert_true(fabs(K[1] - K[2]) <= 1e-14 * (fabs(K[0]) + fabs(K[3])));
        for (int j = 0; j < 2; j++) {
            double h = 1e-6 * fmax(1e-6, hypot(vs[k][0], vs[k][1]));
            double vp[2] = {vs[k][0], vs[k][1]}, vm[2] = {vs[k][0], vs[k][1]};
            double fp[2], fm[2], Kd[4];
            vp[j] += h;
            vm[j] -= h;
            fr.eval(&fr, &p, vp, fp, Kd);
            fr.eval(&fr, &p, vm, fm, Kd);
            for (int i = 0; i < 2; i++) {
                double fd = -(fp[i] - fm[i]) / (2 * h);
                double e = fabs(fd - K[2 * i + j]) / (fabs(K[0]) + fabs(K[3]));
                worst = fmax(worst, e);
            }
        }
    }
    printf("  %s friction: worst relative tangent error vs finite differences %.2e\n",
           name, worst);
    assert_true(worst < 1e-7);
    ff_scene_free(&s);
}

static void test_uniform(void **state) { (void)state; check_law("uniform"); }
static void test_density(void **state) { (void)state; check_law("density"); }

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_uniform),
                                       cmocka_unit_test(test_density)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
