/* ff_quad: quadrature on the reference triangle and on a segment.
 *
 * Triangle rules are in barycentric coordinates with weights summing to 1,
 * so int_T f dS ~= |T| sum_q w_q f(l_q).  A rule of degree d integrates every
 * polynomial of total degree <= d exactly. */
#ifndef FF_QUAD_H
#define FF_QUAD_H

typedef struct {
    int degree;            /* exact for polynomials up to this degree */
    int n;                 /* number of points                         */
    const double (*l)[3];  /* barycentric coordinates of the points    */
    const double *w;       /* weights, sum 1                           */
} ff_quad_tri;

/* The rule of lowest cost with degree >= d (d <= 5), or NULL. */
const ff_quad_tri *ff_quad_tri_rule(int d);

/* Gauss-Legendre on [0, 1] with n = 1, 2 or 3 points (degree 2n - 1):
 * abscissae s[] and weights w[] (sum 1).  Returns 0, or -1 for other n. */
int ff_quad_line(int n, const double **s, const double **w);

#endif
