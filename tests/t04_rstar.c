/* Rest radius: the closed-form cubic (tension edge, p = 3/2) satisfies
 * R0^3 - R*^3 = nu R*^2; the general root finder agrees with it; mixed and
 * traction edges satisfy g(1/R*^2) = -(1-lambda) nu/R* + lambda F0; nu = 0
 * gives R* = R0; lambda F0 >= 1 is refused. */
#include "tutil.h"

#include "ff_parts.h"

static double rstar(const char *extra, const char *const *over, int expect_rc)
{
    char ini[512];
    snprintf(ini, sizeof ini, "[model]\nnu = 0.4\nalpha = 0\nzeta = 1\n%s"
             "[mesh]\nh = 0.2\n[time]\ndt = 0.1\nt_end = 1\n", extra);
    ff_scene s;
    tu_scene(&s, ini, over);
    double R = 0;
    ff_err err = {0, ""};
    int rc = ff_rest_radius(&s, &R, &err);
    assert_int_equal(rc, expect_rc);
    ff_scene_free(&s);
    return R;
}

static void test_cubic(void **state)
{
    (void)state;
    const double nus[] = {0, 0.1, 0.2, 0.4, 0.8, 2.0};
    for (size_t k = 0; k < sizeof nus / sizeof nus[0]; k++) {
        char nu[64];
        snprintf(nu, sizeof nu, "model.nu=%g", nus[k]);
        const char *over[] = {nu, NULL};
        double R = rstar("", over, 0);
        double res = 1 - R * R * R - nus[k] * R * R;
        /* same equation through the general (Brent) path: mixed, lambda 0 */
        const char *over2[] = {nu, "model.lambda=0", NULL};
        double Rb = rstar("edge = mixed\n", over2, 0);
        printf("  nu = %.2f: R* = %.15f (cubic residual %.1e, Brent %.1e apart)\n",
               nus[k], R, res, fabs(R - Rb));
        assert_true(fabs(res) < 1e-14);
        assert_true(fabs(R - Rb) < 1e-12);
        if (nus[k] == 0) assert_true(fabs(R - 1) < 1e-15);
    }
}

static void test_blend(void **state)
{
    (void)state;
    const double lambdas[] = {0.25, 0.5, 1.0};
    for (size_t k = 0; k < 3; k++) {
        char lam[64];
        snprintf(lam, sizeof lam, "model.lambda=%g", lambdas[k]);
        const char *over[] = {lam, NULL};
        for (int p2 = 0; p2 < 2; p2++) {
            double R = rstar(p2 ? "edge = mixed\neos_exponent = 2\n" : "edge = mixed\n",
                             over, 0);
            double p = p2 ? 2.0 : 1.5, l = lambdas[k];
            double g = 1 - pow(1 / (R * R), p);
            double bal = -(1 - l) * 0.4 / R + l * 0.4;
            assert_true(fabs(g - bal) < 1e-13);
        }
    }
    /* lambda F0 >= 1: refused by the scene (FILE:LINE: key, before any
     * run) and, should a caller build such a scene by hand, by the root
     * finder itself */
    char ini[256], path[] = "/tmp/ff_test_XXXXXX";
    snprintf(ini, sizeof ini, "[model]\nnu = 0.4\nalpha = 0\nzeta = 1\n"
             "edge = traction\n[mesh]\nh = 0.2\n[time]\ndt = 0.1\nt_end = 1\n");
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    FILE *f = fdopen(fd, "w");
    fputs(ini, f);
    fclose(f);
    char *bad[] = {"model.F0=1.2"};
    ff_scene s;
    ff_err err = {0, ""};
    assert_int_equal(ff_scene_load(&s, path, bad, 1, &err), FF_EINPUT);
    printf("  F0 1.2, traction edge: %s\n", err.msg);
    assert_non_null(strstr(err.msg, "model.F0"));
    char *ok[] = {"model.F0=0.9"};
    assert_int_equal(ff_scene_load(&s, path, ok, 1, &err), FF_OK);
    unlink(path);
    s.F0 = 1.2;
    double R = 0;
    assert_int_equal(ff_rest_radius(&s, &R, &err), FF_EINPUT);
    ff_scene_free(&s);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_cubic),
                                       cmocka_unit_test(test_blend)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
