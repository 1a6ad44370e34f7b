#include "ff_sweep.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Parse a blank-separated list of finite numbers into a[] (at most n). */
static int number_list(const char *text, double *a, int n, int *count)
{
    char buf[2048];
    snprintf(buf, sizeof buf, "%s", text);
    *count = 0;
    for (char *tok = strtok(buf, " \t,"); tok; tok = strtok(NULL, " \t,")) {
        char *end;
        double x = strtod(tok, &end);
        if (*end || !isfinite(x) || *count >= n) return -1;
        a[(*count)++] = x;
    }
    return *count > 0 ? 0 : -1;
}

typedef struct {
    ff_sweep *w;
    int have_values;
} sweep_ctx;

static int on_foreign(void *ctx, const char *section, const char *name,
                      const char *value, const char *file, int line, ff_err *err)
{
    sweep_ctx *c = ctx;
    ff_sweep *w = c->w;
    if (!strcmp(section, "sweep")) {
        if (!strcmp(name, "param")) {
            snprintf(w->param, sizeof w->param, "%s", value);
            if (!strchr(w->param, '.'))
                return ff_err_set(err, FF_EINPUT, "%s:%d: sweep.param: '%s' is "
                                  "not section.key", file, line, value);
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
            char *end;
            double x = strtod(value, &end);
            int is_order = !strcmp(name, "order");
            /* coarsen = 0 exactly: no coarse solve, no error estimate */
            if (*end || !isfinite(x) || !(x > (is_order ? 0.0 : 1.0) ||
                                          (!is_order && x == 0.0)))
                return ff_err_set(err, FF_EINPUT, "%s:%d: sweep.%s: '%s' must be "
                                  "a number > %s", file, line, name, value,
                                  is_order ? "0" : "1 (or 0: no error estimate)");
            if (!strcmp(name, "order")) w->order = x;
            else w->coarsen = x;
            return FF_OK;
        }
        if (!strcmp(name, "refine") || !strcmp(name, "refine_min") ||
            !strcmp(name, "optimum_tol") || !strcmp(name, "max_added")) {
            char *end;
            double x = strtod(value, &end);
            int is_count = !strcmp(name, "max_added");
            if (*end || !isfinite(x) || x < 0 || (!strcmp(name, "optimum_tol") && x == 0) ||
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
            snprintf(w->curves[k].name, sizeof w->curves[k].name, "%s", cname);
            snprintf(w->curves[k].label, sizeof w->curves[k].label, "%s", cname);
        }
        ff_curve *cv = &w->curves[k];
        if (!strcmp(name, "label")) {
            snprintf(cv->label, sizeof cv->label, "%s", value);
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
                              "section.key = value, label or snapshots", file,
                              line, section, name);
        snprintf(cv->over[cv->n_over++], sizeof cv->over[0], "%s=%s", name, value);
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
    sweep_ctx c = {w, 0};
    FF_TRY(ff_scene_load_with(s, path, NULL, 0, on_foreign, &c, err));
    if (!w->param[0])
        return ff_err_set(err, FF_EINPUT, "%s:0: sweep.param: required key missing", path);
    if (!w->n_values)
        return ff_err_set(err, FF_EINPUT, "%s:0: sweep.values: required key "
                          "missing (values or logspace)", path);
    if (!w->n_curves)
        return ff_err_set(err, FF_EINPUT, "%s:0: no [curve NAME] section", path);
    /* every override and the swept key must be valid scene keys */
    ff_scene probe;
    char buf[256];
    for (int k = 0; k < w->n_curves; k++)
        for (int o = 0; o < w->curves[k].n_over; o++) {
            probe = *s;
            probe.text = NULL;
            if (ff_scene_set(&probe, w->curves[k].over[o], err))
                return ff_err_prefix(err, path);
        }
    probe = *s;
    probe.text = NULL;
    snprintf(buf, sizeof buf, "%s=%.17g", w->param, w->values[0]);
    if (ff_scene_set(&probe, buf, err)) return ff_err_prefix(err, path);
    return FF_OK;
}

int ff_sweep_curve(const ff_sweep *w, const char *name)
{
    for (int k = 0; k < w->n_curves; k++)
        if (!strcmp(w->curves[k].name, name)) return k;
    return -1;
}
