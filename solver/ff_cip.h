/* ff_cip: continuous interior penalty (CIP) stabilisation of the ALE
 * density step.
 *
 * The Galerkin density row (ff_assemble.c) is centred transport: it has no
 * dissipation, and where the flow converges along the edge (the rear
 * stagnation point of a migrating cluster) a node-to-node ripple of rho
 * grows until a triangle folds (README, "What is still weak").  CIP adds
 * to the row of node a, over the interior edges e of the mesh x^n the
 * step starts from,
 *   dt sum_e gamma h_e^2 |w_e| int_e [d_n rho^{n+1}] [d_n phi_a] ds,
 * [d_n f] the jump of the normal derivative of f across e (constant along
 * e for P1, so int_e = h_e times the product), h_e the length of e,
 * gamma = time.cip, and |w_e| the speed relative to the cluster frame at
 * the edge's midpoint in the state the step starts from (|v^n - V^n e_y|).
 * Coefficient and geometry are both lagged: the term is data of the step,
 * so the density rows stay linear in rho, their Jacobian exact, and they
 * do not depend on the new positions (the position columns do not reach
 * beyond the node graph; with the edge geometry on x^{n+1/2} the
 * colouring needed 25 colours instead of 13 on the CI mesh).  At a steady
 * state x^n and x^{n+1} differ by a translation, so the steady equations
 * are those of the unlagged term.  Properties:
 *   - consistent: the jumps vanish for a smooth density;
 *   - N and the first moment of rho are untouched: a constant and the
 *     coordinates x, y have no gradient jumps, so the added rows, weighted
 *     by 1 or by x_a, sum to zero; the discrete centre of mass therefore
 *     still moves with the mean velocity int rho v / N, and a steady state
 *     translates at the speed it reports.  (A streamline-upwind (SUPG)
 *     term, tried first, cannot: on one triangle no weights orthogonal to
 *     1, x and y exist; it left the steady shape drifting at 4% of V at
 *     zeta = 0.01, README.)
 *   - zero at rest and in rigid translation (w = 0).
 * The stencil of an edge is its two triangles: a row reaches the node
 * across each of its triangles' edges, one ring beyond the node graph. */
#ifndef FF_CIP_H
#define FF_CIP_H

#include "ff_err.h"
#include "ff_mesh.h"
#include "ff_sparse.h"

typedef struct {
    int ne;     /* interior edges                                         */
    int *node;  /* 4 ne: the edge's ends a, b, the third node of the
                   triangle on one side, of the triangle on the other     */
} ff_cip;

/* Interior edges of the mesh (topology only; once per mesh). */
int ff_cip_init(ff_cip *c, const ff_mesh *m, ff_err *err);
void ff_cip_free(ff_cip *c);

/* Pattern of the density matrix with the CIP rows: the node graph and
 * every pair of nodes of an edge's two triangles. */
int ff_cip_pattern(const ff_cip *c, const ff_mesh *m, ff_csc *D, ff_err *err);

/* The 4x4 matrix of edge e on the positions x:
 * K[a][b] = h_e^3 j_a j_b, j_a = [d_n phi_a], over the edge's nodes in
 * ff_cip.node order (the factor gamma |w_e| is the caller's). */
void ff_cip_edge(const ff_cip *c, int e, const double *x, double K[4][4]);

#endif
