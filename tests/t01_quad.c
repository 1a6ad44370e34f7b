/* Quadrature: every triangle rule integrates all monomials x^a y^b with
 * a + b <= degree exactly on the reference triangle (int = a! b!/(a+b+2)!),
 * and fails for some monomial of degree + 1 (the degree is sharp); the
 * n-point Gauss rule on [0, 1] integrates s^k exactly for k <= 2n - 1. */
#include "tutil.h"
#include "ff_quad.h"

static double fact(int n) { return n <= 1 ? 1.0 : n * fact(n - 1); }

static double tri_rule(const ff_quad_tri *q, int a, int b)
{
    double s = 0;
    for (int k = 0; k < q->n; k++) {
        double x = q->l[k][1], y = q->l[k][2];
        s += q->w[k] * pow(x, a) * pow(y, b);
    }
    return 0.5 * s; /* area of the reference triangle */
}

static void test_triangle_rules(void **state)
{
    (void)state;
    const ff_quad_tri *prev = NULL;
    for (int d = 1; d <= 5; d++) {
        const ff_quad_tri *q = ff_quad_tri_rule(d);
        assert_non_null(q);
        if (q == prev) continue;
        prev = q;
        assert_true(q->degree >= d);
        double wsum = 0;
        for (int k = 0; k < q->n; k++) wsum += q->w[k];
        assert_true(fabs(wsum - 1) < 1e-14);
        for (int a = 0; a <= q->degree; a++)
            for (int b = 0; a + b <= q->degree; b++) {
                double exact = fact(a) * fact(b) / fact(a + b + 2);
                double err = fabs(tri_rule(q, a, b) - exact) / exact;
                if (err > 1e-13)
                    fail_msg("degree-%d rule: x^%d y^%d error %g", q->degree, a, b, err);
            }
        double worst = 0;
        int e = q->degree + 1;
        for (int a = 0; a <= e; a++) {
            double exact = fact(a) * fact(e - a) / fact(e + 2);
            worst = fmax(worst, fabs(tri_rule(q, a, e - a) - exact) / exact);
        }
        printf("  triangle rule degree %d (%d points): worst relative error at "
               "degree %d = %.2e\n", q->degree, q->n, e, worst);
        assert_true(worst > 1e-8);
    }
    assert_null(ff_quad_tri_rule(6));
}

static void test_line_rules(void **state)
{
    (void)state;
    for (int n = 1; n <= 3; n++) {
        const double *s, *w;
        assert_int_equal(ff_quad_line(n, &s, &w), 0);
        for (int k = 0; k <= 2 * n; k++) {
            double sum = 0;
            for (int i = 0; i < n; i++) sum += w[i] * pow(s[i], k);
            double err = fabs(sum - 1.0 / (k + 1));
            if (k <= 2 * n - 1) assert_true(err < 1e-14);
            else assert_true(err > 1e-6);
        }
    }
    const double *s, *w;
    assert_int_equal(ff_quad_line(4, &s, &w), -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_triangle_rules),
                                       cmocka_unit_test(test_line_rules)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
