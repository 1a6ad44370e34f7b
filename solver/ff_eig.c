/* ff_eig: ARPACK-NG reverse communication on a user operator, and the
 * shift-invert stability pencil (ff_eig.h states the mathematics). */
#include "ff_eig.h"

#include <arpack/arpack.h>
#include <complex.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* ---- ARPACK's info codes (dnaupd.f, dneupd.f of ARPACK-NG 3.8) ---------- */

static const char *naupd_info(int info)
{
    switch (info) {
    case 1: return "maximum number of Arnoldi update iterations taken";
    case 2: return "deprecated informational code (ARPACK release 2)";
    case 3: return "no shifts could be applied during a cycle of the implicitly "
                   "restarted Arnoldi iteration (increase ncv relative to nev)";
    case -1: return "n must be positive";
    case -2: return "nev must be positive";
    case -3: return "ncv - nev >= 2 and ncv <= n must hold";
    case -4: return "the maximum number of Arnoldi update iterations must be "
                    "positive";
    case -5: return "which must be one of LM, SM, LR, SR, LI, SI";
    case -6: return "bmat must be I or G";
    case -7: return "length of private work array workl is not sufficient";
    case -8: return "error return from the LAPACK eigenvalue calculation";
    case -9: return "starting vector is zero";
    case -10: return "iparam(7) (mode) must be 1, 2, 3 or 4";
    case -11: return "mode 1 and bmat G are incompatible";
    case -12: return "iparam(1) (ishift) must be 0 or 1";
    case -9999: return "could not build an Arnoldi factorization";
    default: return "unknown info code";
    }
}

static const char *neupd_info(int info)
{
    switch (info) {
    case 1: return "the Schur form computed by LAPACK dlahqr could not be "
                   "reordered by LAPACK dtrsen";
    case -1: return "n must be positive";
    case -2: return "nev must be positive";
    case -3: return "ncv - nev >= 2 and ncv <= n must hold";
    case -5: return "which must be one of LM, SM, LR, SR, LI, SI";
    case -6: return "bmat must be I or G";
    case -7: return "length of private work array workl is not sufficient";
    case -8: return "error return from the real Schur form (LAPACK dlahqr)";
    case -9: return "error return from the eigenvectors (LAPACK dtrevc)";
    case -10: return "iparam(7) (mode) must be 1, 2, 3 or 4";
    case -11: return "mode 1 and bmat G are incompatible";
    case -12: return "howmny S is not implemented";
    case -13: return "howmny must be A or P when rvec is true";
    case -14: return "dnaupd did not find any eigenvalues to sufficient accuracy";
    case -15: return "dneupd got a different count of converged Ritz values "
                     "than dnaupd (data changed between the calls)";
    default: return "unknown info code";
    }
}

/* FF_EINPUT for what the caller passed wrong, FF_ENUM for numerics. */
static int info_code(int info)
{
    switch (info) {
    case -8: case -9999: case 1: case 3: case -14: return FF_ENUM;
    default: return info < 0 && info != -15 ? FF_EINPUT : FF_ELIB;
    }
}

/* ---- small helpers ------------------------------------------------------ */

/* Fixed pseudo-random vector in [-1, 1] (the same in every run). */
static void lcg_fill(double *x, int n)
{
    unsigned long long s = 0x9e3779b97f4a7c15ULL;
    for (int i = 0; i < n; i++) {
        s = s * 6364136223846793005ULL + 1442695040888963407ULL;
        x[i] = (double)(s >> 11) / 9007199254740992.0 * 2.0 - 1.0;
    }
}

static double nrm2(const double *x, int n)
{
    double s = 0;
    for (int i = 0; i < n; i++) s += x[i] * x[i];
    return sqrt(s);
}

/* Scale x = xr + i xi to unit 2-norm with its entry of largest modulus
 * real and positive. */
static void normalise(double *xr, double *xi, int n)
{
    double s = 0, big = -1;
    int k = 0;
    for (int i = 0; i < n; i++) {
        double m = xr[i] * xr[i] + xi[i] * xi[i];
        s += m;
        if (m > big) big = m, k = i;
    }
    if (s == 0) return;
    double complex ph = (xr[k] + I * xi[k]) / sqrt(big);
    double complex f = conj(ph) / sqrt(s);
    for (int i = 0; i < n; i++) {
        double complex z = (xr[i] + I * xi[i]) * f;
        xr[i] = creal(z);
        xi[i] = cimag(z);
    }
}

void ff_eig_result_free(ff_eig_result *r)
{
    free(r->re);
    free(r->im);
    free(r->nu_re);
    free(r->nu_im);
    free(r->est);
    free(r->res);
    free(r->vr);
    free(r->vi);
    memset(r, 0, sizeof *r);
}

static int result_alloc(ff_eig_result *r, int n, int m, ff_err *err)
{
    r->n = n;
    r->nconv = 0;
    r->re = calloc((size_t)m, sizeof(double));
    r->im = calloc((size_t)m, sizeof(double));
    r->nu_re = calloc((size_t)m, sizeof(double));
    r->nu_im = calloc((size_t)m, sizeof(double));
    r->est = calloc((size_t)m, sizeof(double));
    r->res = calloc((size_t)m, sizeof(double));
    r->vr = calloc((size_t)n * m, sizeof(double));
    r->vi = calloc((size_t)n * m, sizeof(double));
    if (!r->re || !r->im || !r->nu_re || !r->nu_im || !r->est || !r->res ||
        !r->vr || !r->vi)
        return ff_err_set(err, FF_ENOMEM, "ff_eig: out of memory (n %d)", n);
    return FF_OK;
}

/* ---- ff_eig_lm ------------------------------------------------------------ */

typedef struct {
    double mag, im;
    int j;
} order_key;

static int by_mag(const void *a, const void *b)
{
    const order_key *p = a, *q = b;
    double tol = 1e-12 * fmax(p->mag, q->mag);
    if (fabs(p->mag - q->mag) > tol) return p->mag < q->mag ? 1 : -1;
    if (p->im != q->im) return p->im < q->im ? 1 : -1;
    return p->j - q->j;
}

int ff_eig_lm(int n, ff_eig_op op, void *ctx, const ff_eig_opts *o,
              ff_eig_result *r, ff_err *err)
{
    memset(r, 0, sizeof *r);
    int nev = o->nev;
    if (n < 3 || nev < 1 || nev >= n - 1)
        return ff_err_set(err, FF_EINPUT, "ff_eig_lm: need 0 < nev < n - 1 "
                          "(nev %d, n %d)", nev, n);
    int ncv = o->ncv ? o->ncv : 2 * nev + 1 > 20 ? 2 * nev + 1 : 20;
    if (!o->ncv && ncv > n) ncv = n;
    if (ncv - nev < 2 || ncv > n)
        return ff_err_set(err, FF_EINPUT, "ff_eig_lm: need nev + 2 <= ncv <= n "
                          "(nev %d, ncv %d, n %d)", nev, ncv, n);
    int lworkl = 3 * ncv * ncv + 6 * ncv;
    int iparam[11] = {0}, ipntr[14] = {0};
    iparam[0] = 1;                          /* exact shifts      */
    int maxit = o->maxit > 0 ? o->maxit : 300;
    iparam[2] = maxit;
    iparam[6] = 1;                          /* mode 1: OP x = nu x */
    double *resid = malloc((size_t)n * sizeof *resid);
    double *v = malloc((size_t)n * ncv * sizeof *v);
    double *workd = malloc(3 * (size_t)n * sizeof *workd);
    double *workl = malloc((size_t)lworkl * sizeof *workl);
    double *workev = malloc(3 * (size_t)ncv * sizeof *workev);
    double *ritz = malloc(3 * (size_t)ncv * sizeof *ritz);
    double *dr = calloc((size_t)nev + 1, sizeof *dr);
    double *di = calloc((size_t)nev + 1, sizeof *di);
    double *z = calloc((size_t)n * (nev + 1), sizeof *z);
    double *y = malloc(2 * (size_t)n * sizeof *y);
    int *select = calloc((size_t)ncv, sizeof *select);
    order_key *key = malloc(((size_t)nev + 1) * sizeof *key);
    int rc = FF_OK, nops = 0;
    if (!resid || !v || !workd || !workl || !workev || !ritz || !dr || !di ||
        !z || !y || !select || !key) {
        rc = ff_err_set(err, FF_ENOMEM, "ff_eig_lm: out of memory (n %d, ncv %d)",
                        n, ncv);
        goto out;
    }
    if (o->v0) memcpy(resid, o->v0, (size_t)n * sizeof *resid);
    else lcg_fill(resid, n);
    int ido = 0, info = 1; /* info 1: resid holds the start vector */
    for (;;) {
        dnaupd_c(&ido, "I", n, "LM", nev, o->tol, resid, ncv, v, n, iparam,
                 ipntr, workd, workl, lworkl, &info);
        if (ido == -1 || ido == 1) {
            rc = op(ctx, workd + ipntr[0] - 1, workd + ipntr[1] - 1, err);
            nops++;
            if (rc) {
                ff_err_prefix(err, "ff_eig_lm: operator");
                goto out;
            }
            continue;
        }
        if (ido == 99) break;
        rc = ff_err_set(err, FF_ELIB, "dnaupd: unexpected request ido %d in "
                        "mode 1", ido);
        goto out;
    }
    if (info != 0) {
        if (info == 1)
            rc = ff_err_set(err, FF_ENUM, "dnaupd: info 1: %s (maxit %d), %d "
                            "of %d Ritz values converged (tol %g, ncv %d)",
                            naupd_info(1), maxit, iparam[4], nev, o->tol, ncv);
        else if (info == -9999)
            rc = ff_err_set(err, FF_ENUM, "dnaupd: info -9999: %s (size %d)",
                            naupd_info(info), iparam[4]);
        else
            rc = ff_err_set(err, info_code(info), "dnaupd: info %d: %s", info,
                            naupd_info(info));
        goto out;
    }
    /* the Ritz values and estimates of the last Arnoldi step */
    memcpy(ritz, workl + ipntr[5] - 1, (size_t)ncv * sizeof *ritz);
    memcpy(ritz + ncv, workl + ipntr[6] - 1, (size_t)ncv * sizeof *ritz);
    memcpy(ritz + 2 * ncv, workl + ipntr[7] - 1, (size_t)ncv * sizeof *ritz);
    dneupd_c(1, "A", select, dr, di, z, n, 0.0, 0.0, workev, "I", n, "LM", nev,
             o->tol, resid, ncv, v, n, iparam, ipntr, workd, workl, lworkl,
             &info);
    if (info != 0) {
        rc = ff_err_set(err, info_code(info), "dneupd: info %d: %s", info,
                        neupd_info(info));
        goto out;
    }
    int nconv = iparam[4];
    if (nconv < nev || nconv > nev + 1) {
        rc = ff_err_set(err, FF_ENUM, "dneupd: %d Ritz values converged, %d "
                        "wanted", nconv, nev);
        goto out;
    }
    if ((rc = result_alloc(r, n, nconv, err))) goto out;
    r->nconv = nconv;
    r->iters = iparam[2];
    /* complex pair (di[j] > 0, di[j+1] = -di[j]): columns j, j+1 of z are
     * the real and imaginary parts of the vector of dr[j] + i di[j] */
    double *tr = malloc((size_t)n * nconv * sizeof *tr);
    double *ti = malloc((size_t)n * nconv * sizeof *ti);
    if (!tr || !ti) {
        free(tr);
        free(ti);
        rc = ff_err_set(err, FF_ENOMEM, "ff_eig_lm: out of memory");
        goto out;
    }
    for (int j = 0; j < nconv; j++) {
        double *xr = tr + (size_t)n * j, *xi = ti + (size_t)n * j;
        if (di[j] == 0) {
            memcpy(xr, z + (size_t)n * j, (size_t)n * sizeof *xr);
            memset(xi, 0, (size_t)n * sizeof *xi);
        } else if (di[j] > 0 && j + 1 <= nev) {
            memcpy(xr, z + (size_t)n * j, (size_t)n * sizeof *xr);
            memcpy(xi, z + (size_t)n * (j + 1), (size_t)n * sizeof *xi);
        } else if (di[j] < 0 && j > 0 && di[j - 1] == -di[j]) {
            memcpy(xr, z + (size_t)n * (j - 1), (size_t)n * sizeof *xr);
            for (int i = 0; i < n; i++) xi[i] = -z[(size_t)n * j + i];
        } else {
            free(tr);
            free(ti);
            rc = ff_err_set(err, FF_ENUM, "dneupd: complex Ritz value %d "
                            "(%g%+gi) without its conjugate", j, dr[j], di[j]);
            goto out;
        }
        /* residual ||OP x - nu x|| / ||x|| (the conjugate's is the same) */
        if (di[j] < 0) {
            r->res[j] = r->res[j - 1];
        } else {
            if ((rc = op(ctx, xr, y, err)) ||
                (di[j] != 0 && (rc = op(ctx, xi, y + n, err)))) {
                free(tr);
                free(ti);
                ff_err_prefix(err, "ff_eig_lm: operator");
                goto out;
            }
            nops += di[j] != 0 ? 2 : 1;
            double s = 0, x2 = 0;
            for (int i = 0; i < n; i++) {
                double er = y[i] - dr[j] * xr[i] + (di[j] ? di[j] * xi[i] : 0);
                double ei = di[j] ? y[n + i] - dr[j] * xi[i] - di[j] * xr[i] : 0;
                s += er * er + ei * ei;
                x2 += xr[i] * xr[i] + xi[i] * xi[i];
            }
            r->res[j] = x2 > 0 ? sqrt(s / x2) : INFINITY;
        }
        normalise(xr, xi, n);
        key[j] = (order_key){hypot(dr[j], di[j]), di[j], j};
    }
    qsort(key, (size_t)nconv, sizeof *key, by_mag);
    double *rs = malloc((size_t)nconv * sizeof *rs);
    if (!rs) {
        free(tr);
        free(ti);
        rc = ff_err_set(err, FF_ENOMEM, "ff_eig_lm: out of memory");
        goto out;
    }
    memcpy(rs, r->res, (size_t)nconv * sizeof *rs);
    for (int k = 0; k < nconv; k++) {
        int j = key[k].j;
        r->re[k] = r->nu_re[k] = dr[j];
        r->im[k] = r->nu_im[k] = di[j];
        r->res[k] = rs[j];
        memcpy(r->vr + (size_t)n * k, tr + (size_t)n * j, (size_t)n * sizeof *tr);
        memcpy(r->vi + (size_t)n * k, ti + (size_t)n * j, (size_t)n * sizeof *ti);
        /* ARPACK's estimate: that of the nearest Ritz value of the last
         * Arnoldi step (dneupd recomputes the values from the reordered
         * Schur form, equal to roundoff) */
        double best = INFINITY;
        for (int l = 0; l < ncv; l++) {
            double d = hypot(ritz[l] - dr[j], ritz[ncv + l] - di[j]);
            if (d < best) best = d, r->est[k] = fabs(ritz[2 * ncv + l]);
        }
    }
    free(rs);
    free(tr);
    free(ti);
    r->nops = nops;
out:
    free(resid);
    free(v);
    free(workd);
    free(workl);
    free(workev);
    free(ritz);
    free(dr);
    free(di);
    free(z);
    free(y);
    free(select);
    free(key);
    return rc;
}

/* ---- the pencil ----------------------------------------------------------- */

typedef struct {
    ff_lu *lu;
    const ff_csc *M, *B;
    int n, nq;
    const double *q;  /* orthonormal, n x nq */
    double *t, *u;    /* scratch            */
    long nsolve;
} pencil_ctx;

/* y = M^{-1} B x */
static int op_plain(pencil_ctx *c, const double *x, double *y, ff_err *err)
{
    ff_csc_mult(c->B, x, c->t);
    c->nsolve++;
    return ff_lu_solve(c->lu, c->M, c->t, y, err);
}

/* x -= Q Q^T x */
static void project(const pencil_ctx *c, double *x)
{
    for (int k = 0; k < c->nq; k++) {
        const double *qk = c->q + (size_t)c->n * k;
        double d = 0;
        for (int i = 0; i < c->n; i++) d += qk[i] * x[i];
        for (int i = 0; i < c->n; i++) x[i] -= d * qk[i];
    }
}

/* y = P OP P x (OP x when nq = 0) */
static int op_pencil(void *ctx, const double *x, double *y, ff_err *err)
{
    pencil_ctx *c = ctx;
    if (!c->nq) return op_plain(c, x, y, err);
    memcpy(c->u, x, (size_t)c->n * sizeof *c->u);
    project(c, c->u);
    FF_TRY(op_plain(c, c->u, y, err));
    project(c, y);
    return FF_OK;
}

/* Solve the nq x nq complex system A c = b in place (partial pivoting). */
static int csolve(int m, double complex *A, double complex *b)
{
    for (int k = 0; k < m; k++) {
        int p = k;
        for (int i = k + 1; i < m; i++)
            if (cabs(A[i * m + k]) > cabs(A[p * m + k])) p = i;
        if (A[p * m + k] == 0) return -1;
        if (p != k) {
            for (int j = 0; j < m; j++) {
                double complex s = A[k * m + j];
                A[k * m + j] = A[p * m + j];
                A[p * m + j] = s;
            }
            double complex s = b[k];
            b[k] = b[p];
            b[p] = s;
        }
        for (int i = k + 1; i < m; i++) {
            double complex f = A[i * m + k] / A[k * m + k];
            for (int j = k; j < m; j++) A[i * m + j] -= f * A[k * m + j];
            b[i] -= f * b[k];
        }
    }
    for (int k = m - 1; k >= 0; k--) {
        for (int j = k + 1; j < m; j++) b[k] -= A[k * m + j] * b[j];
        b[k] /= A[k * m + k];
    }
    return 0;
}

int ff_eig_pencil(ff_lu *lu, const ff_csc *M, const ff_csc *B, double theta,
                  int nq, const double *q, const ff_eig_opts *o,
                  ff_eig_result *r, ff_err *err)
{
    memset(r, 0, sizeof *r);
    int n = M->n;
    if (B->n != n)
        return ff_err_set(err, FF_EINPUT, "ff_eig_pencil: M of order %d, B of "
                          "order %d", n, B->n);
    if (nq < 0 || (nq > 0 && !q) || nq >= n)
        return ff_err_set(err, FF_EINPUT, "ff_eig_pencil: %d neutral modes "
                          "for order %d", nq, n);
    size_t sn = (size_t)n;
    pencil_ctx c = {lu, M, B, n, nq, NULL, NULL, NULL, 0};
    double *Q = malloc(sn * (nq + 1) * sizeof *Q);       /* orthonormal    */
    double *OQ = malloc(sn * (nq + 1) * sizeof *OQ);     /* OP Q           */
    double complex *D = malloc(((size_t)nq * nq + 1) * sizeof *D); /* Q^T OP Q */
    double complex *A = malloc(((size_t)nq * nq + 1) * sizeof *A);
    double complex *cc = malloc(((size_t)nq + 1) * sizeof *cc);
    double *t = malloc(sn * sizeof *t), *u = malloc(sn * sizeof *u);
    double *w = malloc(4 * sn * sizeof *w), *v0 = malloc(sn * sizeof *v0);
    int rc = FF_OK;
    if (!Q || !OQ || !D || !A || !cc || !t || !u || !w || !v0) {
        rc = ff_err_set(err, FF_ENOMEM, "ff_eig_pencil: out of memory (n %d)", n);
        goto out;
    }
    c.t = t;
    c.u = u;
    c.q = Q;
    /* orthonormalise the neutral modes: modified Gram-Schmidt, twice */
    for (int k = 0; k < nq; k++) {
        double *qk = Q + sn * k;
        memcpy(qk, q + sn * k, sn * sizeof *qk);
        double n0 = nrm2(qk, n);
        for (int pass = 0; pass < 2; pass++)
            for (int l = 0; l < k; l++) {
                const double *ql = Q + sn * l;
                double d = 0;
                for (int i = 0; i < n; i++) d += ql[i] * qk[i];
                for (int i = 0; i < n; i++) qk[i] -= d * ql[i];
            }
        double n1 = nrm2(qk, n);
        if (!(n1 > 1e-10 * n0)) {
            rc = ff_err_set(err, FF_EINPUT, "ff_eig_pencil: neutral mode %d is "
                            "zero or in the span of the ones before it", k);
            goto out;
        }
        for (int i = 0; i < n; i++) qk[i] /= n1;
    }
    /* OP Q, D = Q^T OP Q and the invariance defect ||P OP Q|| / ||OP Q|| */
    double num = 0, den = 0;
    for (int k = 0; k < nq; k++) {
        double *ok = OQ + sn * k;
        if ((rc = op_plain(&c, Q + sn * k, ok, err))) goto lu_fail;
        memcpy(u, ok, sn * sizeof *u);
        for (int l = 0; l < nq; l++) {
            double d = 0;
            for (int i = 0; i < n; i++) d += Q[sn * l + i] * ok[i];
            D[l * nq + k] = d;
        }
        project(&c, u);
        num += pow(nrm2(u, n), 2);
        den += pow(nrm2(ok, n), 2);
    }
    /* start vector in the range of (P) OP (P) */
    ff_eig_opts oo = *o;
    if (!oo.v0) {
        lcg_fill(v0, n);
        if ((rc = op_pencil(&c, v0, w, err))) goto lu_fail;
        memcpy(v0, w, sn * sizeof *v0);
        oo.v0 = v0;
    }
    if ((rc = ff_eig_lm(n, op_pencil, &c, &oo, r, err))) {
        ff_err_prefix(err, "ff_eig_pencil");
        goto out;
    }
    r->deflate_defect = den > 0 ? sqrt(num / den) : 0;
    for (int j = 0; j < r->nconv; j++) {
        double *xr = r->vr + sn * j, *xi = r->vi + sn * j;
        double complex nu = r->nu_re[j] + I * r->nu_im[j];
        if (j > 0 && r->nu_im[j] < 0 && r->nu_im[j - 1] == -r->nu_im[j] &&
            r->nu_re[j - 1] == r->nu_re[j]) {
            /* the conjugate of the pair's first: vector, lambda, residual */
            for (size_t i = 0; i < sn; i++) {
                xr[i] = xr[i - sn];
                xi[i] = -xi[i - sn];
            }
            r->re[j] = r->re[j - 1];
            r->im[j] = -r->im[j - 1];
            r->est[j] = r->est[j - 1];
            r->res[j] = r->res[j - 1];
            continue;
        }
        int cplx = r->nu_im[j] != 0;
        /* w = OP y (unprojected) */
        double *wr = w, *wi = w + sn;
        if ((rc = op_plain(&c, xr, wr, err))) goto lu_fail;
        if (cplx) {
            if ((rc = op_plain(&c, xi, wi, err))) goto lu_fail;
        } else {
            memset(wi, 0, sn * sizeof *wi);
        }
        if (nq) {
            /* x = y + Q c, (nu I - D) c = Q^T OP y; OP x = OP y + OP Q c */
            for (int k = 0; k < nq; k++) {
                double complex s = 0;
                for (int i = 0; i < n; i++)
                    s += Q[sn * k + i] * (wr[i] + I * wi[i]);
                cc[k] = s;
                for (int l = 0; l < nq; l++)
                    A[k * nq + l] = (k == l ? nu : 0) - D[k * nq + l];
            }
            if (csolve(nq, A, cc)) {
                rc = ff_err_set(err, FF_ENUM, "ff_eig_pencil: eigenvalue %d "
                                "(nu %g%+gi) equals one of the neutral modes'",
                                j, creal(nu), cimag(nu));
                goto out;
            }
            for (int k = 0; k < nq; k++)
                for (int i = 0; i < n; i++) {
                    double complex a = cc[k] * OQ[sn * k + i];
                    wr[i] += creal(a);
                    wi[i] += cimag(a);
                }
        }
        /* purified eigenvector phi = OP x / nu */
        for (int i = 0; i < n; i++) {
            double complex p = (wr[i] + I * wi[i]) / nu;
            xr[i] = creal(p);
            xi[i] = cimag(p);
        }
        normalise(xr, xi, n);
        /* lambda = theta - 1/nu and the pencil residual
         * ||M x - (theta - lambda) B x|| with x unit */
        double complex mu = 1.0 / nu;
        double a2 = creal(nu) * creal(nu) + cimag(nu) * cimag(nu);
        r->re[j] = theta - creal(mu);
        r->im[j] = -cimag(mu);
        r->est[j] /= a2;
        double *mr = w + 2 * sn, *mi = w + 3 * sn;
        ff_csc_mult(M, xr, mr);
        ff_csc_mult(M, xi, mi);
        ff_csc_mult(B, xr, wr);
        ff_csc_mult(B, xi, wi);
        double s = 0;
        for (int i = 0; i < n; i++) {
            double complex e = mr[i] + I * mi[i] - mu * (wr[i] + I * wi[i]);
            s += creal(e) * creal(e) + cimag(e) * cimag(e);
        }
        r->res[j] = sqrt(s);
    }
    r->nops = (int)c.nsolve;
    goto out;
lu_fail:
    ff_err_prefix(err, "ff_eig_pencil: M^{-1} B x");
out:
    free(Q);
    free(OQ);
    free(D);
    free(A);
    free(cc);
    free(t);
    free(u);
    free(w);
    free(v0);
    return rc;
}
