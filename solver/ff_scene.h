/* ff_scene: a scene is every parameter of one simulation, read from an INI
 * file (parsed with inih) and optionally overridden on the command line.
 *
 * Every key the program understands is listed once, in the table in
 * ff_scene.c, with its section, type, default, admissible range and a one-
 * line meaning.  Validation, the defaults actually used and the HDF5
 * attributes are all generated from that table. */
#ifndef FF_SCENE_H
#define FF_SCENE_H

#include "ff_err.h"

#include <stddef.h>

typedef enum { FF_EDGE_TENSION, FF_EDGE_TRACTION, FF_EDGE_MIXED } ff_edge_kind;
/* L_y of the activity profile f = 2 alpha (y - Yc) / L_y */
typedef enum { FF_EXTENT_SPAN, FF_EXTENT_SYMMETRIC } ff_extent_kind;
typedef enum {
    FF_FRICTION_UNIFORM,
    FF_FRICTION_DENSITY,
    FF_FRICTION_STICKSLIP,
    FF_FRICTION_PATTERNED,
    FF_FRICTION_PROPELLED
} ff_friction_kind;
/* FF_INIT_FILE: time.init names a saved state (init_file, ff_state.h) */
typedef enum { FF_INIT_REST, FF_INIT_REFERENCE, FF_INIT_FILE } ff_init_kind;
typedef enum { FF_MODE_TRANSIENT, FF_MODE_STEADY } ff_mode_kind;
typedef enum { FF_SOLVER_COUPLED, FF_SOLVER_SPD } ff_solver_kind;
/* pseudo-time step control of the steady driver (ff_steady.c) */
typedef enum { FF_CONTROL_FIXED, FF_CONTROL_SER } ff_control_kind;
/* mesh of the density flux in the steady driver's steps (ff_steady.c) */
typedef enum { FF_FLUX_NEW, FF_FLUX_MID } ff_flux_kind;
/* steady solver (ff_steady.c): pseudo-time, Newton on the steady
 * equations, or auto (Newton from a warm start, pseudo-time otherwise and
 * as its fallback) */
typedef enum { FF_STEADY_PSEUDO, FF_STEADY_NEWTON, FF_STEADY_AUTO } ff_steady_kind;

typedef struct {
    /* [model] -- dimensionless: R0 = k = mu = rho0 = 1 */
    double nu;        /* gamma0 / (k R0), mean line tension               */
    double alpha;     /* tension gradient                                  */
    double zeta;      /* R0^2 eta / mu, friction                           */
    double lambda;    /* weight of the traction edge in a mixed edge       */
    double F0;        /* mean peripheral traction F0 / k (mixed: = nu)     */
    double eos_exp;   /* exponent p of g(rho) = 1 - rho^p                  */
    ff_edge_kind edge;
    ff_extent_kind extent;
    ff_friction_kind friction;
    /* [friction] -- parameters of the non-uniform laws */
    double zeta_stick; /* stick-slip: R0^2 eta1/mu below the threshold     */
    double zeta_slip;  /* stick-slip: R0^2 eta2/mu above the threshold     */
    double vstar;      /* stick-slip: threshold speed, units of R0 k/mu      */
    double corner;     /* stick-slip: the slope changes on [(1-c)v*, v*]    */
    double contrast;   /* patterned: eta_p/eta_i (eta_i = model.zeta)       */
    double band;       /* patterned: width of the peripheral band / R0     */
    double transition; /* patterned: width of the smooth step / R0         */
    double beta;       /* propelled: v0 = -beta grad rho in the interior   */
    int recover;       /* propelled: 1 recovered nodal grad rho, 0 element */
    /* [mesh] */
    double h;         /* bulk element size                                 */
    double h_edge;    /* element size at the edge                          */
    double layer;     /* width of the refined edge layer                   */
    int mesh_seed;    /* gmsh random seed                                  */
    int mirror;       /* 1: mesh mirror-symmetric about x = 0              */
    int max_nodes;    /* refuse a mesh expected to have more nodes         */
    double max_memory; /* refuse a run expected to need more MB           */
    /* [time] */
    double dt;        /* time step                                         */
    double t_end;     /* end time                                          */
    int steps_max;    /* hard cap on the number of steps                   */
    double redist;    /* tangential redistribution rate of edge nodes      */
    double cip;       /* gamma of the density step's CIP term (0: none)  */
    double implicit;  /* theta: weight of pressure and tension responses
                         in the step's iteration matrix                   */
    double tol_step;  /* relative velocity change ending a step's iteration */
    double v_floor;   /* absolute velocity change counted as converged      */
    int iter_max;     /* iterations allowed per step                        */
    int anderson;     /* Anderson acceleration depth (0: plain iteration)   */
    ff_init_kind init;
    char init_file[600]; /* time.init = FILE.h5[:/GROUP] (FF_INIT_FILE)    */
    ff_mode_kind mode;
    ff_solver_kind solver;
    int refactor;     /* coupled: refactorise J every this many iterations  */
    /* [steady] -- pseudo-transient continuation (ff_steady.c) */
    double st_dt0, st_dt0_continue, st_predictor_max, st_dt_max, st_dt_min, st_growth, st_shrink;
    ff_control_kind st_control;
    ff_flux_kind st_flux;
    ff_steady_kind st_method;
    int st_newton_max;  /* Newton iterations allowed (steady.newton_max)   */
    int stab_modes;     /* eigenvalues per steady state (stability.modes)  */
    double stab_shift;  /* shift of the shift-invert (stability.shift)     */
    double st_tol_rho, st_tol_shape, st_tol_V, st_V_floor, st_rate_time;
    int st_steps_max;
    /* [output] */
    int series_every; /* write a time-series row every this many steps     */
    int snapshot_every; /* write the fields as /frames/frame_KKKK every this
                           many steps of a transient run (0: never)        */
    int checkpoint_every;   /* checkpoint file every this many steps (0: by
                               wall time only)                             */
    double checkpoint_wall; /* ... and at least every this many seconds of
                               wall time (0: by steps only)                */

    /* bookkeeping */
    char path[512];   /* scene file it was read from                        */
    char *text;       /* the scene file verbatim (owned)                    */
    int line[96];     /* line of table key k in path; -1: command line;
                         0: not given (default used)                     */
} ff_scene;

/* Kinds of values in the key table. */
typedef enum { FF_KEY_REAL, FF_KEY_INT, FF_KEY_CHOICE } ff_key_type;

/* A key as seen by ff_scene_foreach: its section, name, type, current value
 * (real and int value both filled; for a choice, int is the index and str
 * the name), whether it came from the file or is a default. */
typedef struct {
    const char *section;
    const char *name;
    const char *doc;
    ff_key_type type;
    double real;
    int integer;
    const char *str;
    int given;
} ff_key_view;

/* Fill s with defaults, then read path; overrides are "section.key=value"
 * strings applied after the file.  On failure err->msg reads
 * "FILE:LINE: key: what is wrong" (LINE 0 for a missing key, "command line"
 * as FILE for an override) and FF_EINPUT is returned. */
int ff_scene_load(ff_scene *s, const char *path, char **overrides,
                  int n_overrides, ff_err *err);

/* Handler for keys of sections the scene does not own (a sweep file's
 * [sweep] and [curve ...]); returns 0 or fills err ("file:line: ...") and
 * returns FF_EINPUT. */
typedef int (*ff_scene_foreign)(void *ctx, const char *section,
                                const char *name, const char *value,
                                const char *file, int line, ff_err *err);

/* ff_scene_load, handing keys of other sections to foreign. */
int ff_scene_load_with(ff_scene *s, const char *path, char **overrides,
                       int n_overrides, ff_scene_foreign foreign,
                       void *foreign_ctx, ff_err *err);

/* Apply one "section.key=value" override after loading, as given on the
 * command line.  Checks the key's own range only: call ff_scene_check
 * after the last override. */
int ff_scene_set(ff_scene *s, const char *assignment, ff_err *err);

/* ff_scene_set for an assignment read from line `line` of file `file`
 * (the scene's own file, e.g. a sweep's [curve] override); line 0 means
 * the command line and file is then printed as the origin. */
int ff_scene_set_at(ff_scene *s, const char *assignment, const char *file,
                    int line, ff_err *err);

/* The checks ff_scene_load makes after reading: required keys, cross-key
 * rules (|alpha| <= 1 unless traction, lambda only with a mixed edge, F0
 * not with a tension edge, 0 < h_edge <= h) and derived defaults (h_edge,
 * lambda).  Repeatable: run it after every set of overrides. */
int ff_scene_check(ff_scene *s, ff_err *err);

/* FF_EINPUT, naming mesh.h, when the disk of radius R meshed with the
 * scene's sizes is expected (ff_gmsh_node_estimate) to have more than
 * mesh.max_nodes nodes: gmsh's memory grows without bound and a failed
 * allocation aborts the program.  ff_scene_check runs it with R = 1. */
int ff_scene_check_mesh_size(const ff_scene *s, double R, ff_err *err);

/* The steps a transient run needs from time t0 to time.t_end (*n); 1 when
 * that is at most time.steps_max, 0 otherwise. */
int ff_scene_steps_needed(const ff_scene *s, double t0, double *n);

/* FF_EINPUT, naming FILE:LINE: time.dt (time.steps_max when that is the
 * command line's), when a transient run from t0 at step counter step0
 * cannot reach time.t_end within time.steps_max steps; ff_scene_check runs
 * it with t0 = 0, step0 = 0, a restart with the saved t and step. */
int ff_scene_check_reach(const ff_scene *s, double t0, long step0, ff_err *err);

/* "FILE:LINE: section.key" for key "section.key" ("command line:
 * section.key" for an override, LINE 0 for a default) into buf. */
const char *ff_scene_where(const ff_scene *s, const char *key, char *buf,
                           size_t n);

/* The mesh key to blame for a mesh too large: mesh.h, or mesh.h_edge or
 * mesh.layer when that came from the command line and mesh.h did not. */
const char *ff_scene_mesh_culprit(const ff_scene *s);

/* Parse a decimal number (sign, digits, point, exponent; blanks around).
 * Returns NULL, or why not ("is not a finite number", "underflows ...",
 * "overflows ...") to follow the quoted text in a message.  Hex, inf, nan
 * and results that are not normal doubles (other than 0) are refused. */
const char *ff_parse_real(const char *text, double *x);

/* The type of key "section.key", or -1 when the table has no such key. */
int ff_scene_key_type(const char *key);

/* Call fn for every key of the table, in table order. */
int ff_scene_foreach(const ff_scene *s,
                     int (*fn)(const ff_key_view *k, void *ctx), void *ctx);

void ff_scene_free(ff_scene *s);

/* The mean edge traction F0/k in use: model.F0 if given, else nu
 * (F0 = gamma0/R0), so a curve that overrides nu moves F0 with it. */
double ff_scene_F0(const ff_scene *s);

/* 0 when the scene's result cannot depend on key ("section.key"): a
 * friction law's parameter under another law, lambda without a mixed
 * edge; 1 otherwise (also for keys it does not know). */
int ff_scene_uses(const ff_scene *s, const char *key);

#endif
