/* ff_snap: nodal fields of a state for pictures; layout in ff_snap.h. */
#include "ff_snap.h"

#include <stdlib.h>

/* The law evaluated pointwise at the nodes: f_i = f_fr(v_i; x_i, rho_i,
 * d_i, grad rho_i) and eta_t,i = d|f|/d|v| there, and the self-propulsion
 * velocity v0_i of laws that have one (not a quadrature: pictures only;
 * grad rho is the recovered nodal field). */
void ff_snap_friction(ff_sim *sim, double *f, double *eta_t, double *v0)
{
    ff_friction_prepare(sim, sim->mesh.x, sim->rho);
    if (sim->friction.uses_gradient && !sim->friction.recover)
        ff_recover_gradient(&sim->mesh, sim->mesh.x, sim->rho, sim->grho,
                            sim->grho + 2 * sim->mesh.nn);
    for (int i = 0; i < sim->mesh.nn; i++) {
        ff_fpoint p = {sim->mesh.x[2 * i], sim->mesh.x[2 * i + 1], sim->rho[i],
                       sim->dist[i], {sim->grho[2 * i], sim->grho[2 * i + 1]}};
        double K[4];
        sim->friction.eval(&sim->friction, &p, sim->v + 2 * i, f + 2 * i, K);
        eta_t[i] = sim->friction.coef(&sim->friction, &p, sim->v + 2 * i);
        if (sim->friction.v0) sim->friction.v0(&sim->friction, &p, v0 + 2 * i);
    }
}

int ff_snap_write(ff_h5 *h, const char *group, ff_sim *sim, ff_err *err)
{
    const ff_mesh *m = &sim->mesh;
    double *f = malloc(5 * (size_t)m->nn * sizeof *f);
    if (!f) return ff_err_set(err, FF_ENOMEM, "%s: out of memory", group);
    double *eta_t = f + 2 * m->nn, *v0 = f + 3 * m->nn;
    ff_snap_friction(sim, f, eta_t, v0);
    int rc = ff_h5_write_mesh(h, group, m, err);
    if (!rc) rc = ff_h5_write_array(h, group, "v", sim->v, m->nn, 2, err);
    if (!rc) rc = ff_h5_write_array(h, group, "rho", sim->rho, m->nn, 1, err);
    if (!rc) rc = ff_h5_write_array(h, group, "f_fr", f, m->nn, 2, err);
    if (!rc) rc = ff_h5_write_array(h, group, "eta_t", eta_t, m->nn, 1, err);
    if (!rc && sim->friction.v0)
        rc = ff_h5_write_array(h, group, "v0", v0, m->nn, 2, err);
    if (!rc) rc = ff_h5_attr_real(h, group, "t", sim->t, err);
    if (!rc) rc = ff_h5_attr_real(h, group, "V", sim->diag.V, err);
    if (!rc) rc = ff_h5_attr_real(h, group, "E", sim->diag.E, err);
    if (!rc) rc = ff_h5_attr_real(h, group, "Yc", sim->diag.Yc, err);
    if (!rc) rc = ff_h5_attr_real(h, group, "rho_star", sim->rho_star, err);
    free(f);
    return rc;
}
