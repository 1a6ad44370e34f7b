/* ff_geom: geometry of a mesh's topology on given node positions.
 * Areas and centres are sums over triangles of exact triangle integrals;
 * the recovered gradient is the area-weighted mean of the constant element
 * gradients of the P1 field (ff_p1). */
#include "ff_geom.h"

#include <math.h>
#include <string.h>

#include "ff_p1.h"

/* A_t = ((x1 - x0) x (x2 - x0)) / 2. */
double ff_geom_tri_area(const ff_mesh *m, const double *x, int t)
{
    const int *v = m->tri + 3 * t;
    const double *p = x + 2 * v[0], *q = x + 2 * v[1], *r = x + 2 * v[2];
    return 0.5 * ((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]));
}

/* |Omega| = sum A_t; centre = sum A_t (x0 + x1 + x2) / 3 / |Omega|. */
double ff_geom_area(const ff_mesh *m, const double *x, double centre[2])
{
    double area = 0, cx = 0, cy = 0;

    for (int t = 0; t < m->nt; t++) {
        const int *v = m->tri + 3 * t;
        double a = ff_geom_tri_area(m, x, t);
        area += a;
        cx += a * (x[2 * v[0]] + x[2 * v[1]] + x[2 * v[2]]) / 3;
        cy += a * (x[2 * v[0] + 1] + x[2 * v[1] + 1] + x[2 * v[2] + 1]) / 3;
    }
    if (centre) {
        centre[0] = area != 0 ? cx / area : 0;
        centre[1] = area != 0 ? cy / area : 0;
    }
    return area;
}

/* min_t 4 sqrt(3) A_t / (l01^2 + l12^2 + l20^2). */
double ff_geom_quality_min(const ff_mesh *m, const double *x)
{
    double qmin = HUGE_VAL;

    for (int t = 0; t < m->nt; t++) {
        double l2 = 0;
        for (int k = 0; k < 3; k++) {
            const double *p = x + 2 * m->tri[3 * t + k];
            const double *q = x + 2 * m->tri[3 * t + (k + 1) % 3];
            l2 += (q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]);
        }
        double qt = l2 > 0 ? 4 * sqrt(3.0) * ff_geom_tri_area(m, x, t) / l2 : 0;
        if (qt < qmin) qmin = qt;
    }
    return qmin;
}

/* max_k y(bnd[k]) - min_k y(bnd[k]). */
double ff_geom_extent_y(const ff_mesh *m, const double *x, double *ymin,
                        double *ymax)
{
    double lo = m->nb ? HUGE_VAL : 0, hi = m->nb ? -HUGE_VAL : 0;

    for (int k = 0; k < m->nb; k++) {
        double y = x[2 * m->bnd[k] + 1];
        if (y < lo) lo = y;
        if (y > hi) hi = y;
    }
    if (ymin) *ymin = lo;
    if (ymax) *ymax = hi;
    return hi - lo;
}

void ff_geom_edge_distance(const ff_mesh *m, const double *x, double *d)
{
    for (int i = 0; i < m->nn; i++) {
        const double *p = x + 2 * i;
        double best = HUGE_VAL;
        if (m->bpos[i] >= 0) best = 0;
        for (int k = 0; k < m->nb && best > 0; k++) {
            const double *a = x + 2 * m->bnd[k];
            const double *b = x + 2 * m->bnd[(k + 1) % m->nb];
            double e[2] = {b[0] - a[0], b[1] - a[1]};
            double w[2] = {p[0] - a[0], p[1] - a[1]};
            double t = (w[0] * e[0] + w[1] * e[1]) / (e[0] * e[0] + e[1] * e[1]);
            t = t < 0 ? 0 : t > 1 ? 1 : t;
            double dx = w[0] - t * e[0], dy = w[1] - t * e[1];
            double r2 = dx * dx + dy * dy;
            if (r2 < best) best = r2;
        }
        d[i] = best > 0 ? sqrt(best) : 0.0;
    }
}

/* hmean = sum_k |x(bnd[k+1]) - x(bnd[k])| / nb, hmax = max_k of the same. */
void ff_geom_edge_lengths(const ff_mesh *m, const double *x, double *hmean,
                          double *hmax)
{
    double sum = 0, big = 0;

    for (int k = 0; k < m->nb; k++) {
        const double *p = x + 2 * m->bnd[k];
        const double *q = x + 2 * m->bnd[(k + 1) % m->nb];
        double l = hypot(q[0] - p[0], q[1] - p[1]);
        sum += l;
        if (l > big) big = l;
    }
    if (hmean) *hmean = m->nb ? sum / m->nb : 0;
    if (hmax) *hmax = big;
}

/* n_k = (d_y, -d_x) / |d|, d = x(bnd[k+1]) - x(bnd[k-1]). */
void ff_geom_vertex_normal(const ff_mesh *m, const double *x, int k,
                           double n[2])
{
    const double *xp = x + 2 * m->bnd[(k + m->nb - 1) % m->nb];
    const double *xn = x + 2 * m->bnd[(k + 1) % m->nb];
    double d[2] = {xn[0] - xp[0], xn[1] - xp[1]};
    double L = hypot(d[0], d[1]);
    n[0] = d[1] / L;
    n[1] = -d[0] / L;
}

void ff_geom_vertex_normals(const ff_mesh *m, const double *x, double *nrm)
{
    for (int k = 0; k < m->nb; k++) ff_geom_vertex_normal(m, x, k, nrm + 2 * k);
}

/* G_i = sum_{T ni i} |T| sum_a rho_a g_a|_T / sum_{T ni i} |T|. */
void ff_geom_recover_gradient(const ff_mesh *m, const double *x,
                              const double *rho, double *G, double *wsum)
{
    memset(G, 0, 2 * (size_t)m->nn * sizeof *G);
    memset(wsum, 0, (size_t)m->nn * sizeof *wsum);
    for (int t = 0; t < m->nt; t++) {
        const int *tn = m->tri + 3 * t;
        double g[3][2];
        double A = ff_p1_gradients(x + 2 * tn[0], x + 2 * tn[1], x + 2 * tn[2], g);
        double gr[2] = {0, 0};
        for (int a = 0; a < 3; a++) {
            gr[0] += rho[tn[a]] * g[a][0];
            gr[1] += rho[tn[a]] * g[a][1];
        }
        for (int a = 0; a < 3; a++) {
            G[2 * tn[a]] += A * gr[0];
            G[2 * tn[a] + 1] += A * gr[1];
            wsum[tn[a]] += A;
        }
    }
    for (int i = 0; i < m->nn; i++) {
        G[2 * i] /= wsum[i];
        G[2 * i + 1] /= wsum[i];
    }
}
