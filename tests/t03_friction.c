/* Friction laws: the tangent K = -df/dv returned by each law matches
 * central finite differences of f and is symmetric; f = -d phi/dv for the
 * potential phi.  Stick-slip: f is continuous with a continuous slope
 * across both ends of the corner, slopes eta1 and eta2 outside it, and
 * concave.  Patterned: eta(d) is eta_p at the edge, eta_i deep inside. */
#include "tutil.h"

static void check_law(const char *name)
{
    char ini[512];
    snprintf(ini, sizeof ini, "[model]\nnu = 0.2\nalpha = 0.5\nzeta = 3.7\n"
             "friction = %s\n[friction]\nzeta_stick = 50\nzeta_slip = 0.5\n"
             "vstar = 0.35\ncontrast = 30\nband = 0.1\ntransition = 0.1\nbeta = 0.8\n"
             "[mesh]\nh = 0.2\n[time]\ndt = 0.1\nt_end = 1\n", name);
    ff_scene s;
    tu_scene(&s, ini, NULL);
    ff_friction fr;
    ff_err err;
    assert_int_equal(ff_friction_init(&fr, &s, &err), 0);
    /* speeds 0.36 (stick-slip: slip), 2e-6, 4.1, 0.2 (stick), 0.33 (corner) */
    const double vs[][2] = {{0.3, -0.2}, {1e-6, 2e-6}, {-4, 1}, {0.12, 0.16},
                            {-0.198, 0.264}};
    ff_fpoint p = {0.2, -0.3, 1.17, 0.3, {0.4, -0.7}};
    double worst = 0, worst_phi = 0;
    for (size_t k = 0; k < sizeof vs / sizeof vs[0]; k++) {
        double f[2], K[4];
        fr.eval(&fr, &p, vs[k], f, K);
        assert_true(fabs(K[1] - K[2]) <= 1e-14 * (fabs(K[0]) + fabs(K[3])));
        for (int j = 0; j < 2; j++) {
            double h = 1e-6 * fmax(1e-2, hypot(vs[k][0], vs[k][1]));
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
            double dphi = (fr.potential(&fr, &p, vp) - fr.potential(&fr, &p, vm)) / (2 * h);
            worst_phi = fmax(worst_phi, fabs(dphi + f[j]) / (hypot(f[0], f[1]) + 1e-300));
        }
    }
    printf("  %s friction: worst relative error vs finite differences: tangent "
           "%.2e, potential %.2e\n", name, worst, worst_phi);
    assert_true(worst < 1e-7);
    assert_true(worst_phi < 1e-7);
    ff_scene_free(&s);
}

/* f and f' at both ends of the corner [0.9 v*, v*], approached from both
 * sides: jumps relative to eta1 v* and eta1 */
static void test_stickslip_shape(void **state)
{
    (void)state;
    ff_friction fr = {0};
    fr.eta1 = 100;
    fr.eta2 = 0.01;
    fr.vstar = 1e-3;
    fr.v1 = 0.9e-3;
    double jf = 0, jd = 0, conc = 0, ends[2] = {fr.v1, fr.vstar};
    for (int k = 0; k < 2; k++) {
        double fa, da, fb, db;
        ff_stickslip(&fr, ends[k] * (1 - 1e-12), &fa, &da, NULL);
        ff_stickslip(&fr, ends[k] * (1 + 1e-12), &fb, &db, NULL);
        jf = fmax(jf, fabs(fb - fa) / (fr.eta1 * fr.vstar));
        jd = fmax(jd, fabs(db - da) / fr.eta1);
    }
    double f, d, prev = HUGE_VAL;
    for (int i = 0; i <= 1000; i++) { /* slope non-increasing: concave */
        ff_stickslip(&fr, 2e-3 * i / 1000.0, &f, &d, NULL);
        conc = fmax(conc, d - prev);
        prev = d;
    }
    double f1, d1, f2, d2;
    ff_stickslip(&fr, 0.5e-3, &f1, &d1, NULL);
    ff_stickslip(&fr, 5e-3, &f2, &d2, NULL);
    printf("  stick-slip: jumps at the corner ends: f %.1e, f' %.1e; largest "
           "slope increase %.1e; slopes %g, %g\n", jf, jd, conc, d1, d2);
    assert_true(jf < 1e-10);
    assert_true(jd < 1e-8);
    assert_true(conc <= 0);
    assert_true(d1 == 100 && d2 == 0.01);
}

static void test_patterned_profile(void **state)
{
    (void)state;
    ff_friction fr = {0};
    fr.eta = 0.01;
    fr.eta_p = 1.0;
    fr.band = 0.1;
    fr.width = 0.04;
    double e0 = ff_patterned_eta(&fr, 0), e1 = ff_patterned_eta(&fr, 0.08);
    double em = ff_patterned_eta(&fr, 0.1), e2 = ff_patterned_eta(&fr, 0.12);
    double e3 = ff_patterned_eta(&fr, 0.5);
    printf("  patterned: eta(0) %g, eta(0.08) %g, eta(0.1) %g, eta(0.12) %g, "
           "eta(0.5) %g\n", e0, e1, em, e2, e3);
    assert_true(e0 == 1.0 && e1 == 1.0);
    assert_true(fabs(em - 0.505) < 1e-15);
    assert_true(e2 == 0.01 && e3 == 0.01);
}

static void test_stickslip(void **state) { (void)state; check_law("stickslip"); }
static void test_patterned(void **state) { (void)state; check_law("patterned"); }
static void test_propelled(void **state) { (void)state; check_law("propelled"); }
static void test_uniform(void **state) { (void)state; check_law("uniform"); }
static void test_density(void **state) { (void)state; check_law("density"); }

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_uniform),
                                       cmocka_unit_test(test_density),
                                       cmocka_unit_test(test_stickslip),
                                       cmocka_unit_test(test_patterned),
                                       cmocka_unit_test(test_propelled),
                                       cmocka_unit_test(test_stickslip_shape),
                                       cmocka_unit_test(test_patterned_profile)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
