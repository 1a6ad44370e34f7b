/* ff_init: the initial state, the alpha = 0 steady state of the scene's own
 * edge condition.  A disk of radius R holding N = pi R0^2 rho0 cells has
 * rho = 1/R^2; the normal edge balance sigma_nn = g(rho) = -(1-lambda) nu/R
 * + lambda F0 becomes, multiplying by R^{2p},
 *     q(R) = (1 - lambda F0) R^{2p} + (1 - lambda) nu R^{2p-1} - 1 = 0,
 * increasing in R with q(0) = -1: one positive root when lambda F0 < 1.
 * For the tension edge and p = 3/2 this is the cubic R^3 + nu R^2 - 1 = 0
 * (R0^3 - R*^3 = nu R*^2), solved in closed form by GSL. */
#include <gsl/gsl_errno.h>
#include <gsl/gsl_poly.h>
#include <gsl/gsl_roots.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "ff_gmsh.h"
#include "ff_parts.h"
#include "ff_restart.h"
#include "ff_state.h"

typedef struct {
    double p, a, b; /* q(R) = a R^{2p} + b R^{2p-1} - 1 */
} rest_eq;

static double rest_q(double R, void *par)
{
    const rest_eq *e = par;
    return e->a * pow(R, 2 * e->p) + e->b * pow(R, 2 * e->p - 1) - 1.0;
}

int ff_rest_radius(const ff_scene *s, double *R_star, ff_err *err)
{
    rest_eq e = {s->eos_exp, 1.0 - s->lambda * ff_scene_F0(s), (1.0 - s->lambda) * s->nu};
    if (!(e.a > 0))
        return ff_err_set(err, FF_EINPUT, "%s: lambda F0 = %g >= 1: the edge "
                          "traction exceeds the bulk modulus, no rest state",
                          s->path, s->lambda * ff_scene_F0(s));
    if (s->edge == FF_EDGE_TENSION && s->eos_exp == 1.5) {
        double r[3];
        int n = gsl_poly_solve_cubic(s->nu, 0.0, -1.0, &r[0], &r[1], &r[2]);
        for (int k = n - 1; k >= 0; k--)
            if (r[k] > 0) { *R_star = r[k]; return FF_OK; }
        return ff_err_set(err, FF_ENUM, "gsl_poly_solve_cubic: no positive "
                          "root for nu = %g", s->nu);
    }
    double hi = 1.0;
    while (rest_q(hi, &e) < 0 && hi < 1e6) hi *= 2;
    gsl_function F = {rest_q, &e};
    gsl_root_fsolver *sol = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
    if (!sol) return ff_err_set(err, FF_ENOMEM, "gsl_root_fsolver_alloc");
    gsl_error_handler_t *old = gsl_set_error_handler_off();
    int st = gsl_root_fsolver_set(sol, &F, 0.0, hi);
    double R = 0;
    for (int it = 0; st == GSL_SUCCESS && it < 200; it++) {
        st = gsl_root_fsolver_iterate(sol);
        R = gsl_root_fsolver_root(sol);
        double lo = gsl_root_fsolver_x_lower(sol), up = gsl_root_fsolver_x_upper(sol);
        if (gsl_root_test_interval(lo, up, 0.0, 1e-15) == GSL_SUCCESS) break;
    }
    gsl_root_fsolver_free(sol);
    gsl_set_error_handler(old);
    if (st != GSL_SUCCESS || !(R > 0))
        return ff_err_set(err, FF_ENUM, "%s: rest radius for model.eos_exponent "
                          "= %g, nu = %g, lambda = %g, F0 = %g: brent failed (%s)",
                          s->path, s->eos_exp, s->nu, s->lambda, ff_scene_F0(s),
                          gsl_strerror(st));
    *R_star = R;
    return FF_OK;
}

/* ff_sim_init's work; st (time.init = FILE) fixes the disk the saved state
 * was meshed on.  On failure the caller frees what was built. */
static int sim_build(ff_sim *sim, const ff_scene *s, const ff_state *st,
                     ff_err *err)
{
    sim->scene = s;
    sim->eos.p = s->eos_exp;
    FF_TRY(ff_friction_init(&sim->friction, s, err));
    ff_edge_init(&sim->edge, s);
    FF_TRY(ff_rest_radius(s, &sim->R_star, err));
    sim->rho_star = 1.0 / (sim->R_star * sim->R_star);

    int rest = s->init != FF_INIT_REFERENCE;
    double R = rest ? sim->R_star : 1.0;
    if (st && isfinite(st->R_ref) && st->R_ref > 0) R = st->R_ref;
    sim->R_ref = R;
    ff_gmsh_spec spec = {R, s->h, s->h_edge, s->layer, 6, s->mesh_seed, s->mirror};
    FF_TRY(ff_scene_check_mesh_size(s, R, err)); /* before gmsh allocates */
    FF_TRY(ff_gmsh_disk(&spec, &sim->mesh, err));
    FF_TRY(ff_mesh_copy(&sim->mesh, &sim->ref, err));

    size_t nn = (size_t)sim->mesh.nn;
    sim->v = calloc(2 * nn, sizeof(double));
    sim->rho = malloc(nn * sizeof(double));
    size_t nz = FF_ZB * nn + 4;
    sim->v_step = calloc(2 * nn, sizeof(double));
    sim->u = calloc(2 * nn, sizeof(double));
    sim->rho_old = calloc(nn, sizeof(double));
    sim->x_new = calloc(2 * nn, sizeof(double));
    sim->rho_new = calloc(nn, sizeof(double));
    if (!sim->v || !sim->rho || !sim->u || !sim->rho_old || !sim->x_new ||
        !sim->rho_new || !sim->v_step)
        return ff_err_set(err, FF_ENOMEM, "ff_sim_init: out of memory");
    double rho0 = rest ? sim->rho_star : 1.0;
    for (size_t i = 0; i < nn; i++) sim->rho[i] = rho0;

    FF_TRY(ff_fpoint_init(&sim->fp, sim->mesh.nn, err));
    FF_TRY(ff_velocity_init(&sim->vel, &sim->mesh, err));
    if (s->cip > 0) FF_TRY(ff_cip_init(&sim->cip, &sim->mesh, err));
    FF_TRY(ff_density_init(&sim->dens, &sim->mesh, s->cip > 0 ? &sim->cip : NULL,
                           err));
    if (s->solver == FF_SOLVER_SPD) FF_TRY(ff_motion_init(&sim->motion, &sim->ref, err));
    FF_TRY(ff_coupled_init(sim, err));
    FF_TRY(ff_iter_init(&sim->it, nz, s->anderson, err));
    ff_diag_compute(sim, sim->rho, 0.0);
    return FF_OK;
}

/* time.init = FILE: the saved state on the disk it was meshed on (its R_ref;
 * R* of this scene for files that do not record it). */
int ff_sim_init(ff_sim *sim, const ff_scene *s, ff_err *err)
{
    memset(sim, 0, sizeof *sim); /* every part freeable before it is built */
    sim->flux_theta = 0.5;
    ff_state st, *stp = NULL;
    FF_TRY(ff_sim_precheck(s, err)); /* what ffsim --check checks */
    if (s->init == FF_INIT_FILE) {
        FF_TRY(ff_state_read(&st, s->init_file, err));
        stp = &st;
    }
    int rc = sim_build(sim, s, stp, err);
    if (!rc && stp) rc = ff_state_apply(sim, stp, err);
    if (stp) ff_state_free(stp);
    if (rc) ff_sim_free(sim);
    return rc;
}

int ff_sim_update_model(ff_sim *sim, ff_err *err)
{
    if ((sim->scene->cip > 0) != (sim->cip.ne > 0))
        return ff_err_set(err, FF_EINPUT, "%s: time.cip changed between 0 and "
                          "> 0 on a live simulation: the density pattern was "
                          "built for the other (start it cold)",
                          sim->scene->path);
    FF_TRY(ff_friction_init(&sim->friction, sim->scene, err));
    ff_edge_init(&sim->edge, sim->scene);
    sim->eos.p = sim->scene->eos_exp;
    /* the alpha = 0 rest state of the changed edge (only reported: the
     * state is kept) */
    FF_TRY(ff_rest_radius(sim->scene, &sim->R_star, err));
    sim->rho_star = 1.0 / (sim->R_star * sim->R_star);
    return FF_OK;
}

void ff_sim_free(ff_sim *sim)
{
    ff_mesh_free(&sim->mesh);
    ff_mesh_free(&sim->ref);
    free(sim->v); free(sim->rho);
    free(sim->v_step); free(sim->u); free(sim->x_new); free(sim->rho_new);
    free(sim->rho_old);
    ff_fpoint_free(&sim->fp);
    ff_velocity_free(&sim->vel);
    ff_density_free(&sim->dens);
    ff_cip_free(&sim->cip);
    ff_motion_free(&sim->motion);
    ff_coupled_free(&sim->coupled);
    ff_iter_free(&sim->it);
    memset(sim, 0, sizeof *sim);
}
