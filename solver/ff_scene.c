/* ff_scene: scene files.  One table lists every key; inih tokenises the file
 * and this module types, range-checks and records each value. */
#include "ff_scene.h"
#include "ff_gmsh.h"

#include <errno.h>
#include <float.h>
#include <ini.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <unistd.h>

/* A key of the table: where it lives in ff_scene and what it may hold.
 * Reals and ints must lie in [lo, hi]; lo_open/hi_open make the bound
 * strict.  A choice stores its index into an enum field. */
typedef struct {
    const char *section;
    const char *name;
    ff_key_type type;
    size_t offset;
    int required;
    double def;
    double lo, hi;
    int lo_open, hi_open;
    const char *const *choices; /* NULL-terminated, for FF_KEY_CHOICE */
    const char *doc;
} key_def;

static const char *const edge_names[] = {"tension", "traction", "mixed", NULL};
static const char *const extent_names[] = {"span", "symmetric", NULL};
static const char *const friction_names[] = {"uniform", "density",
                                             "stickslip", "patterned",
                                             "propelled", NULL};
static const char *const init_names[] = {"rest", "reference", NULL};
static const char *const mode_names[] = {"transient", "steady", NULL};
static const char *const solver_names[] = {"coupled", "spd", NULL};
static const char *const control_names[] = {"fixed", "ser", NULL};
static const char *const flux_names[] = {"new", "mid", NULL};
static const char *const steady_method_names[] = {"pseudo", "newton", "auto", NULL};

#define OFF(f) offsetof(ff_scene, f)
#define INF HUGE_VAL

static const key_def keys[] = {
    {"model", "nu", FF_KEY_REAL, OFF(nu), 1, 0, 0, 10, 0, 0, NULL,
     "mean line tension gamma0/(k R0); at most 10 (R* = 0.31: beyond, the "
     "rest disk is smaller than the mesh sizes resolve)"},
    {"model", "alpha", FF_KEY_REAL, OFF(alpha), 1, 0, -1e3, 1e3, 0, 0, NULL,
     "line-tension gradient; |alpha| <= 1 keeps gamma >= 0"},
    {"model", "zeta", FF_KEY_REAL, OFF(zeta), 1, 0, 1e-6, 1e8, 0, 0, NULL,
     "friction R0^2 eta/mu, in [1e-6, 1e8]: the range the solver resolves "
     "(V ~ 1e-17 at 1e8; below 1e-6 a step's iteration does not converge)"},
    {"model", "edge", FF_KEY_CHOICE, OFF(edge), 0, FF_EDGE_TENSION, 0, 0, 0, 0,
     edge_names, "edge condition: tension, traction or mixed"},
    {"model", "extent", FF_KEY_CHOICE, OFF(extent), 0, FF_EXTENT_SYMMETRIC, 0,
     0, 0, 0, extent_names, "L_y of the activity profile f = 2 alpha "
     "(y - Yc)/L_y: symmetric (2 max |y - Yc|, so that |f| <= |alpha| and "
     "gamma >= 0 for |alpha| <= 1 on every shape) or span (max - min of the "
     "edge's y: a rear farther than L_y/2 from Yc has f < -alpha, negative "
     "tension at alpha = 1, an ill-posed edge)"},
    {"model", "lambda", FF_KEY_REAL, OFF(lambda), 0, 0, 0, 1, 0, 0, NULL,
     "weight of the traction edge: (1-lambda) tension + lambda traction"},
    {"model", "F0", FF_KEY_REAL, OFF(F0), 0, -1, -1e3, 1e3, 0, 0, NULL,
     "mean edge traction F0/k; default (-1) means nu, i.e. F0 = gamma0/R0"},
    {"model", "eos_exponent", FF_KEY_REAL, OFF(eos_exp), 0, 1.5, 0, 10, 1, 0,
     NULL, "p in g(rho) = 1 - rho^p: 1.5 (g, default) or 2 (g2)"},
    {"model", "friction", FF_KEY_CHOICE, OFF(friction), 0, FF_FRICTION_UNIFORM,
     0, 0, 0, 0, friction_names, "friction law: uniform (-eta v), density (-eta rho v), "
     "stickslip (bilinear in |v|, [friction] zeta_stick, zeta_slip, vstar, "
     "corner) or patterned (eta_p in a band along the edge, eta_i = zeta "
     "inside, [friction] contrast, band, transition) or propelled "
     "(-eta (v - v0), v0 = -beta grad rho outside the band, [friction] beta, "
     "band, transition, recover)"},
    {"friction", "zeta_stick", FF_KEY_REAL, OFF(zeta_stick), 0, 100, 1e-6, 1e8,
     0, 0, NULL, "stick-slip: slope R0^2 eta1/mu of |f| below (1-corner) v*"},
    {"friction", "zeta_slip", FF_KEY_REAL, OFF(zeta_slip), 0, 0.01, 1e-6, 1e8,
     0, 0, NULL, "stick-slip: slope R0^2 eta2/mu of |f| above v*"},
    {"friction", "vstar", FF_KEY_REAL, OFF(vstar), 0, 1e-3, 1e-14, 1e4, 0, 0, NULL,
     "stick-slip: threshold speed v*/(R0 k/mu)"},
    {"friction", "corner", FF_KEY_REAL, OFF(corner), 0, 0.1, 0, 1, 1, 0, NULL,
     "stick-slip: the slope goes from eta1 to eta2 on [(1-corner) v*, v*] "
     "(cubic smoothstep of the slope: |f| is C2)"},
    {"friction", "contrast", FF_KEY_REAL, OFF(contrast), 0, 1, 0, 1e8, 1, 0,
     NULL, "patterned: eta_p/eta_i, the band's friction over the interior's "
     "(the band's zeta contrast * model.zeta at most 1e8, as model.zeta)"},
    {"friction", "band", FF_KEY_REAL, OFF(band), 0, 0.1, 0, 1, 1, 0, NULL,
     "patterned: width of the peripheral band (distance to the current "
     "edge, units of R0) where the friction is eta_p"},
    {"friction", "transition", FF_KEY_REAL, OFF(transition), 0, 0.04, 0, 1, 1,
     0, NULL, "patterned: width over which eta steps from eta_p to eta_i "
     "(cubic smoothstep centred on the band's inner boundary); propelled: "
     "the same step switches v0 off in the band"},
    {"friction", "beta", FF_KEY_REAL, OFF(beta), 0, 0, 0, 1e4, 0, 0, NULL,
     "propelled: self-propulsion v0 = -beta grad rho of interior cells "
     "(units R0^2 k/(mu rho0))"},
    {"friction", "recover", FF_KEY_INT, OFF(recover), 0, 1, 0, 1, 0, 0, NULL,
     "propelled: 1 uses the recovered continuous grad rho (area-weighted "
     "nodal average of the element gradients), 0 the element gradient"},
    {"mesh", "h", FF_KEY_REAL, OFF(h), 1, 0, 0, 1, 1, 0, NULL,
     "bulk element size"},
    {"mesh", "h_edge", FF_KEY_REAL, OFF(h_edge), 0, -1, -INF, 1, 0, 0, NULL,
     "element size at the edge; default (-1) means h"},
    {"mesh", "layer", FF_KEY_REAL, OFF(layer), 0, 0, 0, 1, 0, 0, NULL,
     "width of the size transition from h_edge to h"},
    {"mesh", "seed", FF_KEY_INT, OFF(mesh_seed), 0, 0, 0, 1e9, 0, 0, NULL,
     "0: gmsh's mesh as is; N > 0: every interior node moved by a "
     "pseudo-random offset (seeded by N) of at most 0.1 of its shortest "
     "edge, mirror-symmetric with mirror = 1: another mesh of the same "
     "sizes, to check that a result does not depend on one mesh"},
    {"mesh", "mirror", FF_KEY_INT, OFF(mirror), 0, 1, 0, 1, 0, 0, NULL,
     "1: mesh the half x >= 0 and reflect it, so the mesh is exactly mirror-"
     "symmetric like every scene and V_x measures only roundoff or an "
     "instability; 0: mesh the whole disk"},
    {"mesh", "max_nodes", FF_KEY_INT, OFF(max_nodes), 0, 200000, 1, 1e8, 0, 0,
     NULL, "refuse a mesh expected to have more nodes than this (the "
     "estimate is within about 10% of gmsh's count); raise it on purpose"},
    {"mesh", "max_memory", FF_KEY_REAL, OFF(max_memory), 0, 1000, 1, 1e7, 0, 0,
     NULL, "refuse a run expected to need more memory than this many MB "
     "(estimate: 60 MB + 11.4 kB nn^1.1 for nn nodes, from the measured "
     "peak of the coupled solver's first step; 1000 MB is about 2.9e4 "
     "nodes, some 60 s per step on 2 cores); raise it on purpose"},
    {"time", "dt", FF_KEY_REAL, OFF(dt), 1, 0, 0, 1e12, 1, 0, NULL,
     "time step (units of mu/k)"},
    {"time", "t_end", FF_KEY_REAL, OFF(t_end), 1, 0, 0, 1e12, 0, 0, NULL,
     "end time"},
    {"time", "steps_max", FF_KEY_INT, OFF(steps_max), 0, 1000000, 1, 1e9, 0, 0,
     NULL, "maximum number of steps"},
    {"time", "redistribution", FF_KEY_REAL, OFF(redist), 0, 1, 0, 1, 0, 0, NULL,
     "fraction of the arc-length imbalance of edge nodes removed per step"},
    {"time", "cip", FF_KEY_REAL, OFF(cip), 0, 0.05, 0, 100, 0, 0, NULL,
     "continuous interior penalty (CIP) stabilisation of the density step: "
     "gamma of gamma h_e^2 |w| int_e [d_n rho][d_n phi] (ff_cip.h); 0 = "
     "centred Galerkin transport, which lets a node-to-node ripple of the "
     "edge density grow where the flow converges"},
    {"time", "implicit", FF_KEY_REAL, OFF(implicit), 0, 1, 0, 100, 0, 0, NULL,
     "theta, weight of the pressure and tension responses in the iteration "
     "matrix of a step (steers convergence, not the converged answer)"},
    {"time", "tol_step", FF_KEY_REAL, OFF(tol_step), 0, 1e-10, 0, 1e-2, 1, 0,
     NULL, "a step's iteration stops when max|dv| <= tol_step max|v| + v_floor"},
    {"time", "v_floor", FF_KEY_REAL, OFF(v_floor), 0, 1e-13, 0, 1e-3, 0, 0,
     NULL, "absolute velocity change below which a step's iteration has "
     "converged (roundoff level; matters only near rest)"},
    {"time", "iter_max", FF_KEY_INT, OFF(iter_max), 0, 200, 1, 1e6, 0, 0, NULL,
     "iterations allowed per step before it is rejected"},
    {"time", "solver", FF_KEY_CHOICE, OFF(solver), 0, FF_SOLVER_COUPLED, 0, 0, 0,
     0, solver_names, "iteration of a step: coupled (Newton in velocity and "
     "density, UMFPACK) or spd (velocity only, CHOLMOD)"},
    {"time", "refactor", FF_KEY_INT, OFF(refactor), 0, 1000, 1, 1e6, 0, 0, NULL,
     "coupled solver: refactorise the Jacobian every this many iterations "
     "(1: Newton; more: chord iterations in between)"},
    {"time", "anderson", FF_KEY_INT, OFF(anderson), 0, 10, 0, 100, 0, 0, NULL,
     "depth of the Anderson acceleration of a step's iteration (0: off)"},
    {"time", "init", FF_KEY_CHOICE, OFF(init), 0, FF_INIT_REST, 0, 0, 0, 0,
     init_names, "initial state: rest (alpha = 0 steady disk R*, rho*), "
     "reference (R0, rho0), or FILE.h5[:/GROUP], a saved state (mesh x, v, "
     "rho, t) of a result or checkpoint file: GROUP /checkpoint (default "
     "when present), /final (default otherwise), a frame or a snapshot; "
     "the [mesh] keys must be those of the run that saved it"},
    {"time", "mode", FF_KEY_CHOICE, OFF(mode), 0, FF_MODE_TRANSIENT, 0, 0, 0, 0,
     mode_names, "transient: step dt to t_end; steady: pseudo-transient "
     "continuation to the steady state ([steady] section)"},
    {"steady", "dt0", FF_KEY_REAL, OFF(st_dt0), 0, 0.5, 0, INF, 1, 0, NULL,
     "first pseudo-time step from a state that is not steady (rest, "
     "reference): the ramp"},
    {"steady", "dt0_continue", FF_KEY_REAL, OFF(st_dt0_continue), 0, 1000, 0,
     INF, 0, 0, NULL, "first pseudo-time step from a neighbouring steady "
     "state (a sweep's continuation point): near-Newton at once; when that "
     "step is rejected the solve falls back to the dt0 ramp, and when it "
     "does not converge the point is solved again from the same state with "
     "the ramp; 0: dt0"},
    {"steady", "predictor_max", FF_KEY_REAL, OFF(st_predictor_max), 0, 2, 0,
     100, 0, 0, NULL, "a sweep's point continued from point a, itself "
     "continued from b, starts from the secant extrapolation through a and "
     "b (in the swept value, or its log on a log grid) when the step is at "
     "most this many times the one from b to a; 0: from a's state"},
    {"steady", "dt_max", FF_KEY_REAL, OFF(st_dt_max), 0, 1e6, 0, INF, 1, 0, NULL,
     "largest pseudo-time step"},
    {"steady", "dt_min", FF_KEY_REAL, OFF(st_dt_min), 0, 1e-6, 0, INF, 1, 0, NULL,
     "a point fails when rejections push dt below this"},
    {"steady", "growth", FF_KEY_REAL, OFF(st_growth), 0, 2, 1, 100, 0, 0, NULL,
     "dt factor after an accepted step"},
    {"steady", "shrink", FF_KEY_REAL, OFF(st_shrink), 0, 0.25, 0, 1, 1, 1, NULL,
     "dt factor after a rejected step"},
    {"steady", "control", FF_KEY_CHOICE, OFF(st_control), 0, FF_CONTROL_FIXED, 0,
     0, 0, 0, control_names, "dt after an accepted step: fixed (times growth) "
     "or ser (switched evolution relaxation: times the fall of the steady "
     "residual over the step, between 1 and growth, and never above a step "
     "grown past over which the residual rose)"},
    {"steady", "flux_mesh", FF_KEY_CHOICE, OFF(st_flux), 0, FF_FLUX_NEW, 0, 0, 0,
     0, flux_names, "mesh of the density flux in a pseudo-time step: new "
     "(x^{n+1}: the steps contract at any dt) or mid (x^{n+1/2}, as in "
     "physical time); the steady state is the same"},
    {"steady", "method", FF_KEY_CHOICE, OFF(st_method), 0, FF_STEADY_AUTO, 0,
     0, 0, 0, steady_method_names, "steady solver: pseudo (pseudo-time "
     "steps, the dt0 ramp), newton (Newton on the steady travelling-wave "
     "equations in the cluster's frame, the dt -> infinity limit of the "
     "coupled step, exact Jacobian, from whatever state the run starts in; "
     "no fallback) or auto (the default: Newton from a warm start, a "
     "sweep's continuation point or time.init = FILE, with time.solver = "
     "coupled; pseudo-time for cold starts "
     "and from the same start when Newton fails).  Newton stops on the "
     "tol_rho, tol_shape, tol_V tests applied to the steady residual and to "
     "its last correction (over rate_time); time.solver = coupled only"},
    {"steady", "newton_max", FF_KEY_INT, OFF(st_newton_max), 0, 50, 1, 1000, 0,
     0, NULL, "Newton iterations allowed per steady state (steady.method "
     "newton or auto)"},
    {"stability", "modes", FF_KEY_INT, OFF(stab_modes), 0, 0, 0, 50, 0, 0, NULL,
     "eigenvalues of the steady equations' pencil computed at every steady "
     "state (ff_stab.h: J phi = -lambda B phi, shift-invert Arnoldi, one "
     "factorisation; checked against time stepping: paper/stability.md); "
     "0: none.  time.solver = coupled only"},
    {"stability", "shift", FF_KEY_REAL, OFF(stab_shift), 0, 0, -1e3, 1e3, 0, 0,
     NULL, "the eigenvalues nearest this growth rate (k/mu) are found: 0, "
     "the slowest modes"},
    {"steady", "tol_rho", FF_KEY_REAL, OFF(st_tol_rho), 0, 1e-8, 0, INF, 1, 0,
     NULL, "max |d rho/dt| / mean rho at convergence"},
    {"steady", "tol_shape", FF_KEY_REAL, OFF(st_tol_shape), 0, 1e-8, 0, INF, 1,
     0, NULL, "max normal edge speed in the cluster frame / radius"},
    {"steady", "tol_V", FF_KEY_REAL, OFF(st_tol_V), 0, 1e-8, 0, INF, 1, 0, NULL,
     "|dV/dt| / |V| at convergence"},
    {"steady", "rate_time", FF_KEY_REAL, OFF(st_rate_time), 0, 1, 0, INF, 1, 0,
     NULL, "a pseudo-time step longer than this counts its change of rho and "
     "V as made over this time in tol_rho and tol_V (1e300: pure rates)"},
    {"steady", "V_floor", FF_KEY_REAL, OFF(st_V_floor), 0, 1e-12, 0, INF, 1, 0,
     NULL, "|V| below this counts as this in the relative V residual"},
    {"steady", "steps_max", FF_KEY_INT, OFF(st_steps_max), 0, 400, 1, 1e9, 0, 0,
     NULL, "pseudo-time steps allowed per steady state"},
    {"output", "series_every", FF_KEY_INT, OFF(series_every), 0, 1, 1, 1e9, 0,
     0, NULL, "write one time-series row every this many steps"},
    {"output", "snapshot_every", FF_KEY_INT, OFF(snapshot_every), 0, 0, 0, 1e9,
     0, 0, NULL, "transient runs: write the fields as group /frames/frame_KKKK "
     "at step 0 and every this many steps (and at the last step); 0: none"},
    {"output", "checkpoint_every", FF_KEY_INT, OFF(checkpoint_every), 0, 0, 0,
     1e9, 0, 0, NULL, "write the checkpoint OUT.ckpt.h5 (a complete result "
     "file of the run so far, with its state in /checkpoint, renamed into "
     "place) every this many steps (ffsim) or points (ffsweep); 0: by "
     "checkpoint_wall only"},
    {"output", "checkpoint_wall", FF_KEY_REAL, OFF(checkpoint_wall), 0, 60, 0,
     INF, 0, 0, NULL, "also write the checkpoint when this many seconds of "
     "wall time passed since the last one (0: by checkpoint_every only; "
     "both 0: never); a killed run loses at most this much"},
};

/* Choice keys that also accept the name of a file, stored as a string:
 * a value that is none of the choices and names a readable file selects
 * the choice index `file_kind` and is kept at path_off. */
static const struct {
    size_t off, path_off, path_len;
    int file_kind;
} choice_files[] = {
    {OFF(init), OFF(init_file), sizeof ((ff_scene *)0)->init_file, FF_INIT_FILE},
};

/* The entry of choice_files[] for key d, or -1. */
static int choice_file(const key_def *d)
{
    for (int i = 0; i < (int)(sizeof choice_files / sizeof choice_files[0]); i++)
        if (choice_files[i].off == d->offset) return i;
    return -1;
}

#define NKEYS ((int)(sizeof keys / sizeof keys[0]))
_Static_assert(sizeof keys / sizeof keys[0] <= 96, "ff_scene.line[] too short");

/* The state of one parse: the reader's line count and a failure met by
 * either the reader (a refused line) or the handler (a refused pair). */
typedef struct {
    ff_scene *s;
    ff_err *err;
    const char *file;
    FILE *f;
    char *buf;       /* getline buffer */
    size_t cap;
    int line;        /* lines read = line of the pair being handled */
    int failed;      /* line of the first refused line or pair, 0: none */
    ff_scene_foreign foreign;
    void *foreign_ctx;
} parse_ctx;

static int is_scene_section(const char *section)
{
    for (int i = 0; i < (int)(sizeof keys / sizeof keys[0]); i++)
        if (!strcmp(keys[i].section, section)) return 1;
    return 0;
}

static double *real_at(ff_scene *s, const key_def *k)
{
    return (double *)((char *)s + k->offset);
}

static int *int_at(ff_scene *s, const key_def *k)
{
    return (int *)((char *)s + k->offset);
}

static int find_key(const char *section, const char *name);

double ff_scene_F0(const ff_scene *s)
{
    return s->line[find_key("model", "F0")] ? s->F0 : s->nu;
}

static int find_key(const char *section, const char *name)
{
    for (int i = 0; i < NKEYS; i++)
        if (!strcmp(keys[i].section, section) && !strcmp(keys[i].name, name))
            return i;
    return -1;
}

/* A decimal number: [+-] digits [. digits] [e|E [+-] digits], blanks around
 * allowed.  strtod alone would also take hex ("0x10"), "inf", "nan" and
 * silently round 1e-400 to 0 or keep the denormal 1e-320. */
const char *ff_parse_real(const char *text, double *x)
{
    const char *p = text;
    while (*p == ' ' || *p == '\t') p++;
    const char *start = p;
    if (*p == '+' || *p == '-') p++;
    size_t digits = strspn(p, "0123456789");
    p += digits;
    if (*p == '.') {
        size_t frac = strspn(p + 1, "0123456789");
        digits += frac;
        p += 1 + frac;
    }
    if (digits && (*p == 'e' || *p == 'E')) {
        const char *q = p + 1;
        if (*q == '+' || *q == '-') q++;
        size_t ex = strspn(q, "0123456789");
        if (ex) p = q + ex;
    }
    while (*p == ' ' || *p == '\t') p++;
    if (!digits || *p) return "is not a finite number";
    errno = 0;
    *x = strtod(start, NULL); /* stops where the syntax above did */
    if (errno == ERANGE || !isfinite(*x) || (*x != 0 && fabs(*x) < DBL_MIN))
        return fabs(*x) >= 1 ? "overflows a double"
                             : "underflows (nonzero, below 2.2e-308 in magnitude)";
    return NULL;
}

/* Set key k from text; on error fill err with "file:line: key: reason". */
static int assign(ff_scene *s, int k, const char *value, const char *file,
                  int line, ff_err *err)
{
    const key_def *d = &keys[k];
    char where[600];
    if (line > 0)
        snprintf(where, sizeof where, "%s:%d: %s.%s", file, line, d->section,
                 d->name);
    else
        snprintf(where, sizeof where, "%s: %s.%s", file, d->section, d->name);

    if (d->type == FF_KEY_CHOICE) {
        for (int c = 0; d->choices[c]; c++)
            if (!strcasecmp(value, d->choices[c])) {
                *int_at(s, d) = c;
                s->line[k] = line > 0 ? line : -1;
                return FF_OK;
            }
        char list[256] = "";
        for (int c = 0; d->choices[c]; c++) {
            strncat(list, c ? ", " : "", sizeof list - strlen(list) - 1);
            strncat(list, d->choices[c], sizeof list - strlen(list) - 1);
        }
        int cf = choice_file(d);
        if (cf >= 0) { /* FILE[:/GROUP] naming a readable file */
            char *path = (char *)s + choice_files[cf].path_off;
            const char *colon = strrchr(value, ':');
            size_t n = colon && colon[1] == '/' ? (size_t)(colon - value) : strlen(value);
            char file[600];
            if (n == 0 || strlen(value) >= choice_files[cf].path_len)
                return ff_err_set(err, FF_EINPUT, "%s: '%s' is not one of: %s, "
                                  "nor a file name", where, value, list);
            memcpy(file, value, n);
            file[n] = '\0';
            if (access(file, R_OK) != 0)
                return ff_err_set(err, FF_EINPUT, "%s: '%s' is not one of: %s, "
                                  "nor a readable file", where, file, list);
            snprintf(path, choice_files[cf].path_len, "%s", value);
            *int_at(s, d) = choice_files[cf].file_kind;
            s->line[k] = line > 0 ? line : -1;
            return FF_OK;
        }
        return ff_err_set(err, FF_EINPUT, "%s: '%s' is not one of: %s", where,
                          value, list);
    }

    double x;
    const char *why = ff_parse_real(value, &x);
    if (why)
        return ff_err_set(err, FF_EINPUT, "%s: '%s' %s", where, value, why);
    if (d->type == FF_KEY_INT && x != floor(x))
        return ff_err_set(err, FF_EINPUT, "%s: '%s' is not an integer", where,
                          value);
    int below = d->lo_open ? !(x > d->lo) : !(x >= d->lo);
    int above = d->hi_open ? !(x < d->hi) : !(x <= d->hi);
    if (below || above)
        /* an infinite bound is never reached: printed open, "inf)" */
        return ff_err_set(err, FF_EINPUT, "%s: %g is outside %s%g, %g%s",
                          where, x, d->lo_open || isinf(d->lo) ? "(" : "[",
                          d->lo, d->hi, d->hi_open || isinf(d->hi) ? ")" : "]");
    if (d->type == FF_KEY_INT)
        *int_at(s, d) = (int)x;
    else
        *real_at(s, d) = x;
    s->line[k] = line > 0 ? line : -1;
    return FF_OK;
}

static int on_pair(void *user, const char *section, const char *name,
                   const char *value)
{
    parse_ctx *c = user;
    int rc;
    if (c->failed) return 0;
    if (c->foreign && !is_scene_section(section)) {
        rc = c->foreign(c->foreign_ctx, section, name, value, c->file, c->line,
                        c->err);
    } else {
        int k = find_key(section, name);
        if (k < 0 && (!strcmp(section, "sweep") || !strncmp(section, "curve ", 6)))
            rc = ff_err_set(c->err, FF_EINPUT, "%s:%d: [%s]: a panel's section: "
                            "this is a panel file, run it with ffsweep",
                            c->file, c->line, section);
        else if (k < 0)
            rc = ff_err_set(c->err, FF_EINPUT, "%s:%d: %s.%s: unknown key",
                            c->file, c->line, section, name);
        else if (c->s->line[k])
            rc = ff_err_set(c->err, FF_EINPUT, "%s:%d: %s.%s: given twice "
                            "(first on line %d)", c->file, c->line, section,
                            name, c->s->line[k]);
        else
            rc = assign(c->s, k, value, c->file, c->line, c->err);
    }
    if (rc) c->failed = c->line;
    return !rc;
}

/* Why line text[0..n) is refused, or NULL: inih would cut a line longer
 * than its buffer (num bytes, "\r\n\0" included) and parse the rest as a
 * new line, and a NUL byte would silently end it. */
static int line_refused(parse_ctx *c, const char *text, size_t n, int num)
{
    size_t len = n;
    if (len && text[len - 1] == '\n') len--;
    if (len && text[len - 1] == '\r') len--;
    for (size_t i = 0; i < len; i++) {
        unsigned char b = (unsigned char)text[i];
        if ((b < 0x20 && b != '\t') || b == 0x7f)
            return ff_err_set(c->err, FF_EINPUT, "%s:%d: control byte 0x%02x "
                              "at column %zu", c->file, c->line, b, i + 1);
    }
    if (len > (size_t)num - 3)
        return ff_err_set(c->err, FF_EINPUT, "%s:%d: line longer than %d "
                          "bytes", c->file, c->line, num - 3);
    /* one comment rule: a comment is a whole line starting with '#' or
     * ';'; a blank followed by either inside a line is refused (inih would
     * cut the value at ' ;' and keep ' #') */
    size_t i = 0;
    while (i < len && (text[i] == ' ' || text[i] == '\t')) i++;
    if (i < len && text[i] != '#' && text[i] != ';')
        for (size_t j = i + 1; j < len; j++)
            if ((text[j] == '#' || text[j] == ';') &&
                (text[j - 1] == ' ' || text[j - 1] == '\t'))
                return ff_err_set(c->err, FF_EINPUT, "%s:%d: '%c' at column "
                                  "%zu starts a comment inside a line: "
                                  "comments take whole lines", c->file,
                                  c->line, text[j], j + 1);
    return FF_OK;
}

/* inih's reader: one whole line per call (so the count is a count of
 * newlines), checked by line_refused, leading blanks dropped (an indented
 * line is read as written, never as inih's continuation of the line
 * before).  A refused line ends the parse. */
static char *read_line(char *str, int num, void *stream)
{
    parse_ctx *c = stream;
    if (c->failed) return NULL;
    ssize_t n = getline(&c->buf, &c->cap, c->f);
    if (n < 0) return NULL;
    c->line++;
    if (line_refused(c, c->buf, (size_t)n, num)) {
        c->failed = c->line;
        return NULL;
    }
    const char *p = c->buf;
    while (*p == ' ' || *p == '\t') p++;
    snprintf(str, (size_t)num, "%s", p);
    return str;
}

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) return NULL;
    size_t cap = 4096, n = 0;
    char *buf = malloc(cap);
    size_t got;
    while (buf && (got = fread(buf + n, 1, cap - n - 1, f)) > 0) {
        n += got;
        if (n + 1 >= cap) {
            char *nb = realloc(buf, cap *= 2);
            if (!nb) { free(buf); buf = NULL; }
            else buf = nb;
        }
    }
    fclose(f);
    if (buf) buf[n] = '\0';
    return buf;
}

static void set_defaults(ff_scene *s)
{
    for (int k = 0; k < NKEYS; k++) {
        if (keys[k].type == FF_KEY_REAL)
            *real_at(s, &keys[k]) = keys[k].def;
        else
            *int_at(s, &keys[k]) = (int)keys[k].def;
    }
}

/* "FILE:LINE: section.key", "command line: section.key" or, for a key
 * left at its default, "FILE:0: section.key" (the key named in a message). */
static const char *where(const ff_scene *s, const char *section,
                         const char *name, char *buf, size_t n)
{
    int ln = s->line[find_key(section, name)];
    if (ln > 0) snprintf(buf, n, "%s:%d: %s.%s", s->path, ln, section, name);
    else if (ln < 0) snprintf(buf, n, "command line: %s.%s", section, name);
    else snprintf(buf, n, "%s:0: %s.%s", s->path, section, name);
    return buf;
}

/* Where the other key of a cross-key rule came from, for the message:
 * "line L", "the command line" or "the default". */
static const char *origin(const ff_scene *s, const char *section,
                          const char *name, char *buf, size_t n)
{
    int ln = s->line[find_key(section, name)];
    if (ln > 0) snprintf(buf, n, "line %d", ln);
    else snprintf(buf, n, "%s", ln < 0 ? "the command line" : "the default");
    return buf;
}

/* The key to blame of two that together break a rule: the one given on
 * the command line (an -s override is the likely culprit), else a. */
static const char *culprit(const ff_scene *s, const char *a, const char *b)
{
    const char *da = strchr(a, '.'), *db = strchr(b, '.');
    char sa[32], sb[32];
    snprintf(sa, sizeof sa, "%.*s", (int)(da - a), a);
    snprintf(sb, sizeof sb, "%.*s", (int)(db - b), b);
    int la = s->line[find_key(sa, da + 1)], lb = s->line[find_key(sb, db + 1)];
    return lb < 0 && la >= 0 ? b : a;
}

/* The mesh size key to blame for too many nodes: h_edge or layer when it
 * came from the command line and h did not, else mesh.h. */
static const char *mesh_culprit(const ff_scene *s)
{
    if (s->line[find_key("mesh", "h")] < 0) return "mesh.h";
    if (s->line[find_key("mesh", "h_edge")] < 0) return "mesh.h_edge";
    if (s->line[find_key("mesh", "layer")] < 0) return "mesh.layer";
    return "mesh.h";
}

/* "FILE:LINE: section.key" of key "section.key" (where() of a joined name). */
static const char *where_key(const ff_scene *s, const char *key, char *buf,
                             size_t n)
{
    const char *dot = strchr(key, '.');
    char sec[32];
    snprintf(sec, sizeof sec, "%.*s", (int)(dot - key), key);
    return where(s, sec, dot + 1, buf, n);
}

const char *ff_scene_where(const ff_scene *s, const char *key, char *buf,
                           size_t n)
{
    return where_key(s, key, buf, n);
}

int ff_scene_steps_needed(const ff_scene *s, double t0, double *n)
{
    double left = s->t_end * (1 - 1e-12) - t0;
    /* a step of dt, the last one shortened to end on t_end: the loop of
     * ffsim stops once t >= t_end (1 - 1e-12) */
    *n = left > 0 ? ceil(left / s->dt * (1 - 1e-12)) : 0;
    return *n <= (double)s->steps_max;
}

/* FF_OK when a transient run from time t0 at step step0 reaches t_end in
 * at most time.steps_max steps (its counter included); else FF_EINPUT
 * naming time.dt, or time.steps_max when that came from the command line.
 * A steady run stops on its own counter: always FF_OK. */
static int check_reach(const ff_scene *s, double t0, long step0, ff_err *err)
{
    char w[600];
    double n;
    if (s->mode != FF_MODE_TRANSIENT) return FF_OK;
    ff_scene_steps_needed(s, t0, &n);
    if (step0 + n <= (double)s->steps_max) return FF_OK;
    return ff_err_set(err, FF_EINPUT, "%s: time.dt = %g needs %.3g steps to go "
                      "from t = %g to time.t_end = %g, more than time.steps_max "
                      "= %d%s%s: the run would stop short of t_end",
                      where_key(s, culprit(s, "time.dt", "time.steps_max"), w,
                                sizeof w), s->dt, n, t0, s->t_end, s->steps_max,
                      step0 ? " minus the " : "", step0 ? "steps already made" : "");
}

int ff_scene_check_reach(const ff_scene *s, double t0, long step0, ff_err *err)
{
    return check_reach(s, t0, step0, err);
}

/* FF_OK when the alpha = 0 rest state exists (ff_init.c: lambda F0 < 1,
 * the edge traction below the bulk modulus); else FF_EINPUT naming
 * model.F0 or model.lambda (the one from the command line). */
static int check_rest_state(const ff_scene *s, ff_err *err)
{
    char w[600];
    double lf = s->lambda * ff_scene_F0(s);
    if (s->edge == FF_EDGE_TENSION || lf < 1) return FF_OK;
    const char *key = s->line[find_key("model", "F0")]
                          ? culprit(s, "model.F0", "model.lambda")
                          : culprit(s, "model.nu", "model.lambda");
    if (s->edge == FF_EDGE_TRACTION)
        key = s->line[find_key("model", "F0")] ? "model.F0" : "model.nu";
    return ff_err_set(err, FF_EINPUT, "%s: lambda F0 = %g * %g = %g >= 1 "
                      "(model.edge = %s%s): the edge traction exceeds the bulk "
                      "modulus, no rest state", where_key(s, key, w, sizeof w),
                      s->lambda, ff_scene_F0(s), lf, edge_names[s->edge],
                      s->line[find_key("model", "F0")] ? "" : ", F0 = nu");
}

/* Cross-key rules and derived defaults, after everything is read.  Derived
 * values are recomputed from the keys given, so this may run again after
 * more overrides (a sweep checks every point this way). */
static int finish(ff_scene *s, ff_err *err)
{
    char w[600], o[64];
    for (int k = 0; k < NKEYS; k++)
        if (keys[k].required && !s->line[k])
            return ff_err_set(err, FF_EINPUT, "%s:0: %s.%s: required key "
                              "missing (%s)", s->path, keys[k].section,
                              keys[k].name, keys[k].doc);
    if (s->edge != FF_EDGE_TRACTION && fabs(s->alpha) > 1)
        return ff_err_set(err, FF_EINPUT, "%s: |alpha| = %g > 1 makes the "
                          "line tension negative on part of the edge "
                          "(model.edge = %s from %s)",
                          where(s, "model", "alpha", w, sizeof w),
                          fabs(s->alpha), edge_names[s->edge],
                          origin(s, "model", "edge", o, sizeof o));
    if (s->edge != FF_EDGE_MIXED && s->line[find_key("model", "lambda")])
        return ff_err_set(err, FF_EINPUT, "%s: only meaningful with "
                          "model.edge = mixed (model.edge = %s from %s)",
                          where(s, "model", "lambda", w, sizeof w),
                          edge_names[s->edge],
                          origin(s, "model", "edge", o, sizeof o));
    if (s->edge == FF_EDGE_TENSION) s->lambda = 0;
    if (s->edge == FF_EDGE_TRACTION) s->lambda = 1;
    if (s->edge == FF_EDGE_TENSION && s->line[find_key("model", "F0")])
        return ff_err_set(err, FF_EINPUT, "%s: a tension edge has no "
                          "traction (model.edge = tension from %s)",
                          where(s, "model", "F0", w, sizeof w),
                          origin(s, "model", "edge", o, sizeof o));
    /* the rest state solves q(R) = a R^{2p} + b R^{2p-1} - 1 = 0 with
     * b = (1 - lambda) nu (ff_init.c): for p < 1/2 and b > 0, q -> +inf
     * as R -> 0 and the rest radius is not unique, or does not exist */
    if (s->eos_exp < 0.5 && (1 - s->lambda) * s->nu > 0)
        return ff_err_set(err, FF_EINPUT, "%s: %g < 0.5 with a line tension "
                          "(nu = %g, lambda = %g): no unique rest state",
                          where(s, "model", "eos_exponent", w, sizeof w),
                          s->eos_exp, s->nu, s->lambda);
    if (s->friction == FF_FRICTION_PATTERNED && !(s->zeta * s->contrast <= 1e8))
        return ff_err_set(err, FF_EINPUT, "%s: %g makes the band's friction "
                          "model.zeta * contrast = %g (model.zeta from %s), "
                          "above the 1e8 the solver resolves",
                          where_key(s, culprit(s, "friction.contrast", "model.zeta"),
                                    w, sizeof w), s->contrast,
                          s->zeta * s->contrast, origin(s, "model", "zeta", o, sizeof o));
    /* from a saved state the restart checks (ff_restart.c) take its t */
    if (s->init != FF_INIT_FILE) FF_TRY(check_reach(s, 0.0, 0, err));
    FF_TRY(check_rest_state(s, err));
    if (!s->line[find_key("mesh", "h_edge")]) s->h_edge = s->h;
    if (!(s->h_edge > 0) || s->h_edge > s->h)
        return ff_err_set(err, FF_EINPUT, "%s: %g must lie in (0, mesh.h = "
                          "%g] (mesh.h from %s)",
                          where(s, "mesh", "h_edge", w, sizeof w), s->h_edge,
                          s->h, origin(s, "mesh", "h", o, sizeof o));
    return ff_scene_check_mesh_size(s, 1.0, err);
}

int ff_scene_check(ff_scene *s, ff_err *err)
{
    return finish(s, err);
}

const char *ff_scene_mesh_culprit(const ff_scene *s)
{
    return mesh_culprit(s);
}

int ff_scene_check_mesh_size(const ff_scene *s, double R, ff_err *err)
{
    char w[600], o[64];
    ff_gmsh_spec spec = {R, s->h, s->h_edge, s->layer, 6, s->mesh_seed,
                         s->mirror};
    double n = ff_gmsh_node_estimate(&spec);
    if (!(n <= s->max_nodes))
        return ff_err_set(err, FF_EINPUT, "%s: about %.3g nodes expected "
                          "(h = %g, h_edge = %g, layer = %g, radius %g), more "
                          "than mesh.max_nodes = %d (from %s): raise it to "
                          "mesh this finely", where_key(s, mesh_culprit(s), w, sizeof w),
                          n, s->h, s->h_edge, s->layer, R, s->max_nodes,
                          origin(s, "mesh", "max_nodes", o, sizeof o));
    return FF_OK;
}

int ff_scene_load(ff_scene *s, const char *path, char **overrides,
                  int n_overrides, ff_err *err)
{
    return ff_scene_load_with(s, path, overrides, n_overrides, NULL, NULL, err);
}

int ff_scene_load_with(ff_scene *s, const char *path, char **overrides,
                       int n_overrides, ff_scene_foreign foreign,
                       void *foreign_ctx, ff_err *err)
{
    memset(s, 0, sizeof *s);
    set_defaults(s);
    snprintf(s->path, sizeof s->path, "%s", path);

    parse_ctx c = {s, err, path, fopen(path, "r"), NULL, 0, 0, 0, foreign,
                   foreign_ctx};
    if (!c.f)
        return ff_err_set(err, FF_EINPUT, "%s:0: cannot open: %s", path,
                          strerror(errno));
    /* inih reads a line, then calls the handler for it, so c.line is the
     * line of the pair being handled; it goes on after a syntax error and
     * returns the first one's line. */
    int rc = ini_parse_stream(read_line, &c, on_pair, &c);
    int read_error = ferror(c.f);
    free(c.buf);
    fclose(c.f);
    if (rc > 0 && (!c.failed || rc < c.failed))
        return ff_err_set(err, FF_EINPUT, "%s:%d: syntax error", path, rc);
    if (c.failed) return FF_EINPUT;
    if (rc < 0 || read_error)
        return ff_err_set(err, FF_EINPUT, "%s:0: cannot read", path);

    for (int i = 0; i < n_overrides; i++)
        FF_TRY(ff_scene_set(s, overrides[i], err));

    FF_TRY(finish(s, err));
    s->text = slurp(path);
    if (!s->text) return ff_err_set(err, FF_ENOMEM, "%s: cannot keep text", path);
    return FF_OK;
}

int ff_scene_set(ff_scene *s, const char *assignment, ff_err *err)
{
    return ff_scene_set_at(s, assignment, "command line", 0, err);
}

int ff_scene_set_at(ff_scene *s, const char *assignment, const char *file,
                    int line, ff_err *err)
{
    char *buf = strdup(assignment), *eq, *dot;
    char where[600];
    int rc;
    if (line > 0) snprintf(where, sizeof where, "%s:%d", file, line);
    else snprintf(where, sizeof where, "%s", file);
    if (!buf) return ff_err_set(err, FF_ENOMEM, "%s: out of memory", where);
    eq = strchr(buf, '=');
    dot = strchr(buf, '.');
    if (!eq || !dot || dot > eq) {
        rc = ff_err_set(err, FF_EINPUT, "%s: '%.60s%s': expected "
                        "section.key=value", where, assignment,
                        strlen(assignment) > 60 ? "..." : "");
    } else {
        *eq = '\0';
        *dot = '\0';
        int k = find_key(buf, dot + 1);
        if (k < 0)
            rc = ff_err_set(err, FF_EINPUT, "%s: %.40s.%.60s: unknown key",
                            where, buf, dot + 1);
        else
            rc = assign(s, k, eq + 1, file, line, err);
    }
    free(buf);
    return rc;
}

int ff_scene_key_type(const char *key)
{
    const char *dot = strchr(key, '.');
    for (int k = 0; dot && k < NKEYS; k++)
        if (strlen(keys[k].section) == (size_t)(dot - key) &&
            !strncmp(keys[k].section, key, (size_t)(dot - key)) &&
            !strcmp(keys[k].name, dot + 1))
            return (int)keys[k].type;
    return -1;
}

int ff_scene_foreach(const ff_scene *s,
                     int (*fn)(const ff_key_view *k, void *ctx), void *ctx)
{
    for (int k = 0; k < NKEYS; k++) {
        const key_def *d = &keys[k];
        ff_key_view v = {d->section, d->name, d->doc, d->type, 0, 0, NULL,
                         s->line[k] != 0};
        if (d->type == FF_KEY_REAL) {
            v.real = *(const double *)((const char *)s + d->offset);
        } else {
            v.integer = *(const int *)((const char *)s + d->offset);
            v.real = v.integer;
            int cf = d->type == FF_KEY_CHOICE ? choice_file(d) : -1;
            if (cf >= 0 && v.integer == choice_files[cf].file_kind)
                v.str = (const char *)s + choice_files[cf].path_off;
            else if (d->type == FF_KEY_CHOICE)
                v.str = d->choices[v.integer];
        }
        FF_TRY(fn(&v, ctx));
    }
    return FF_OK;
}

void ff_scene_free(ff_scene *s)
{
    free(s->text);
    s->text = NULL;
}

int ff_scene_uses(const ff_scene *s, const char *key)
{
    static const char *const stick[] = {"friction.zeta_stick", "friction.zeta_slip",
                                        "friction.vstar", "friction.corner"};
    for (int k = 0; k < 4; k++)
        if (!strcmp(key, stick[k])) return s->friction == FF_FRICTION_STICKSLIP;
    if (!strcmp(key, "friction.contrast")) return s->friction == FF_FRICTION_PATTERNED;
    if (!strcmp(key, "friction.band") || !strcmp(key, "friction.transition"))
        return s->friction == FF_FRICTION_PATTERNED || s->friction == FF_FRICTION_PROPELLED;
    if (!strcmp(key, "friction.beta") || !strcmp(key, "friction.recover"))
        return s->friction == FF_FRICTION_PROPELLED;
    if (!strcmp(key, "model.lambda")) return s->edge == FF_EDGE_MIXED;
    return 1;
}
