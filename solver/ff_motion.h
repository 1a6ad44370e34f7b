/* ff_motion: the mesh motion of the SPD step (time.solver = spd); the
 * coupled step moves the mesh through its own unknowns (ff_coupled.c).
 * The module owns the reference Laplacian, its factorisation and its
 * scratch. */
#ifndef FF_MOTION_H
#define FF_MOTION_H

#include "ff_err.h"
#include "ff_mesh.h"
#include "ff_sparse.h"

typedef struct {
    ff_csc lap;      /* reference Laplacian, identity rows at edge nodes */
    ff_chol chol;    /* its factorisation                                */
    double *work;    /* 3 nn: Dirichlet data, right-hand side, solution  */
    double *tau;     /* nb tangential redistribution speeds              */
    double *db;      /* 2 nb edge displacement rates                     */
    double *nrm;     /* 2 nb vertex normals of the old edge              */
} ff_motion;

/* Assemble and factorise the Laplacian of the reference mesh ref. */
int ff_motion_init(ff_motion *mo, const ff_mesh *ref, ff_err *err);
void ff_motion_free(ff_motion *mo);

/* Harmonic extension dx (2 nn) of edge displacements db (2 nb, per edge
 * position) on the reference mesh ref. */
int ff_motion_extend(ff_motion *mo, const ff_mesh *ref, const double *db,
                     double *dx, ff_err *err);

#endif
