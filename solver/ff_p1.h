/* ff_p1: element kernels of the P1 triangle.
 *
 * On triangle T with vertices x0, x1, x2 the basis functions phi_a are the
 * barycentric coordinates; their gradients g_a are constant on T. */
#ifndef FF_P1_H
#define FF_P1_H

/* Gradients g[a] of the P1 basis on the triangle (x0, x1, x2) (each a
 * point (x, y)); returns the signed area, positive when counter-clockwise.
 * g is undefined for a degenerate triangle (area 0). */
double ff_p1_gradients(const double *x0, const double *x1, const double *x2,
                       double g[3][2]);

/* 6x6 element viscous matrix int_T 2 eps(phi_a e_c) : eps(phi_b e_d),
 * row and column 2 a + c, from the area and the basis gradients. */
void ff_p1_viscous(double area, double g[3][2], double Ke[6][6]);

#endif
