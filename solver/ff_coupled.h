/* ff_coupled: the workspace of the coupled step (the equations, their
 * unknowns and the Jacobian's construction are in ff_coupled.c; its
 * functions, which need the whole simulation, in ff_parts.h): the edge
 * nodes' rays and the colouring of the nodes for the position columns
 * (built once per mesh), the Jacobian J of the step's equations in
 * z = (v, rho, y per node; W, Yc, Ly) with its LU factorisation, and
 * the scratch of the residual and of the Jacobian's difference columns. */
#ifndef FF_COUPLED_H
#define FF_COUPLED_H

#include "ff_sparse.h"

/* Unknowns per node of the coupled step: v_x, v_y, rho, and the node's
 * displacement y_x, y_y. */
#define FF_ZB 5

typedef struct {
    double *ray;     /* 2 nb unit direction d_k of edge node k's ray       */
    double c[2];     /* the rays' common origin, on the area centroid      */
    int *ring_ptr;   /* nn + 1: ring(j) = ring[ring_ptr[j] .. ring_ptr[j+1]) */
    int *ring;       /* the nodes whose rows a move of node j changes      */
    int *color;      /* nn: colour of node j; nodes of one colour have
                        disjoint rings                                     */
    int n_color;
    double *klap;    /* 9 nt: element stiffness int grad phi_a . grad phi_b
                        on the reference mesh, row a zeroed where node a is
                        on the edge (the harmonic-extension rows)          */
    ff_csc J;        /* dF/dz, FF_ZB nn + 4 square (pattern once per mesh) */
    /* scatter maps into J.x, built with J's pattern (ff_coupled_init) and
     * freed with it, so that the Jacobian's assembly adds without a search
     * per entry; fields are the unknowns v_x, v_y, rho (c, d < 3) */
    int *at_tri;     /* 81 nt: at_tri[81 t + 27 a + 9 b + 3 c + d] = index
                        into J.x of J(FF_ZB tri[3 t + a] + c,
                        FF_ZB tri[3 t + b] + d): field rows on field
                        columns (ff_assemble_coupled)                      */
    int *at_cip;     /* 16 ne, with the CIP rows only (else NULL):
                        at_cip[16 e + 4 a + b] = index of
                        J(FF_ZB node[4 e + a] + 2, FF_ZB node[4 e + b] + 2) */
    int *at_ring;    /* 9 ring_ptr[nn]: for ring entry p of node j,
                        i = ring[p], at_ring[9 p + 3 k + c] = index of
                        J(FF_ZB i + c, FF_ZB j + 3 + k), c < 3, for k = 0, 1
                        (position columns) and k = 2: J(FF_ZB i + c,
                        FF_ZB j + 2) (density columns, field_columns with
                        the recovered gradient)                            */
    int *at_lap;     /* 18 nt: at_lap[18 t + 9 k + 3 a + b] = index of
                        J(FF_ZB tri[3 t + a] + 3 + k, FF_ZB tri[3 t + b] + 3 + k),
                        k < 2 (the Laplace rows, motion_jacobian)          */
    int *at_W;       /* 2 nn: at_W[2 i + c] = index of J(FF_ZB i + 2,
                        FF_ZB nn + c) (density rows on W)                  */
    int *at_mass;    /* 3 nn: at_mass[3 j + e] = index of J(r, FF_ZB j + 2
                        + e), e < 3, r = FF_ZB mass_node + 2 (the mass row
                        at s = 0 on rho and the positions, mass_row)        */
    int *mass_all;   /* n_mass_all: every index of row r in J.x, in column
                        order (the row's entries the mass row zeroes)      */
    int n_mass_all;
    ff_lu lu;        /* its factorisation (no iterative refinement)        */
    /* scratch of the residual and Jacobian */
    double *Fp, *Fz3, *Fd;   /* 3 nn each: field rows at the iterate, and
                                perturbed (Jacobian)                        */
    double *xp, *up;         /* 2 nn each: perturbed positions, mesh speed */
    double *hx;              /* nn: difference steps as represented        */
    double *rho_p;           /* nn: perturbed density (Jacobian)           */
    double *R_rho;           /* nn: density residual                       */
    double mass0;            /* s = 0: the mass of the mass row (node
                                mass_node's density row replaced,
                                ff_coupled.c)                              */
    int mass_node;           /* interior node nearest the centroid         */
} ff_coupled;

void ff_coupled_free(ff_coupled *co);

#endif
