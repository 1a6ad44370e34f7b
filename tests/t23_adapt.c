/* The adaptive sweep (ff_adapt.c) on a curve with a known maximum, a mock
 * of the steady solve: in u = log10 x,
 *     E(u) = E0 exp(-((u - u0) / w)^2),  V(u) = E(u)^(1/2) (a peak too),
 * with the peak between grid points and narrow against the grid, like the
 * stick-slip optimum (E changes by decades within half a decade):
 * u0 = -2.37, w = 0.15, E0 = 0.7, grid 2 points per decade over [-4, -1].
 *  - refinement (refine = 0.1, min_step 0.02): every neighbour pair left
 *    differs by at most a tenth of the curve's range of log10 E and of its
 *    max V, or is at most 0.04 decade apart;
 *  - the maximum of E is located to the stated xtol (1e-3 decade) in at
 *    most 30 solves, E at it within 1e-5 relative of E0; the maximum of
 *    |V| is found at the same u;
 *  - a solve that fails to converge stops the search, which then reports
 *    converged = 0 and the best point it had;
 *  - every solve continues from a converged point at most the current
 *    spacing away (the callback checks it). */
#include "tutil.h"
#include "ff_adapt.h"

static const double u0 = -2.37, w = 0.15, E0 = 0.7;

typedef struct {
    const ff_adapt_curve *c;
    int solves;
    double fail_above; /* u beyond which a solve does not converge */
    double max_jump;   /* largest |u - u_from| of a continuation    */
} mock;

static int solve(void *ctx, double x, int from, double *V, double *E,
                 int *converged, ff_err *err)
{
    (void)err;
    mock *m = ctx;
    double u = log10(x);
    if (from >= 0) {
        assert_true(m->c->conv[from]);
        m->max_jump = fmax(m->max_jump, fabs(u - log10(m->c->x[from])));
    }
    m->solves++;
    *E = E0 * exp(-pow((u - u0) / w, 2));
    *V = sqrt(*E);
    *converged = u < m->fail_above;
    return FF_OK;
}

/* The grid u = -4, -3.5, .., -1, each point continued from the last. */
static void grid(ff_adapt_curve *c, mock *m)
{
    ff_err err = {0, ""};
    c->n = 0;
    for (int i = 0; i <= 6; i++)
        assert_int_equal(ff_adapt_add(c, pow(10.0, -4 + 0.5 * i), c->n - 1,
                                      FF_ADAPT_GRID, solve, m, &err), FF_OK);
}

static void test_refine_and_maximum(void **st)
{
    (void)st;
    static ff_adapt_curve c;
    mock m = {&c, 0, HUGE_VAL, 0};
    ff_err err = {0, ""};
    grid(&c, &m);
    ff_adapt_opts o = {1, 0.1, 0.02, 1e-3, 200};
    int added;
    assert_int_equal(ff_adapt_refine(&c, &o, solve, &m, &added, &err), FF_OK);
    int perm[FF_ADAPT_MAX];
    ff_adapt_order(&c, perm);
    double lo = HUGE_VAL, hi = -HUGE_VAL, vmax = 0;
    for (int k = 0; k < c.n; k++) {
        lo = fmin(lo, log10(c.E[k]));
        hi = fmax(hi, log10(c.E[k]));
        vmax = fmax(vmax, c.V[k]);
    }
    for (int k = 0; k + 1 < c.n; k++) {
        int a = perm[k], b = perm[k + 1];
        double gap = log10(c.x[b] / c.x[a]);
        int ok = gap <= 0.04 + 1e-12 ||
                 (fabs(log10(c.E[b] / c.E[a])) <= 0.1 * (hi - lo) &&
                  fabs(c.V[b] - c.V[a]) <= 0.1 * vmax);
        assert_true(ok);
    }
    printf("  refinement: %d points added, largest continuation %.3f decade\n",
           added, m.max_jump);
    int before = m.solves;
    ff_adapt_max mx;
    assert_int_equal(ff_adapt_maximum(&c, 0, &o, solve, &m, &mx, &err), FF_OK);
    printf("  maximum of E: u = %.6f (exact %.6f), E = %.8f (exact %.8f), "
           "bracket %.2e decade, %d solves\n", log10(mx.x), u0, mx.value, E0,
           log10(mx.x_hi / mx.x_lo), m.solves - before);
    assert_true(mx.found && mx.converged);
    assert_true(m.solves - before <= 30);
    assert_true(log10(mx.x_hi / mx.x_lo) <= 1e-3);
    assert_true(fabs(log10(mx.x) - u0) <= 1e-3);
    assert_true(fabs(mx.value / E0 - 1) <= 1e-5);
    ff_adapt_max mv;
    assert_int_equal(ff_adapt_maximum(&c, 1, &o, solve, &m, &mv, &err), FF_OK);
    assert_true(mv.found && mv.converged);
    assert_true(fabs(log10(mv.x) - u0) <= 1e-3);
    assert_true(m.max_jump <= 0.5 + 1e-12);
}

static void test_failed_search(void **st)
{
    (void)st;
    static ff_adapt_curve c;
    mock m = {&c, 0, HUGE_VAL, 0};
    ff_err err = {0, ""};
    grid(&c, &m);
    m.fail_above = u0 - 0.01; /* the peak itself does not converge */
    ff_adapt_opts o = {1, 0.0, 0.02, 1e-3, 200};
    ff_adapt_max mx;
    assert_int_equal(ff_adapt_maximum(&c, 0, &o, solve, &m, &mx, &err), FF_OK);
    assert_true(mx.found);
    assert_false(mx.converged);
    assert_true(c.conv[mx.index]);
    assert_true(log10(mx.x) < m.fail_above);
    printf("  failed search: stopped after %d solves, best u = %.4f\n",
           mx.evaluations, log10(mx.x));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_refine_and_maximum),
        cmocka_unit_test(test_failed_search),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
