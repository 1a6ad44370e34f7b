/* ff_sim: one simulation -- the model built from a scene, the moving mesh
 * and its fields, and the workspaces of the modules that advance it, each
 * owned by its module (init/free there): the coupled step's rays, colours
 * and scratch (ff_coupled.c), the SPD step's mesh motion (ff_motion.h), the
 * density stabilisation's edges (ff_cip.h), the step's iteration state
 * (ff_step.c).  What programs use is declared here; what the modules share
 * with each other (assemblies, the coupled equations, friction point data)
 * in ff_parts.h. */
#ifndef FF_SIM_H
#define FF_SIM_H

#include "ff_err.h"
#include "ff_mesh.h"
#include "ff_model.h"
#include "ff_cip.h"
#include "ff_motion.h"
#include "ff_scene.h"
#include "ff_accel.h"
#include "ff_sparse.h"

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

/* Unknowns per node of the coupled step (ff_coupled.c): v_x, v_y, rho,
 * and the node's displacement y_x, y_y. */
#define FF_ZB 5

/* The coupled step's mesh-motion data (ff_coupled.c): the edge nodes' rays
 * and the colouring of the nodes for the position columns. */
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
    /* scratch of the residual and Jacobian */
    double *Fp, *Fz3, *Fd;   /* 3 nn each: field rows at the iterate, and
                                perturbed (Jacobian)                        */
    double *xp, *up;         /* 2 nn each: perturbed positions, mesh speed */
    double *hx;              /* nn: difference steps as represented        */
    double *rho_p;           /* nn: perturbed density (Jacobian)           */
    double *R_rho;           /* nn: density residual                       */
} ff_rays;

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

    /* workspace */
    ff_csc K;                /* velocity Jacobian (upper, 2x2 blocks)      */
    ff_chol chol;
    ff_csc D;                /* density matrix (full)                      */
    ff_lu lu;
    ff_csc J;                /* coupled (v, rho) Jacobian, 3 dofs a node   */
    ff_lu lu_J;
    ff_motion motion;        /* SPD step: the mesh motion (ff_motion.h)   */
    ff_rays rays;            /* coupled step: rays and colouring           */
    ff_cip cip;              /* interior edges of the density stabilisation */
    double *v_step;          /* 2 nn: the step's velocity                  */
    double *R, *load;        /* 2 nn each: residual, edge load             */
    double *g_node, *b_rho;  /* nn each: nodal pressure, density rhs       */
    double *u;               /* 2 nn mesh velocity                         */
    double *dist;            /* nn distance to the edge (friction laws with
                                uses_distance), of the positions last
                                passed to ff_fpoint_prepare                 */
    double *grho;            /* 2 nn recovered density gradient (propelled)
                                and nn of scratch, likewise                 */
    double *nrm;             /* 2 nb vertex normals                        */
    double *x_new, *rho_new; /* the step's iterate: positions, density     */
    double *x_old, *rho_old; /* positions and density before the last step */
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
