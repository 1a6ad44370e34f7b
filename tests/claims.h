/* claims: the driver shared by the claims programs.  A claims file
 * (paper/claims_*.tsv) lists the paper's trends, one per line, seven tab-
 * separated fields: id, where in the paper, the claim, the quantity we
 * measure, tolerance, why that tolerance, status (CHECK: must pass;
 * DISAGREES: contradicted by a converged result, reported, not failed, but
 * failed if the claim holds again, so that the file cannot go stale), and
 * for DISAGREES an eighth field with the evidence.  The evaluator's pass
 * means "the paper's statement holds at full strength"; the figure's
 * program supplies one evaluator that knows every id of its file, and its
 * data (panels, snapshots, curve indices) as the evaluator's context.
 * The programs link the library (build/libff.a) for its mesh geometry. */
#ifndef CLAIMS_H
#define CLAIMS_H

#include "ff_mesh.h"
#include "panel.h"

/* Evaluate claim id with tolerance tol on the program's data ctx (passed
 * through claims_run, as gsl_function passes params): set *measured and
 * *pass; return 0, or -1 for an id the evaluator does not know. */
typedef int (*claims_eval)(const char *id, double tol, double *measured,
                           int *pass, void *ctx);

/* Run every claim of the file; prints the table; returns the number of
 * failed CHECK claims, or -1 on a malformed file or unknown id. */
int claims_run(const char *tsv, claims_eval eval, void *ctx);

/* A panel file opened for the claims, with its curves. */
typedef struct {
    const char *file;
    hid_t f;
    int nc;
    curve cs[MAXC];
} claims_panel;

/* The program's set-up: argc must be nargs, else "usage: USAGE" on stderr
 * and exit status 2. */
void claims_args(int argc, int nargs, const char *usage);

/* Open file (exits with a message if it cannot) and read its curves. */
void claims_open(claims_panel *p, const char *file);
void claims_close(claims_panel *p);

/* The zeta series of Fig. 3: the indices of curves z0.1, z1 and z10 into
 * k; curve z1 must have two snapshots, else "PROG: FILE: curve z1 needs
 * WHAT" on stderr and exit status 1. */
void claims_zeta_series(const claims_panel *p, int k[3], const char *prog,
                        const char *what);

/* The end of every program: run the claims of tsv on ctx, print "U
 * unconverged points[WHERE]; F claim(s) failed" and return the exit
 * status, 1 if a CHECK claim failed (or the file is bad) or U > 0. */
int claims_finish(const char *tsv, claims_eval eval, void *ctx,
                  int unconverged, const char *where);

/* Interpolation of E (which = 0, in log) or V (1, linear) of curve c at
 * the parameter value z, log-spaced (logx) or linear; NAN outside. */
double claims_at(const curve *c, double z, int which, int logx);

/* Slope of log E over log z between z0 and z1 (log interpolation). */
double claims_slope(const curve *c, double z0, double z1);

/* Index of the curve named name in cs, exits with a message if absent. */
int claims_need(const curve *cs, int nc, const char *name, const char *file);

/* The indices of the curves names[0 .. n-1] of p into k (claims_need). */
void claims_need_all(const claims_panel *p, int n, const char *const *names, int *k);

/* Unconverged points of curve c. */
int claims_unconverged(const curve *c);

/* Unconverged points of the curves cs[0 .. nc-1]. */
int claims_unconverged_all(const curve *cs, int nc);

/* Largest cluster-frame speed max_i |v_i - V e_y| of a snapshot. */
double claims_vc_max(const snapshot *s);

/* The snapshot's triangulation as a mesh for the geometry layer
 * (ff_geom.h): x, tri and bnd are the snapshot's, bpos is allocated
 * (exits if it cannot be); claims_mesh_free releases it. */
ff_mesh claims_mesh(const snapshot *s);
void claims_mesh_free(ff_mesh *m);

#endif
