#include "ff_accel.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <stdlib.h>
#include <string.h>

int ff_accel_init(ff_accel *a, int n, int m, ff_err *err)
{
    memset(a, 0, sizeof *a);
    a->n = a->cap = n;
    a->m = m;
    size_t nm = (size_t)n * (size_t)(m > 0 ? m : 1);
    a->dF = malloc(nm * sizeof(double));
    a->dG = malloc(nm * sizeof(double));
    a->A = malloc(nm * sizeof(double));
    a->f_prev = malloc((size_t)n * sizeof(double));
    a->g_prev = malloc((size_t)n * sizeof(double));
    a->rhs = malloc((size_t)n * sizeof(double));
    a->resid = malloc((size_t)n * sizeof(double));
    a->tau = malloc((size_t)(m + 1) * sizeof(double));
    a->gamma = malloc((size_t)(m + 1) * sizeof(double));
    if (!a->dF || !a->dG || !a->A || !a->f_prev || !a->g_prev || !a->rhs ||
        !a->resid || !a->tau || !a->gamma) {
        ff_accel_free(a);
        return ff_err_set(err, FF_ENOMEM, "ff_accel_init: out of memory");
    }
    return FF_OK;
}

void ff_accel_reset(ff_accel *a, int n)
{
    a->k = a->head = a->have_prev = 0;
    a->n = n <= a->cap ? n : a->cap;
}

void ff_accel_update(ff_accel *a, double *x, const double *g)
{
    int n = a->n;
    double *f = a->rhs;
    for (int i = 0; i < n; i++) f[i] = g[i] - x[i];
    if (a->have_prev && a->m > 0) {
        double *cf = a->dF + (size_t)a->head * n, *cg = a->dG + (size_t)a->head * n;
        for (int i = 0; i < n; i++) {
            cf[i] = f[i] - a->f_prev[i];
            cg[i] = g[i] - a->g_prev[i];
        }
        a->head = (a->head + 1) % a->m;
        if (a->k < a->m) a->k++;
    }
    memcpy(a->f_prev, f, (size_t)n * sizeof(double));
    memcpy(a->g_prev, g, (size_t)n * sizeof(double));
    a->have_prev = 1;
    memcpy(x, g, (size_t)n * sizeof(double));
    int k = a->k;
    if (k == 0 || k > n) return;
    /* A = dF (n x k, row-major for GSL), solve min |f - A gamma| */
    for (int i = 0; i < n; i++)
        for (int j = 0; j < k; j++) a->A[(size_t)i * k + j] = a->dF[(size_t)j * n + i];
    gsl_matrix_view A = gsl_matrix_view_array(a->A, (size_t)n, (size_t)k);
    gsl_vector_view tau = gsl_vector_view_array(a->tau, (size_t)k);
    gsl_vector_view b = gsl_vector_view_array(f, (size_t)n);
    gsl_vector_view gam = gsl_vector_view_array(a->gamma, (size_t)k);
    gsl_vector_view res = gsl_vector_view_array(a->resid, (size_t)n);
    gsl_error_handler_t *old = gsl_set_error_handler_off();
    int st = gsl_linalg_QR_decomp(&A.matrix, &tau.vector);
    /* a rank-deficient history (R has a ~zero diagonal) is dropped */
    double rmax = 0;
    for (int j = 0; j < k && !st; j++) {
        double r = gsl_matrix_get(&A.matrix, (size_t)j, (size_t)j);
        if (r < 0) r = -r;
        if (r > rmax) rmax = r;
    }
    for (int j = 0; j < k && !st; j++) {
        double r = gsl_matrix_get(&A.matrix, (size_t)j, (size_t)j);
        if ((r < 0 ? -r : r) <= 1e-12 * rmax) st = GSL_ESING;
    }
    if (!st)
        st = gsl_linalg_QR_lssolve(&A.matrix, &tau.vector, &b.vector, &gam.vector,
                                   &res.vector);
    gsl_set_error_handler(old);
    if (st) {
        ff_accel_reset(a, n);
        memcpy(a->f_prev, a->rhs, (size_t)n * sizeof(double));
        memcpy(a->g_prev, g, (size_t)n * sizeof(double));
        a->have_prev = 1;
        return;
    }
    for (int j = 0; j < k; j++) {
        const double *cg = a->dG + (size_t)j * n;
        for (int i = 0; i < n; i++) x[i] -= a->gamma[j] * cg[i];
    }
}

void ff_accel_free(ff_accel *a)
{
    free(a->dF); free(a->dG); free(a->A); free(a->f_prev); free(a->g_prev);
    free(a->rhs); free(a->resid); free(a->tau); free(a->gamma);
    memset(a, 0, sizeof *a);
}
