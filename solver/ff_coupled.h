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
