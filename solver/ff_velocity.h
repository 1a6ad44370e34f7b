/* ff_velocity: the workspace of the velocity problem of one step on given
 * node positions x (ff_assemble_velocity, ff_assemble.c): for the P1
 * velocity v, the residual
 *     R(v; w) = int 2 eps(v):eps(w) - int f_fr(v) . w + int g div w + L . w
 * with the nodal pressure g_a = g(rho_a) and the edge load L (the load
 * vector, 2 nn), and the symmetric positive definite iteration matrix
 *     K = viscous + friction tangent + theta (pressure and tension
 *         responses over the step)
 * stored as its upper triangle in 2x2 node blocks, with its Cholesky
 * factorisation (CHOLMOD, pattern analysed once per mesh).  The SPD step
 * (ff_step.c) and the Newton minimisation (ff_newton.c) solve with K; the
 * coupled step's momentum rows (ff_coupled.c) use g, L and R only (its
 * Jacobian is the coupled step's, ff_coupled.h). */
#ifndef FF_VELOCITY_H
#define FF_VELOCITY_H

#include "ff_err.h"
#include "ff_mesh.h"
#include "ff_sparse.h"

typedef struct {
    ff_csc K;        /* iteration matrix (upper, 2x2 blocks)              */
    ff_chol chol;    /* its factorisation                                 */
    double *R;       /* 2 nn residual R(v), also the update K^{-1} R       */
    double *load;    /* 2 nn edge load L                                  */
    double *g;       /* nn nodal pressure g(rho_a)                        */
} ff_velocity;

/* Arrays for the mesh m, the pattern of its node graph, its analysis. */
int ff_velocity_init(ff_velocity *ve, const ff_mesh *m, ff_err *err);
void ff_velocity_free(ff_velocity *ve);

#endif
