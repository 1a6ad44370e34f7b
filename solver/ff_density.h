/* ff_density: the linear system of the ALE density step (the assembly is
 * ff_assemble_density, ff_assemble.c): for the new positions x^{n+1} and
 * the velocity relative to the mesh v - u,
 *     D rho^{n+1} = b,   D = M(x^{n+1}) - dt C(x_f, v - u) (+ CIP rows),
 *                        b = M(x^n) rho^n,
 * M the consistent P1 mass matrix, C the transport on the flux mesh x_f
 * (ff_flux_point), stored in full and solved by LU (UMFPACK, pattern
 * analysed once per mesh).  The SPD step and the end of a coupled step
 * solve it (ff_step.c); the coupled step's density rows are D rho - b
 * (ff_coupled.c). */
#ifndef FF_DENSITY_H
#define FF_DENSITY_H

#include "ff_cip.h"
#include "ff_err.h"
#include "ff_mesh.h"
#include "ff_sparse.h"

typedef struct {
    ff_csc D;        /* the matrix (full)                                 */
    ff_lu lu;        /* its factorisation                                 */
    double *b;       /* nn right-hand side                                */
    /* scatter maps into D.x, built with the pattern (ff_density_init) and
     * freed with it: the element and edge matrices of ff_assemble_density
     * add through them, without a search per entry */
    int *at_tri;     /* 9 nt: at_tri[9 t + 3 a + b] = index into D.x of
                        D(tri[3 t + a], tri[3 t + b]), a, b < 3            */
    int *at_cip;     /* 16 ne, with the CIP rows only (else NULL):
                        at_cip[16 e + 4 a + b] = index of
                        D(node[4 e + a], node[4 e + b]), ff_cip.node order */
} ff_density;

/* Arrays for the mesh m and the pattern of D: the node graph, or with the
 * CIP rows of the interior edges cip (NULL: time.cip = 0) the pairs of
 * nodes of an edge's two triangles too; the scatter maps of the pattern. */
int ff_density_init(ff_density *de, const ff_mesh *m, const ff_cip *cip,
                    ff_err *err);
void ff_density_free(ff_density *de);

/* rho = D^{-1} b with the current values of D and b (a new numeric
 * factorisation). */
int ff_density_solve(ff_density *de, double *rho, ff_err *err);

#endif
