/* ff_motion: how the mesh moves (ALE).
 *
 * Coupled step (time.solver = coupled, the default): the node positions are
 * unknowns of the step, with the edge nodes on rays and the kinematic
 * condition on the new edge -- see ff_coupled.c.  Its interior rows are the
 * harmonic extension of this file, posed as equations.
 *
 * SPD step (time.solver = spd): edge node i moves with
 *     u_i = Vf e_y + n_i n_i . (v_i - Vf e_y) + tau_i t_i,
 * i.e. with the fluid's normal speed (kinematic condition, n_i the normal of
 * the OLD polygon at the vertex), plus a rigid translation with the frame
 * velocity Vf and a tangential slide tau_i that restores equal arc-length
 * spacing.  Interior nodes follow u - Vf e_y extended harmonically: the
 * reference mesh's Laplacian with the edge values as Dirichlet data
 * (factorised once).  With the old normal the transport of the edge shape
 * by the tangential flow is explicit: stable only for dt |v_t| < h_edge
 * where no tension damps it (README). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ff_geom.h"
#include "ff_motion.h"
#include "ff_p1.h"
#include "ff_parts.h"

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
int ff_motion_init(ff_motion *mo, const ff_mesh *m, ff_err *err)
{
    memset(mo, 0, sizeof *mo);
    mo->work = calloc(3 * (size_t)m->nn, sizeof(double));
    mo->tau = calloc((size_t)m->nb, sizeof(double));
    mo->db = calloc(2 * (size_t)m->nb, sizeof(double));
    mo->nrm = calloc(2 * (size_t)m->nb, sizeof(double));
    if (!mo->work || !mo->tau || !mo->db || !mo->nrm)
        return ff_err_set(err, FF_ENOMEM, "ff_motion_init: out of memory");
    FF_TRY(ff_csc_mesh(&mo->lap, m, 1, 1, err));
    for (int t = 0; t < m->nt; t++) {
        const int *tn = m->tri + 3 * t;
        double g[3][2];
        double A = ff_p1_gradients(m->x + 2 * tn[0], m->x + 2 * tn[1],
                                   m->x + 2 * tn[2], g);
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++) {
                if (m->bpos[tn[a]] >= 0 || m->bpos[tn[b]] >= 0) continue;
                double k = A * (g[a][0] * g[b][0] + g[a][1] * g[b][1]);
                ff_csc_add(&mo->lap, tn[a], tn[b], k);
            }
    }
    for (int k = 0; k < m->nb; k++) ff_csc_add(&mo->lap, m->bnd[k], m->bnd[k], 1.0);
    FF_TRY(ff_chol_init(&mo->chol, err));
    FF_TRY(ff_chol_analyze(&mo->chol, &mo->lap, err));
    return ff_chol_factor(&mo->chol, &mo->lap, err);
}

void ff_motion_free(ff_motion *mo)
{
    ff_chol_free(&mo->chol);
    ff_csc_free(&mo->lap);
    free(mo->work);
    free(mo->tau);
    free(mo->db);
    free(mo->nrm);
    memset(mo, 0, sizeof *mo);
}

/* Each component solves the reference Laplacian with db as Dirichlet
 * data. */
int ff_motion_extend(ff_motion *mo, const ff_mesh *r, const double *db,
                     double *dx, ff_err *err)
{
    double *ub = mo->work, *rhs = mo->work + r->nn, *sol = mo->work + 2 * r->nn;
    for (int c = 0; c < 2; c++) {
        memset(rhs, 0, sizeof *rhs * (size_t)r->nn);
        memset(ub, 0, sizeof *ub * (size_t)r->nn);
        for (int k = 0; k < r->nb; k++) ub[r->bnd[k]] = db[2 * k + c];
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
        for (int k = 0; k < r->nb; k++) rhs[r->bnd[k]] = ub[r->bnd[k]];
        FF_TRY(ff_chol_solve(&mo->chol, rhs, sol, err));
        for (int i = 0; i < r->nn; i++) dx[2 * i + c] = sol[i];
    }
    return FF_OK;
}

int ff_motion_velocity(ff_sim *sim, double dt, const double *v, double *u,
                       ff_err *err)
{
    const ff_mesh *m = &sim->mesh;
    ff_motion *mo = &sim->motion;
    double Vf = sim->Vf, *db = mo->db;
    ff_geom_vertex_normals(m, m->x, mo->nrm);
    redistribution(m, sim->scene->redist, dt, mo->tau);
    for (int k = 0; k < m->nb; k++) {
        int i = m->bnd[k];
        const double *n = mo->nrm + 2 * k;
        double t[2] = {-n[1], n[0]};
        double vn = n[0] * v[2 * i] + n[1] * (v[2 * i + 1] - Vf);
        db[2 * k] = vn * n[0] + mo->tau[k] * t[0];
        db[2 * k + 1] = vn * n[1] + mo->tau[k] * t[1];
    }
    FF_TRY(ff_motion_extend(mo, &sim->ref, db, u, err));
    for (int i = 0; i < m->nn; i++) u[2 * i + 1] += Vf;
    return FF_OK;
}
