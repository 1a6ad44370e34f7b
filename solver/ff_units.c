/* ff_units: the table of dataset units and descriptions; see ff_units.h. */
#include "ff_units.h"

#include <string.h>

typedef struct {
    const char *name;
    ff_quantity q;
} entry;

/* /series: one row per output step of a run (ffsim) */
static const entry series[] = {
    {"t", {"mu/k", "time"}},
    {"dt", {"mu/k", "step just taken"}},
    {"V", {"R0 k/mu", "centre-of-mass velocity int rho v_y dS / int rho dS"}},
    {"Vgeo", {"R0 k/mu", "speed of the geometric centre over the last step"}},
    {"Vx", {"R0 k/mu", "centre-of-mass velocity, x component"}},
    {"Xc", {"R0", "geometric centre int x dS / |Omega|, x"}},
    {"Yc", {"R0", "geometric centre, y"}},
    {"N", {"rho0 R0^2", "cell number int rho dS"}},
    {"area", {"R0^2", "area |Omega|"}},
    {"radius", {"R0", "sqrt(|Omega| / pi)"}},
    {"E", {"1", "Lighthill efficiency V e_y . int f(V e_y) dS / int v . f(v) dS"}},
    {"vc_max", {"R0 k/mu", "max over nodes of |v - V e_y|"}},
    {"v_max", {"R0 k/mu", "max over nodes of |v|"}},
    {"res_rho", {"k/mu", "max |rho^{n+1} - rho^n| / (dt mean rho)"}},
    {"res_shape", {"R0 k/mu", "max over edge nodes of |(v - V e_y) . n|, the "
                   "normal edge speed in the cluster frame"}},
    {"res_V", {"R0 k^2/mu^2", "|V^{n+1} - V^n| / dt"}},
    {"force_ratio", {"1", "|int f_fr dS| / int |f_fr| dS"}},
    {"rho_min", {"rho0", "smallest nodal density"}},
    {"rho_max", {"rho0", "largest nodal density"}},
    {"quality", {"1", "smallest triangle quality 4 sqrt(3) A / sum of squared "
                 "edge lengths (1: equilateral)"}},
    {"iters", {"1", "iterations of the step"}},
    {NULL, {NULL, NULL}}};

/* snapshot layout (ff_snap.h): /final, /checkpoint, frames, snapshots */
static const entry fields[] = {
    {"x", {"R0", "node positions (nn x 2), lab frame (steady solves: "
           "relative to the area centroid)"}},
    {"tri", {"1", "triangles (nt x 3), 0-based node indices, counter-clockwise"}},
    {"bnd", {"1", "edge loop: 0-based node indices, counter-clockwise"}},
    {"v", {"R0 k/mu", "velocity (nn x 2), lab frame"}},
    {"rho", {"rho0", "cell density at the nodes"}},
    {"f_fr", {"k/R0", "friction traction f_fr(v; x, rho) at the nodes (nn x 2)"}},
    {"eta_t", {"mu/R0^2", "tangent friction coefficient d|f_fr|/d|v| at the "
               "nodes (eta for the linear laws, eta(x) when patterned)"}},
    {"v0", {"R0 k/mu", "self-propulsion velocity v0 = -beta grad rho (nn x 2)"}},
    {NULL, {NULL, NULL}}};

/* view/ of a snapshot: the fields as viewers want them (ff_snap.h) */
static const entry view[] = {
    {"density_rel", {"1", "rho / rho*, rho* the alpha = 0 rest density"}},
    {"velocity", {"R0 k/mu", "v, lab frame, padded to nn x 3 (z = 0)"}},
    {"velocity_cluster_frame", {"R0 k/mu", "v - V e_y, padded to nn x 3"}},
    {"friction_traction", {"k/R0", "f_fr, padded to nn x 3"}},
    {"v0", {"R0 k/mu", "self-propulsion velocity, padded to nn x 3"}},
    {NULL, {NULL, NULL}}};

/* a sweep's curve group (ffsweep): one entry per swept value */
static const entry curve[] = {
    {"value", {"as the key named by the attribute param",
               "the swept scene key's value at each point"}},
    {"V", {"R0 k/mu", "steady centre-of-mass velocity, panel mesh"}},
    {"E", {"1", "steady Lighthill efficiency, panel mesh"}},
    {"V_coarse", {"R0 k/mu", "V on the mesh coarsened by attribute coarsen"}},
    {"E_coarse", {"1", "E on the coarsened mesh"}},
    {"V_err", {"R0 k/mu", "error estimate max(|V_h - V_ch| / (c^p - 1), err_floor |V_h|)"}},
    {"E_err", {"1", "error estimate max(|E_h - E_ch| / (c^p - 1), err_floor |E_h|)"}},
    {"converged", {"1", "1 when both meshes reached the steady tolerances"}},
    {"steps", {"1", "accepted pseudo-time steps (panel mesh)"}},
    {"rejected", {"1", "rejected pseudo-time steps (panel mesh)"}},
    {"iterations", {"1", "step iterations summed over accepted steps"}},
    {"factorizations", {"1", "numeric factorisations (panel mesh)"}},
    {"factorizations_coarse", {"1", "numeric factorisations (coarse mesh)"}},
    {"wall", {"s", "wall time of the point (panel mesh)"}},
    {"wall_coarse", {"s", "wall time of the point (coarse mesh)"}},
    {"res_rho", {"k/mu", "final max |d rho| / mean rho over the last step, per "
                            "min(dt, steady.rate_time)"}},
    {"res_shape", {"k/mu", "final max normal edge speed (cluster frame) / radius"}},
    {"res_V", {"k/mu", "final |dV| / |V| over the last step, per min(dt, "
                          "steady.rate_time)"}},
    {"origin", {"1", "0 grid point, 1 inserted by refinement, 2 by a search "
                     "for a maximum, 3 one state of a curve not using the "
                     "swept key"}},
    {"start", {"1", "how the steady solve started: 0 cold (steady.dt0 "
                    "ramp), 1 from a neighbour's steady state with the step "
                    "steady.dt0_continue, 2 that step rejected and the ramp "
                    "taken, 3 not converged and solved again with the ramp"}},
    {"newton", {"1", "which path produced the state: 0 pseudo-time steps, 1 "
                     "Newton on the steady equations, 2 Newton failed and "
                     "pseudo-time did (steady.method)"}},
    {"lambda_re", {"k/mu", "growth rate Re lambda of the linearised "
                           "equations' modes nearest stability.shift, "
                           "decreasing (ff_stab.h; > 0: unstable)"}},
    {"lambda_im", {"k/mu", "angular frequency Im lambda of those modes"}},
    {"lambda_res", {"1", "||(J + lambda B) phi|| / max |J_ij|, phi unit: the "
                         "eigenpair's residual"}},
    {"mode_rho", {"rho0", "leading mode (largest Re lambda), real part: "
                          "density, scaled to max 1 over density and "
                          "displacement, on the /final mesh"}},
    {"mode_y", {"R0", "leading mode, real part: node displacement (nn x 2)"}},
    {"mode_v", {"R0 k/mu", "leading mode, real part: velocity (nn x 2)"}},
    {"lead_re", {"k/mu", "largest growth rate Re lambda of the state's "
                         "stability.modes modes (ff_stab.h; > 0: unstable; "
                         "NaN: not computed)"}},
    {"lead_im", {"k/mu", "its angular frequency Im lambda"}},
    {"unstable", {"1", "modes with Re lambda > 0 among those computed "
                       "(-1: not computed)"}},
    {"predicted", {"1", "1: the solve started from the secant predictor "
                        "through the two points before (steady.predictor_max)"}},
    {NULL, {NULL, NULL}}};

static const entry scene[] = {
    {"text", {"none", "the scene file verbatim"}},
    {NULL, {NULL, NULL}}};

static const ff_quantity *find(const entry *t, const char *name)
{
    for (; t->name; t++)
        if (!strcmp(t->name, name)) return &t->q;
    return NULL;
}

/* 1 when the parent path[0, plen) ends in the component want. */
static int parent_is(const char *parent, size_t plen, const char *want)
{
    size_t n = strlen(want);
    return plen >= n && !strncmp(parent + plen - n, want, n) &&
           (plen == n || parent[plen - n - 1] == '/');
}

const ff_quantity *ff_units_of(const char *path)
{
    const char *name = strrchr(path, '/');
    if (!name) return NULL;
    name++;
    size_t plen = (size_t)(name - 1 - path); /* parent is path[0, plen) */
    const char *parent = path;
    while (plen && *parent == '/') parent++, plen--;
    int depth1 = plen > 0 && !memchr(parent, '/', plen); /* a top-level group */
    if (parent_is(parent, plen, "series")) return find(series, name);
    if (parent_is(parent, plen, "scene")) return find(scene, name);
    if (parent_is(parent, plen, "view")) return find(view, name);
    const ff_quantity *q = find(fields, name);
    int snapshot = !depth1 || parent_is(parent, plen, "final") ||
                   parent_is(parent, plen, "checkpoint");
    if (snapshot && q) return q;
    return depth1 ? find(curve, name) : NULL;
}
