/* ffconv: error against run time, and the benchmark.
 *
 *   ffconv convergence SCENE.ini OUTBASE   levels 0..4 at zeta = 0.01, 1,
 *                                          100: OUTBASE.h5 (the diagram:
 *                                          ffplot convergence)
 *   ffconv bench SCENE.ini                 the three scenes at level 4
 *
 * Level l refines mesh and steady tolerance together: h = 0.16 / 2^(l/4),
 * h_edge = h / 3.2, tol = 1e-5 / 10^(l/4), pseudo-time steps uncapped;
 * level 4 is the figures' resolution.
 * Errors are relative to the finest level; observed orders come from
 * successive differences, p = log(|Q_l - Q_{l+1}| / |Q_{l+1} - Q_{l+2}|)
 * / log(2^(1/4)). */
#include <hdf5.h>
#include <hdf5_hl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ff_clock.h"
#include "ff_scene.h"
#include "ff_sim.h"
#include "ff_steady.h"

#define NL 5
#define NZ 3
static const double zetas[NZ] = {0.01, 1.0, 100.0};

typedef struct {
    double V, E, wall, nodes, conv, steps, fact;
    ff_timing tm;
} result;

static int solve(const char *path, double zeta, int level, result *r)
{
    char o[4][64];
    double h = 0.16 / pow(2.0, level / 4.0), tol = 1e-5 / pow(10.0, level / 4.0);
    snprintf(o[0], 64, "model.zeta=%.17g", zeta);
    snprintf(o[1], 64, "mesh.h=%.17g", h);
    snprintf(o[2], 64, "mesh.h_edge=%.17g", h / 3.2);
    snprintf(o[3], 64, "steady.tol_rho=%.17g", tol);
    char *over[7] = {o[0], o[1], o[2], o[3], NULL, NULL, NULL};
    char t1[64], t2[64], t4[64];
    snprintf(t1, 64, "steady.tol_shape=%.17g", tol);
    snprintf(t2, 64, "steady.tol_V=%.17g", tol);
    snprintf(t4, 64, "steady.steps_max=20000");
    over[4] = t1;
    over[5] = t2;
    over[6] = t4;
    ff_scene s;
    ff_err err = {0, ""};
    ff_sim sim;
    ff_steady_report rep;
    double t0 = ff_clock_now();
    if (ff_scene_load(&s, path, over, 7, &err) || ff_sim_init(&sim, &s, &err) ||
        ff_steady_solve(&sim, &rep, &err)) {
        fprintf(stderr, "ffconv: %s\n", err.msg);
        return 1;
    }
    r->wall = ff_clock_now() - t0;
    r->V = sim.diag.V;
    r->E = sim.diag.E;
    r->nodes = sim.mesh.nn;
    r->conv = rep.converged;
    r->steps = rep.steps;
    r->fact = rep.factorizations;
    r->tm = sim.time;
    if (!rep.converged) fprintf(stderr, "ffconv: zeta %g level %d: %s\n", zeta, level, rep.reason);
    fprintf(stderr, "ffconv: zeta %g level %d: %.0f nodes, V = %.9e, E = %.9e, %.1f s, "
            "%ld steps\n", zeta, level, r->nodes, r->V, r->E, r->wall, rep.steps);
    ff_sim_free(&sim);
    ff_scene_free(&s);
    return 0;
}

static int bench(const char *path)
{
    printf("%-8s %7s %7s %6s %6s %8s  %s\n", "zeta", "nodes", "wall/s", "steps",
           "factor", "s/step", "split: assemble factor solve mesh density (s)");
    for (int z = 0; z < NZ; z++) {
        result r;
        if (solve(path, zetas[z], 4, &r)) return 1;
        printf("%-8g %7.0f %7.2f %6.0f %6.0f %8.4f  %.2f %.2f %.2f %.2f %.2f%s\n", zetas[z],
               r.nodes, r.wall, r.steps, r.fact, r.wall / r.steps, r.tm.assemble,
               r.tm.factor, r.tm.solve, r.tm.mesh, r.tm.density,
               r.conv ? "" : "  (NOT CONVERGED)");
    }
    return 0;
}

static int convergence(const char *path, const char *out)
{
    static result r[NZ][NL];
    for (int z = 0; z < NZ; z++)
        for (int l = 0; l < NL; l++)
            if (solve(path, zetas[z], l, &r[z][l])) return 1;
    printf("%-6s %5s %7s %8s %13s %9s %13s %9s\n", "zeta", "level", "nodes", "wall/s",
           "V", "err(V)", "E", "err(E)");
    double ev[NZ][NL], ee[NZ][NL], wall[NZ][NL];
    for (int z = 0; z < NZ; z++) {
        const result *f = &r[z][NL - 1];
        for (int l = 0; l < NL; l++) {
            ev[z][l] = fabs(r[z][l].V - f->V) / fabs(f->V);
            ee[z][l] = fabs(r[z][l].E - f->E) / fabs(f->E);
            wall[z][l] = r[z][l].wall;
            printf("%-6g %5d %7.0f %8.2f %13.6e %9.2e %13.6e %9.2e%s\n", zetas[z], l,
                   r[z][l].nodes, wall[z][l], r[z][l].V, ev[z][l], r[z][l].E, ee[z][l],
                   r[z][l].conv ? "" : "  NOT CONVERGED");
        }
        printf("zeta %g observed orders (V; E):", zetas[z]);
        for (int l = 0; l + 2 < NL; l++) {
            double pv = log(fabs(r[z][l].V - r[z][l + 1].V) / fabs(r[z][l + 1].V - r[z][l + 2].V)) / log(pow(2.0, 0.25));
            double pe = log(fabs(r[z][l].E - r[z][l + 1].E) / fabs(r[z][l + 1].E - r[z][l + 2].E)) / log(pow(2.0, 0.25));
            printf("  %.2f; %.2f", pv, pe);
        }
        printf("\n");
    }
    /* HDF5 table */
    char h5[512], tmp[540];
    snprintf(h5, sizeof h5, "%s.h5", out);
    snprintf(tmp, sizeof tmp, "%s.tmp", h5);
    hid_t f = H5Fcreate(tmp, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (f < 0) { fprintf(stderr, "ffconv: cannot create %s\n", tmp); return 1; }
    for (int z = 0; z < NZ; z++) {
        char g[64];
        double V[NL], E[NL], n[NL];
        hsize_t d = NL;
        snprintf(g, sizeof g, "/zeta_%g", zetas[z]);
        hid_t gid = H5Gcreate2(f, g, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
        H5Gclose(gid);
        for (int l = 0; l < NL; l++) { V[l] = r[z][l].V; E[l] = r[z][l].E; n[l] = r[z][l].nodes; }
        char p[128];
        snprintf(p, sizeof p, "%s/V", g); H5LTmake_dataset_double(f, p, 1, &d, V);
        snprintf(p, sizeof p, "%s/E", g); H5LTmake_dataset_double(f, p, 1, &d, E);
        snprintf(p, sizeof p, "%s/nodes", g); H5LTmake_dataset_double(f, p, 1, &d, n);
        snprintf(p, sizeof p, "%s/wall", g); H5LTmake_dataset_double(f, p, 1, &d, wall[z]);
        snprintf(p, sizeof p, "%s/err_V", g); H5LTmake_dataset_double(f, p, 1, &d, ev[z]);
        snprintf(p, sizeof p, "%s/err_E", g); H5LTmake_dataset_double(f, p, 1, &d, ee[z]);
    }
    H5Fclose(f);
    if (rename(tmp, h5)) { perror(h5); return 1; }
    /* the diagram: ffplot convergence OUT.h5 OUT (workprec.c; make convergence) */
    return 0;
}

int main(int argc, char **argv)
{
    if (argc == 3 && !strcmp(argv[1], "bench")) return bench(argv[2]);
    if (argc == 4 && !strcmp(argv[1], "convergence")) return convergence(argv[2], argv[3]);
    fprintf(stderr, "usage: ffconv convergence SCENE.ini OUTBASE | ffconv bench SCENE.ini\n");
    return 2;
}
