/* ff_p1: element kernels of the P1 triangle.
 *
 * With 2A = (x1 - x0) x (x2 - x0) the gradient of phi_0 is
 * (y1 - y2, x2 - x1) / 2A and cyclically; the viscous kernel integrates a
 * constant integrand (one point, exact). */
#include "ff_p1.h"

double ff_p1_gradients(const double *x0, const double *x1, const double *x2,
                       double g[3][2])
{
    double a2 = (x1[0] - x0[0]) * (x2[1] - x0[1]) -
                (x2[0] - x0[0]) * (x1[1] - x0[1]);
    double s = 1.0 / a2;
    g[0][0] = (x1[1] - x2[1]) * s;
    g[0][1] = (x2[0] - x1[0]) * s;
    g[1][0] = (x2[1] - x0[1]) * s;
    g[1][1] = (x0[0] - x2[0]) * s;
    g[2][0] = (x0[1] - x1[1]) * s;
    g[2][1] = (x1[0] - x0[0]) * s;
    return 0.5 * a2;
}

/* int_T 2 eps(phi_a e_c) : eps(phi_b e_d) = |T| (delta_cd g_a.g_b + g_a,d g_b,c) */
void ff_p1_viscous(double area, double g[3][2], double Ke[6][6])
{
    for (int a = 0; a < 3; a++)
        for (int c = 0; c < 2; c++)
            for (int b = 0; b < 3; b++)
                for (int d = 0; d < 2; d++) {
                    double dot = g[a][0] * g[b][0] + g[a][1] * g[b][1];
                    Ke[2 * a + c][2 * b + d] =
                        area * ((c == d ? dot : 0.0) + g[a][d] * g[b][c]);
                }
}
