/* The eigen-solver layer (ff_eig.h): ARPACK-NG mode 1 on OP = M^{-1} B,
 * M = J + theta B factorised by UMFPACK (ff_lu), for the pencil
 * J phi = -lambda B phi.
 *  (a) diagonal pencil, n = 30, lambda_i = -d_i / b_i known: the nev = 6
 *      returned are the 6 closest to theta = -3.05, in order of distance,
 *      to 1e-10 relative, each eigenvector a unit vector e_i.
 *  (b) nonsymmetric pencil of order 60: 40 dynamic unknowns (B diagonal,
 *      positive), 20 algebraic rows (B rows zero) interleaved, coupled both
 *      ways to the dynamic ones; the finite spectrum is -eig(S) for a block
 *      upper triangular S with three complex pairs.  Every returned lambda
 *      (nev 10 and nev 36) is one of the known ones (no spurious finite
 *      eigenvalue from the algebraic rows), they are the nev closest to
 *      theta, pencil residuals below 1e-10.  Then a neutral mode
 *      (lambda = 0, its vector known) at theta = 0.5: without deflation it
 *      leads; passed as q it is gone, the rest unchanged, residuals small.
 *  (c) u_t = u_xx on [0, 1], u = 0 at both ends (algebraic rows), P1 FEM:
 *      B the mass, J the stiffness; theta = 0.  The 4 leading lambda agree
 *      with the closed-form discrete eigenvalues to 1e-10 relative, and
 *      with -(k pi)^2 to the FE error, of observed order 2 (within 0.05)
 *      between N = 50 and 100 elements; each eigenvector is sin(k pi x)
 *      at the nodes (1 - |cos angle| <= 1e-12).
 *  (d) error paths of ff_eig_lm on diag(1..200): nev, ncv out of range,
 *      ARPACK's info -9 (zero start vector) and info 1 (maxit 1), a
 *      failing operator; each gives its code and names the call.
 * Each test prints its time. */
#include "tutil.h"

#include <time.h>

#include "ff_eig.h"
#include "ff_sparse.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

/* A from the row-major dense a (entries != 0 and the diagonal). */
static void dense_csc(ff_csc *A, int n, const double *a)
{
    int *ri = calloc((size_t)n * n, sizeof *ri), *ci = calloc((size_t)n * n, sizeof *ci);
    long np = 0;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            if (a[(size_t)i * n + j] != 0 || i == j) ri[np] = i, ci[np++] = j;
    ff_err err = {0, ""};
    if (ff_csc_pairs(A, n, np, ri, ci, &err)) fail_msg("csc: %s", err.msg);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            if (a[(size_t)i * n + j] != 0) ff_csc_add(A, i, j, a[(size_t)i * n + j]);
    free(ri);
    free(ci);
}

/* Factorise M = J + theta B and solve the pencil; returns the rc. */
static int pencil_csc(const ff_csc *J, const ff_csc *B, double theta, int nev, int nq,
                      const double *q, ff_eig_result *r, ff_err *err)
{
    /* M on the union pattern: J's pattern holds B's in every test here */
    ff_csc M = *J;
    M.x = malloc((size_t)J->p[J->n] * sizeof *M.x);
    memcpy(M.x, J->x, (size_t)J->p[J->n] * sizeof *M.x);
    for (int c = 0; c < B->n; c++)
        for (int k = B->p[c]; k < B->p[c + 1]; k++) {
            long m = ff_csc_find(&M, B->i[k], c);
            assert_true(m >= 0);
            M.x[m] += theta * B->x[k];
        }
    ff_lu lu;
    ff_eig_opts o = {.nev = nev};
    int rc = ff_lu_analyze(&lu, &M, err);
    if (!rc) rc = ff_lu_factor(&lu, &M, err);
    if (!rc) rc = ff_eig_pencil(&lu, &M, B, theta, nq, q, &o, r, err);
    ff_lu_free(&lu);
    free(M.x);
    return rc;
}

static void pencil_dense(int n, const double *J, const double *B, double theta, int nev,
                         int nq, const double *q, ff_eig_result *r)
{
    double *JB = malloc((size_t)n * n * sizeof *JB);
    for (size_t k = 0; k < (size_t)n * n; k++) JB[k] = J[k] != 0 || B[k] != 0;
    ff_csc Jc, Bc;
    dense_csc(&Jc, n, JB); /* pattern of J + B */
    ff_csc_zero(&Jc);
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            if (J[(size_t)i * n + j] != 0) ff_csc_add(&Jc, i, j, J[(size_t)i * n + j]);
    dense_csc(&Bc, n, B);
    ff_err err = {0, ""};
    if (pencil_csc(&Jc, &Bc, theta, nev, nq, q, r, &err)) fail_msg("pencil: %s", err.msg);
    ff_csc_free(&Jc);
    ff_csc_free(&Bc);
    free(JB);
}

static double sort_theta;
static int cmp_dist(const void *a, const void *b)
{
    const double *p = a, *q = b;
    double dp = hypot(p[0] - sort_theta, p[1]), dq = hypot(q[0] - sort_theta, q[1]);
    if (dp != dq) return dp < dq ? -1 : 1;
    return p[1] > q[1] ? -1 : p[1] < q[1];
}

/* Sort nk known (re, im) pairs by distance to theta. */
static void sort_known(double *k, int nk, double theta)
{
    sort_theta = theta;
    qsort(k, (size_t)nk, 2 * sizeof *k, cmp_dist);
}

/* Every returned lambda j equals known[j] (sorted by distance): max relative
 * error; also checks the residuals. */
static double match_known(const ff_eig_result *r, const double *known, double res_tol)
{
    double emax = 0;
    for (int j = 0; j < r->nconv; j++) {
        double e = hypot(r->re[j] - known[2 * j], r->im[j] - known[2 * j + 1]) /
                   fmax(1.0, hypot(known[2 * j], known[2 * j + 1]));
        if (e > 1e-8)
            printf("    MISMATCH %d: %.12g%+.12gi, known %.12g%+.12gi\n", j, r->re[j],
                   r->im[j], known[2 * j], known[2 * j + 1]);
        emax = fmax(emax, e);
        if (!(r->res[j] <= res_tol))
            printf("    residual %d: %.2e > %.1e\n", j, r->res[j], res_tol);
        assert_true(r->res[j] <= res_tol);
    }
    return emax;
}

static void print_result(const ff_eig_result *r)
{
    printf("    nconv %d, %d restarts, %d solves\n", r->nconv, r->iters, r->nops);
    for (int j = 0; j < r->nconv && j < 8; j++)
        printf("    lambda %2d = %+.10f %+.10fi  est %.1e  res %.1e\n", j, r->re[j], r->im[j],
               r->est[j], r->res[j]);
}

/* ---- (a) -------------------------------------------------------------------- */

static void test_diagonal(void **st)
{
    (void)st;
    double t0 = now();
    const int n = 30, nev = 6;
    const double theta = -3.05;
    double *J = calloc((size_t)n * n, sizeof *J), *B = calloc((size_t)n * n, sizeof *B);
    double known[2 * 30];
    for (int i = 0; i < n; i++) {
        double d = 1 + i, b = 1 + 0.1 * i;
        J[(size_t)i * n + i] = d;
        B[(size_t)i * n + i] = b;
        known[2 * i] = -d / b;
        known[2 * i + 1] = 0;
    }
    ff_eig_result r;
    pencil_dense(n, J, B, theta, nev, 0, NULL, &r);
    print_result(&r);
    sort_known(known, n, theta);
    double e = match_known(&r, known, 1e-10);
    printf("    max relative error %.1e\n", e);
    assert_true(e <= 1e-10);
    assert_int_equal(r.nconv, nev);
    /* eigenvectors: unit vectors e_i, i the index of known[j] */
    for (int j = 0; j < r.nconv; j++) {
        double big = 0;
        for (int i = 0; i < n; i++) big = fmax(big, hypot(r.vr[(size_t)n * j + i], r.vi[(size_t)n * j + i]));
        assert_true(fabs(big - 1) <= 1e-10);
    }
    ff_eig_result_free(&r);
    free(J);
    free(B);
    printf("  (a) diagonal pencil: %.3f s\n", now() - t0);
}

/* ---- (b) -------------------------------------------------------------------- */

enum { ND = 40, NA = 20, NB = ND + NA };

/* The pencil of (b) with S[0][0] = s0; known: the 40 finite lambda;
 * phi0: the eigenvector of lambda = -s0 (global numbering). */
static void build_b(double s0, double *J, double *B, double *known, double *phi0)
{
    static double S[ND][ND], Bd[ND], Jaa[NA], Jda[ND][NA], Jad[NA][ND];
    int blk[ND];
    memset(S, 0, sizeof S);
    memset(Jda, 0, sizeof Jda);
    memset(Jad, 0, sizeof Jad);
    /* diagonal blocks: 1x1 s0, three 2x2 pairs, then reals */
    S[0][0] = s0;
    blk[0] = 0;
    const double pr[3][3] = {{0.1, 4, 1}, {0.5, 2, 8}, {1.5, 1, 1}}; /* a, b, c */
    int nk = 0;
    known[2 * nk] = -s0, known[2 * nk++ + 1] = 0;
    for (int p = 0; p < 3; p++) {
        int i = 1 + 2 * p;
        S[i][i] = S[i + 1][i + 1] = pr[p][0];
        S[i][i + 1] = pr[p][1];
        S[i + 1][i] = -pr[p][2];
        blk[i] = blk[i + 1] = 1 + p;
        double w = sqrt(pr[p][1] * pr[p][2]); /* eig a +- i w -> lambda -a -+ i w */
        known[2 * nk] = -pr[p][0], known[2 * nk++ + 1] = w;
        known[2 * nk] = -pr[p][0], known[2 * nk++ + 1] = -w;
    }
    for (int i = 7; i < ND; i++) {
        S[i][i] = 0.2 + 0.31 * (i - 6);
        blk[i] = i;
        known[2 * nk] = -S[i][i], known[2 * nk++ + 1] = 0;
    }
    srand(19);
    for (int i = 0; i < ND; i++)
        for (int k = 0; k < ND; k++)
            if (blk[k] > blk[i] && (i + 2 * k) % 3 == 0)
                S[i][k] = 0.6 * (rand() / (double)RAND_MAX - 0.5);
    for (int i = 0; i < ND; i++) Bd[i] = 1 + 0.5 * sin(i + 1.0);
    for (int a = 0; a < NA; a++) {
        Jaa[a] = 2 + cos(a + 0.5);
        Jad[a][2 * a] = 1.0 + 0.1 * a;
        Jad[a][2 * a + 1] = -0.7;
        Jda[2 * a][a] = 0.8;
        Jda[(2 * a + 5) % ND][a] = -0.4 - 0.02 * a;
    }
    /* global numbering: algebraic unknown a at 3a + 2, dynamic ones between */
    int gd[ND], ga[NA], nd = 0, na = 0;
    for (int g = 0; g < NB; g++) {
        if (g % 3 == 2) ga[na++] = g;
        else gd[nd++] = g;
    }
    memset(J, 0, sizeof(double) * NB * NB);
    memset(B, 0, sizeof(double) * NB * NB);
    for (int i = 0; i < ND; i++) {
        B[gd[i] * NB + gd[i]] = Bd[i];
        for (int k = 0; k < ND; k++) {
            double s = Bd[i] * S[i][k];
            for (int a = 0; a < NA; a++) s += Jda[i][a] * Jad[a][k] / Jaa[a];
            J[gd[i] * NB + gd[k]] = s;
        }
        for (int a = 0; a < NA; a++) J[gd[i] * NB + ga[a]] = Jda[i][a];
    }
    for (int a = 0; a < NA; a++) {
        J[ga[a] * NB + ga[a]] = Jaa[a];
        for (int k = 0; k < ND; k++) J[ga[a] * NB + gd[k]] = Jad[a][k];
    }
    /* phi0: pd = e_0, pa = -Jaa^{-1} Jad e_0 */
    memset(phi0, 0, sizeof(double) * NB);
    phi0[gd[0]] = 1;
    for (int a = 0; a < NA; a++) phi0[ga[a]] = -Jad[a][0] / Jaa[a];
}

static void test_nonsymmetric(void **st)
{
    (void)st;
    double t0 = now();
    double *J = malloc(sizeof(double) * NB * NB), *B = malloc(sizeof(double) * NB * NB);
    double known[2 * ND], phi0[NB];
    build_b(0.3, J, B, known, phi0);
    const double theta = 0;
    sort_known(known, ND, theta);
    int nevs[2] = {10, 36};
    for (int t = 0; t < 2; t++) {
        ff_eig_result r;
        pencil_dense(NB, J, B, theta, nevs[t], 0, NULL, &r);
        printf("  nev %d, theta %g:\n", nevs[t], theta);
        print_result(&r);
        double e = match_known(&r, known, 1e-10);
        printf("    max relative error against the known finite spectrum %.1e\n", e);
        assert_true(e <= 1e-9);
        assert_true(r.nconv >= nevs[t]);
        int pairs = 0;
        for (int j = 0; j < r.nconv; j++) pairs += r.im[j] > 0;
        assert_true(pairs >= (nevs[t] == 10 ? 2 : 3));
        ff_eig_result_free(&r);
    }
    /* the neutral mode lambda = 0 at theta = 0.5, then projected out */
    build_b(0.0, J, B, known, phi0);
    const double th = 0.5;
    sort_known(known, ND, th);
    ff_eig_result r;
    pencil_dense(NB, J, B, th, 6, 0, NULL, &r);
    printf("  neutral mode kept, theta %g:\n", th);
    print_result(&r);
    assert_true(match_known(&r, known, 1e-10) <= 1e-9);
    assert_true(hypot(r.re[0], r.im[0]) <= 1e-10);
    ff_eig_result_free(&r);
    for (int i = 0; i < NB; i++) phi0[i] *= 2; /* any scale */
    pencil_dense(NB, J, B, th, 6, 1, phi0, &r);
    printf("  neutral mode projected out (defect %.1e):\n", r.deflate_defect);
    print_result(&r);
    double e = match_known(&r, known + 2, 1e-10);
    printf("    max relative error against the rest %.1e\n", e);
    assert_true(e <= 1e-9);
    assert_true(r.deflate_defect <= 1e-12);
    ff_eig_result_free(&r);
    free(J);
    free(B);
    printf("  (b) nonsymmetric pencil, singular B: %.3f s\n", now() - t0);
}

/* ---- (c) -------------------------------------------------------------------- */

/* lambda_1..4 of u_t = u_xx on N elements into lam[]; checks them against
 * the discrete closed form. */
static void diffusion(int N, double *lam)
{
    int n = N + 1;
    double h = 1.0 / N;
    int *ri = malloc(3 * (size_t)n * sizeof *ri), *ci = malloc(3 * (size_t)n * sizeof *ci);
    long np = 0;
    for (int i = 0; i < n; i++)
        for (int j = i - 1; j <= i + 1; j++)
            if (j >= 0 && j < n) ri[np] = i, ci[np++] = j;
    ff_csc J, B;
    ff_err err = {0, ""};
    if (ff_csc_pairs(&J, n, np, ri, ci, &err) || ff_csc_pairs(&B, n, np, ri, ci, &err))
        fail_msg("csc: %s", err.msg);
    for (int e = 0; e < N; e++) {
        int a = e, b = e + 1;
        const int nd[2] = {a, b};
        for (int p = 0; p < 2; p++)
            for (int q = 0; q < 2; q++) {
                int r = nd[p], c = nd[q];
                if (r == 0 || r == N) continue; /* Dirichlet rows below */
                ff_csc_add(&J, r, c, (p == q ? 1 : -1) / h);
                ff_csc_add(&B, r, c, h / 6 * (p == q ? 2 : 1));
            }
    }
    ff_csc_add(&J, 0, 0, 1);
    ff_csc_add(&J, N, N, 1); /* u = 0: algebraic rows, B rows zero */
    ff_eig_result r;
    if (pencil_csc(&J, &B, 0.0, 4, 0, NULL, &r, &err)) fail_msg("pencil: %s", err.msg);
    printf("  N = %d:\n", N);
    print_result(&r);
    assert_int_equal(r.nconv, 4);
    for (int k = 1; k <= 4; k++) {
        double c = cos(k * M_PI * h);
        double lh = -6 / (h * h) * (1 - c) / (2 + c);
        lam[k - 1] = r.re[k - 1];
        double e = fabs(r.re[k - 1] - lh) / fabs(lh);
        printf("    k %d: lambda %.12f, discrete closed form %.12f (rel %.1e), "
               "-(k pi)^2 %.6f\n", k, r.re[k - 1], lh, e, -pow(k * M_PI, 2));
        assert_true(e <= 1e-10);
        assert_true(fabs(r.im[k - 1]) <= 1e-10 * fabs(lh));
        assert_true(r.res[k - 1] <= 1e-10 * fabs(lh));
        /* the discrete eigenvector is sin(k pi x) at the nodes, exactly:
         * 1 - |<phi, s>| / ||s|| (phi unit) */
        double dot = 0, ss = 0, im = 0;
        for (int i = 0; i < n; i++) {
            double sk = sin(k * M_PI * i * h);
            dot += r.vr[(size_t)n * (k - 1) + i] * sk;
            ss += sk * sk;
            im = fmax(im, fabs(r.vi[(size_t)n * (k - 1) + i]));
        }
        double dev = 1 - fabs(dot) / sqrt(ss);
        printf("    k %d: eigenvector 1 - |cos angle to sin(k pi x)| = %.1e, "
               "max|Im| %.1e, boundary values %.1e %.1e\n", k, dev, im,
               r.vr[(size_t)n * (k - 1)], r.vr[(size_t)n * (k - 1) + N]);
        assert_true(dev <= 1e-12 && im <= 1e-12);
    }
    ff_eig_result_free(&r);
    ff_csc_free(&J);
    ff_csc_free(&B);
    free(ri);
    free(ci);
}

static void test_diffusion(void **st)
{
    (void)st;
    double t0 = now();
    double l1[4], l2[4];
    diffusion(50, l1);
    diffusion(100, l2);
    for (int k = 1; k <= 4; k++) {
        double ex = -pow(k * M_PI, 2);
        double e1 = fabs(l1[k - 1] - ex), e2 = fabs(l2[k - 1] - ex);
        double p = tu_order(e1, e2, 1.0 / 50, 1.0 / 100);
        printf("    k %d: error %.3e (N 50), %.3e (N 100), observed order %.3f\n", k, e1, e2, p);
        assert_true(fabs(p - 2) <= 0.05);
        assert_true(e2 / fabs(ex) <= 1e-2);
    }
    printf("  (c) 1D diffusion, P1: %.3f s\n", now() - t0);
}

/* ---- (d) error paths -------------------------------------------------------- */

typedef struct {
    int n, fail_at, calls;
} diag_ctx;

/* y = diag(1, 2, ..., n) x; fails at call fail_at (0: never) */
static int diag_op(void *ctx, const double *x, double *y, ff_err *err)
{
    diag_ctx *c = ctx;
    if (++c->calls == c->fail_at) return ff_err_set(err, FF_ENUM, "boom");
    for (int i = 0; i < c->n; i++) y[i] = (i + 1) * x[i];
    return FF_OK;
}

static void expect(int rc, int code, const ff_err *err, const char *text)
{
    printf("    rc %d: %s\n", rc, err->msg);
    assert_int_equal(rc, code);
    assert_non_null(strstr(err->msg, text));
}

static void test_errors(void **st)
{
    (void)st;
    double t0 = now();
    enum { N = 200 };
    diag_ctx c = {N, 0, 0};
    ff_eig_result r;
    ff_err err = {0, ""};
    ff_eig_opts o = {.nev = N - 1};
    expect(ff_eig_lm(N, diag_op, &c, &o, &r, &err), FF_EINPUT, &err, "0 < nev < n - 1");
    ff_eig_result_free(&r);
    o = (ff_eig_opts){.nev = 4, .ncv = 5};
    expect(ff_eig_lm(N, diag_op, &c, &o, &r, &err), FF_EINPUT, &err, "nev + 2 <= ncv");
    ff_eig_result_free(&r);
    /* ARPACK's own codes, through the table */
    double zero[N] = {0};
    o = (ff_eig_opts){.nev = 4, .v0 = zero};
    expect(ff_eig_lm(N, diag_op, &c, &o, &r, &err), FF_EINPUT, &err,
           "dnaupd: info -9: starting vector is zero");
    ff_eig_result_free(&r);
    o = (ff_eig_opts){.nev = 4, .ncv = 8, .maxit = 1};
    expect(ff_eig_lm(N, diag_op, &c, &o, &r, &err), FF_ENUM, &err,
           "dnaupd: info 1: maximum number of Arnoldi update iterations");
    ff_eig_result_free(&r);
    /* the operator's failure stops the iteration and is passed on */
    c.fail_at = 5;
    c.calls = 0;
    o = (ff_eig_opts){.nev = 4};
    expect(ff_eig_lm(N, diag_op, &c, &o, &r, &err), FF_ENUM, &err, "ff_eig_lm: operator: boom");
    ff_eig_result_free(&r);
    /* and the same operator converges when left alone: 200, 199, 198, 197 */
    c.fail_at = 0;
    if (ff_eig_lm(N, diag_op, &c, &o, &r, &err)) fail_msg("%s", err.msg);
    printf("    nconv %d, %d restarts, %d OP, nu %.12g %.12g %.12g %.12g, res %.1e\n",
           r.nconv, r.iters, r.nops, r.re[0], r.re[1], r.re[2], r.re[3], r.res[0]);
    for (int j = 0; j < 4; j++) assert_true(fabs(r.re[j] - (N - j)) <= 1e-9 * N);
    ff_eig_result_free(&r);
    printf("  (d) error paths: %.3f s\n", now() - t0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(test_diagonal),
                                       cmocka_unit_test(test_nonsymmetric),
                                       cmocka_unit_test(test_diffusion),
                                       cmocka_unit_test(test_errors)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
