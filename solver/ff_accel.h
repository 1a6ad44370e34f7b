/* ff_accel: Anderson acceleration of a fixed-point iteration x <- G(x).
 *
 * With f_k = G(x_k) - x_k and the differences of the last m pairs,
 * dF = [f_k - f_{k-1}, ...], dG = [G_k - G_{k-1}, ...], the next iterate is
 *     x_{k+1} = G(x_k) - dG gamma,   gamma = argmin || f_k - dF gamma ||_2
 * (Walker & Ni, SIAM J. Numer. Anal. 49, 2011).  For an affine map this is
 * GMRES on the fixed-point equation; the least-squares problem is solved by
 * Householder QR (GSL). */
#ifndef FF_ACCEL_H
#define FF_ACCEL_H

#include "ff_err.h"

typedef struct {
    int n, m;      /* vector length in use, history depth          */
    int cap;       /* allocated vector length                      */
    int k;         /* pairs stored (<= m)                          */
    int head;      /* next slot of the ring                        */
    double *dF, *dG;  /* n x m each, column j is slot j           */
    double *f_prev, *g_prev;
    int have_prev;
    double *A, *tau, *rhs, *gamma, *resid; /* least-squares workspace */
} ff_accel;

int ff_accel_init(ff_accel *a, int n, int m, ff_err *err);
/* Forget the history; the next vectors have length n (<= capacity). */
void ff_accel_reset(ff_accel *a, int n);
/* Given x_k and g = G(x_k), overwrite x with the accelerated x_{k+1}. */
void ff_accel_update(ff_accel *a, double *x, const double *g);
void ff_accel_free(ff_accel *a);

#endif
