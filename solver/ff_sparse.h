/* ff_sparse: compressed-column matrices on the node graph of a mesh, and
 * the two direct solvers used on them: CHOLMOD (symmetric positive definite
 * systems, upper triangle stored) and UMFPACK (unsymmetric systems).  The
 * symbolic analysis is done once per sparsity pattern; each new set of
 * values costs one numeric factorisation. */
#ifndef FF_SPARSE_H
#define FF_SPARSE_H

#include <cholmod.h>

#include "ff_err.h"
#include "ff_mesh.h"

typedef struct {
    int n;      /* order                                               */
    int bs;     /* unknowns per node (dof = bs * node + component)     */
    int upper;  /* 1: only entries with row <= col are stored          */
    int *p;     /* n + 1 column pointers                               */
    int *i;     /* row indices, sorted within each column              */
    double *x;  /* values                                              */
} ff_csc;

/* Pattern of the node graph (nodes sharing a triangle), bs unknowns per
 * node, values zero. */
int ff_csc_mesh(ff_csc *A, const ff_mesh *m, int bs, int upper, ff_err *err);

/* General pattern of order n from np (row, col) pairs (duplicates
 * allowed), values zero, bs = 1. */
int ff_csc_pairs(ff_csc *A, int n, long np, const int *row, const int *col,
                 ff_err *err);

void ff_csc_free(ff_csc *A);
void ff_csc_zero(ff_csc *A);

/* Index into x of entry (r, c), or -1 if outside the pattern (a binary
 * search in column c). */
long ff_csc_find(const ff_csc *A, int r, int c);

/* *k = the index into x of entry (r, c), which must be in the pattern
 * (else FF_ENUM, "where: ..."): for the scatter maps of the assemblies,
 * built once per pattern so that assembling a matrix adds through
 * x[map[...]] with no search per entry. */
int ff_csc_index(const ff_csc *A, int r, int c, int *k, const char *where,
                 ff_err *err);

/* A(r, c) += v; for an upper matrix, entries below the diagonal are
 * dropped (callers add symmetric contributions whole). */
static inline void ff_csc_add(ff_csc *A, int r, int c, double v)
{
    if (A->upper && r > c) return;
    long k = ff_csc_find(A, r, c);
    if (k >= 0) A->x[k] += v;
}

/* y = A x (the full symmetric matrix when A is upper). */
void ff_csc_mult(const ff_csc *A, const double *x, double *y);

/* ---- CHOLMOD ---------------------------------------------------------- */

typedef struct {
    cholmod_common c;
    cholmod_sparse A;    /* header over an ff_csc's arrays */
    cholmod_factor *L;
    long n_factor;       /* numeric factorisations so far  */
    int started;
} ff_chol;

int ff_chol_init(ff_chol *ch, ff_err *err);
/* Symbolic analysis of the pattern of A (kept until ff_chol_free). */
int ff_chol_analyze(ff_chol *ch, ff_csc *A, ff_err *err);
/* Numeric factorisation of the current values of A. */
int ff_chol_factor(ff_chol *ch, ff_csc *A, ff_err *err);
/* x = A^{-1} b with the last factorisation (x and b may alias). */
int ff_chol_solve(ff_chol *ch, const double *b, double *x, ff_err *err);
void ff_chol_free(ff_chol *ch);

/* ---- UMFPACK ---------------------------------------------------------- */

typedef struct {
    void *symbolic;
    void *numeric;
    long n_factor;
    double control[20];
    double info[90];
} ff_lu;

/* Checks that A is stored in full and sets UMFPACK's defaults; the
 * symbolic analysis waits for the first ff_lu_factor (it needs values). */
int ff_lu_analyze(ff_lu *lu, const ff_csc *A, ff_err *err);
int ff_lu_factor(ff_lu *lu, const ff_csc *A, ff_err *err);
int ff_lu_solve(ff_lu *lu, const ff_csc *A, const double *b, double *x,
                ff_err *err);
/* At most steps of iterative refinement per solve (UMFPACK's default 2). */
void ff_lu_refinement(ff_lu *lu, int steps);
void ff_lu_free(ff_lu *lu);

#endif
