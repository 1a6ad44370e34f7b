/* ff_sim: one simulation -- the model built from a scene, the moving mesh
 * and its fields, the step's iterate, and the workspaces of the modules
 * that advance it, each owned by its module (init/free there): the
 * velocity problem's matrix and vectors (ff_velocity.h), the density
 * step's (ff_density.h), the coupled step's rays, Jacobian and scratch
 * (ff_coupled.h), the SPD step's mesh motion (ff_motion.h), the density
 * stabilisation's edges (ff_cip.h), the friction point data at the nodes
 * (ff_fpoint.h), the step's iteration state (ff_step.c).  ff_init.c
 * composes them.  What programs use is declared here; what the modules
 * share with each other (assemblies, the coupled equations, friction
 * point data) in ff_parts.h. */
#ifndef FF_SIM_H
#define FF_SIM_H

#include "ff_err.h"
#include "ff_mesh.h"
#include "ff_model.h"
#include "ff_accel.h"
#include "ff_cip.h"
#include "ff_coupled.h"
#include "ff_density.h"
#include "ff_fpoint.h"
#include "ff_motion.h"
#include "ff_scene.h"
#include "ff_velocity.h"

/* Observables of the state after a step (ff_diag.c). */
typedef struct {
    double t;        /* time                                                */
    double V;        /* centre-of-mass velocity int rho v_y / int rho       */
    double Vx;       /* same, x component                                   */
    double Vgeo;     /* speed of the geometric centre over the last step    */
    double Xc, Yc;   /* geometric centre                                    */
    double N;        /* cell number int rho dS                              */
    double area;     /* |Omega|                                             */
    double radius;   /* sqrt(|Omega| / pi)                                  */
    double E;        /* Lighthill efficiency                                */
    double vc_max;   /* max |v - V e_y| over nodes                          */
    double v_max;    /* max |v| over nodes                                  */
    double res_rho;  /* max |rho^{n+1} - rho^n| / (dt mean rho)             */
    double res_shape;/* max |(v - V e_y) . n| over edge nodes (comoving
                        normal speed of the edge)                           */
    double res_V;    /* |V^{n+1} - V^n| / dt                                */
    double force_ratio; /* |int f_fr dS| / int |f_fr| dS                    */
    double rho_min, rho_max;
    double quality;  /* minimum triangle quality                            */
    int iters;       /* iterations of the last step                         */
    long backtracks; /* iterates pulled back (cumulative)                   */
    long substeps;   /* steps split in two by ff_sim_advance (cumulative)   */
    double dt;       /* step just taken                                     */
} ff_diag;

/* Wall time spent per phase (seconds, cumulative). */
typedef struct {
    double assemble, factor, solve, mesh, density, diag;
} ff_timing;

/* The iteration state of a step (ff_step.c; sized for the coupled step,
 * FF_ZB nn + 4 each): iterate z, its image gz = z - dz, update dz,
 * residual F, last admissible iterate z_ok, Anderson history.  Free
 * between steps (ff_newton.c borrows gz and dz). */
typedef struct {
    double *z, *gz, *dz, *F, *z_ok;
    ff_accel accel;
} ff_iter;

typedef struct {
    const ff_scene *scene;
    ff_eos eos;
    ff_friction friction;
    ff_edge edge;
    double R_star, rho_star; /* alpha = 0 rest state of the scene's edge  */
    double R_ref;            /* radius of the disk meshed at the start (the
                                reference mesh ref is that disk)           */

    ff_mesh mesh;            /* current mesh (moves)                       */
    ff_mesh ref;             /* initial mesh: reference for the extension  */
    double *v;               /* 2 nn velocity from the last step           */
    double *rho;             /* nn density                                 */
    double t, dt_prev;
    double dt_resume;        /* pseudo-time step a saved steady state was
                                about to take (time.init = FILE), 0: none  */
    double Vf;               /* frame velocity along y (previous V)        */
    long step;
    double flux_theta;       /* the density flux's mesh (ff_assemble_density)
                                is (1 - theta) x^n + theta x^{n+1}: 1/2 in
                                physical time (geometric conservation), set
                                by the steady driver from steady.flux_mesh */

    /* the modules' workspaces, each built and freed by its module */
    ff_velocity vel;         /* velocity problem: K, chol, R, load, g
                                (ff_velocity.h)                            */
    ff_density dens;         /* density step: D, lu, b (ff_density.h)      */
    ff_coupled coupled;      /* coupled step: rays, colouring, J, lu
                                (ff_coupled.h)                             */
    ff_motion motion;        /* SPD step: the mesh motion (ff_motion.h)   */
    ff_cip cip;              /* interior edges of the density stabilisation */
    ff_fpoint_nodal fp;      /* friction point data at the nodes
                                (ff_fpoint.h)                              */
    /* The step's iterate in nodal form: the velocity, the positions and
     * density that follow from it and the mesh velocity.  State of the
     * step, not of one module: the coupled step fills it from z
     * (ff_coupled_residual), the SPD step from its velocity (ff_step.c),
     * and the assemblies, the Jacobian, the Newton minimisation
     * (ff_newton.c reads rho_new) and ff_sim_step (which accepts it as
     * the new state) all read it. */
    double *v_step;          /* 2 nn velocity                              */
    double *x_new, *rho_new; /* positions, density                         */
    double *u;               /* 2 nn mesh velocity (x_new - x) / dt        */
    double *rho_old;         /* density before the last step: what the
                                observables' res_rho compare with
                                (ff_sim_step; a restart sets the saved one) */
    ff_iter it;              /* the step's iteration (ff_step.c)           */
    ff_timing time;
    ff_diag diag;
    int verbose;             /* >0: drivers trace their progress on stderr */
} ff_sim;

/* One coordinate of the density flux's mesh from the step's old and new
 * positions. */
static inline double ff_flux_point(const ff_sim *sim, double x_old, double x_new)
{
    return (1 - sim->flux_theta) * x_old + sim->flux_theta * x_new;
}

/* Numeric factorisations so far of the step's matrices (the SPD step's
 * and Newton's K, the coupled step's J). */
static inline long ff_sim_factorizations(const ff_sim *sim)
{
    return sim->vel.chol.n_factor + sim->coupled.lu.n_factor;
}

/* Build the model, mesh the rest disk with gmsh, set the initial state.
 * On failure everything built so far is freed (sim is left zeroed). */
int ff_sim_init(ff_sim *sim, const ff_scene *s, ff_err *err);

/* Rebuild the friction law, edge activity and equation of state from the
 * (changed) scene, and its rest state R*, rho*, keeping the state:
 * continuation along a sweep. */
int ff_sim_update_model(ff_sim *sim, ff_err *err);

/* Advance by dt.  On failure the state is left as before the step. */
int ff_sim_step(ff_sim *sim, double dt, ff_err *err);

/* Advance by dt in physical time: a step that fails numerically (FF_ENUM)
 * is split into two half steps, recursively, at most depth times; the
 * error of the last try is returned if that is not enough. */
int ff_sim_advance(ff_sim *sim, double dt, int depth, ff_err *err);

/* Translate the mesh (and everything positional) so that its area
 * centroid is at the origin: long pseudo-time paths travel dt V per step,
 * and coordinates far from the origin lose the digits the step's
 * tolerance needs.  The equations are translation invariant. */
void ff_sim_recentre(ff_sim *sim);

void ff_sim_free(ff_sim *sim);

/* ---- setting a state from outside (restarts, sweeps) ----------------- */

/* Observables of the current state after a step of length dt from
 * density rho_old (fills sim->diag). */
void ff_diag_compute(ff_sim *sim, const double *rho_old, double dt);
/* Put the rays' origin on the centroid of the current mesh (after the
 * positions were set from outside, e.g. a saved state). */
void ff_coupled_recentre(ff_sim *sim);

#endif
