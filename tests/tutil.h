/* tutil: helpers shared by the tests (cmocka).  A scene is written from an
 * INI string to a temporary file and loaded the way ffsim loads one. */
#ifndef TUTIL_H
#define TUTIL_H

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "ff_scene.h"
#include "ff_geom.h"
#include "ff_p1.h"
#include "ff_sim.h"

/* Load a scene from INI text plus "section.key=value" overrides (NULL-
 * terminated list); fails the test on error. */
static inline void tu_scene(ff_scene *s, const char *ini, const char *const *over)
{
    char path[] = "/tmp/ff_test_XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    FILE *f = fdopen(fd, "w");
    fputs(ini, f);
    fclose(f);
    int n = 0;
    while (over && over[n]) n++;
    ff_err err = {0, ""};
    int rc = ff_scene_load(s, path, (char **)over, n, &err);
    unlink(path);
    if (rc) fail_msg("scene: %s", err.msg);
}

static inline void tu_init(ff_sim *sim, const ff_scene *s)
{
    ff_err err = {0, ""};
    if (ff_sim_init(sim, s, &err)) fail_msg("init: %s", err.msg);
}

static inline void tu_step(ff_sim *sim, double dt)
{
    ff_err err = {0, ""};
    if (ff_sim_step(sim, dt, &err)) fail_msg("step: %s", err.msg);
}

/* Step with dt until t_end. */
static inline void tu_run(ff_sim *sim, double dt, double t_end)
{
    while (sim->t < t_end * (1 - 1e-12)) tu_step(sim, fmin(dt, t_end - sim->t));
}

/* Observed order of convergence between two resolutions. */
static inline double tu_order(double e_coarse, double e_fine, double h_coarse,
                              double h_fine)
{
    return log(e_coarse / e_fine) / log(h_coarse / h_fine);
}

/* Mean boundary edge length of the simulation's mesh. */
static inline double tu_hedge(const ff_sim *sim)
{
    double hm, hx;
    ff_geom_edge_lengths(&sim->mesh, sim->mesh.x, &hm, &hx);
    return hm;
}

#endif
