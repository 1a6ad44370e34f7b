#include "ff_sweep.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Parse a blank-separated list of decimal numbers (ff_parse_real) into a[]
 * (at most n). */
static int number_list(const char *text, double *a, int n, int *count)
{
    char buf[2048];
    if (snprintf(buf, sizeof buf, "%s", text) >= (int)sizeof buf) return -1;
    *count = 0;
    for (char *tok = strtok(buf, " \t,"); tok; tok = strtok(NULL, " \t,")) {
        double x;
        if (ff_parse_real(tok, &x) || *count >= n) return -1;
        a[(*count)++] = x;
    }
    return *count > 0 ? 0 : -1;
}

/* Copy value into dst[n]; FF_EINPUT naming file:line and what when it does
 * not fit (nothing is ever cut silently). */
static int copy_field(char *dst, size_t n, const char *value, const char *file,
                      int line, const char *what, ff_err *err)
{
    if (snprintf(dst, n, "%s", value) >= (int)n)
        return ff_err_set(err, FF_EINPUT, "%s:%d: %s: longer than %zu bytes",
                          file, line, what, n - 1);
    return FF_OK;
}

/* Keys of [sweep] and [curve ...] seen so far, for "given twice". */
#define SEEN_MAX (FF_SWEEP_MAX_CURVES * (FF_SWEEP_MAX_OVER + 2) + 8)
typedef struct {
    char key[200]; /* "section\nname" */
    int line;
} seen_key;

typedef struct {
    ff_sweep *w;
    int have_values;
    seen_key *seen; /* SEEN_MAX entries */
    int n_seen;
} sweep_ctx;

/* FF_EINPUT if section.name was given before (a repeated [curve] key would
 * silently replace or add to the first). */
static int once(sweep_ctx *c, const char *section, const char *name,
                const char *file, int line, ff_err *err)
{
    char key[200];
    snprintf(key, sizeof key, "%s\n%s", section, name);
    for (int k = 0; k < c->n_seen; k++)
        if (!strcmp(c->seen[k].key, key))
            return ff_err_set(err, FF_EINPUT, "%s:%d: %s.%s: given twice (first "
                              "on line %d)", file, line, section, name,
                              c->seen[k].line);
    if (c->n_seen == SEEN_MAX)
        return ff_err_set(err, FF_EINPUT, "%s:%d: too many keys", file, line);
    snprintf(c->seen[c->n_seen].key, sizeof c->seen[0].key, "%s", key);
    c->seen[c->n_seen++].line = line;
    return FF_OK;
}

static int on_foreign(void *ctx, const char *section, const char *name,
                      const char *value, const char *file, int line, ff_err *err)
{
    sweep_ctx *c = ctx;
    ff_sweep *w = c->w;
    FF_TRY(once(c, section, name, file, line, err));
    if (!strcmp(section, "sweep")) {
        if (!strcmp(name, "param")) {
            if (w->param_line)
                return ff_err_set(err, FF_EINPUT, "%s:%d: sweep.param: given "
                                  "twice (first on line %d)", file, line,
                                  w->param_line);
            FF_TRY(copy_field(w->param, sizeof w->param, value, file, line,
                              "sweep.param", err));
            if (ff_scene_key_type(w->param) < 0)
                return ff_err_set(err, FF_EINPUT, "%s:%d: sweep.param: '%s' is "
                                  "not a scene key (section.key)", file, line,
                                  value);
            w->param_line = line;
            return FF_OK;
        }
        if (!strcmp(name, "values") || !strcmp(name, "logspace")) {
            double a[FF_SWEEP_MAX_VALUES];
            int n;
            if (c->have_values)
                return ff_err_set(err, FF_EINPUT, "%s:%d: sweep.%s: values "
                                  "given twice", file, line, name);
            if (number_list(value, a, FF_SWEEP_MAX_VALUES, &n))
                return ff_err_set(err, FF_EINPUT, "%s:%d: sweep.%s: '%s' is "
                                  "not a list of numbers", file, line, name, value);
            c->have_values = 1;
            w->values_line = line;
            if (!strcmp(name, "values")) {
                memcpy(w->values, a, sizeof(double) * (size_t)n);
                w->n_values = n;
                return FF_OK;
            }
            if (n != 3 || a[2] < 1 || a[2] != floor(a[2]) || a[2] > FF_SWEEP_MAX_VALUES)
                return ff_err_set(err, FF_EINPUT, "%s:%d: sweep.logspace: need "
                                  "'log10(first) log10(last) count'", file, line);
            w->n_values = (int)a[2];
            w->log = 1;
            for (int i = 0; i < w->n_values; i++)
                w->values[i] = pow(10.0, w->n_values == 1 ? a[0] :
                                   a[0] + (a[1] - a[0]) * i / (w->n_values - 1));
            return FF_OK;
        }
        if (!strcmp(name, "coarsen") || !strcmp(name, "order")) {
            double x = 0;
            int is_order = !strcmp(name, "order");
            /* coarsen = 0 exactly: no coarse solve, no error estimate */
            if (ff_parse_real(value, &x) || !(x > (is_order ? 0.0 : 1.0) ||
                                              (!is_order && x == 0.0)))
                return ff_err_set(err, FF_EINPUT, "%s:%d: sweep.%s: '%s' must be "
                                  "a number > %s", file, line, name, value,
                                  is_order ? "0" : "1 (or 0: no error estimate)");
            if (!strcmp(name, "order")) w->order = x;
            else w->coarsen = x, w->coarsen_line = line;
            return FF_OK;
        }
        if (!strcmp(name, "err_floor")) {
            double x = 0;
            if (ff_parse_real(value, &x) || !(x >= 0 && x < 1))
                return ff_err_set(err, FF_EINPUT, "%s:%d: sweep.err_floor: '%s' "
                                  "must be a number in [0, 1)", file, line, value);
            w->err_floor = x;
            return FF_OK;
        }
        if (!strcmp(name, "refine") || !strcmp(name, "refine_min") ||
            !strcmp(name, "optimum_tol") || !strcmp(name, "max_added")) {
            /* the strict number syntax of scene keys: an empty value, hex,
             * inf or nan are refused (strtod took "" as 0) */
            double x = 0;
            int is_count = !strcmp(name, "max_added");
            if (ff_parse_real(value, &x) || !isfinite(x) || x < 0 || (!strcmp(name, "optimum_tol") && x == 0) ||
                (is_count && (x != floor(x) || x > FF_SWEEP_MAX_VALUES)))
                return ff_err_set(err, FF_EINPUT, "%s:%d: sweep.%s: '%s' must be "
                                  "%s", file, line, name, value,
                                  is_count ? "a whole number from 0 to 128"
                                           : "a number >= 0 (optimum_tol > 0)");
            if (!strcmp(name, "refine")) w->refine = x;
            else if (!strcmp(name, "refine_min")) w->refine_min = x;
            else if (!strcmp(name, "optimum_tol")) w->optimum_tol = x;
            else w->max_added = (int)x;
            return FF_OK;
        }
        if (!strcmp(name, "start")) {
            /* cold: every point from its own mesh and rest state, to
             * measure what a continuation saves (and to test that each
             * steady state is reachable without one) */
            if (!strcmp(value, "continue")) w->start_cold = 0;
            else if (!strcmp(value, "cold")) w->start_cold = 1;
            else
                return ff_err_set(err, FF_EINPUT, "%s:%d: sweep.start: '%s' is "
                                  "not continue or cold", file, line, value);
            return FF_OK;
        }
        if (!strcmp(name, "optimum")) {
            char buf[128], *save, *tok;
            snprintf(buf, sizeof buf, "%s", value);
            w->optimum = 0;
            for (tok = strtok_r(buf, " \t,", &save); tok; tok = strtok_r(NULL, " \t,", &save)) {
                if (!strcmp(tok, "E")) w->optimum |= 1;
                else if (!strcmp(tok, "V")) w->optimum |= 2;
                else if (strcmp(tok, "none"))
                    return ff_err_set(err, FF_EINPUT, "%s:%d: sweep.optimum: '%s' "
                                      "is not E, V or none", file, line, tok);
            }
            return FF_OK;
        }
        return ff_err_set(err, FF_EINPUT, "%s:%d: sweep.%s: unknown key", file,
                          line, name);
    }
    if (!strncmp(section, "curve ", 6)) {
        const char *cname = section + 6;
        int k = ff_sweep_curve(w, cname);
        if (k < 0) {
            if (w->n_curves >= FF_SWEEP_MAX_CURVES)
                return ff_err_set(err, FF_EINPUT, "%s:%d: too many curves", file, line);
            k = w->n_curves++;
            w->curves[k].err_floor = -1; /* sweep.err_floor */
            FF_TRY(copy_field(w->curves[k].name, sizeof w->curves[k].name,
                              cname, file, line, "curve name", err));
            FF_TRY(copy_field(w->curves[k].label, sizeof w->curves[k].label,
                              cname, file, line, "curve name", err));
        }
        ff_curve *cv = &w->curves[k];
        if (!strcmp(name, "label"))
            return copy_field(cv->label, sizeof cv->label, value, file, line,
                              "label", err);
        if (!strcmp(name, "order")) {
            double x = 0;
            if (ff_parse_real(value, &x) || !(x > 0))
                return ff_err_set(err, FF_EINPUT, "%s:%d: %s.order: '%s' must "
                                  "be a number > 0", file, line, section, value);
            cv->order = x;
            return FF_OK;
        }
        if (!strcmp(name, "err_floor")) {
            double x = 0;
            if (ff_parse_real(value, &x) || !(x >= 0 && x < 1))
                return ff_err_set(err, FF_EINPUT, "%s:%d: %s.err_floor: '%s' "
                                  "must be a number in [0, 1)", file, line,
                                  section, value);
            cv->err_floor = x;
            return FF_OK;
        }
        if (!strcmp(name, "snapshots")) {
            char buf[2048], *word;
            snprintf(buf, sizeof buf, "%s", value);
            if ((word = strstr(buf, "best"))) {
                cv->snap_best = 1;
                memset(word, ' ', 4);
            }
            if ((word = strstr(buf, "all"))) {
                cv->snap_all = 1;
                memset(word, ' ', 3);
            }
            if ((cv->snap_best || cv->snap_all) &&
                strspn(buf, " \t,") == strlen(buf))
                return FF_OK;
            if (number_list(buf, cv->snap, FF_SWEEP_MAX_SNAP, &cv->n_snap))
                return ff_err_set(err, FF_EINPUT, "%s:%d: %s.snapshots: '%s' is "
                                  "not a list of numbers", file, line, section, value);
            return FF_OK;
        }
        if (!strchr(name, '.') || cv->n_over >= FF_SWEEP_MAX_OVER)
            return ff_err_set(err, FF_EINPUT, "%s:%d: %s.%s: expected "
                              "section.key = value, label, order or snapshots", file,
                              line, section, name);
        if (snprintf(cv->over[cv->n_over], sizeof cv->over[0], "%s=%s", name,
                     value) >= (int)sizeof cv->over[0])
            return ff_err_set(err, FF_EINPUT, "%s:%d: %s.%s: longer than %zu "
                              "bytes", file, line, section, name,
                              sizeof cv->over[0] - 1);
        /* the key and its own range now, so errors come in file order;
         * the cross-key rules per point (ff_sweep_validate) */
        ff_scene probe; /* scratch: only the key's field is written */
        memset(&probe, 0, sizeof probe);
        FF_TRY(ff_scene_set_at(&probe, cv->over[cv->n_over], file, line, err));
        cv->over_line[cv->n_over++] = line;
        return FF_OK;
    }
    return ff_err_set(err, FF_EINPUT, "%s:%d: [%s]: unknown section", file, line,
                      section);
}

int ff_sweep_load(ff_sweep *w, ff_scene *s, const char *path, ff_err *err)
{
    memset(w, 0, sizeof *w);
    w->coarsen = sqrt(2.0);
    w->order = 1.0;
    w->refine_min = 0.02;
    w->optimum_tol = 0.005;
    w->max_added = 40;
    sweep_ctx c = {w, 0, calloc(SEEN_MAX, sizeof(seen_key)), 0};
    if (!c.seen) return ff_err_set(err, FF_ENOMEM, "%s: out of memory", path);
    int rc = ff_scene_load_with(s, path, NULL, 0, on_foreign, &c, err);
    free(c.seen);
    if (rc) return rc;
    if (!w->param[0])
        return ff_err_set(err, FF_EINPUT, "%s:0: sweep.param: required key missing", path);
    if (!w->n_values)
        return ff_err_set(err, FF_EINPUT, "%s:0: sweep.values: required key "
                          "missing (values or logspace)", path);
    if (!w->n_curves)
        return ff_err_set(err, FF_EINPUT, "%s:0: no [curve NAME] section", path);
    return ff_sweep_validate(w, s, NULL, 0, err);
}

/* Append " (what)" to the message in err; returns err->code. */
static int err_note(ff_err *err, const char *what)
{
    size_t n = strlen(err->msg);
    snprintf(err->msg + n, sizeof err->msg - n, " (%s)", what);
    return err->code;
}

int ff_sweep_curve_scene(const ff_curve *cv, const ff_scene *base,
                         char **over, int n_over, ff_scene *out, ff_err *err)
{
    *out = *base;
    for (int o = 0; o < cv->n_over; o++)
        FF_TRY(ff_scene_set_at(out, cv->over[o], base->path, cv->over_line[o],
                               err));
    for (int o = 0; o < n_over; o++) FF_TRY(ff_scene_set(out, over[o], err));
    if (out->mode != FF_MODE_STEADY)
        FF_TRY(ff_scene_set_at(out, "time.mode=steady", "ffsweep", 0, err));
    return FF_OK;
}

int ff_sweep_point(const ff_sweep *w, const ff_curve *cv, const ff_scene *base,
                   char **over, int n_over, int i, double coarsen,
                   ff_scene *out, ff_err *err)
{
    return ff_sweep_point_at(w, cv, base, over, n_over, w->values[i], i, coarsen,
                             out, err);
}

int ff_sweep_point_at(const ff_sweep *w, const ff_curve *cv, const ff_scene *base,
                      char **over, int n_over, double value, int i, double coarsen,
                      ff_scene *out, ff_err *err)
{
    char set[128], note[256];
    if (i >= 0)
        snprintf(note, sizeof note, "point %d of %d, %s = %g, of curve %s%s", i + 1,
                 w->n_values, w->param, value, cv->name,
                 coarsen > 0 ? ", coarse mesh" : "");
    else
        snprintf(note, sizeof note, "inserted point %s = %g of curve %s%s",
                 w->param, value, cv->name, coarsen > 0 ? ", coarse mesh" : "");
    if (ff_sweep_curve_scene(cv, base, over, n_over, out, err))
        return err_note(err, note);
    snprintf(set, sizeof set, "%s=%.17g", w->param, value);
    if (ff_scene_set_at(out, set, base->path, w->values_line, err) ||
        ff_scene_check(out, err))
        return err_note(err, note);
    if (!(coarsen > 0)) return FF_OK;
    double h = out->h * coarsen, he = out->h_edge * coarsen;
    if (!(h <= 1))
        return ff_err_set(err, FF_EINPUT, "%s:%d: sweep.coarsen: the coarse "
                          "mesh.h = %g * %g = %g is outside (0, 1] (%s)",
                          base->path, w->coarsen_line, out->h, coarsen, h,
                          note);
    snprintf(set, sizeof set, "mesh.h=%.17g", h);
    if (ff_scene_set_at(out, set, "ffsweep", 0, err)) return err_note(err, note);
    snprintf(set, sizeof set, "mesh.h_edge=%.17g", he);
    if (ff_scene_set_at(out, set, "ffsweep", 0, err) || ff_scene_check(out, err))
        return err_note(err, note);
    return FF_OK;
}

int ff_sweep_validate(const ff_sweep *w, const ff_scene *base, char **over,
                      int n_over, ff_err *err)
{
    ff_scene pt;
    for (int k = 0; k < w->n_curves; k++)
        for (int i = 0; i < w->n_values; i++) {
            FF_TRY(ff_sweep_point(w, &w->curves[k], base, over, n_over, i, 0,
                                  &pt, err));
            if (w->coarsen > 0)
                FF_TRY(ff_sweep_point(w, &w->curves[k], base, over, n_over, i,
                                      w->coarsen, &pt, err));
        }
    return FF_OK;
}

int ff_sweep_cold(const ff_sweep *w)
{
    /* ff_sim_update_model carries a live state across a change of these:
     * the real-valued model, friction, step and steady-driver keys */
    static const char *const warm[] = {"model.", "friction.", "time.",
                                       "steady."};
    if (w->start_cold || ff_scene_key_type(w->param) != FF_KEY_REAL) return 1;
    /* time.cip = 0 builds no CIP edges and a narrower density pattern */
    if (!strcmp(w->param, "time.cip")) return 1;
    for (size_t k = 0; k < sizeof warm / sizeof warm[0]; k++)
        if (!strncmp(w->param, warm[k], strlen(warm[k]))) return 0;
    return 1;
}

int ff_sweep_curve(const ff_sweep *w, const char *name)
{
    for (int k = 0; k < w->n_curves; k++)
        if (!strcmp(w->curves[k].name, name)) return k;
    return -1;
}
