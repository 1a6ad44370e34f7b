/* ff_snap: nodal fields of a state for pictures; layout in ff_snap.h. */
#include "ff_snap.h"

#include <stdio.h>
#include <stdlib.h>

#include "ff_geom.h"
#include "ff_parts.h"

/* The law evaluated pointwise at the nodes: f_i = f_fr(v_i; x_i, rho_i,
 * d_i, grad rho_i) and eta_t,i = d|f|/d|v| there, and the self-propulsion
 * velocity v0_i of laws that have one (not a quadrature: pictures only;
 * grad rho is the recovered nodal field). */
void ff_snap_friction(ff_sim *sim, double *f, double *eta_t, double *v0)
{
    ff_fpoint_prepare(sim, sim->mesh.x, sim->rho);
    if (sim->friction.uses_gradient && !sim->friction.recover)
        ff_geom_recover_gradient(&sim->mesh, sim->mesh.x, sim->rho, sim->fp.grho,
                                 sim->fp.wsum);
    for (int i = 0; i < sim->mesh.nn; i++) {
        ff_fpoint p = {sim->mesh.x[2 * i], sim->mesh.x[2 * i + 1], sim->rho[i],
                       sim->fp.dist[i], {sim->fp.grho[2 * i], sim->fp.grho[2 * i + 1]}};
        double K[4];
        sim->friction.eval(&sim->friction, &p, sim->v + 2 * i, f + 2 * i, K);
        eta_t[i] = sim->friction.coef(&sim->friction, &p, sim->v + 2 * i);
        if (sim->friction.v0) sim->friction.v0(&sim->friction, &p, v0 + 2 * i);
    }
}

/* group/view/name: the nn x 2 field a (shifted by -shift along y) as
 * nn x 3 with a zero third component, in scratch w (3 nn). */
static int view_vector(ff_h5 *h, const char *view, const char *name,
                       const double *a, double shift, int nn, double *w,
                       ff_err *err)
{
    for (int i = 0; i < nn; i++) {
        w[3 * i] = a[2 * i];
        w[3 * i + 1] = a[2 * i + 1] - shift;
        w[3 * i + 2] = 0.0;
    }
    return ff_h5_write_array(h, view, name, w, nn, 3, err);
}

/* The viewer copies of the fields (ff_snap.h: view/). */
static int write_view(ff_h5 *h, const char *group, const ff_sim *sim,
                      const double *f, const double *v0, double *w,
                      ff_err *err)
{
    char view[192];
    int nn = sim->mesh.nn;
    snprintf(view, sizeof view, "%s/view", group);
    for (int i = 0; i < nn; i++) w[i] = sim->rho[i] / sim->rho_star;
    FF_TRY(ff_h5_write_array(h, view, "density_rel", w, nn, 1, err));
    FF_TRY(view_vector(h, view, "velocity", sim->v, 0.0, nn, w, err));
    FF_TRY(view_vector(h, view, "velocity_cluster_frame", sim->v,
                       sim->diag.V, nn, w, err));
    FF_TRY(view_vector(h, view, "friction_traction", f, 0.0, nn, w, err));
    if (sim->friction.v0)
        FF_TRY(view_vector(h, view, "v0", v0, 0.0, nn, w, err));
    return FF_OK;
}

/* The state's fields, the view copies and the attributes of ff_snap.h. */
static int write_all(ff_h5 *h, const char *group, ff_sim *sim, double *f,
                     ff_err *err)
{
    const ff_mesh *m = &sim->mesh;
    double *eta_t = f + 2 * m->nn, *v0 = f + 3 * m->nn, *w = f + 5 * m->nn;
    ff_snap_friction(sim, f, eta_t, v0);
    FF_TRY(ff_h5_write_mesh(h, group, m, err));
    FF_TRY(ff_h5_write_array(h, group, "v", sim->v, m->nn, 2, err));
    FF_TRY(ff_h5_write_array(h, group, "rho", sim->rho, m->nn, 1, err));
    FF_TRY(ff_h5_write_array(h, group, "f_fr", f, m->nn, 2, err));
    FF_TRY(ff_h5_write_array(h, group, "eta_t", eta_t, m->nn, 1, err));
    if (sim->friction.v0)
        FF_TRY(ff_h5_write_array(h, group, "v0", v0, m->nn, 2, err));
    FF_TRY(write_view(h, group, sim, f, v0, w, err));
    FF_TRY(ff_h5_attr_real(h, group, "t", sim->t, err));
    FF_TRY(ff_h5_attr_real(h, group, "V", sim->diag.V, err));
    FF_TRY(ff_h5_attr_real(h, group, "E", sim->diag.E, err));
    FF_TRY(ff_h5_attr_real(h, group, "Yc", sim->diag.Yc, err));
    FF_TRY(ff_h5_attr_real(h, group, "rho_star", sim->rho_star, err));
    FF_TRY(ff_h5_attr_int(h, group, "step", sim->step, err));
    FF_TRY(ff_h5_attr_real(h, group, "Vf", sim->Vf, err));
    FF_TRY(ff_h5_attr_real(h, group, "origin_x", sim->coupled.c[0], err));
    FF_TRY(ff_h5_attr_real(h, group, "origin_y", sim->coupled.c[1], err));
    return ff_h5_attr_real(h, group, "R_ref", sim->R_ref, err);
}

int ff_snap_write(ff_h5 *h, const char *group, ff_sim *sim, ff_err *err)
{
    /* f (2 nn), eta_t (nn), v0 (2 nn), scratch (3 nn) */
    double *f = malloc(8 * (size_t)sim->mesh.nn * sizeof *f);
    if (!f) return ff_err_set(err, FF_ENOMEM, "%s: out of memory", group);
    int rc = write_all(h, group, sim, f, err);
    free(f);
    return rc;
}
