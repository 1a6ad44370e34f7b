/* ff_scene: scene files.  One table lists every key; inih tokenises the file
 * and this module types, range-checks and records each value. */
#include "ff_scene.h"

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
static const char *const friction_names[] = {"uniform", "density",
                                             "stickslip", "patterned",
                                             "propelled", NULL};
static const char *const init_names[] = {"rest", "reference", NULL};
static const char *const mode_names[] = {"transient", "steady", NULL};
static const char *const solver_names[] = {"coupled", "spd", NULL};

#define OFF(f) offsetof(ff_scene, f)
#define INF HUGE_VAL

static const key_def keys[] = {
    {"model", "nu", FF_KEY_REAL, OFF(nu), 1, 0, 0, INF, 0, 0, NULL,
     "mean line tension gamma0/(k R0)"},
    {"model", "alpha", FF_KEY_REAL, OFF(alpha), 1, 0, -INF, INF, 0, 0, NULL,
     "line-tension gradient; |alpha| <= 1 keeps gamma >= 0"},
    {"model", "zeta", FF_KEY_REAL, OFF(zeta), 1, 0, 0, INF, 1, 0, NULL,
     "friction R0^2 eta/mu"},
    {"model", "edge", FF_KEY_CHOICE, OFF(edge), 0, FF_EDGE_TENSION, 0, 0, 0, 0,
     edge_names, "edge condition: tension, traction or mixed"},
    {"model", "lambda", FF_KEY_REAL, OFF(lambda), 0, 0, 0, 1, 0, 0, NULL,
     "weight of the traction edge: (1-lambda) tension + lambda traction"},
    {"model", "F0", FF_KEY_REAL, OFF(F0), 0, -1, -INF, INF, 0, 0, NULL,
     "mean edge traction F0/k; default (-1) means nu, i.e. F0 = gamma0/R0"},
    {"model", "eos_exponent", FF_KEY_REAL, OFF(eos_exp), 0, 1.5, 0, INF, 1, 0,
     NULL, "p in g(rho) = 1 - rho^p: 1.5 (g, default) or 2 (g2)"},
    {"model", "friction", FF_KEY_CHOICE, OFF(friction), 0, FF_FRICTION_UNIFORM,
     0, 0, 0, 0, friction_names, "friction law: uniform (-eta v), density (-eta rho v), "
     "stickslip (bilinear in |v|, [friction] zeta_stick, zeta_slip, vstar, "
     "corner) or patterned (eta_p in a band along the edge, eta_i = zeta "
     "inside, [friction] contrast, band, transition) or propelled "
     "(-eta (v - v0), v0 = -beta grad rho outside the band, [friction] beta, "
     "band, transition, recover)"},
    {"friction", "zeta_stick", FF_KEY_REAL, OFF(zeta_stick), 0, 100, 0, INF, 1,
     0, NULL, "stick-slip: slope R0^2 eta1/mu of |f| below (1-corner) v*"},
    {"friction", "zeta_slip", FF_KEY_REAL, OFF(zeta_slip), 0, 0.01, 0, INF, 1,
     0, NULL, "stick-slip: slope R0^2 eta2/mu of |f| above v*"},
    {"friction", "vstar", FF_KEY_REAL, OFF(vstar), 0, 1e-3, 0, INF, 1, 0, NULL,
     "stick-slip: threshold speed v*/(R0 k/mu)"},
    {"friction", "corner", FF_KEY_REAL, OFF(corner), 0, 0.1, 0, 1, 1, 0, NULL,
     "stick-slip: the slope goes from eta1 to eta2 on [(1-corner) v*, v*] "
     "(cubic smoothstep of the slope: |f| is C2)"},
    {"friction", "contrast", FF_KEY_REAL, OFF(contrast), 0, 1, 0, INF, 1, 0,
     NULL, "patterned: eta_p/eta_i, the band's friction over the interior's"},
    {"friction", "band", FF_KEY_REAL, OFF(band), 0, 0.1, 0, 1, 1, 0, NULL,
     "patterned: width of the peripheral band (distance to the current "
     "edge, units of R0) where the friction is eta_p"},
    {"friction", "transition", FF_KEY_REAL, OFF(transition), 0, 0.04, 0, 1, 1,
     0, NULL, "patterned: width over which eta steps from eta_p to eta_i "
     "(cubic smoothstep centred on the band's inner boundary); propelled: "
     "the same step switches v0 off in the band"},
    {"friction", "beta", FF_KEY_REAL, OFF(beta), 0, 0, 0, INF, 0, 0, NULL,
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
    {"mesh", "seed", FF_KEY_INT, OFF(mesh_seed), 0, 1, 0, 1e9, 0, 0, NULL,
     "gmsh random seed"},
    {"mesh", "mirror", FF_KEY_INT, OFF(mirror), 0, 1, 0, 1, 0, 0, NULL,
     "1: mesh the half x >= 0 and reflect it, so the mesh is exactly mirror-"
     "symmetric like every scene and V_x measures only roundoff or an "
     "instability; 0: mesh the whole disk"},
    {"time", "dt", FF_KEY_REAL, OFF(dt), 1, 0, 0, INF, 1, 0, NULL,
     "time step (units of mu/k)"},
    {"time", "t_end", FF_KEY_REAL, OFF(t_end), 1, 0, 0, INF, 0, 0, NULL,
     "end time"},
    {"time", "steps_max", FF_KEY_INT, OFF(steps_max), 0, 1000000, 1, 1e9, 0, 0,
     NULL, "maximum number of steps"},
    {"time", "redistribution", FF_KEY_REAL, OFF(redist), 0, 1, 0, 1, 0, 0, NULL,
     "fraction of the arc-length imbalance of edge nodes removed per step"},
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
     "first pseudo-time step"},
    {"steady", "dt_max", FF_KEY_REAL, OFF(st_dt_max), 0, 1e6, 0, INF, 1, 0, NULL,
     "largest pseudo-time step"},
    {"steady", "dt_min", FF_KEY_REAL, OFF(st_dt_min), 0, 1e-6, 0, INF, 1, 0, NULL,
     "a point fails when rejections push dt below this"},
    {"steady", "growth", FF_KEY_REAL, OFF(st_growth), 0, 2, 1, 100, 0, 0, NULL,
     "dt factor after an accepted step"},
    {"steady", "shrink", FF_KEY_REAL, OFF(st_shrink), 0, 0.25, 0, 1, 1, 1, NULL,
     "dt factor after a rejected step"},
    {"steady", "tol_rho", FF_KEY_REAL, OFF(st_tol_rho), 0, 1e-8, 0, INF, 1, 0,
     NULL, "max |d rho/dt| / mean rho at convergence"},
    {"steady", "tol_shape", FF_KEY_REAL, OFF(st_tol_shape), 0, 1e-8, 0, INF, 1,
     0, NULL, "max normal edge speed in the cluster frame / radius"},
    {"steady", "tol_V", FF_KEY_REAL, OFF(st_tol_V), 0, 1e-8, 0, INF, 1, 0, NULL,
     "|dV/dt| / |V| at convergence"},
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

typedef struct {
    ff_scene *s;
    ff_err *err;
    const char *file;
    const int *line; /* current line, counted by the reader */
    int failed;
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

    char *end = NULL;
    double x = strtod(value, &end);
    while (end && (*end == ' ' || *end == '\t')) end++;
    if (end == value || !end || *end != '\0' || !isfinite(x))
        return ff_err_set(err, FF_EINPUT, "%s: '%s' is not a finite number",
                          where, value);
    if (d->type == FF_KEY_INT && x != floor(x))
        return ff_err_set(err, FF_EINPUT, "%s: '%s' is not an integer", where,
                          value);
    int below = d->lo_open ? !(x > d->lo) : !(x >= d->lo);
    int above = d->hi_open ? !(x < d->hi) : !(x <= d->hi);
    if (below || above)
        return ff_err_set(err, FF_EINPUT, "%s: %g is outside %s%g, %g%s",
                          where, x, d->lo_open ? "(" : "[", d->lo, d->hi,
                          d->hi_open ? ")" : "]");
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
    if (c->failed) return 0;
    if (c->foreign && !is_scene_section(section)) {
        if (c->foreign(c->foreign_ctx, section, name, value, c->file, *c->line,
                       c->err)) {
            c->failed = 1;
            return 0;
        }
        return 1;
    }
    int k = find_key(section, name);
    if (k < 0) {
        ff_err_set(c->err, FF_EINPUT, "%s:%d: %s.%s: unknown key", c->file,
                   *c->line, section, name);
        c->failed = 1;
        return 0;
    }
    if (c->s->line[k]) {
        ff_err_set(c->err, FF_EINPUT, "%s:%d: %s.%s: given twice (first on "
                   "line %d)", c->file, *c->line, section, name, c->s->line[k]);
        c->failed = 1;
        return 0;
    }
    if (assign(c->s, k, value, c->file, *c->line, c->err)) {
        c->failed = 1;
        return 0;
    }
    return 1;
}

/* inih reader that counts lines, so the handler knows where it is. */
typedef struct {
    FILE *f;
    int *line;
} line_reader;

static char *read_line(char *str, int num, void *stream)
{
    line_reader *r = stream;
    char *p = fgets(str, num, r->f);
    if (p) (*r->line)++;
    return p;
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

/* Cross-key rules and derived defaults, checked after everything is read. */
static const char *where(const ff_scene *s, const char *section,
                         const char *name, char *buf, size_t n)
{
    int ln = s->line[find_key(section, name)];
    if (ln > 0) snprintf(buf, n, "%s:%d: %s.%s", s->path, ln, section, name);
    else if (ln < 0) snprintf(buf, n, "command line: %s.%s", section, name);
    else snprintf(buf, n, "%s:0: %s.%s", s->path, section, name);
    return buf;
}

static int finish(ff_scene *s, ff_err *err)
{
    char w[600];
    if (s->edge != FF_EDGE_TRACTION && fabs(s->alpha) > 1)
        return ff_err_set(err, FF_EINPUT, "%s: |alpha| = %g > 1 makes the "
                          "line tension negative on part of the edge",
                          where(s, "model", "alpha", w, sizeof w),
                          fabs(s->alpha));
    if (s->edge == FF_EDGE_TENSION) s->lambda = 0;
    if (s->edge == FF_EDGE_TRACTION) s->lambda = 1;
    if (s->edge != FF_EDGE_MIXED && s->line[find_key("model", "lambda")])
        return ff_err_set(err, FF_EINPUT, "%s: only meaningful with "
                          "model.edge = mixed",
                          where(s, "model", "lambda", w, sizeof w));
    if (s->edge == FF_EDGE_TENSION && s->line[find_key("model", "F0")])
        return ff_err_set(err, FF_EINPUT, "%s: a tension edge has no "
                          "traction", where(s, "model", "F0", w, sizeof w));
    if (s->h_edge == -1 && !s->line[find_key("mesh", "h_edge")])
        s->h_edge = s->h;
    if (!(s->h_edge > 0) || s->h_edge > s->h)
        return ff_err_set(err, FF_EINPUT, "%s: %g must lie in (0, mesh.h = "
                          "%g]", where(s, "mesh", "h_edge", w, sizeof w),
                          s->h_edge, s->h);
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

    FILE *f = fopen(path, "r");
    if (!f) return ff_err_set(err, FF_EINPUT, "%s:0: cannot open", path);
    int line = 0;
    line_reader r = {f, &line};
    /* inih reads a line, then calls the handler for it, so `line` is the
     * line of the pair being handled. */
    parse_ctx c = {s, err, path, &line, 0, foreign, foreign_ctx};
    int rc = ini_parse_stream(read_line, &r, on_pair, &c);
    fclose(f);
    if (c.failed) return FF_EINPUT;
    if (rc > 0)
        return ff_err_set(err, FF_EINPUT, "%s:%d: syntax error", path, rc);
    if (rc < 0) return ff_err_set(err, FF_EINPUT, "%s:0: cannot read", path);

    for (int i = 0; i < n_overrides; i++)
        FF_TRY(ff_scene_set(s, overrides[i], err));

    for (int k = 0; k < NKEYS; k++)
        if (keys[k].required && !s->line[k])
            return ff_err_set(err, FF_EINPUT, "%s:0: %s.%s: required key "
                              "missing (%s)", path, keys[k].section,
                              keys[k].name, keys[k].doc);
    FF_TRY(finish(s, err));
    s->text = slurp(path);
    if (!s->text) return ff_err_set(err, FF_ENOMEM, "%s: cannot keep text", path);
    return FF_OK;
}

int ff_scene_set(ff_scene *s, const char *assignment, ff_err *err)
{
    char buf[256];
    snprintf(buf, sizeof buf, "%s", assignment);
    char *eq = strchr(buf, '='), *dot = strchr(buf, '.');
    if (!eq || !dot || dot > eq)
        return ff_err_set(err, FF_EINPUT, "command line: '%s': expected "
                          "section.key=value", assignment);
    *eq = '\0';
    *dot = '\0';
    int k = find_key(buf, dot + 1);
    if (k < 0)
        return ff_err_set(err, FF_EINPUT, "command line: %s.%s: unknown key",
                          buf, dot + 1);
    return assign(s, k, eq + 1, "command line", 0, err);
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
