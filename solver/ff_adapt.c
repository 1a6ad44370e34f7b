#include "ff_adapt.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_min.h>
#include <math.h>
#include <stdlib.h>

static double coord(const ff_adapt_opts *o, double x) { return o->log ? log10(x) : x; }
static double param(const ff_adapt_opts *o, double u) { return o->log ? pow(10.0, u) : u; }

void ff_adapt_order(const ff_adapt_curve *c, int *perm)
{
    for (int k = 0; k < c->n; k++) perm[k] = k;
    for (int a = 1; a < c->n; a++) /* insertion sort: n is small */
        for (int b = a; b > 0 && c->x[perm[b]] < c->x[perm[b - 1]]; b--) {
            int t = perm[b]; perm[b] = perm[b - 1]; perm[b - 1] = t;
        }
}

int ff_adapt_add(ff_adapt_curve *c, double x, int from, int org,
                 ff_adapt_solve f, void *ctx, ff_err *err)
{
    if (c->n >= FF_ADAPT_MAX)
        return ff_err_set(err, FF_EINPUT, "adaptive sweep: more than %d points",
                          FF_ADAPT_MAX);
    double V, E;
    int conv;
    FF_TRY(f(ctx, x, from, &V, &E, &conv, err));
    int k = c->n++;
    c->x[k] = x;
    c->V[k] = V;
    c->E[k] = E;
    c->conv[k] = conv && isfinite(V) && isfinite(E);
    c->origin[k] = org;
    return FF_OK;
}

/* a and b differ by more than r of the curve's ranges: of log10 E and of V
 * (max |V| over the curve's converged points) */
static int differ(const ff_adapt_curve *c, int a, int b, double r,
                  double range_lE, double range_V)
{
    return fabs(log10(c->E[b] / c->E[a])) > r * range_lE ||
           fabs(c->V[b] - c->V[a]) > r * range_V;
}

int ff_adapt_refine(ff_adapt_curve *c, const ff_adapt_opts *o, ff_adapt_solve f,
                    void *ctx, int *added, ff_err *err)
{
    int perm[FF_ADAPT_MAX];
    *added = 0;
    if (!(o->refine > 0)) return FF_OK;
    for (;;) {
        ff_adapt_order(c, perm);
        int split = -1;
        /* the widest pair (in u) that asks for a point */
        double widest = 0, lo = HUGE_VAL, hi = -HUGE_VAL, vmax = 0;
        for (int k = 0; k < c->n; k++)
            if (c->conv[k] && c->E[k] > 0) {
                lo = fmin(lo, log10(c->E[k]));
                hi = fmax(hi, log10(c->E[k]));
                vmax = fmax(vmax, fabs(c->V[k]));
            }
        for (int k = 0; k + 1 < c->n; k++) {
            int a = perm[k], b = perm[k + 1];
            double gap = coord(o, c->x[b]) - coord(o, c->x[a]);
            if (!c->conv[a] || !c->conv[b] || !(c->E[a] > 0 && c->E[b] > 0) ||
                gap <= 2 * o->min_step)
                continue;
            if (differ(c, a, b, o->refine, hi - lo, vmax) && gap > widest) {
                widest = gap;
                split = k;
            }
        }
        if (split < 0 || *added >= o->max_solves) return FF_OK;
        int a = perm[split], b = perm[split + 1];
        double u = 0.5 * (coord(o, c->x[a]) + coord(o, c->x[b]));
        FF_TRY(ff_adapt_add(c, param(o, u), a, FF_ADAPT_REFINED, f, ctx, err));
        (*added)++;
    }
}

/* ---- Brent's search ------------------------------------------------------ */

typedef struct {
    ff_adapt_curve *c;
    const ff_adapt_opts *o;
    ff_adapt_solve f;
    void *ctx;
    ff_err *err;
    int which;
    int rc;          /* first error of a solve, FF_OK while none        */
    int failed;      /* a search point did not converge                 */
    int evaluations;
    double worst;    /* a finite value above both bracket ends          */
} search_ctx;

static double merit(const ff_adapt_curve *c, int k, int which)
{
    return -log(which ? fabs(c->V[k]) : c->E[k]);
}

/* gsl_function: -log E (or -log |V|) at u, a new point continued from the
 * converged point nearest in u.  A failed or unconverged solve returns a
 * value above the bracket ends and stops the search (flags set). */
static double search_f(double u, void *p)
{
    search_ctx *s = p;
    ff_adapt_curve *c = s->c;
    if (s->rc || s->failed) return s->worst;
    int near = -1;
    double best = HUGE_VAL;
    for (int k = 0; k < c->n; k++) {
        double d = fabs(coord(s->o, c->x[k]) - u);
        if (c->conv[k] && d < best) { best = d; near = k; }
    }
    s->rc = ff_adapt_add(c, param(s->o, u), near, FF_ADAPT_SEARCH, s->f, s->ctx, s->err);
    s->evaluations++;
    if (s->rc || !c->conv[c->n - 1] ||
        (s->which ? c->V[c->n - 1] == 0 : !(c->E[c->n - 1] > 0))) {
        s->failed = 1;
        return s->worst;
    }
    return merit(c, c->n - 1, s->which);
}

int ff_adapt_maximum(ff_adapt_curve *c, int which, const ff_adapt_opts *o,
                     ff_adapt_solve f, void *ctx, ff_adapt_max *m, ff_err *err)
{
    int perm[FF_ADAPT_MAX];
    *m = (ff_adapt_max){0, -1, NAN, NAN, NAN, NAN, 0, 0};
    ff_adapt_order(c, perm);
    /* converged points in order; the interior maximum of largest value */
    int q[FF_ADAPT_MAX], nq = 0;
    for (int k = 0; k < c->n; k++)
        if (c->conv[perm[k]] && (which ? c->V[perm[k]] != 0 : c->E[perm[k]] > 0))
            q[nq++] = perm[k];
    int j = -1;
    for (int k = 1; k + 1 < nq; k++) {
        double mk = merit(c, q[k], which);
        if (mk < merit(c, q[k - 1], which) && mk < merit(c, q[k + 1], which) &&
            (j < 0 || mk < merit(c, q[j], which)))
            j = k;
    }
    if (j < 0) return FF_OK;
    int lo = q[j - 1], mid = q[j], hi = q[j + 1];
    search_ctx s = {c, o, f, ctx, err, which, FF_OK, 0, 0,
                    fmax(merit(c, lo, which), merit(c, hi, which)) + 1.0};
    gsl_function F = {search_f, &s};
    gsl_min_fminimizer *mz = gsl_min_fminimizer_alloc(gsl_min_fminimizer_brent);
    if (!mz) return ff_err_set(err, FF_ENOMEM, "adaptive sweep: out of memory");
    /* the values at the three points are known: no solve to start */
    int st = gsl_min_fminimizer_set_with_values(
        mz, &F, coord(o, c->x[mid]), merit(c, mid, which), coord(o, c->x[lo]),
        merit(c, lo, which), coord(o, c->x[hi]), merit(c, hi, which));
    if (st) {
        gsl_min_fminimizer_free(mz);
        return ff_err_set(err, FF_ENUM, "adaptive sweep: bracket rejected by "
                          "gsl_min (%s)", gsl_strerror(st));
    }
    double a = coord(o, c->x[lo]), b = coord(o, c->x[hi]);
    while (b - a > o->xtol && s.evaluations < o->max_solves) {
        st = gsl_min_fminimizer_iterate(mz);
        if (s.rc || s.failed || st) break;
        a = gsl_min_fminimizer_x_lower(mz);
        b = gsl_min_fminimizer_x_upper(mz);
    }
    gsl_min_fminimizer_free(mz);
    if (s.rc) return s.rc;
    /* the best converged point inside the final bracket */
    int k_best = mid;
    for (int k = 0; k < c->n; k++) {
        double u = coord(o, c->x[k]);
        if (c->conv[k] && u >= a && u <= b && (which ? c->V[k] != 0 : c->E[k] > 0) &&
            merit(c, k, which) < merit(c, k_best, which))
            k_best = k;
    }
    m->found = 1;
    m->index = k_best;
    m->x = c->x[k_best];
    m->x_lo = param(o, a);
    m->x_hi = param(o, b);
    m->value = which ? fabs(c->V[k_best]) : c->E[k_best];
    m->evaluations = s.evaluations;
    m->converged = !s.failed && !st && b - a <= o->xtol;
    return FF_OK;
}
