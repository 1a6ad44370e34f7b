/* ff_stab: linear stability of a steady travelling state.
 *
 * The coupled step's rows are affine in s = 1/dt (ff_coupled.c):
 *     R(z; s) = s A(z; z^n) + S(z),
 * and the steady state z* solves S(z*) = 0 in the cluster's frame (the
 * mass condition in place of one density row, the phase rows C(X) = c,
 * the Laplace and ray rows of the mesh, Yc and Ly).  Linearised about z*,
 * the time-dependent equations are
 *     B phi_t = -J phi,    J = dS/dz (z*),    B = dA/dz (z*),
 * and a mode phi e^{lambda t} solves J phi = -lambda B phi: Re lambda > 0
 * grows (ff_eig.h).  J is the coupled Jacobian at s = 0 and
 *     B = J(s = 1) - J(s = 0)
 * exactly (the rows, and so their difference columns, are affine in s),
 * with the mass row of B set to zero: the mass, the translation (phase
 * rows), the mesh's gauge (Laplace and ray rows), W, Yc and Ly are
 * algebraic (rows of B zero), so neither the mass mode, the translation
 * nor a motion of the nodes along the edge is an eigenvalue.
 *
 * The nev eigenvalues nearest the shift theta (stability.shift) by
 * shift-invert Arnoldi on M = J + theta B (ff_eig_pencil): one numeric
 * factorisation of M, the Arnoldi iteration by back-substitutions.  With
 * theta = 0 these are the slowest modes.  An unstable mode far from theta
 * (a fast oscillation) can lie beyond the nev found: "stable" means no
 * Re lambda > 0 among them.  The density flux is taken on X (x_f = X,
 * as in the steady driver), and the CIP weights and geometry, which the
 * step takes from its starting state, are differentiated (ff_stab.c).
 * Needs time.solver = coupled. */
#ifndef FF_STAB_H
#define FF_STAB_H

#include "ff_sim.h"

typedef struct {
    int n;            /* eigenvalues found                                 */
    double *re, *im;  /* lambda, by decreasing real part (a conjugate pair
                         positive imaginary part first)                   */
    double *res;      /* ||(J + lambda B) phi|| / (||J|| ||phi||)           */
    int n_unstable;   /* how many have Re lambda > 0                       */
    /* the leading mode (largest Re lambda), real part, scaled to max 1 in
     * its density and displacement parts together: */
    double *mode_rho; /* nn: density                                       */
    double *mode_y;   /* 2 nn: node displacement                           */
    double *mode_v;   /* 2 nn: velocity                                    */
    long factorizations;
    int nops;         /* solves with M (back-substitutions)                */
    double wall;
} ff_stab_result;

/* The stability of the steady state sim holds (its mesh, v, rho, Vf as a
 * steady solve left them) with the scene's [stability] keys; r is
 * allocated here (ff_stab_free, also after an error).  The coupled
 * Jacobian and its factorisation are overwritten. */
int ff_stab_compute(ff_sim *sim, ff_stab_result *r, ff_err *err);

void ff_stab_free(ff_stab_result *r);

#endif
