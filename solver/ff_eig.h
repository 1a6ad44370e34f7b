/* ff_eig: a few eigenvalues of a real nonsymmetric operator by ARPACK-NG's
 * implicitly restarted Arnoldi (reverse communication dnaupd/dneupd, regular
 * mode 1, bmat 'I', which 'LM'), and the linear stability of a steady state
 * by shift-invert on a factorisation the caller already has.
 *
 * ARPACK is called through the ISO C binding that ARPACK-NG ships
 * (dnaupd_c / dneupd_c in <arpack/arpack.h>, Debian libarpack2-dev): the
 * same Fortran routines, without the hidden string-length arguments.
 *
 * ---- the pencil ---------------------------------------------------------
 * The time-dependent equations are A(z)_t + S(z) = 0 (the step residual is
 * s A(z) + S(z) - s A(z_old), s = 1/dt; the steady residual is S(z) = 0).
 * Linearised at a steady state z*, with J = dS/dz and B = dA/dz:
 *
 *     B phi_t = -J phi,   phi = e^{lambda t} phi0:   J phi0 = -lambda B phi0.
 *
 * Re(lambda) > 0 is an unstable mode.  (Issue 28 writes J phi = lambda B
 * phi; with this J, the derivative of the steady residual, the growth rate
 * is -that lambda: here lambda is the growth rate itself.)  Rows of B that
 * are zero (algebraic
 * rows: constraints, phase and mass conditions) make B singular; they carry
 * infinite eigenvalues, which no finite lambda may stand for.
 *
 * Shift-invert with a real shift theta: M = J + theta B (for theta = s this
 * is the step Jacobian at dt = 1/s; theta = 0 is the steady Jacobian).  From
 * J phi = -lambda B phi,
 *
 *     M phi = (theta - lambda) B phi   =>   M^{-1} B phi = nu phi,
 *     nu = 1 / (theta - lambda),         lambda = theta - 1/nu.
 *
 * So OP = M^{-1} B has the same eigenvectors; the nu of largest |nu| are the
 * lambda closest to theta in the complex plane, and the infinite lambda
 * (B phi = 0) map to nu = 0, at the far end of the spectrum of OP.  For
 * nu = a + ib: lambda = theta - a/|nu|^2 + i b/|nu|^2 (conjugate pairs stay
 * pairs).  With theta = 0 these are the lambda of smallest modulus; with
 * theta > 0 (all lambda in the left half plane) the nearest to theta are the
 * least stable.  "Nearest to theta" is not "largest real part": an
 * unstable lambda far from theta (a fast oscillatory one, |Im| large) can
 * lie beyond the nev returned; nothing here detects that.  Only a real
 * shift is supported (M real).  A Ritz value whose residual on OP is r has an eigenvalue
 * error of about r / |nu|^2 on lambda (first order, a well-conditioned
 * eigenvalue): ff_eig_pencil reports that beside the residual of the pencil
 * itself, ||(J + lambda B) phi|| = ||M phi - (theta - lambda) B phi||.
 *
 * Spurious eigenvalues from singular B: the Arnoldi start vector is
 * OP applied to a fixed pseudo-random vector (so it lies in the range of
 * OP, free of the nu = 0 eigenspace when that is semisimple: index-1
 * algebraic rows), and every returned eigenvector is purified once,
 * phi <- OP phi / nu (Meerbergen & Spence), which removes what is left in
 * that eigenspace.  Index-2 algebraic structure (nilpotent Jordan blocks at
 * nu = 0) is not tested.
 *
 * Known neutral modes (translation, mass: lambda = 0 in the pencil without
 * the phase or mass condition) can be removed by passing their vectors
 * Q (n x nq, any basis of an invariant subspace of the pencil: J Q = -B Q L
 * for some nq x nq L).  They are orthonormalised, P = I - Q Q^T, and ARPACK
 * runs on P OP P, whose spectrum is {0 (on Q), the other eigenvalues of
 * OP}: in the orthonormal basis [Q, Q'] OP is block upper triangular,
 * [[D, X], [0, Y]] with D = Q^T OP Q, and P OP P = [[0, 0], [0, Y]].  An
 * eigenvector y (in Q') of P OP P is mapped back to the eigenvector of OP,
 * x = y + Q c with (nu I - D) c = Q^T OP y.  If Q is not exactly invariant
 * the eigenvalues move by about ||P OP Q||, returned as deflate_defect
 * (relative to ||OP Q||).  Only right eigenvectors are needed.  If the caller
 * has already fixed those modes by bordering M (phase and mass conditions as
 * algebraic rows of B), pass nq = 0: nothing is projected. */
/* ARPACK keeps state between reverse-communication calls in Fortran SAVE
 * variables: ff_eig_lm is not re-entrant (an operator must not call it) nor
 * thread-safe. */
#ifndef FF_EIG_H
#define FF_EIG_H

#include "ff_err.h"
#include "ff_sparse.h"

/* y = OP x, x and y of length n (never aliased).  Returns 0 or an FF_E*
 * code with err filled in (the Arnoldi iteration stops and passes it on). */
typedef int (*ff_eig_op)(void *ctx, const double *x, double *y, ff_err *err);

typedef struct {
    int nev;          /* eigenvalues wanted (0 < nev < n - 1)              */
    int ncv;          /* Arnoldi basis size; 0: min(n, max(2 nev + 1, 20))  */
    int maxit;        /* restarts allowed; 0: 300                           */
    double tol;       /* relative accuracy of a Ritz value; 0: machine eps  */
    const double *v0; /* start vector (length n), or NULL: fixed pseudo-
                       * random (ff_eig_pencil: OP applied to it)           */
} ff_eig_opts;

typedef struct {
    int n;            /* order                                             */
    int nconv;        /* eigenvalues returned: nev, or nev + 1 when a
                       * conjugate pair straddles the nev-th place          */
    double *re, *im;  /* eigenvalues: nu of OP (ff_eig_lm) or lambda of the
                       * pencil (ff_eig_pencil), sorted by decreasing |nu|,
                       * a conjugate pair adjacent, positive imaginary first */
    double *nu_re, *nu_im; /* eigenvalues of OP (= re, im for ff_eig_lm)    */
    double *est;      /* ARPACK's Ritz estimate ||OP x - nu x|| (x unit) of
                       * the last Arnoldi step, of the Ritz value nearest;
                       * ff_eig_pencil: est / |nu|^2, the error in lambda.
                       * Exactly 0 for a Ritz value locked by deflation of
                       * the Hessenberg matrix (the usual case once
                       * converged): res is the measured residual.          */
    double *res;      /* computed residual, x unit: ff_eig_lm
                       * ||OP x - nu x||; ff_eig_pencil ||(J + lambda B) x||
                       * = ||M x - (theta - lambda) B x||                    */
    double *vr, *vi;  /* eigenvectors, column j of n x nconv (column-major):
                       * x_j = vr_j + i vi_j, unit 2-norm, the entry of
                       * largest modulus real and positive                  */
    int iters;        /* Arnoldi restarts taken (IPARAM(3))                 */
    int nops;         /* OP applications in total (ours included)           */
    double deflate_defect; /* ff_eig_pencil with nq > 0: ||P OP Q||_F /
                            * ||OP Q||_F (0 for an exactly invariant Q)     */
} ff_eig_result;

/* The nev eigenvalues of largest magnitude of OP (real, nonsymmetric,
 * order n), their Ritz estimates, computed residuals and eigenvectors.
 * r is allocated here (free with ff_eig_result_free, also after an
 * error).  Errors: FF_EINPUT (nev, ncv out of range), FF_ENUM (no
 * convergence within maxit, no shifts could be applied, LAPACK failures
 * inside ARPACK), FF_ENOMEM, or what op returned. */
int ff_eig_lm(int n, ff_eig_op op, void *ctx, const ff_eig_opts *o,
              ff_eig_result *r, ff_err *err);

/* The nev eigenvalues lambda of J phi = -lambda B phi closest to theta
 * (see the header comment), by ff_eig_lm on OP = M^{-1} B, M = J + theta B
 * factorised by the caller in lu (ff_lu_factor on the values in M; M is
 * also used for the solves' iterative refinement and the residuals).  q:
 * nq neutral-mode vectors (n x nq, column-major) to project out, or nq = 0
 * and q = NULL.  r->vr, r->vi are eigenvectors of the pencil. */
int ff_eig_pencil(ff_lu *lu, const ff_csc *M, const ff_csc *B, double theta,
                  int nq, const double *q, const ff_eig_opts *o,
                  ff_eig_result *r, ff_err *err);

void ff_eig_result_free(ff_eig_result *r);

#endif
