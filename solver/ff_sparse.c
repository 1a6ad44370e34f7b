#include "ff_sparse.h"

#include <stdlib.h>
#include <string.h>
#include <umfpack.h>

/* Node adjacency lists (sorted, self included) from the triangles. */
static int node_graph(const ff_mesh *m, int **ptr_out, int **adj_out)
{
    int nn = m->nn;
    int *cnt = calloc((size_t)nn + 1, sizeof *cnt);
    int *tmp = malloc(sizeof *tmp * (size_t)m->nt * 9);
    int *tptr = calloc((size_t)nn + 1, sizeof *tptr);
    if (!cnt || !tmp || !tptr) goto fail;
    for (int t = 0; t < m->nt; t++)
        for (int a = 0; a < 3; a++) tptr[m->tri[3 * t + a] + 1] += 3;
    for (int i = 0; i < nn; i++) tptr[i + 1] += tptr[i];
    for (int t = 0; t < m->nt; t++)
        for (int a = 0; a < 3; a++) {
            int i = m->tri[3 * t + a];
            for (int b = 0; b < 3; b++) tmp[tptr[i] + cnt[i]++] = m->tri[3 * t + b];
        }
    /* sort and deduplicate each list in place */
    int *ptr = calloc((size_t)nn + 1, sizeof *ptr);
    if (!ptr) goto fail;
    int w = 0;
    for (int i = 0; i < nn; i++) {
        int *l = tmp + tptr[i], k = tptr[i + 1] - tptr[i];
        for (int a = 1; a < k; a++) { /* insertion sort: lists are short */
            int v = l[a], b = a - 1;
            while (b >= 0 && l[b] > v) { l[b + 1] = l[b]; b--; }
            l[b + 1] = v;
        }
        ptr[i] = w;
        for (int a = 0; a < k; a++)
            if (a == 0 || l[a] != l[a - 1]) tmp[w++] = l[a];
    }
    ptr[nn] = w;
    free(cnt);
    free(tptr);
    *ptr_out = ptr;
    *adj_out = tmp;
    return 0;
fail:
    free(cnt);
    free(tmp);
    free(tptr);
    return -1;
}

int ff_csc_mesh(ff_csc *A, const ff_mesh *m, int bs, int upper, ff_err *err)
{
    int *ptr, *adj;
    memset(A, 0, sizeof *A);
    if (node_graph(m, &ptr, &adj))
        return ff_err_set(err, FF_ENOMEM, "ff_csc_mesh: out of memory");
    int n = bs * m->nn;
    long nnz = (long)ptr[m->nn] * bs * bs;
    A->n = n;
    A->bs = bs;
    A->upper = upper;
    A->p = malloc(sizeof *A->p * ((size_t)n + 1));
    A->i = malloc(sizeof *A->i * (size_t)nnz);
    A->x = NULL;
    if (!A->p || !A->i) {
        free(ptr); free(adj); ff_csc_free(A);
        return ff_err_set(err, FF_ENOMEM, "ff_csc_mesh: out of memory");
    }
    long k = 0;
    for (int j = 0; j < m->nn; j++)
        for (int cj = 0; cj < bs; cj++) {
            int col = bs * j + cj;
            A->p[col] = (int)k;
            for (int q = ptr[j]; q < ptr[j + 1]; q++)
                for (int ci = 0; ci < bs; ci++) {
                    int row = bs * adj[q] + ci;
                    if (!upper || row <= col) A->i[k++] = row;
                }
        }
    A->p[n] = (int)k;
    free(ptr);
    free(adj);
    A->x = calloc((size_t)k, sizeof *A->x);
    if (!A->x) {
        ff_csc_free(A);
        return ff_err_set(err, FF_ENOMEM, "ff_csc_mesh: out of memory");
    }
    return FF_OK;
}

static int cmp_long(const void *a, const void *b)
{
    long x = *(const long *)a, y = *(const long *)b;
    return (x > y) - (x < y);
}

int ff_csc_pairs(ff_csc *A, int n, long np, const int *row, const int *col,
                 ff_err *err)
{
    memset(A, 0, sizeof *A);
    long *key = malloc(sizeof *key * (size_t)(np > 0 ? np : 1));
    if (!key) return ff_err_set(err, FF_ENOMEM, "ff_csc_pairs: out of memory");
    for (long q = 0; q < np; q++) key[q] = (long)col[q] * n + row[q];
    qsort(key, (size_t)np, sizeof *key, cmp_long);
    long k = 0;
    for (long q = 0; q < np; q++)
        if (q == 0 || key[q] != key[q - 1]) key[k++] = key[q];
    A->n = n;
    A->bs = 1;
    A->p = calloc((size_t)n + 1, sizeof *A->p);
    A->i = malloc(sizeof *A->i * (size_t)(k > 0 ? k : 1));
    A->x = calloc((size_t)(k > 0 ? k : 1), sizeof *A->x);
    if (!A->p || !A->i || !A->x) {
        free(key);
        ff_csc_free(A);
        return ff_err_set(err, FF_ENOMEM, "ff_csc_pairs: out of memory");
    }
    for (long q = 0; q < k; q++) {
        A->i[q] = (int)(key[q] % n);
        A->p[key[q] / n + 1]++;
    }
    for (int c = 0; c < n; c++) A->p[c + 1] += A->p[c];
    free(key);
    return FF_OK;
}

void ff_csc_free(ff_csc *A)
{
    free(A->p);
    free(A->i);
    free(A->x);
    memset(A, 0, sizeof *A);
}

void ff_csc_zero(ff_csc *A) { memset(A->x, 0, sizeof *A->x * (size_t)A->p[A->n]); }

long ff_csc_find(const ff_csc *A, int r, int c)
{
    int lo = A->p[c], hi = A->p[c + 1] - 1;
    while (lo <= hi) {
        int mid = (lo + hi) >> 1;
        if (A->i[mid] < r) lo = mid + 1;
        else if (A->i[mid] > r) hi = mid - 1;
        else return mid;
    }
    return -1;
}

int ff_csc_index(const ff_csc *A, int r, int c, int *k, const char *where,
                 ff_err *err)
{
    long e = ff_csc_find(A, r, c);
    if (e < 0)
        return ff_err_set(err, FF_ENUM, "%s: entry (%d, %d) outside the "
                          "pattern", where, r, c);
    *k = (int)e;
    return FF_OK;
}

void ff_csc_mult(const ff_csc *A, const double *x, double *y)
{
    memset(y, 0, sizeof *y * (size_t)A->n);
    for (int c = 0; c < A->n; c++)
        for (int k = A->p[c]; k < A->p[c + 1]; k++) {
            int r = A->i[k];
            y[r] += A->x[k] * x[c];
            if (A->upper && r != c) y[c] += A->x[k] * x[r];
        }
}

/* ---- CHOLMOD ---------------------------------------------------------- */

static void wrap(ff_chol *ch, ff_csc *A)
{
    cholmod_sparse *S = &ch->A;
    memset(S, 0, sizeof *S);
    S->nrow = S->ncol = (size_t)A->n;
    S->nzmax = (size_t)A->p[A->n];
    S->p = A->p;
    S->i = A->i;
    S->x = A->x;
    S->stype = A->upper ? 1 : 0;
    S->itype = CHOLMOD_INT;
    S->xtype = CHOLMOD_REAL;
    S->dtype = CHOLMOD_DOUBLE;
    S->sorted = 1;
    S->packed = 1;
}

int ff_chol_init(ff_chol *ch, ff_err *err)
{
    memset(ch, 0, sizeof *ch);
    if (!cholmod_start(&ch->c))
        return ff_err_set(err, FF_ELIB, "cholmod_start failed");
    ch->c.print = 0;
    ch->c.error_handler = NULL;
    ch->started = 1;
    return FF_OK;
}

int ff_chol_analyze(ff_chol *ch, ff_csc *A, ff_err *err)
{
    wrap(ch, A);
    if (ch->L) cholmod_free_factor(&ch->L, &ch->c);
    ch->L = cholmod_analyze(&ch->A, &ch->c);
    if (!ch->L || ch->c.status < 0)
        return ff_err_set(err, FF_ELIB, "cholmod_analyze: status %d (n = %d)",
                          ch->c.status, A->n);
    return FF_OK;
}

int ff_chol_factor(ff_chol *ch, ff_csc *A, ff_err *err)
{
    wrap(ch, A);
    int ok = cholmod_factorize(&ch->A, ch->L, &ch->c);
    ch->n_factor++;
    if (!ok || ch->c.status < 0)
        return ff_err_set(err, FF_ELIB, "cholmod_factorize: status %d",
                          ch->c.status);
    if (ch->c.status == CHOLMOD_NOT_POSDEF)
        return ff_err_set(err, FF_ENUM, "cholmod_factorize: matrix not "
                          "positive definite (column %d of %d)",
                          (int)ch->L->minor, A->n);
    return FF_OK;
}

int ff_chol_solve(ff_chol *ch, const double *b, double *x, ff_err *err)
{
    size_t n = ch->A.nrow;
    cholmod_dense *B = cholmod_allocate_dense(n, 1, n, CHOLMOD_REAL, &ch->c);
    if (!B) return ff_err_set(err, FF_ENOMEM, "cholmod_allocate_dense");
    memcpy(B->x, b, sizeof(double) * n);
    cholmod_dense *X = cholmod_solve(CHOLMOD_A, ch->L, B, &ch->c);
    cholmod_free_dense(&B, &ch->c);
    if (!X || ch->c.status < 0)
        return ff_err_set(err, FF_ELIB, "cholmod_solve: status %d", ch->c.status);
    memcpy(x, X->x, sizeof(double) * n);
    cholmod_free_dense(&X, &ch->c);
    return FF_OK;
}

void ff_chol_free(ff_chol *ch)
{
    if (!ch->started) return;
    if (ch->L) cholmod_free_factor(&ch->L, &ch->c);
    cholmod_finish(&ch->c);
    ch->started = 0;
}

/* ---- UMFPACK ---------------------------------------------------------- */

int ff_lu_analyze(ff_lu *lu, const ff_csc *A, ff_err *err)
{
    if (A->upper)
        return ff_err_set(err, FF_ELIB, "ff_lu: needs a full (unsymmetric) "
                          "pattern");
    umfpack_di_defaults(lu->control);
    lu->symbolic = lu->numeric = NULL;
    lu->n_factor = 0;
    return FF_OK;
}

int ff_lu_factor(ff_lu *lu, const ff_csc *A, ff_err *err)
{
    /* The symbolic analysis is done once, at the first factorisation, with
     * the values: from the pattern alone UMFPACK's automatic choice takes
     * its unsymmetric strategy (column ordering, pivots anywhere in the
     * column), on the coupled Jacobian of the Fig. 2(a) mesh 2.3 times the
     * fill and 3.2 times the flops of the symmetric strategy (AMD on
     * A + A', diagonal pivots preferred) it picks once it sees the values.
     * Later factorisations keep it (the pattern does not change). */
    if (!lu->symbolic) {
        int st = umfpack_di_symbolic(A->n, A->n, A->p, A->i, A->x, &lu->symbolic,
                                     lu->control, lu->info);
        if (st != UMFPACK_OK)
            return ff_err_set(err, FF_ELIB, "umfpack_di_symbolic: status %d", st);
    }
    if (lu->numeric) umfpack_di_free_numeric(&lu->numeric);
    int st = umfpack_di_numeric(A->p, A->i, A->x, lu->symbolic, &lu->numeric,
                                lu->control, lu->info);
    lu->n_factor++;
    if (st == UMFPACK_WARNING_singular_matrix)
        return ff_err_set(err, FF_ENUM, "umfpack_di_numeric: singular matrix");
    if (st != UMFPACK_OK)
        return ff_err_set(err, FF_ELIB, "umfpack_di_numeric: status %d", st);
    return FF_OK;
}

int ff_lu_solve(ff_lu *lu, const ff_csc *A, const double *b, double *x,
                ff_err *err)
{
    int st = umfpack_di_solve(UMFPACK_A, A->p, A->i, A->x, x, b, lu->numeric,
                              lu->control, lu->info);
    if (st != UMFPACK_OK)
        return ff_err_set(err, FF_ELIB, "umfpack_di_solve: status %d", st);
    return FF_OK;
}

void ff_lu_refinement(ff_lu *lu, int steps)
{
    lu->control[UMFPACK_IRSTEP] = steps;
}

void ff_lu_free(ff_lu *lu)
{
    if (lu->numeric) umfpack_di_free_numeric(&lu->numeric);
    if (lu->symbolic) umfpack_di_free_symbolic(&lu->symbolic);
}
