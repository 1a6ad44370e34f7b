/* sample: P1 evaluation at points; see sample.h. */
#include "sample.h"

#include <math.h>

/* Barycentric coordinates of p in the triangle a, b, c: solve
 * p - c = l_a (a - c) + l_b (b - c), l_c = 1 - l_a - l_b; 0 for a
 * degenerate triangle. */
static int barycentric(const double *a, const double *b, const double *c,
                       const double *p, double l[3])
{
    double e1x = a[0] - c[0], e1y = a[1] - c[1];
    double e2x = b[0] - c[0], e2y = b[1] - c[1];
    double det = e1x * e2y - e2x * e1y;
    if (det == 0) return 0;
    double rx = p[0] - c[0], ry = p[1] - c[1];
    l[0] = (rx * e2y - e2x * ry) / det;
    l[1] = (e1x * ry - rx * e1y) / det;
    l[2] = 1.0 - l[0] - l[1];
    return 1;
}

void sample_locate(int nt, const int *tri, const double *x, int np,
                   const double *p, sample_loc *loc)
{
    for (int k = 0; k < np; k++) {
        loc[k].tri = -1;
        for (int t = 0; t < nt; t++) {
            const int *n = tri + 3 * t;
            double l[3];
            if (!barycentric(x + 2 * n[0], x + 2 * n[1], x + 2 * n[2],
                             p + 2 * k, l))
                continue;
            if (l[0] >= -1e-12 && l[1] >= -1e-12 && l[2] >= -1e-12) {
                loc[k].tri = t;
                for (int a = 0; a < 3; a++) loc[k].l[a] = l[a];
                break;
            }
        }
    }
}

void sample_eval(int np, const sample_loc *loc, const int *tri,
                 const double *f, int ncomp, double *out)
{
    for (int k = 0; k < np; k++)
        for (int c = 0; c < ncomp; c++) {
            double s = 0;
            if (loc[k].tri >= 0)
                for (int a = 0; a < 3; a++)
                    s += loc[k].l[a] * f[ncomp * tri[3 * loc[k].tri + a] + c];
            out[ncomp * k + c] = s;
        }
}

int sample_grid(int nt, const int *tri, const double *x, double x0, double x1,
                double y0, double y1, double d, int max, double *p,
                sample_loc *loc)
{
    int nx = (int)floor((x1 - x0) / d), ny = (int)floor((y1 - y0) / d), n = 0;
    double ox = 0.5 * (x0 + x1) - 0.5 * (nx - 1) * d;
    double oy = 0.5 * (y0 + y1) - 0.5 * (ny - 1) * d;
    for (int j = 0; j < ny; j++)
        for (int i = 0; i < nx && n < max; i++) {
            double q[2] = {ox + i * d, oy + j * d};
            sample_loc l;
            sample_locate(nt, tri, x, 1, q, &l);
            if (l.tri < 0) continue;
            p[2 * n] = q[0];
            p[2 * n + 1] = q[1];
            loc[n++] = l;
        }
    return n;
}
