/* ff_coupled: the equations of one coupled backward-Euler step and their
 * Jacobian, with the node positions among the unknowns, written in the
 * cluster's comoving frame with s = 1/dt as a parameter: s = 1/dt is the
 * step of length dt, s = 0 its dt -> infinity limit, the steady
 * travelling-wave equations (ff_steady.c, Newton).
 *
 * Unknowns (FF_ZB = 5 per node, then 4 global):
 *   z[5i .. 5i+4]  = v_x, v_y, rho^{n+1}, y_x, y_y   at node i,
 *   z[5nn .. +3]   = W_x, W_y, Yc, Ly,
 * W the frame velocity (the step translates the mesh by dt W, so with
 * sigma = dt W the lab positions x^n + sigma + y of the step), with the
 * comoving positions and mesh velocity
 *   X_i = x_i^n + y_i,      u_i = W + s y_i.
 * Every equation is translation invariant (the friction laws see the
 * distance to the edge, the density and its gradient, never lab
 * coordinates; the activity profile is relative to the unknown Yc), so the
 * lab step's equations on x^n + sigma + y are those below on X, and the
 * rows are scaled so that the residual is affine in s,
 * R(z; s) = s A(z; z^n) + S(z).  Rows, per node i: the two momentum rows
 * (ff_assemble.c: the velocity residual on X with the activity profile
 * of Yc, Ly; no dt in them) and the density row (the ALE density step
 * divided by dt:
 *   s [M(X) rho - M(x^n) rho^n] - C(x_f, v - u) rho + CIP rows / dt,
 * ff_assemble_density), then
 *   interior node:  (L y)_i = 0, both components, L the reference mesh's
 *                   Laplacian (the harmonic extension of the edge motion);
 *   edge node k:    G_k = (s y_k - (v_k - W)) . N_k(X) / |N_k^n|
 *                   (kinematic condition on the NEW edge, N_k the chord
 *                   normal rot(X_{k+1} - X_{k-1})), and
 *                   d_k^perp . y_k = 0 (the node stays on its ray, fixed
 *                   direction d_k from the origin c);
 * and the global rows
 *   C(X) - c = 0   (2: the rays' origin on the area centroid C, so the
 *                   mesh of a shape is unique and a steady state, y = 0,
 *                   W = V e_y, does not depend on the path to it; the
 *                   phase condition of the steady problem),
 *   Yc - C_y(X) = 0,  Ly - L_y(X, Yc) = 0 (ff_edge_extent).
 * s = 0: the density rows sum to zero (the flux and CIP terms conserve
 * mass), so the density row of node k0 = sim->coupled.mass_node, the
 * interior node nearest the reference centroid, is replaced by the mass
 * condition (a row replaced, not a bordered system; an edge node's row
 * there left Newton on propelled states without decrease: its balance
 * came back only through the sum of all others)
 *   sum_T int_T rho dA(X) - N = 0,     N = sim->coupled.mass0,
 * with its exact row (d/d rho_b: the consistent mass column sum
 * sum_{T ni b} |T|/3; d/d y: the area derivatives times the mean density).
 * The CIP rows' weights |w_e| and K_e are taken from the state the step
 * starts from (sim->v, sim->Vf, x^n), not differentiated.
 *
 * Jacobian: the momentum and density rows in (v, rho) are assembled
 * exactly (ff_assemble_coupled); their columns in the positions y are
 * one-sided differences with the nodes coloured so that no two nodes of a
 * colour share a row (distance-2 colouring of the node graph; with the
 * recovered density gradient the stencil is one ring wider): one residual
 * per colour and component; Yc and Ly by central differences (two
 * residuals each); W analytically (only the density rows, through
 * u: + int_{x_f} rho d_c phi_a, and the kinematic rows, + N_c/|N^n|);
 * the kinematic, ray, Laplace, origin and profile rows
 * exactly (the centroid's derivative by central differences of the
 * polygon); with the recovered density gradient also the density columns
 * by differences over the same colours.  What is not exact: the patterned
 * law's distance to the edge responds to an edge node's motion beyond the
 * node's rings (left out). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ff_geom.h"
#include "ff_p1.h"
#include "ff_parts.h"

/* Area centroid of the edge polygon of positions x, the shoelace sums
 * taken relative to the first edge node (the mesh travels far from the
 * origin: absolute coordinates in the cross products would cancel). */
static void polygon_centroid(const ff_mesh *m, const double *x, double C[2])
{
    const double *o = x + 2 * m->bnd[0];
    double A = 0, cx = 0, cy = 0;
    for (int k = 0; k < m->nb; k++) {
        const double *pa = x + 2 * m->bnd[k], *pb = x + 2 * m->bnd[(k + 1) % m->nb];
        double a[2] = {pa[0] - o[0], pa[1] - o[1]}, b[2] = {pb[0] - o[0], pb[1] - o[1]};
        double cr = a[0] * b[1] - b[0] * a[1];
        A += cr;
        cx += (a[0] + b[0]) * cr;
        cy += (a[1] + b[1]) * cr;
    }
    C[0] = o[0] + cx / (3 * A);
    C[1] = o[1] + cy / (3 * A);
}

/* Edge positions of the lowest and highest edge node (first of ties). */
static void extent_nodes(const ff_mesh *m, const double *x, int *kmin, int *kmax)
{
    *kmin = *kmax = 0;
    for (int k = 1; k < m->nb; k++) {
        double y = x[2 * m->bnd[k] + 1];
        if (y < x[2 * m->bnd[*kmin] + 1]) *kmin = k;
        if (y > x[2 * m->bnd[*kmax] + 1]) *kmax = k;
    }
}

int ff_coupled_place(ff_sim *sim, double s, const double *z, double *x_new,
                     double *u, ff_err *err)
{
    const ff_mesh *m = &sim->mesh;
    int nn = m->nn;
    const double *W = z + FF_ZB * nn;
    for (int i = 0; i < nn; i++)
        for (int c = 0; c < 2; c++) {
            double y = z[FF_ZB * i + 3 + c];
            u[2 * i + c] = W[c] + s * y;
            x_new[2 * i + c] = m->x[2 * i + c] + y;
        }
    for (int t = 0; t < m->nt; t++) {
        const int *tn = m->tri + 3 * t;
        const double *a = x_new + 2 * tn[0], *b = x_new + 2 * tn[1],
                     *c = x_new + 2 * tn[2];
        double a2 = (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
        if (!(a2 > 0))
            return ff_err_set(err, FF_ENUM, "triangle %d inverted by the mesh "
                              "motion", t);
    }
    return FF_OK;
}

int ff_coupled_fields(ff_sim *sim, double s, const double *v,
                      const double *rho, const double *x, const double *u,
                      const double YcLy[2], double *F, ff_err *err)
{
    const ff_mesh *m = &sim->mesh;
    int nn = m->nn;
    double *R = sim->vel.R, *Rr = sim->coupled.R_rho, *b = sim->dens.b;
    ff_edge_load_at(sim, x, YcLy[0], YcLy[1], sim->vel.load);
    for (int i = 0; i < nn; i++) sim->vel.g[i] = ff_eos_g(&sim->eos, rho[i]);
    /* the residual holds no dt (only the SPD matrix, not built here) */
    FF_TRY(ff_assemble_velocity(sim, x, rho, s > 0 ? 1.0 / s : 0.0, v,
                                sim->vel.g, sim->vel.load, R, 0, err));
    ff_assemble_density(sim, s, m->x, x, v, u, sim->rho, b);
    ff_csc_mult(&sim->dens.D, rho, Rr);
    for (int i = 0; i < nn; i++) {
        F[3 * i] = R[2 * i];
        F[3 * i + 1] = R[2 * i + 1];
        F[3 * i + 2] = Rr[i] - b[i];
    }
    return FF_OK;
}

double ff_coupled_mass(const ff_mesh *m, const double *x, const double *rho)
{
    double N = 0;
    for (int t = 0; t < m->nt; t++) {
        const int *tn = m->tri + 3 * t;
        N += ff_geom_tri_area(m, x, t) * (rho[tn[0]] + rho[tn[1]] + rho[tn[2]]) / 3.0;
    }
    return N;
}

/* The kinematic row of edge node k (position i, neighbours ip, im):
 * G_k = w . N / |N^n|, w = s y_i - (v_i - W), N the chord normal
 * rot(x_ip - x_im) at the new positions, |N^n| its length at the old ones
 * (a fixed scale, so that the row is linear in w). */
typedef struct {
    int i, ip, im;
    double N[2], No, w[2];
} ff_kin;

static void kinematic(const ff_mesh *m, const double *x_new, const double *z,
                      double s, int k, ff_kin *q)
{
    int nb = m->nb;
    q->i = m->bnd[k];
    q->ip = m->bnd[(k + 1) % nb];
    q->im = m->bnd[(k + nb - 1) % nb];
    const double *v = z + FF_ZB * q->i, *W = z + FF_ZB * m->nn;
    q->N[0] = x_new[2 * q->ip + 1] - x_new[2 * q->im + 1];
    q->N[1] = -(x_new[2 * q->ip] - x_new[2 * q->im]);
    q->No = hypot(m->x[2 * q->ip] - m->x[2 * q->im], m->x[2 * q->ip + 1] - m->x[2 * q->im + 1]);
    q->w[0] = s * v[3] - (v[0] - W[0]);
    q->w[1] = s * v[4] - (v[1] - W[1]);
}

/* The motion rows of F (entries 5i+3, 5i+4 and the four global rows). */
static void motion_rows(ff_sim *sim, double s, const double *z,
                        const double *x_new, double *F)
{
    const ff_mesh *m = &sim->mesh, *r = &sim->ref;
    int nn = m->nn, nb = m->nb;
    const double *sig = z + FF_ZB * nn, *d = sim->coupled.ray;
    for (int i = 0; i < nn; i++) F[FF_ZB * i + 3] = F[FF_ZB * i + 4] = 0.0;
    /* (L y)_i on interior rows: int grad phi_i . grad y on the reference */
    for (int t = 0; t < r->nt; t++) {
        const int *tn = r->tri + 3 * t;
        const double *kl = sim->coupled.klap + 9 * t;
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++) {
                F[FF_ZB * tn[a] + 3] += kl[3 * a + b] * z[FF_ZB * tn[b] + 3];
                F[FF_ZB * tn[a] + 4] += kl[3 * a + b] * z[FF_ZB * tn[b] + 4];
            }
    }
    for (int k = 0; k < nb; k++) {
        ff_kin q;
        kinematic(m, x_new, z, s, k, &q);
        F[FF_ZB * q.i + 3] = (q.w[0] * q.N[0] + q.w[1] * q.N[1]) / q.No;
        F[FF_ZB * q.i + 4] = -d[2 * k + 1] * z[FF_ZB * q.i + 3] + d[2 * k] * z[FF_ZB * q.i + 4];
    }
    double C[2];
    int kmin, kmax;
    polygon_centroid(m, x_new, C);
    extent_nodes(m, x_new, &kmin, &kmax);
    double *Fg = F + FF_ZB * nn;
    Fg[0] = C[0] - sim->coupled.c[0];
    Fg[1] = C[1] - sim->coupled.c[1];
    Fg[2] = sig[2] - C[1];
    Fg[3] = sig[3] - ff_edge_extent(&sim->edge, x_new[2 * m->bnd[kmin] + 1],
                                    x_new[2 * m->bnd[kmax] + 1], sig[2]);
}

int ff_coupled_residual(ff_sim *sim, double s, const double *z, double *F,
                        ff_err *err)
{
    const ff_mesh *m = &sim->mesh;
    int nn = m->nn;
    double *v = sim->v_step, *rho = sim->rho_new, *F3 = sim->coupled.Fp;
    for (int i = 0; i < nn; i++) {
        v[2 * i] = z[FF_ZB * i];
        v[2 * i + 1] = z[FF_ZB * i + 1];
        rho[i] = z[FF_ZB * i + 2];
        if (!(rho[i] > 0))
            return ff_err_set(err, FF_ENUM, "density %g at node %d not "
                              "positive", rho[i], i);
    }
    FF_TRY(ff_coupled_place(sim, s, z, sim->x_new, sim->u, err));
    FF_TRY(ff_coupled_fields(sim, s, v, rho, sim->x_new, sim->u,
                             z + FF_ZB * nn + 2, F3, err));
    for (int i = 0; i < nn; i++)
        for (int c = 0; c < 3; c++) F[FF_ZB * i + c] = F3[3 * i + c];
    if (s == 0)
        F[FF_ZB * sim->coupled.mass_node + 2] =
            ff_coupled_mass(m, sim->x_new, rho) - sim->coupled.mass0;
    motion_rows(sim, s, z, sim->x_new, F);
    return FF_OK;
}

void ff_coupled_state_z(const ff_sim *sim, const double W[2], double *z)
{
    const ff_mesh *m = &sim->mesh;
    int nn = m->nn, G = FF_ZB * nn;
    double ctr[2], ymin, ymax;
    for (int i = 0; i < nn; i++) {
        z[FF_ZB * i] = sim->v[2 * i];
        z[FF_ZB * i + 1] = sim->v[2 * i + 1];
        z[FF_ZB * i + 2] = sim->rho[i];
        z[FF_ZB * i + 3] = z[FF_ZB * i + 4] = 0.0;
    }
    ff_geom_area(m, m->x, ctr);
    ff_geom_extent_y(m, m->x, &ymin, &ymax);
    z[G] = W[0];
    z[G + 1] = W[1];
    z[G + 2] = ctr[1];
    z[G + 3] = ff_edge_extent(&sim->edge, ymin, ymax, ctr[1]);
}

/* ---- pattern ------------------------------------------------------------ */

/* Pattern of sim->coupled.J (once per mesh, after the rings). */
static int pattern(ff_sim *sim, ff_err *err)
{
    const ff_mesh *m = &sim->mesh;
    const ff_coupled *co = &sim->coupled;
    int nn = m->nn, nb = m->nb, n = FF_ZB * nn + 4, G = FF_ZB * nn;
    long np = (long)m->nt * 9 * FF_ZB * FF_ZB + (long)co->ring_ptr[nn] * 9 +
              40L * nb + 15L * nn + 16L * sim->cip.ne;
    int *row = malloc(sizeof *row * (size_t)np), *col = malloc(sizeof *col * (size_t)np);
    if (!row || !col) {
        free(row); free(col);
        return ff_err_set(err, FF_ENOMEM, "ff_coupled_init: out of memory "
                          "(pattern of J)");
    }
    long q = 0;
#define PUT(r_, c_) (row[q] = (r_), col[q++] = (c_))
    /* node graph, every unknown of a node on every row of a neighbour */
    for (int t = 0; t < m->nt; t++)
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++)
                for (int c = 0; c < FF_ZB; c++)
                    for (int e = 0; e < FF_ZB; e++)
                        PUT(FF_ZB * m->tri[3 * t + a] + c, FF_ZB * m->tri[3 * t + b] + e);
    /* position columns (and, with the recovered gradient, density
     * columns): the field rows of the node's rings */
    int wide = sim->friction.uses_gradient && sim->friction.recover;
    /* the CIP rows: density on density across an edge's two triangles */
    for (int e = 0; e < sim->cip.ne; e++)
        for (int a = 0; a < 4; a++)
            for (int b = 0; b < 4; b++)
                PUT(FF_ZB * sim->cip.node[4 * e + a] + 2, FF_ZB * sim->cip.node[4 * e + b] + 2);
    for (int j = 0; j < nn; j++)
        for (int p = co->ring_ptr[j]; p < co->ring_ptr[j + 1]; p++)
            for (int c = 0; c < 3; c++) {
                PUT(FF_ZB * co->ring[p] + c, FF_ZB * j + 3);
                PUT(FF_ZB * co->ring[p] + c, FF_ZB * j + 4);
                if (wide) PUT(FF_ZB * co->ring[p] + c, FF_ZB * j + 2);
            }
    for (int k = 0; k < nb; k++) {
        int i = m->bnd[k];
        for (int o = -1; o <= 1; o++) {       /* G_k on y_{k-1}, y_k, y_{k+1} */
            int j = m->bnd[(k + nb + o) % nb];
            PUT(FF_ZB * i + 3, FF_ZB * j + 3);
            PUT(FF_ZB * i + 3, FF_ZB * j + 4);
        }
        for (int c = 0; c < 2; c++) {
            PUT(FF_ZB * i + 3, G + c);          /* G_k on W */
            PUT(G + c, FF_ZB * i + 3);          /* origin rows on y_k */
            PUT(G + c, FF_ZB * i + 4);
            PUT(FF_ZB * i + c, G + 2);          /* momentum rows on Yc and */
            PUT(FF_ZB * i + c, G + 3);          /* Ly (edge load)          */
        }
        PUT(G + 2, FF_ZB * i + 3);              /* Yc row on y_k */
        PUT(G + 2, FF_ZB * i + 4);
        PUT(G + 3, FF_ZB * i + 4);              /* Ly row on y_k (extremes) */
    }
    for (int j = 0; j < nn; j++)                /* the mass row (s = 0) */
        for (int e = 2; e < FF_ZB; e++) PUT(FF_ZB * co->mass_node + 2, FF_ZB * j + e);
    /* density rows on W (the mesh velocity; in the comoving frame W moves
     * no position, so neither the momentum nor the origin, Yc and Ly rows
     * hold it) */
    for (int i = 0; i < nn; i++)
        for (int c = 0; c < 2; c++) PUT(FF_ZB * i + 2, G + c);
    PUT(G + 2, G + 2);
    PUT(G + 3, G + 2);                          /* symmetric extent on Yc */
    PUT(G + 3, G + 3);
#undef PUT
    int rc = ff_csc_pairs(&sim->coupled.J, n, q, row, col, err);
    free(row);
    free(col);
    return rc;
}

/* The scatter maps of J's pattern (ff_coupled.h says what they hold). */
static int scatter_maps(ff_sim *sim, ff_err *err)
{
    const ff_mesh *m = &sim->mesh;
    ff_coupled *co = &sim->coupled;
    const ff_csc *J = &co->J;
    const ff_cip *cip = &sim->cip;
    int nn = m->nn;
    const char *where = "ff_coupled_init (scatter maps of J)";
    co->at_tri = malloc(sizeof *co->at_tri * 81 * (size_t)(m->nt > 0 ? m->nt : 1));
    co->at_ring = malloc(sizeof *co->at_ring * 9 * (size_t)(co->ring_ptr[nn] > 0 ? co->ring_ptr[nn] : 1));
    co->at_lap = malloc(sizeof *co->at_lap * 18 * (size_t)(m->nt > 0 ? m->nt : 1));
    co->at_W = malloc(sizeof *co->at_W * 2 * (size_t)(nn > 0 ? nn : 1));
    co->at_mass = malloc(sizeof *co->at_mass * 3 * (size_t)(nn > 0 ? nn : 1));
    co->mass_all = malloc(sizeof *co->mass_all * (size_t)(J->n > 0 ? J->n : 1));
    if (cip->ne > 0) co->at_cip = malloc(sizeof *co->at_cip * 16 * (size_t)cip->ne);
    if (!co->at_tri || !co->at_ring || !co->at_lap || !co->at_W || !co->at_mass ||
        !co->mass_all || (cip->ne > 0 && !co->at_cip))
        return ff_err_set(err, FF_ENOMEM, "%s: out of memory", where);
    for (int t = 0; t < m->nt; t++) {
        const int *tn = m->tri + 3 * t;
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++) {
                for (int c = 0; c < 3; c++)
                    for (int d = 0; d < 3; d++)
                        FF_TRY(ff_csc_index(J, FF_ZB * tn[a] + c, FF_ZB * tn[b] + d,
                                            co->at_tri + 81 * t + 27 * a + 9 * b + 3 * c + d,
                                            where, err));
                for (int k = 0; k < 2; k++)
                    FF_TRY(ff_csc_index(J, FF_ZB * tn[a] + 3 + k, FF_ZB * tn[b] + 3 + k,
                                        co->at_lap + 18 * t + 9 * k + 3 * a + b, where, err));
            }
    }
    for (int i = 0; i < nn; i++)
        for (int c = 0; c < 2; c++)
            FF_TRY(ff_csc_index(J, FF_ZB * i + 2, FF_ZB * nn + c, co->at_W + 2 * i + c,
                                where, err));
    for (int e = 0; e < cip->ne; e++)
        for (int a = 0; a < 4; a++)
            for (int b = 0; b < 4; b++)
                FF_TRY(ff_csc_index(J, FF_ZB * cip->node[4 * e + a] + 2,
                                    FF_ZB * cip->node[4 * e + b] + 2,
                                    co->at_cip + 16 * e + 4 * a + b, where, err));
    for (int j = 0; j < nn; j++)
        for (int p = co->ring_ptr[j]; p < co->ring_ptr[j + 1]; p++)
            for (int k = 0; k < 3; k++)
                for (int c = 0; c < 3; c++)
                    FF_TRY(ff_csc_index(J, FF_ZB * co->ring[p] + c,
                                        FF_ZB * j + (k < 2 ? 3 + k : 2),
                                        co->at_ring + 9 * p + 3 * k + c, where, err));
    int r = FF_ZB * co->mass_node + 2;
    for (int j = 0; j < nn; j++)
        for (int e = 0; e < 3; e++)
            FF_TRY(ff_csc_index(J, r, FF_ZB * j + 2 + e, co->at_mass + 3 * j + e,
                                where, err));
    co->n_mass_all = 0;
    for (int j = 0; j < J->n; j++) {
        long e = ff_csc_find(J, r, j);
        if (e >= 0) co->mass_all[co->n_mass_all++] = (int)e;
    }
    return FF_OK;
}

/* ---- Jacobian ----------------------------------------------------------- */

static void set(ff_csc *J, int r, int c, double v)
{
    long e = ff_csc_find(J, r, c);
    if (e >= 0) J->x[e] = v;
}

static void add(ff_csc *J, int r, int c, double v)
{
    long e = ff_csc_find(J, r, c);
    if (e >= 0) J->x[e] += v;
}

/* columns of the positions, W, Yc and Ly in the field rows: one-sided
 * differences of the field residual F3 (3 nn) at the current iterate */
static int field_columns(ff_sim *sim, double s, const double *z,
                         const double *F3, ff_err *err)
{
    const ff_mesh *m = &sim->mesh;
    ff_coupled *co = &sim->coupled;
    ff_csc *J = &co->J;
    int nn = m->nn, nb = m->nb, G = FF_ZB * nn;
    double eps = 1e-8 * sim->R_star, *Fq = co->Fz3;
    const double *YcLy = z + G + 2;
    for (int col = 0; col < co->n_color; col++)
        for (int c = 0; c < 2; c++) {
            memcpy(co->xp, sim->x_new, 2 * (size_t)nn * sizeof(double));
            memcpy(co->up, sim->u, 2 * (size_t)nn * sizeof(double));
            for (int j = 0; j < nn; j++)
                if (co->color[j] == col) {
                    /* the step as represented (coordinates far from the
                     * origin round it), kept for the quotient */
                    double xj = sim->x_new[2 * j + c];
                    co->xp[2 * j + c] = xj + eps;
                    co->hx[j] = co->xp[2 * j + c] - xj;
                    co->up[2 * j + c] += s * co->hx[j];
                }
            FF_TRY(ff_coupled_fields(sim, s, sim->v_step, sim->rho_new, co->xp,
                                     co->up, YcLy, Fq, err));
            for (int j = 0; j < nn; j++) {
                if (co->color[j] != col) continue;
                for (int p = co->ring_ptr[j]; p < co->ring_ptr[j + 1]; p++) {
                    int i = co->ring[p];
                    const int *at = co->at_ring + 9 * p + 3 * c;
                    for (int e = 0; e < 3; e++)
                        J->x[at[e]] = (Fq[3 * i + e] - F3[3 * i + e]) / co->hx[j];
                }
            }
        }
    /* density columns of the self-propelled law with the recovered
     * gradient: v0 at a point depends on rho two rings away, beyond the
     * element stencil ff_assemble_coupled differentiates; the whole
     * column (pressure, friction and density rows) by differences */
    if (sim->friction.uses_gradient && sim->friction.recover)
        for (int col = 0; col < co->n_color; col++) {
            memcpy(co->rho_p, sim->rho_new, (size_t)nn * sizeof(double));
            for (int j = 0; j < nn; j++)
                if (co->color[j] == col) {
                    double rj = sim->rho_new[j];
                    co->rho_p[j] = rj + 1e-7 * rj;
                    co->hx[j] = co->rho_p[j] - rj;
                }
            FF_TRY(ff_coupled_fields(sim, s, sim->v_step, co->rho_p, sim->x_new,
                                     sim->u, YcLy, Fq, err));
            for (int j = 0; j < nn; j++) {
                if (co->color[j] != col) continue;
                for (int p = co->ring_ptr[j]; p < co->ring_ptr[j + 1]; p++) {
                    int i = co->ring[p];
                    const int *at = co->at_ring + 9 * p + 6;
                    for (int e = 0; e < 3; e++)
                        J->x[at[e]] = (Fq[3 * i + e] - F3[3 * i + e]) / co->hx[j];
                }
            }
        }
    /* Yc and Ly: only the edge load responds (linear in Yc; central) */
    for (int c = 0; c < 2; c++) {
        double *Fc[2] = {co->Fd, co->Fz3}, h = 1e-6 * fmax(1.0, fabs(YcLy[c]));
        for (int sgn = 0; sgn < 2; sgn++) {
            double p[2] = {YcLy[0], YcLy[1]};
            p[c] += sgn ? -h : h;
            FF_TRY(ff_coupled_fields(sim, s, sim->v_step, sim->rho_new, sim->x_new,
                                     sim->u, p, Fc[sgn], err));
        }
        for (int k = 0; k < nb; k++) {
            int i = m->bnd[k];
            for (int e = 0; e < 2; e++) {
                double dF = (Fc[0][3 * i + e] - Fc[1][3 * i + e]) / (2 * h);
                set(J, FF_ZB * i + e, G + 2 + c, dF);
            }
        }
    }
    /* W in the density rows: a uniform mesh velocity (the positions do
     * not move with it in the comoving frame), so
     * d R_rho,a / d W_c = int_{x_f} rho d_c phi_a, x_f the flux mesh
     * (ff_flux_point) */
    const double *x_old = m->x;
    for (int t = 0; t < m->nt; t++) {
        const int *tn = m->tri + 3 * t;
        double xm[3][2], gm[3][2];
        for (int a = 0; a < 3; a++)
            for (int c = 0; c < 2; c++)
                xm[a][c] = ff_flux_point(sim, x_old[2 * tn[a] + c], sim->x_new[2 * tn[a] + c]);
        double Am = ff_p1_gradients(xm[0], xm[1], xm[2], gm);
        double irho = Am * (sim->rho_new[tn[0]] + sim->rho_new[tn[1]] +
                            sim->rho_new[tn[2]]) / 3.0;
        for (int a = 0; a < 3; a++)
            for (int c = 0; c < 2; c++) J->x[co->at_W[2 * tn[a] + c]] += gm[a][c] * irho;
    }
    return FF_OK;
}

/* the motion rows, exactly */
static void motion_jacobian(ff_sim *sim, double s, const double *z,
                            const double *x_new)
{
    const ff_mesh *m = &sim->mesh, *r = &sim->ref;
    ff_csc *J = &sim->coupled.J;
    int nn = m->nn, nb = m->nb, G = FF_ZB * nn;
    const double *d = sim->coupled.ray;
    /* the reference mesh's triangles are the mesh's (same topology) */
    for (int t = 0; t < r->nt; t++) {
        const int *tn = r->tri + 3 * t, *at = sim->coupled.at_lap + 18 * t;
        const double *kl = sim->coupled.klap + 9 * t;
        for (int a = 0; a < 3; a++) {
            if (r->bpos[tn[a]] >= 0) continue;
            for (int b = 0; b < 3; b++) {
                J->x[at[3 * a + b]] += kl[3 * a + b];
                J->x[at[9 + 3 * a + b]] += kl[3 * a + b];
            }
        }
    }
    for (int k = 0; k < nb; k++) {
        ff_kin q;
        kinematic(m, x_new, z, s, k, &q);
        int i = q.i, row = FF_ZB * i + 3;
        for (int c = 0; c < 2; c++) {
            add(J, row, FF_ZB * i + c, -q.N[c] / q.No);
            add(J, row, FF_ZB * i + 3 + c, s * q.N[c] / q.No);
            add(J, row, G + c, q.N[c] / q.No);
        }
        /* N = rot(x_{k+1} - x_{k-1}), rot(a) = (a_y, -a_x) */
        add(J, row, FF_ZB * q.ip + 3, -q.w[1] / q.No);
        add(J, row, FF_ZB * q.ip + 4, q.w[0] / q.No);
        add(J, row, FF_ZB * q.im + 3, q.w[1] / q.No);
        add(J, row, FF_ZB * q.im + 4, -q.w[0] / q.No);
        add(J, FF_ZB * i + 4, FF_ZB * i + 3, -d[2 * k + 1]);
        add(J, FF_ZB * i + 4, FF_ZB * i + 4, d[2 * k]);
    }
    /* origin and Yc rows: the polygon centroid's derivative, central
     * differences; Ly row: its extreme nodes */
    double *x = sim->coupled.xp, Cp[2], Cm[2];
    memcpy(x, x_new, 2 * (size_t)nn * sizeof *x);
    for (int k = 0; k < nb; k++) {
        int i = m->bnd[k];
        for (int c = 0; c < 2; c++) {
            double h = 1e-6 * sim->R_star, x0 = x[2 * i + c];
            x[2 * i + c] = x0 + h;
            polygon_centroid(m, x, Cp);
            x[2 * i + c] = x0 - h;
            polygon_centroid(m, x, Cm);
            x[2 * i + c] = x0;
            double dCx = (Cp[0] - Cm[0]) / (2 * h), dCy = (Cp[1] - Cm[1]) / (2 * h);
            add(J, G, FF_ZB * i + 3 + c, dCx);
            add(J, G + 1, FF_ZB * i + 3 + c, dCy);
            add(J, G + 2, FF_ZB * i + 3 + c, -dCy);
        }
    }
    add(J, G + 2, G + 2, 1.0);
    /* Ly row: Ly - (y_max - y_min), or (symmetric) Ly - 2 (y_max - Yc) or
     * Ly - 2 (Yc - y_min), whichever side is farther */
    int kmin, kmax;
    extent_nodes(m, x_new, &kmin, &kmax);
    double ylo = x_new[2 * m->bnd[kmin] + 1], yhi = x_new[2 * m->bnd[kmax] + 1];
    if (!sim->edge.symmetric) {
        add(J, G + 3, FF_ZB * m->bnd[kmax] + 4, -1.0);
        add(J, G + 3, FF_ZB * m->bnd[kmin] + 4, 1.0);
    } else {
        /* the extreme node's y moves with its y_k */
        double sgn = yhi - z[G + 2] > z[G + 2] - ylo ? -1.0 : 1.0;
        int k = sgn < 0 ? kmax : kmin;
        add(J, G + 3, FF_ZB * m->bnd[k] + 4, 2.0 * sgn);
        add(J, G + 3, G + 2, -2.0 * sgn);
    }
    add(J, G + 3, G + 3, 1.0);
}

/* s = 0: node mass_node's density row replaced by the mass row's exact
 * derivatives (its other entries, set by the assembly, zeroed first) */
static void mass_row(ff_sim *sim)
{
    const ff_mesh *m = &sim->mesh;
    ff_csc *J = &sim->coupled.J;
    const double *x = sim->x_new, *rho = sim->rho_new;
    const int *at = sim->coupled.at_mass, *all = sim->coupled.mass_all;
    for (int k = 0; k < sim->coupled.n_mass_all; k++) J->x[all[k]] = 0.0;
    for (int t = 0; t < m->nt; t++) {
        const int *tn = m->tri + 3 * t;
        double A = ff_geom_tri_area(m, x, t);
        double rb = (rho[tn[0]] + rho[tn[1]] + rho[tn[2]]) / 3.0;
        for (int a = 0; a < 3; a++) {
            /* 2A = (x_b - x_a) x (x_c - x_a): d(2A)/dx_a = (y_b - y_c, x_c - x_b) */
            const double *xb = x + 2 * tn[(a + 1) % 3], *xc = x + 2 * tn[(a + 2) % 3];
            const int *aa = at + 3 * tn[a];
            J->x[aa[0]] += A / 3.0;
            J->x[aa[1]] += 0.5 * (xb[1] - xc[1]) * rb;
            J->x[aa[2]] += 0.5 * (xc[0] - xb[0]) * rb;
        }
    }
}

int ff_coupled_jacobian(ff_sim *sim, double s, const double *z, ff_err *err)
{
    FF_TRY(ff_assemble_coupled(sim, s, sim->v_step, sim->rho_new, sim->x_new,
                               sim->u, err));
    /* the field residual at z (ff_coupled_residual left it in sim->coupled.Fp) */
    FF_TRY(field_columns(sim, s, z, sim->coupled.Fp, err));
    motion_jacobian(sim, s, z, sim->x_new);
    if (s == 0) mass_row(sim);
    return FF_OK;
}

/* ---- colouring ------------------------------------------------------- */

int ff_coupled_init(ff_sim *sim, ff_err *err)
{
    const ff_mesh *m = &sim->ref;
    ff_coupled *co = &sim->coupled;
    int nb = m->nb, nn = m->nn;
    memset(co, 0, sizeof *co);
    int wide = sim->friction.uses_gradient && sim->friction.recover;
    co->ray = malloc(sizeof *co->ray * 2 * (size_t)nb);
    co->color = malloc(sizeof *co->color * (size_t)nn);
    co->klap = malloc(sizeof *co->klap * 9 * (size_t)m->nt);
    co->Fp = calloc(3 * (size_t)nn, sizeof(double));
    co->Fz3 = calloc(3 * (size_t)nn, sizeof(double));
    co->Fd = calloc(3 * (size_t)nn, sizeof(double));
    co->xp = calloc(2 * (size_t)nn, sizeof(double));
    co->up = calloc(2 * (size_t)nn, sizeof(double));
    co->hx = calloc((size_t)nn, sizeof(double));
    co->rho_p = calloc((size_t)nn, sizeof(double));
    co->R_rho = calloc((size_t)nn, sizeof(double));
    if (!co->ray || !co->color || !co->klap || !co->Fp || !co->Fz3 ||
        !co->Fd || !co->xp || !co->up || !co->hx || !co->rho_p || !co->R_rho)
        return ff_err_set(err, FF_ENOMEM, "ff_coupled_init: out of memory");
    polygon_centroid(m, m->x, co->c);
    /* the node whose density row the mass row replaces at s = 0: the
     * interior node nearest the centroid (an edge node's row, whose
     * balance the others recover only through their sum, left the
     * propelled steady states' Newton without a decrease, measured) */
    {
        double best = HUGE_VAL;
        co->mass_node = 0;
        for (int i = 0; i < nn; i++) {
            if (m->bpos[i] >= 0) continue;
            double d = hypot(m->x[2 * i] - co->c[0], m->x[2 * i + 1] - co->c[1]);
            if (d < best) { best = d; co->mass_node = i; }
        }
    }
    /* P1 stiffness on the reference mesh (exact: constant gradients) */
    for (int t = 0; t < m->nt; t++) {
        const int *tn = m->tri + 3 * t;
        double g[3][2], *kl = co->klap + 9 * t;
        double A = ff_p1_gradients(m->x + 2 * tn[0], m->x + 2 * tn[1],
                                   m->x + 2 * tn[2], g);
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++)
                kl[3 * a + b] = m->bpos[tn[a]] >= 0 ? 0.0
                    : A * (g[a][0] * g[b][0] + g[a][1] * g[b][1]);
    }
    for (int k = 0; k < nb; k++) {
        const double *x = m->x + 2 * m->bnd[k];
        double e[2] = {x[0] - co->c[0], x[1] - co->c[1]}, L = hypot(e[0], e[1]);
        co->ray[2 * k] = e[0] / L;
        co->ray[2 * k + 1] = e[1] / L;
    }
    /* node graph (sorted adjacency with self) */
    ff_csc A;
    FF_TRY(ff_csc_mesh(&A, m, 1, 0, err));
    /* ring(j): the rows a move of node j reaches: its neighbours (one ring
     * more for the recovered gradient) */
    int *mark = calloc((size_t)nn, sizeof *mark), *list = malloc(sizeof *list * (size_t)nn);
    co->ring_ptr = calloc((size_t)nn + 1, sizeof *co->ring_ptr);
    long cap = (long)A.p[nn] * (wide ? 8 : 1) + nn, used = 0;
    co->ring = malloc(sizeof *co->ring * (size_t)cap);
    if (!mark || !list || !co->ring_ptr || !co->ring) {
        free(mark); free(list); ff_csc_free(&A);
        return ff_err_set(err, FF_ENOMEM, "ff_coupled_init: out of memory");
    }
    for (int j = 0; j < nn; j++) {
        int cnt = 0;
        for (int p = A.p[j]; p < A.p[j + 1]; p++) {
            int i = A.i[p];
            if (mark[i] != j + 1) { mark[i] = j + 1; list[cnt++] = i; }
            if (!wide) continue;
            for (int q = A.p[i]; q < A.p[i + 1]; q++) {
                int l = A.i[q];
                if (mark[l] != j + 1) { mark[l] = j + 1; list[cnt++] = l; }
            }
        }
        if (used + cnt > cap) {
            cap = 2 * (used + cnt);
            int *g = realloc(co->ring, sizeof *g * (size_t)cap);
            if (!g) { free(mark); free(list); ff_csc_free(&A);
                      return ff_err_set(err, FF_ENOMEM, "ff_coupled_init: out of memory"); }
            co->ring = g;
        }
        memcpy(co->ring + used, list, sizeof *list * (size_t)cnt);
        used += cnt;
        co->ring_ptr[j + 1] = (int)used;
    }
    /* greedy colouring: j and j' clash when their rings share a node */
    int maxc = 256;
    unsigned char *owner = calloc((size_t)nn * (size_t)maxc, 1);
    if (!owner) { free(mark); free(list); ff_csc_free(&A);
                  return ff_err_set(err, FF_ENOMEM, "ff_coupled_init: out of memory"); }
    co->n_color = 0;
    int rc = FF_OK;
    for (int j = 0; j < nn && !rc; j++) {
        int col = 0;
        for (; col < maxc; col++) {
            int clash = 0;
            for (int p = co->ring_ptr[j]; p < co->ring_ptr[j + 1] && !clash; p++)
                clash = owner[(size_t)co->ring[p] * maxc + col];
            if (!clash) break;
        }
        if (col == maxc) {
            rc = ff_err_set(err, FF_ENUM, "ff_coupled_init: more than %d colours", maxc);
            break;
        }
        co->color[j] = col;
        if (col + 1 > co->n_color) co->n_color = col + 1;
        for (int p = co->ring_ptr[j]; p < co->ring_ptr[j + 1]; p++)
            owner[(size_t)co->ring[p] * maxc + col] = 1;
    }
    free(owner); free(mark); free(list);
    ff_csc_free(&A);
    if (rc || sim->scene->solver != FF_SOLVER_COUPLED) return rc;
    FF_TRY(pattern(sim, err));
    FF_TRY(scatter_maps(sim, err));
    FF_TRY(ff_lu_analyze(&co->lu, &co->J, err));
    /* no iterative refinement of the Newton solves: the outer iteration
     * corrects them (UMFPACK's default 2 steps took 3/4 of the solve
     * time, measured on the Fig. 2(a) mesh) */
    ff_lu_refinement(&co->lu, 0);
    return FF_OK;
}

void ff_coupled_recentre(ff_sim *sim)
{
    polygon_centroid(&sim->mesh, sim->mesh.x, sim->coupled.c);
}

void ff_coupled_free(ff_coupled *co)
{
    ff_lu_free(&co->lu);
    ff_csc_free(&co->J);
    free(co->at_tri); free(co->at_cip); free(co->at_ring); free(co->at_lap);
    free(co->at_W); free(co->at_mass); free(co->mass_all);
    free(co->ray); free(co->ring_ptr); free(co->ring); free(co->color);
    free(co->klap);
    free(co->Fp); free(co->Fz3); free(co->Fd); free(co->xp); free(co->up);
    free(co->hx); free(co->rho_p); free(co->R_rho);
    memset(co, 0, sizeof *co);
}
