/* The leading eigenvalues of a steady state (ff_stab.h).  Asserted: the
 * eigenpairs' residuals are at roundoff; the states the paper's protocol
 * reaches (physical time from rest: the rest disk, uniform friction
 * alpha 1, the stick-slip optimum of the CI Fig. 2(b) curve nu 0.2,
 * alpha 0.5 at v* = 1.785e-3) have no growing mode among those found; the
 * leading eigenvalue converges under mesh refinement (h_edge 0.057, 0.04,
 * 0.028, observed order printed).
 *
 * Asserted against time stepping, which does not use the eigen-solver:
 * from z* + eps phi the steady driver's step (backward Euler, flux on the
 * new mesh, recentred) maps the amplitude by mu = 1 / (1 - dt lambda)
 * per step; over K steps of dt = 1/|lambda| the rate (1 - 1/mu) / dt,
 * mu = (a_K / a_0)^(1/K), must equal lambda within 1%.  Physical time
 * (mid-step flux mesh, dt 0.1) is printed beside it. */
#include "tutil.h"
#include "ff_stab.h"
#include "ff_steady.h"

static const char *ini =
    "[model]\nnu = 0.2\nalpha = 1\nzeta = 1\n"
    "[friction]\nzeta_stick = 100\nzeta_slip = 0.01\n"
    "[mesh]\nh = 0.12\nh_edge = 0.04\nlayer = 0.3\n"
    "[time]\ndt = 0.5\nt_end = 1\nmode = steady\n"
    "[steady]\ntol_rho = 1e-10\ntol_shape = 1e-10\ntol_V = 1e-10\n"
    "steps_max = 1000\n[stability]\nmodes = 4\n";

typedef struct {
    double *x, *rho;
} state;

static void save(const ff_sim *sim, state *st)
{
    size_t nn = (size_t)sim->mesh.nn;
    st->x = malloc(sizeof(double) * 2 * nn);
    st->rho = malloc(sizeof(double) * nn);
    assert_non_null(st->x);
    assert_non_null(st->rho);
    memcpy(st->x, sim->mesh.x, sizeof(double) * 2 * nn);
    memcpy(st->rho, sim->rho, sizeof(double) * nn);
}

static void load(ff_sim *sim, const state *st, const ff_stab_result *r, double eps)
{
    size_t nn = (size_t)sim->mesh.nn;
    for (size_t i = 0; i < 2 * nn; i++) sim->mesh.x[i] = st->x[i] + eps * r->mode_y[i];
    for (size_t i = 0; i < nn; i++) sim->rho[i] = st->rho[i] + eps * r->mode_rho[i];
    ff_coupled_recentre(sim);
    ff_diag_compute(sim, sim->rho, 0.0);
}

static double amplitude(const ff_sim *sim, const state *st, const ff_stab_result *r)
{
    size_t nn = (size_t)sim->mesh.nn;
    double num = 0, den = 0;
    for (size_t i = 0; i < 2 * nn; i++) {
        num += (sim->mesh.x[i] - st->x[i]) * r->mode_y[i];
        den += r->mode_y[i] * r->mode_y[i];
    }
    for (size_t i = 0; i < nn; i++) {
        num += (sim->rho[i] - st->rho[i]) * r->mode_rho[i];
        den += r->mode_rho[i] * r->mode_rho[i];
    }
    return num / den;
}

/* gauge-free observables of the state: V, the area, the edge's extent
 * along y and int rho^2 dS (P1 rho, the 3-point edge-midpoint rule, exact
 * for quadratics) */
static void observe(const ff_sim *sim, double q[4])
{
    const ff_mesh *m = &sim->mesh;
    double ymin, ymax, r2 = 0;
    ff_geom_extent_y(m, m->x, &ymin, &ymax);
    for (int t = 0; t < m->nt; t++) {
        const int *tn = m->tri + 3 * t;
        double A = ff_geom_tri_area(m, m->x, t), s = 0;
        for (int a = 0; a < 3; a++) {
            double mid = 0.5 * (sim->rho[tn[a]] + sim->rho[tn[(a + 1) % 3]]);
            s += mid * mid;
        }
        r2 += A * s / 3.0;
    }
    q[0] = sim->diag.V;
    q[1] = sim->diag.area;
    q[2] = ymax - ymin;
    q[3] = r2;
}

/* The perturbation's ratio a_K / a_0 after K steps of dt from
 * z* + eps phi (flux theta: the steady driver's 1, or physical time's
 * 1/2): the projection on phi (the observables, printed, tell whether
 * the perturbation stayed along it); which[0] the observable the mode
 * changes most. */
static double decay(ff_sim *sim, const state *st, const ff_stab_result *r,
                    double theta, double dt, int K, const double qs[4], int *which)
{
    const double eps = 1e-4;
    double q0[4], q[4];
    load(sim, st, r, eps);
    observe(sim, q0);
    int w = 0;
    for (int j = 1; j < 4; j++)
        if (fabs(q0[j] - qs[j]) / fmax(fabs(qs[j]), 1e-3) >
            fabs(q0[w] - qs[w]) / fmax(fabs(qs[w]), 1e-3)) w = j;
    double th = sim->flux_theta;
    sim->flux_theta = theta;
    for (int k = 0; k < K; k++) {
        tu_step(sim, dt);
        ff_sim_recentre(sim);
    }
    sim->flux_theta = th;
    observe(sim, q);
    printf("      ratios after %d steps of %.3g: V %.6f area %.6f extent %.6f "
           "int rho^2 %.6f; projection %.6f\n", K, dt, (q[0] - qs[0]) / (q0[0] - qs[0]),
           (q[1] - qs[1]) / (q0[1] - qs[1]), (q[2] - qs[2]) / (q0[2] - qs[2]),
           (q[3] - qs[3]) / (q0[3] - qs[3]), amplitude(sim, st, r) / eps);
    *which = w;
    return amplitude(sim, st, r) / eps; /* the projection on phi */
}

static void check_state(const char *name, const char *const *over)
{
    ff_scene s;
    tu_scene(&s, ini, over);
    ff_sim sim;
    tu_init(&sim, &s);
    ff_steady_report rep;
    ff_err err = {0, ""};
    assert_int_equal(ff_steady_solve(&sim, &rep, &err), 0);
    if (!rep.converged) fail_msg("%s: not converged: %s", name, rep.reason);
    double V = sim.diag.V, qs[4];
    observe(&sim, qs);
    state st;
    save(&sim, &st);
    ff_stab_result r;
    if (ff_stab_compute(&sim, &r, &err)) fail_msg("%s: %s", name, err.msg);
    double lam = r.re[0];
    assert_true(r.im[0] == 0); /* a real leading mode: a one-number amplitude */
    assert_true(lam < 0);
    const int K = 8;
    const double dt = 1.0 / fabs(lam); /* mu = 1/2 per step */
    int w, wp;
    double q = decay(&sim, &st, &r, 1.0, dt, K, qs, &w);
    double mu = pow(q, 1.0 / K), lam_step = (1 - 1 / mu) / dt;
    const double dtp = 0.1;
    const int Kp = (int)ceil(2.0 / (fabs(lam) * dtp)); /* two e-foldings */
    double qp = decay(&sim, &st, &r, 0.5, dtp, Kp, qs, &wp);
    double lam_phys = log(qp) / (Kp * dtp);
    printf("  %-28s V = %.6e  lambda = %.6f (next %.6f%+.6fi, residual %.1e, "
           "%d solves)\n      pseudo-time steps: %.6f (%+.2e relative); physical "
           "time dt %.1f: %.6f (%+.2e)\n", name, V, lam, r.re[1], r.im[1],
           r.res[0], r.nops, lam_step, lam_step / lam - 1, dtp, lam_phys,
           lam_phys / lam - 1);
    for (int j = 0; j < r.n; j++) assert_true(r.res[j] < 1e-10);
    assert_int_equal(r.n_unstable, 0);
    assert_true(fabs(lam_step / lam - 1) <= 0.01);
    free(st.x);
    free(st.rho);
    ff_stab_free(&r);
    ff_sim_free(&sim);
    ff_scene_free(&s);
}

static void test_rest(void **state)
{
    (void)state;
    const char *over[] = {"model.alpha=0", "steady.V_floor=1e-6", NULL};
    check_state("rest disk, alpha 0", over);
}

static void test_uniform(void **state)
{
    (void)state;
    check_state("uniform, alpha 1, zeta 1", NULL);
    const char *over[] = {"time.cip=0", NULL};
    check_state("uniform, alpha 1, cip 0", over);
}

static void test_stickslip(void **state)
{
    (void)state;
    const char *over[] = {"model.alpha=0.5", "model.friction=stickslip",
                          "friction.vstar=1.785e-3", NULL};
    check_state("stick-slip optimum, alpha 0.5", over);
}

static double leading(double h, double h_edge)
{
    char a[64], b[64];
    snprintf(a, sizeof a, "mesh.h=%.17g", h);
    snprintf(b, sizeof b, "mesh.h_edge=%.17g", h_edge);
    const char *over[] = {a, b, NULL};
    ff_scene s;
    tu_scene(&s, ini, over);
    ff_sim sim;
    tu_init(&sim, &s);
    ff_steady_report rep;
    ff_err err = {0, ""};
    assert_int_equal(ff_steady_solve(&sim, &rep, &err), 0);
    assert_true(rep.converged);
    ff_stab_result r;
    if (ff_stab_compute(&sim, &r, &err)) fail_msg("%s", err.msg);
    double lam = r.re[0];
    printf("  h_edge %.4f (%d nodes): lambda = %.8f\n", h_edge, sim.mesh.nn, lam);
    ff_stab_free(&r);
    ff_sim_free(&sim);
    ff_scene_free(&s);
    return lam;
}

static void test_meshes(void **state)
{
    (void)state;
    const double c = sqrt(2.0);
    double l0 = leading(0.12 * c, 0.04 * c), l1 = leading(0.12, 0.04),
           l2 = leading(0.12 / c, 0.04 / c);
    double d0 = fabs(l1 - l0), d1 = fabs(l2 - l1);
    printf("  changes %.2e, %.2e: observed order %.2f (mesh ratio sqrt 2)\n", d0,
           d1, log(d0 / d1) / log(c));
    assert_true(d1 < d0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_rest), cmocka_unit_test(test_uniform),
        cmocka_unit_test(test_stickslip), cmocka_unit_test(test_meshes)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
