#include "claims.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

double claims_at(const curve *c, double z, int which, int logx)
{
    for (int i = 0; i + 1 < c->n; i++) {
        double a0 = c->x[i], a1 = c->x[i + 1];
        if (z < fmin(a0, a1) - 1e-12 * fabs(z) || z > fmax(a0, a1) + 1e-12 * fabs(z))
            continue;
        double t = logx ? log(z / a0) / log(a1 / a0) : (z - a0) / (a1 - a0);
        double a = which ? c->V[i] : c->E[i], b = which ? c->V[i + 1] : c->E[i + 1];
        if (which) return a + t * (b - a);
        return exp(log(a) + t * (log(b) - log(a)));
    }
    return NAN;
}

double claims_slope(const curve *c, double z0, double z1)
{
    return log(claims_at(c, z1, 0, 1) / claims_at(c, z0, 0, 1)) / log(z1 / z0);
}

int claims_need(const curve *cs, int nc, const char *name, const char *file)
{
    for (int k = 0; k < nc; k++)
        if (!strcmp(cs[k].name, name)) return k;
    fprintf(stderr, "claims: %s has no curve %s\n", file, name);
    exit(1);
}

int claims_unconverged(const curve *c)
{
    int n = 0;
    for (int i = 0; i < c->n; i++) n += !c->conv[i];
    return n;
}

int claims_unconverged_all(const curve *cs, int nc)
{
    int n = 0;
    for (int k = 0; k < nc; k++) n += claims_unconverged(&cs[k]);
    return n;
}

double claims_vc_max(const snapshot *s)
{
    double m = 0;
    for (int i = 0; i < s->nn; i++) m = fmax(m, hypot(s->v[2 * i], s->v[2 * i + 1] - s->V));
    return m;
}

void claims_need_all(const claims_panel *p, int n, const char *const *names, int *k)
{
    for (int j = 0; j < n; j++) k[j] = claims_need(p->cs, p->nc, names[j], p->file);
}

ff_mesh claims_mesh(const snapshot *s)
{
    ff_mesh m = {.nn = s->nn, .nt = s->nt, .nb = s->nb, .x = s->x, .tri = s->tri,
                 .bnd = s->bnd, .bpos = malloc((size_t)s->nn * sizeof(int))};
    if (!m.bpos) {
        fprintf(stderr, "claims: out of memory\n");
        exit(1);
    }
    for (int i = 0; i < s->nn; i++) m.bpos[i] = -1;
    for (int k = 0; k < s->nb; k++) m.bpos[s->bnd[k]] = k;
    return m;
}

void claims_mesh_free(ff_mesh *m)
{
    free(m->bpos);
    m->bpos = NULL;
}

void claims_args(int argc, int nargs, const char *usage)
{
    if (argc != nargs) {
        fprintf(stderr, "usage: %s\n", usage);
        exit(2);
    }
}

void claims_open(claims_panel *p, const char *file)
{
    p->file = file;
    p->f = panel_open(file);
    p->nc = panel_curves(p->f, file, p->cs);
}

void claims_close(claims_panel *p) { H5Fclose(p->f); }

void claims_zeta_series(const claims_panel *p, int k[3], const char *prog,
                        const char *what)
{
    static const char *const names[3] = {"z0.1", "z1", "z10"};
    claims_need_all(p, 3, names, k);
    if (p->cs[k[1]].n_snap < 2) {
        fprintf(stderr, "%s: %s: curve z1 needs %s\n", prog, p->file, what);
        exit(1);
    }
}

int claims_finish(const char *tsv, claims_eval eval, void *ctx,
                  int unconverged, const char *where)
{
    int fails = claims_run(tsv, eval, ctx);
    printf("%d unconverged points%s; %d claim(s) failed\n", unconverged, where, fails);
    return fails || unconverged ? 1 : 0;
}

int claims_run(const char *tsv, claims_eval eval, void *ctx)
{
    FILE *cf = fopen(tsv, "r");
    if (!cf) {
        perror(tsv);
        return -1;
    }
    char line[8192];
    int fails = 0, lineno = 0;
    printf("%-22s %14s %12s  %s\n", "claim", "measured", "tolerance", "verdict");
    while (fgets(line, sizeof line, cf)) {
        lineno++;
        if (line[0] == '#' || line[0] == '\n') continue;
        if (!strchr(line, '\n') && !feof(cf)) {
            fprintf(stderr, "%s:%d: line longer than %zu bytes\n", tsv, lineno,
                    sizeof line - 2);
            fclose(cf);
            return -1;
        }
        char *field[9] = {0};
        int nf = 0;
        for (char *p = strtok(line, "\t\n"); p && nf < 9; p = strtok(NULL, "\t\n"))
            field[nf++] = p;
        if (nf < 7) {
            fprintf(stderr, "%s:%d: expected 7 tab-separated fields\n", tsv, lineno);
            fclose(cf);
            return -1;
        }
        double m = NAN;
        int pass = 0;
        if (eval(field[0], atof(field[4]), &m, &pass, ctx)) {
            fprintf(stderr, "%s:%d: claim '%s' has no test\n", tsv, lineno, field[0]);
            fclose(cf);
            return -1;
        }
        /* CHECK: the claim must hold.  DISAGREES: the converged result
         * contradicts it (evidence in the file); if the claim starts to hold
         * the file is stale, which fails too. */
        int disagrees = !strncmp(field[6], "DISAGREES", 9);
        const char *verdict = !isfinite(m) ? "FAIL (no measurement)"
                              : disagrees && pass ? "FAIL (holds now: DISAGREES is stale)"
                              : disagrees         ? "DISAGREES"
                              : pass              ? "PASS"
                                                  : "FAIL";
        if (!strncmp(verdict, "FAIL", 4)) fails++;
        printf("%-22s %14.4g %12.4g  %s\n", field[0], m, atof(field[4]), verdict);
    }
    fclose(cf);
    return fails;
}
