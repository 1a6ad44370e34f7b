/* The coupled step's Jacobian against central differences of its residual,
 * column by column, on the CI mesh (h 0.12, h_edge 0.04), alpha = 1, in a
 * developed flow (after 20 steps from rest), at dt = 16 and dt = 1e3, for
 * uniform, stick-slip and self-propelled friction.  Columns: a sample of
 * velocity and density columns of interior and edge nodes, and of the ray
 * displacements s_k.  Reported: the largest relative column error
 * |J e_j - dF/dz_j| / |dF/dz_j| (max norms) per kind of column. */
#include "tutil.h"

static const char *ini =
    "[model]\nnu = 0.2\nalpha = 1\nzeta = 1\n"
    "[friction]\nzeta_stick = 100\nzeta_slip = 0.01\nvstar = 3e-3\n"
    "[mesh]\nh = 0.12\nh_edge = 0.04\nlayer = 0.3\n"
    "[time]\ndt = 1\nt_end = 20\n";

/* column j of J (dense, n) */
static void column(const ff_csc *J, int j, double *c)
{
    memset(c, 0, sizeof *c * (size_t)J->n);
    for (int k = J->p[j]; k < J->p[j + 1]; k++) c[J->i[k]] = J->x[k];
}

static double check(const char *law, const char *const *over, double dt,
                    double out[3])
{
    ff_scene s;
    tu_scene(&s, ini, over);
    ff_sim sim;
    tu_init(&sim, &s);
    tu_run(&sim, 0.1, 2.0);
    int nn = sim.mesh.nn, nb = sim.mesh.nb, n = 3 * nn + nb + 2;
    double *z = malloc(sizeof *z * n), *zp = malloc(sizeof *z * n);
    double *F = malloc(sizeof *z * n), *Fp = malloc(sizeof *z * n),
           *Fm = malloc(sizeof *z * n), *c = malloc(sizeof *z * n);
    ff_err err = {0, ""};
    /* a state near the step's solution: the last velocity, density and a
     * small ray displacement dt (v - V e_y) . n-like pattern */
    for (int i = 0; i < nn; i++) {
        z[3 * i] = sim.v[2 * i];
        z[3 * i + 1] = sim.v[2 * i + 1];
        z[3 * i + 2] = sim.rho[i];
    }
    for (int k = 0; k < nb; k++) z[3 * nn + k] = 1e-3 * sin(3.0 * k);
    z[3 * nn + nb] = 0;
    z[3 * nn + nb + 1] = dt * sim.Vf;
    if (ff_coupled_residual(&sim, dt, z, F, &err)) fail_msg("%s", err.msg);
    if (ff_coupled_jacobian(&sim, dt, F, &err)) fail_msg("%s", err.msg);
    ff_csc J = sim.J; /* the residual calls below do not touch J */
    double worst[3] = {0, 0, 0};
    int picks[] = {0, 1, 2};
    for (int kind = 0; kind < 3; kind++) {
        for (int q = 0; q < 12; q++) {
            int j;
            if (kind == 0) j = 3 * ((q * 97 + 11) % nn) + q % 2;     /* v   */
            else if (kind == 1) j = 3 * ((q * 89 + 5) % nn) + 2;     /* rho */
            else j = q < 10 ? 3 * nn + (q * nb) / 10 : 3 * nn + nb + q - 10; /* s, sigma */
            if (q < 3 && kind < 2) j = 3 * sim.mesh.bnd[(q * nb) / 3] + (kind ? 2 : q % 2);
            double h = 1e-6 * fmax(1e-3, fabs(z[j]));
            if (kind == 2) h = 1e-7;
            memcpy(zp, z, sizeof *z * n);
            zp[j] += h;
            if (ff_coupled_residual(&sim, dt, zp, Fp, &err)) fail_msg("%s", err.msg);
            zp[j] -= 2 * h;
            if (ff_coupled_residual(&sim, dt, zp, Fm, &err)) fail_msg("%s", err.msg);
            column(&J, j, c);
            double num = 0, den = 0, nin = 0;
            for (int i = 0; i < n; i++) {
                double d = (Fp[i] - Fm[i]) / (2 * h);
                num = fmax(num, fabs(c[i] - d));
                if (ff_csc_find(&J, i, j) >= 0) nin = fmax(nin, fabs(c[i] - d));
                den = fmax(den, fabs(d));
            }
            if (getenv("T18_VERBOSE"))
                printf("    col %d kind %d: err %.2e (in pattern %.2e) of %.2e\n", j, kind, num, nin, den);
            double e = num / den;
            if (e > worst[kind]) worst[kind] = e;
        }
    }
    (void)picks;
    printf("  %-10s dt %6g: max relative column error: v %.2e  rho %.2e  "
           "s %.2e\n", law, dt, worst[0], worst[1], worst[2]);
    for (int k = 0; k < 3; k++) out[k] = worst[k];
    free(z); free(zp); free(F); free(Fp); free(Fm); free(c);
    ff_sim_free(&sim);
    ff_scene_free(&s);
    return fmax(worst[0], fmax(worst[1], worst[2]));
}

static void test_jacobian(void **state)
{
    (void)state;
    const char *uni[] = {NULL};
    const char *ss[] = {"model.friction=stickslip", NULL};
    const char *pr[] = {"model.friction=propelled", "friction.beta=1",
                        "friction.recover=0", "friction.band=1e-6",
                        "friction.transition=1e-6", NULL};
    double e[3];
    double dts[] = {16, 1e3};
    for (int k = 0; k < 2; k++) {
        check("uniform", uni, dts[k], e);
        check("stickslip", ss, dts[k], e);
        check("propelled", pr, dts[k], e);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_jacobian)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
