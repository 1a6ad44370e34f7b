/* claims: the driver shared by the claims programs.  A claims file
 * (paper/claims_*.tsv) lists the paper's trends, one per line, seven tab-
 * separated fields: id, where in the paper, the claim, the quantity we
 * measure, tolerance, why that tolerance, status (CHECK: must pass;
 * DISAGREES: contradicted by a converged result, reported, not failed, but
 * failed if the claim holds again, so that the file cannot go stale), and
 * for DISAGREES an eighth field with the evidence.  The evaluator's pass
 * means "the paper's statement holds at full strength"; the figure's
 * program supplies one evaluator that knows every id of its file. */
#ifndef CLAIMS_H
#define CLAIMS_H

#include "panel.h"

/* Evaluate claim id with tolerance tol: set *measured and *pass; return 0,
 * or -1 for an id the evaluator does not know. */
typedef int (*claims_eval)(const char *id, double tol, double *measured,
                           int *pass);

/* Run every claim of the file; prints the table; returns the number of
 * failed CHECK claims, or -1 on a malformed file or unknown id. */
int claims_run(const char *tsv, claims_eval eval);

/* Interpolation of E (which = 0, in log) or V (1, linear) of curve c at
 * the parameter value z, log-spaced (logx) or linear; NAN outside. */
double claims_at(const curve *c, double z, int which, int logx);

/* Index of the curve named name in cs, exits with a message if absent. */
int claims_need(const curve *cs, int nc, const char *name, const char *file);

/* Unconverged points of curve c. */
int claims_unconverged(const curve *c);

/* Unconverged points of the curves cs[0 .. nc-1]. */
int claims_unconverged_all(const curve *cs, int nc);

/* Largest cluster-frame speed max_i |v_i - V e_y| of a snapshot. */
double claims_vc_max(const snapshot *s);

#endif
