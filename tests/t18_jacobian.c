/* The coupled step's Jacobian against central differences of its residual,
 * column by column, on the CI mesh (h 0.12, h_edge 0.04), alpha = 1, in a
 * developed flow (20 steps of dt 0.1 from rest), at dt = 16 and dt = 1e3,
 * and at s = 1/dt = 0 (the steady equations, with the mass row),
 * for uniform friction (L_y the span, and symmetric about Yc), stick-slip
 * and self-propelled friction (v0 on every cell
 * with the element gradient; v0 in the band with the recovered gradient),
 * and uniform, stick-slip and every-cell propelled with the density row's
 * CIP term (time.cip = 0.1, ff_cip.h), and uniform, stick-slip and
 * every-cell propelled with the density flux on the new mesh (the steady
 * driver's, steady.flux_mesh = new).  Columns: a sample of velocity, density and position
 * columns of interior and edge nodes, and the four global unknowns
 * (W, Yc, Ly).  The largest relative column error
 * |J e_j - dF/dz_j| / |dF/dz_j| (max norms) per kind must be below 1e-6,
 * except the position columns of the band law (measured 2.2e-4: the
 * distance to the edge is left out of the matrix, see below). */
#include "tutil.h"

#include "ff_parts.h"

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
                    double theta, double out[4])
{
    ff_scene s;
    tu_scene(&s, ini, over);
    ff_sim sim;
    tu_init(&sim, &s);
    tu_run(&sim, 0.1, 2.0);
    sim.flux_theta = theta;
    int nn = sim.mesh.nn, nb = sim.mesh.nb, n = FF_ZB * nn + 4;
    double *z = malloc(sizeof *z * n), *zp = malloc(sizeof *z * n);
    double *F = malloc(sizeof *z * n), *Fp = malloc(sizeof *z * n),
           *Fm = malloc(sizeof *z * n), *c = malloc(sizeof *z * n);
    ff_err err = {0, ""};
    /* a state near the step's solution: the last velocity, density and a
     * small ray displacement dt (v - V e_y) . n-like pattern */
    /* a state near the step's solution: the last velocity and density, a
     * small smooth displacement, the translation dt V */
    for (int i = 0; i < nn; i++) {
        z[FF_ZB * i] = sim.v[2 * i];
        z[FF_ZB * i + 1] = sim.v[2 * i + 1];
        z[FF_ZB * i + 2] = sim.rho[i];
        z[FF_ZB * i + 3] = 1e-3 * sin(3.0 * sim.mesh.x[2 * i + 1]);
        z[FF_ZB * i + 4] = 1e-3 * cos(2.0 * sim.mesh.x[2 * i]);
    }
    double ctr[2], ymin, ymax;
    ff_geom_area(&sim.mesh, sim.mesh.x, ctr);
    z[FF_ZB * nn] = 0;
    z[FF_ZB * nn + 1] = sim.Vf;
    z[FF_ZB * nn + 2] = ctr[1];
    z[FF_ZB * nn + 3] = ff_geom_extent_y(&sim.mesh, sim.mesh.x, &ymin, &ymax);
    /* s = 1/dt, the step; dt = 0 here: s = 0, the steady rows (with the
     * mass row on one interior node's density row) */
    double sp = dt > 0 ? 1.0 / dt : 0.0;
    sim.coupled.mass0 = 0.99 * ff_coupled_mass(&sim.mesh, sim.mesh.x, sim.rho);
    if (ff_coupled_residual(&sim, sp, z, F, &err)) fail_msg("%s", err.msg);
    if (ff_coupled_jacobian(&sim, sp, z, &err)) fail_msg("%s", err.msg);
    ff_csc J = sim.coupled.J; /* the residual calls below do not touch J */
    double worst[4] = {0, 0, 0, 0};
    for (int kind = 0; kind < 4; kind++) {
        for (int q = 0; q < (kind == 3 ? 4 : 12); q++) {
            int node = q < 3 ? sim.mesh.bnd[(q * nb) / 3] : (q * 97 + 11) % nn, j;
            if (kind == 0) j = FF_ZB * node + q % 2;           /* v        */
            else if (kind == 1) j = FF_ZB * node + 2;          /* rho      */
            else if (kind == 2) j = FF_ZB * node + 3 + q % 2;  /* position */
            else j = FF_ZB * nn + q;                           /* globals  */
            double h = 1e-6 * fmax(1e-3, fabs(z[j]));
            if (kind == 2) h = 1e-7;
            /* W: relative to the frame velocity |V| (~1e-3 to 1e-5) */
            if (kind == 3) h = 1e-7 * fmax(j < FF_ZB * nn + 2 ? 1e-3 : 1.0, fabs(z[j]));
            memcpy(zp, z, sizeof *z * n);
            zp[j] += h;
            if (ff_coupled_residual(&sim, sp, zp, Fp, &err)) fail_msg("%s", err.msg);
            zp[j] -= 2 * h;
            if (ff_coupled_residual(&sim, sp, zp, Fm, &err)) fail_msg("%s", err.msg);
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
    printf("  %-13s dt %6g: max relative column error: v %.2e  rho %.2e  "
           "position %.2e  globals %.2e\n", law, dt, worst[0], worst[1],
           worst[2], worst[3]);
    for (int k = 0; k < 4; k++) out[k] = worst[k];
    free(z); free(zp); free(F); free(Fp); free(Fm); free(c);
    ff_sim_free(&sim);
    ff_scene_free(&s);
    return fmax(fmax(worst[0], worst[1]), fmax(worst[2], worst[3]));
}

static void test_jacobian(void **state)
{
    (void)state;
    const char *uni[] = {NULL};
    const char *sym[] = {"model.extent=symmetric", NULL};
    const char *ss[] = {"model.friction=stickslip", NULL};
    const char *pr[] = {"model.friction=propelled", "friction.beta=1",
                        "friction.recover=0", "friction.band=1e-6",
                        "friction.transition=1e-6", NULL};
    const char *prr[] = {"model.friction=propelled", "friction.beta=1",
                         "friction.recover=1", NULL};
    const char *uc[] = {"time.cip=0.1", NULL};
    const char *sc[] = {"model.friction=stickslip", "time.cip=0.1", NULL};
    const char *pc[] = {"model.friction=propelled", "friction.beta=1",
                         "friction.recover=0", "friction.band=1e-6",
                         "friction.transition=1e-6", "time.cip=0.1", NULL};
    double e[4];
    /* dt 0: s = 0, the steady equations (Newton, ff_steady.c) */
    double dts[] = {16, 1e3, 0};
    for (int k = 0; k < 3; k++) {
        assert_true(check("uniform", uni, dts[k], 0.5, e) < 1e-6);
        assert_true(check("symmetric", sym, dts[k], 0.5, e) < 1e-6);
        assert_true(check("stickslip", ss, dts[k], 0.5, e) < 1e-6);
        assert_true(check("propelled", pr, dts[k], 0.5, e) < 1e-6);
        /* with the CIP term of the density row (ff_cip.h) */
        assert_true(check("uniform.cip", uc, dts[k], 0.5, e) < 1e-6);
        assert_true(check("stickslip.cip", sc, dts[k], 0.5, e) < 1e-6);
        assert_true(check("propelled.cip", pc, dts[k], 0.5, e) < 1e-6);
        /* the steady driver's density flux on the new mesh
         * (steady.flux_mesh = new: flux_theta 1) */
        assert_true(check("uniform.new", uni, dts[k], 1.0, e) < 1e-6);
        assert_true(check("stickslip.new", ss, dts[k], 1.0, e) < 1e-6);
        assert_true(check("propelled.new", pr, dts[k], 1.0, e) < 1e-6);
        /* v0 in the band: chi(d) needs the distance d to the edge, which a
         * move of an edge node changes beyond the node's rings; the matrix
         * leaves that out, so only the position columns are inexact */
        check("prop.band", prr, dts[k], 0.5, e);
        assert_true(e[0] < 1e-6 && e[1] < 1e-6 && e[3] < 1e-6);
        assert_true(e[2] < 1e-3);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_jacobian)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
