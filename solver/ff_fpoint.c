/* ff_fpoint: what a friction law is evaluated on at a quadrature point
 * (ff_fpoint, ff_model.h): position, density, distance to the edge and
 * density gradient, interpolated from nodal values with the point's
 * barycentric coordinates l: p = sum_a l_a p_a.  The nodal distance and
 * the recovered gradient are computed once per set of positions
 * (ff_fpoint_prepare); the element gradient (recover = 0) is the
 * constant sum_a rho_a grad phi_a of the triangle. */
#include "ff_fpoint.h"

#include <stdlib.h>
#include <string.h>

#include "ff_geom.h"
#include "ff_p1.h"
#include "ff_parts.h"

int ff_fpoint_init(ff_fpoint_nodal *fp, int nn, ff_err *err)
{
    memset(fp, 0, sizeof *fp);
    fp->dist = calloc((size_t)nn, sizeof(double));
    fp->grho = calloc(2 * (size_t)nn, sizeof(double));
    fp->wsum = calloc((size_t)nn, sizeof(double));
    if (!fp->dist || !fp->grho || !fp->wsum)
        return ff_err_set(err, FF_ENOMEM, "ff_fpoint_init: out of memory");
    return FF_OK;
}

void ff_fpoint_free(ff_fpoint_nodal *fp)
{
    free(fp->dist); free(fp->grho); free(fp->wsum);
    memset(fp, 0, sizeof *fp);
}

void ff_fpoint_at(const ff_sim *sim, const double *x, const double *rho,
                  const int *tn, const double l[3], ff_fpoint *p)
{
    const ff_friction *fr = &sim->friction;
    memset(p, 0, sizeof *p);
    for (int a = 0; a < 3; a++) {
        p->x += l[a] * x[2 * tn[a]];
        p->y += l[a] * x[2 * tn[a] + 1];
        if (rho) p->rho += l[a] * rho[tn[a]];
        if (fr->uses_distance) p->d += l[a] * sim->fp.dist[tn[a]];
        if (fr->uses_gradient && fr->recover) {
            p->grho[0] += l[a] * sim->fp.grho[2 * tn[a]];
            p->grho[1] += l[a] * sim->fp.grho[2 * tn[a] + 1];
        }
    }
    if (fr->uses_gradient && !fr->recover && rho) {
        double g[3][2];
        ff_p1_gradients(x + 2 * tn[0], x + 2 * tn[1], x + 2 * tn[2], g);
        for (int a = 0; a < 3; a++) {
            p->grho[0] += rho[tn[a]] * g[a][0];
            p->grho[1] += rho[tn[a]] * g[a][1];
        }
    }
}

void ff_fpoint_prepare(ff_sim *sim, const double *x, const double *rho)
{
    const ff_mesh *m = &sim->mesh;
    if (sim->friction.uses_distance) ff_geom_edge_distance(m, x, sim->fp.dist);
    if (sim->friction.uses_gradient && sim->friction.recover)
        ff_geom_recover_gradient(m, x, rho, sim->fp.grho, sim->fp.wsum);
}
