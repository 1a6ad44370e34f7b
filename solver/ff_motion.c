/* ff_motion: how the mesh moves (ALE).
 *
 * Coupled step (ff_step.c): every edge node k slides on a ray of fixed
 * direction d_k (the unit vector from the reference disk's centre to the
 * node) issued from a common origin c that is carried with the cluster:
 * over a step of length dt
 *     x_k^{n+1} = x_k^n + sigma + s_k d_k,      c^{n+1} = c^n + sigma,
 * where the ray displacements s_k and the translation sigma (2) are
 * unknowns of the step.  sigma keeps the origin on the area centroid,
 *     C(x^{n+1}) - c^{n+1} = 0      (2 equations),
 * so the mesh of a shape is unique (rays at fixed angles from its
 * centroid, interior the extension of the edge) and a steady state,
 * s = 0, sigma = dt V e_y, does not depend on the path to it; the s_k are
 * fixed by the kinematic condition on the NEW edge,
 *     G_k = (x_k^{n+1} - x_k^n - dt v_k) . N_k(x^{n+1}) / |N_k(x^n)| = 0,
 *     N_k = rot(x_{k+1} - x_{k-1}) (outward vertex normal, not normalised).
 * Evaluating N_k on the new edge makes the transport of the edge shape by
 * the tangential flow implicit: with the normal of the old edge it is an
 * explicit advection, stable only for dt |v_t| < h_edge where no tension
 * damps it (the alpha = 1 zero-tension point; measured, README).  Nodes
 * keep their angular order on the rays, so the edge cannot fold.
 * Interior nodes follow the edge displacement by a harmonic extension (the
 * reference mesh's Laplacian, factorised once).
 *
 * SPD step (time.solver = spd): edge node i moves with
 *     u_i = Vf e_y + n_i n_i . (v_i - Vf e_y) + tau_i t_i,
 * i.e. with the fluid's normal speed (kinematic condition, n_i the normal of
 * the polygon at the vertex, parallel to the derivative of the enclosed area
 * with respect to x_i), plus a rigid translation with the frame velocity Vf
 * and a tangential slide tau_i that restores equal arc-length spacing.
 * Interior nodes follow u - Vf e_y extended harmonically: the reference
 * mesh's Laplacian with the edge values as Dirichlet data (factorised once).
 * At a steady state in the frame that moves with Vf = V, every node moves
 * rigidly with V e_y, so the mesh is steady in that frame. */
#include <math.h>
#include <string.h>

#include "ff_sim.h"

void ff_vertex_normals(const ff_mesh *m, double *nrm)
{
    for (int k = 0; k < m->nb; k++) {
        const double *xp = m->x + 2 * m->bnd[(k + m->nb - 1) % m->nb];
        const double *xn = m->x + 2 * m->bnd[(k + 1) % m->nb];
        double d[2] = {xn[0] - xp[0], xn[1] - xp[1]};
        double L = hypot(d[0], d[1]);
        nrm[2 * k] = d[1] / L;
        nrm[2 * k + 1] = -d[0] / L;
    }
}

/* Tangential speeds tau_k that move each edge node a fraction `rate` of the
 * way to equal arc-length spacing within one step, with no net slide
 * (sum of displacements zero). */
static void redistribution(const ff_mesh *m, double rate, double dt,
                           double *tau)
{
    int nb = m->nb;
    double s = 0, mean_s = 0, L;
    tau[0] = 0;
    for (int k = 1; k < nb; k++) {
        const double *xa = m->x + 2 * m->bnd[k - 1], *xb = m->x + 2 * m->bnd[k];
        s += hypot(xb[0] - xa[0], xb[1] - xa[1]);
        tau[k] = s;
    }
    const double *xa = m->x + 2 * m->bnd[nb - 1], *xb = m->x + 2 * m->bnd[0];
    L = s + hypot(xb[0] - xa[0], xb[1] - xa[1]);
    for (int k = 0; k < nb; k++) mean_s += tau[k] / nb;
    double off = mean_s - L * (nb - 1) / (2.0 * nb);
    for (int k = 0; k < nb; k++)
        tau[k] = rate * (off + k * L / nb - tau[k]) / dt;
}

/* Reference Laplacian int grad phi_a . grad phi_b with identity rows and
 * columns at edge nodes (harmonic extension with Dirichlet data). */
int ff_motion_init(ff_sim *sim, ff_err *err)
{
    const ff_mesh *m = &sim->ref;
    FF_TRY(ff_csc_mesh(&sim->Lap, m, 1, 1, err));
    for (int t = 0; t < m->nt; t++) {
        const int *tn = m->tri + 3 * t;
        double g[3][2];
        double A = ff_p1_gradients(m->x + 2 * tn[0], m->x + 2 * tn[1],
                                   m->x + 2 * tn[2], g);
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++) {
                if (m->bpos[tn[a]] >= 0 || m->bpos[tn[b]] >= 0) continue;
                double k = A * (g[a][0] * g[b][0] + g[a][1] * g[b][1]);
                ff_csc_add(&sim->Lap, tn[a], tn[b], k);
            }
    }
    for (int k = 0; k < m->nb; k++) ff_csc_add(&sim->Lap, m->bnd[k], m->bnd[k], 1.0);
    FF_TRY(ff_chol_init(&sim->lap_chol, err));
    FF_TRY(ff_chol_analyze(&sim->lap_chol, &sim->Lap, err));
    return ff_chol_factor(&sim->lap_chol, &sim->Lap, err);
}

/* Harmonic extension of edge displacements db (2 nb, per edge position)
 * into dx (2 nn): each component solves the reference Laplacian with db as
 * Dirichlet data. */
int ff_motion_extend(ff_sim *sim, const double *db, double *dx, ff_err *err)
{
    const ff_mesh *m = &sim->mesh, *r = &sim->ref;
    double *ub = sim->work, *rhs = sim->work + m->nn, *sol = sim->work + 2 * m->nn;
    for (int c = 0; c < 2; c++) {
        memset(rhs, 0, sizeof *rhs * (size_t)m->nn);
        memset(ub, 0, sizeof *ub * (size_t)m->nn);
        for (int k = 0; k < m->nb; k++) ub[m->bnd[k]] = db[2 * k + c];
        for (int t = 0; t < r->nt; t++) {
            const int *tn = r->tri + 3 * t;
            if (r->bpos[tn[0]] < 0 && r->bpos[tn[1]] < 0 && r->bpos[tn[2]] < 0)
                continue;
            double g[3][2];
            double A = ff_p1_gradients(r->x + 2 * tn[0], r->x + 2 * tn[1],
                                       r->x + 2 * tn[2], g);
            for (int a = 0; a < 3; a++) {
                if (r->bpos[tn[a]] >= 0) continue;
                for (int b = 0; b < 3; b++)
                    if (r->bpos[tn[b]] >= 0)
                        rhs[tn[a]] -= A * (g[a][0] * g[b][0] + g[a][1] * g[b][1]) *
                                      ub[tn[b]];
            }
        }
        for (int k = 0; k < m->nb; k++) rhs[m->bnd[k]] = ub[m->bnd[k]];
        FF_TRY(ff_chol_solve(&sim->lap_chol, rhs, sol, err));
        for (int i = 0; i < m->nn; i++) dx[2 * i + c] = sol[i];
    }
    return FF_OK;
}

int ff_mesh_velocity(ff_sim *sim, double dt, const double *v, double *u,
                     ff_err *err)
{
    const ff_mesh *m = &sim->mesh;
    double Vf = sim->Vf, *db = sim->rays.db;
    ff_vertex_normals(m, sim->nrm);
    redistribution(m, sim->scene->redist, dt, sim->tau);
    for (int k = 0; k < m->nb; k++) {
        int i = m->bnd[k];
        const double *n = sim->nrm + 2 * k;
        double t[2] = {-n[1], n[0]};
        double vn = n[0] * v[2 * i] + n[1] * (v[2 * i + 1] - Vf);
        db[2 * k] = vn * n[0] + sim->tau[k] * t[0];
        db[2 * k + 1] = vn * n[1] + sim->tau[k] * t[1];
    }
    FF_TRY(ff_motion_extend(sim, db, u, err));
    for (int i = 0; i < m->nn; i++) u[2 * i + 1] += Vf;
    return FF_OK;
}

/* ---- edge nodes on rays (the coupled step) ---------------------------- */

int ff_rays_init(ff_sim *sim, ff_err *err)
{
    const ff_mesh *m = &sim->ref;
    ff_rays *ry = &sim->rays;
    int nb = m->nb, nn = m->nn;
    double *c = ry->c;
    ff_mesh_area(m, c);
    ry->ray = malloc(sizeof *ry->ray * 2 * (size_t)nb);
    ry->ring_ptr = calloc((size_t)nb + 1, sizeof *ry->ring_ptr);
    ry->color = malloc(sizeof *ry->color * (size_t)nb);
    ry->db = calloc(2 * (size_t)nb, sizeof *ry->db);
    ry->dC = calloc(2 * (size_t)nb, sizeof *ry->dC);
    int *cnt = calloc((size_t)nb, sizeof *cnt);
    if (!ry->ray || !ry->ring_ptr || !ry->color || !ry->db || !ry->dC || !cnt) {
        free(cnt);
        return ff_err_set(err, FF_ENOMEM, "ff_rays_init: out of memory");
    }
    for (int k = 0; k < nb; k++) {
        const double *x = m->x + 2 * m->bnd[k];
        double d[2] = {x[0] - c[0], x[1] - c[1]}, L = hypot(d[0], d[1]);
        ry->ray[2 * k] = d[0] / L;
        ry->ray[2 * k + 1] = d[1] / L;
    }
    /* ring(k): the nodes of the triangles around edge node k, with
     * repetitions (3 per triangle) */
    for (int t = 0; t < m->nt; t++)
        for (int a = 0; a < 3; a++) {
            int k = m->bpos[m->tri[3 * t + a]];
            if (k >= 0) ry->ring_ptr[k + 1] += 3;
        }
    for (int k = 0; k < nb; k++) ry->ring_ptr[k + 1] += ry->ring_ptr[k];
    ry->ring = malloc(sizeof *ry->ring * (size_t)(ry->ring_ptr[nb] + 1));
    if (!ry->ring) {
        free(cnt);
        return ff_err_set(err, FF_ENOMEM, "ff_rays_init: out of memory");
    }
    for (int t = 0; t < m->nt; t++)
        for (int a = 0; a < 3; a++) {
            int k = m->bpos[m->tri[3 * t + a]];
            if (k < 0) continue;
            for (int b = 0; b < 3; b++)
                ry->ring[ry->ring_ptr[k] + cnt[k]++] = m->tri[3 * t + b];
        }
    free(cnt);
    /* colour the edge nodes so that no two of one colour share a ring node:
     * moving all nodes of a colour at once changes disjoint residual rows
     * (greedy, in loop order) */
    int *owner = malloc(sizeof *owner * (size_t)nn * 64);
    if (!owner) return ff_err_set(err, FF_ENOMEM, "ff_rays_init: out of memory");
    for (long q = 0; q < (long)nn * 64; q++) owner[q] = 0;
    ry->n_color = 0;
    for (int k = 0; k < nb; k++) {
        int col = 0;
        for (; col < 64; col++) {
            int clash = 0;
            for (int q = ry->ring_ptr[k]; q < ry->ring_ptr[k + 1] && !clash; q++)
                clash = owner[(long)ry->ring[q] * 64 + col];
            if (!clash) break;
        }
        if (col == 64) {
            free(owner);
            return ff_err_set(err, FF_ENUM, "ff_rays_init: more than 64 colours");
        }
        ry->color[k] = col;
        if (col + 1 > ry->n_color) ry->n_color = col + 1;
        for (int q = ry->ring_ptr[k]; q < ry->ring_ptr[k + 1]; q++)
            owner[(long)ry->ring[q] * 64 + col] = 1;
    }
    free(owner);
    return FF_OK;
}

void ff_rays_free(ff_rays *ry)
{
    free(ry->ray); free(ry->ring_ptr); free(ry->ring); free(ry->color); free(ry->db);
    free(ry->dC);
    memset(ry, 0, sizeof *ry);
}

int ff_rays_place(ff_sim *sim, double dt, const double *s,
                  const double sigma[2], double *x_new, double *u, ff_err *err)
{
    const ff_mesh *m = &sim->mesh;
    const ff_rays *ry = &sim->rays;
    double *db = sim->rays.db;
    for (int k = 0; k < m->nb; k++) {
        db[2 * k] = s[k] * ry->ray[2 * k];
        db[2 * k + 1] = s[k] * ry->ray[2 * k + 1];
    }
    FF_TRY(ff_motion_extend(sim, db, x_new, err));
    for (int i = 0; i < m->nn; i++) {
        x_new[2 * i] += sigma[0];
        x_new[2 * i + 1] += sigma[1];
        u[2 * i] = x_new[2 * i] / dt;
        u[2 * i + 1] = x_new[2 * i + 1] / dt;
        x_new[2 * i] += m->x[2 * i];
        x_new[2 * i + 1] += m->x[2 * i + 1];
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

/* Area centroid of the edge polygon x (edge loop of m). */
static void polygon_centroid(const ff_mesh *m, const double *x, double C[2])
{
    double A = 0, cx = 0, cy = 0;
    for (int k = 0; k < m->nb; k++) {
        const double *a = x + 2 * m->bnd[k], *b = x + 2 * m->bnd[(k + 1) % m->nb];
        double cr = a[0] * b[1] - b[0] * a[1];
        A += cr;
        cx += (a[0] + b[0]) * cr;
        cy += (a[1] + b[1]) * cr;
    }
    C[0] = cx / (3 * A);
    C[1] = cy / (3 * A);
}

void ff_rays_origin(const ff_sim *sim, const double *x_new,
                    const double sigma[2], double Gc[2])
{
    double C[2];
    polygon_centroid(&sim->mesh, x_new, C);
    Gc[0] = C[0] - sim->rays.c[0] - sigma[0];
    Gc[1] = C[1] - sim->rays.c[1] - sigma[1];
}

void ff_rays_origin_grad(ff_sim *sim, const double *x_new, double *dC)
{
    const ff_mesh *m = &sim->mesh;
    double *x = sim->xp, Cp[2], Cm[2];
    memcpy(x, x_new, 2 * (size_t)m->nn * sizeof *x);
    for (int k = 0; k < m->nb; k++) {
        int i = m->bnd[k];
        const double *d = sim->rays.ray + 2 * k;
        double h = 1e-6 * sim->R_star, x0 = x[2 * i], y0 = x[2 * i + 1];
        x[2 * i] = x0 + h * d[0];
        x[2 * i + 1] = y0 + h * d[1];
        polygon_centroid(m, x, Cp);
        x[2 * i] = x0 - h * d[0];
        x[2 * i + 1] = y0 - h * d[1];
        polygon_centroid(m, x, Cm);
        x[2 * i] = x0;
        x[2 * i + 1] = y0;
        dC[2 * k] = (Cp[0] - Cm[0]) / (2 * h);
        dC[2 * k + 1] = (Cp[1] - Cm[1]) / (2 * h);
    }
}

void ff_rays_kinematic(const ff_sim *sim, double dt, const double *v,
                       const double *x_new, double *G)
{
    const ff_mesh *m = &sim->mesh;
    int nb = m->nb;
    for (int k = 0; k < nb; k++) {
        int i = m->bnd[k], ip = m->bnd[(k + 1) % nb], im = m->bnd[(k + nb - 1) % nb];
        double N[2] = {x_new[2 * ip + 1] - x_new[2 * im + 1],
                       -(x_new[2 * ip] - x_new[2 * im])};
        double No = hypot(m->x[2 * ip] - m->x[2 * im], m->x[2 * ip + 1] - m->x[2 * im + 1]);
        double w[2] = {x_new[2 * i] - m->x[2 * i] - dt * v[2 * i],
                       x_new[2 * i + 1] - m->x[2 * i + 1] - dt * v[2 * i + 1]};
        G[k] = (w[0] * N[0] + w[1] * N[1]) / No;
    }
}
