/* fields: what the maps show, from a snapshot's nodal values; see fields.h. */
#include "fields.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

double *fields_alloc(size_t n, const char *who)
{
    double *p = malloc((n ? n : 1) * sizeof *p);
    if (!p) { fprintf(stderr, "%s: out of memory\n", who); exit(3); }
    return p;
}

void fields_density(const snapshot *s, double *rn)
{
    for (int i = 0; i < s->nn; i++) rn[i] = s->rho[i] / s->rho_star;
}

double fields_density_range(double rlo, double rhi)
{
    return fmax(fmax(rhi - 1, 1 - rlo), 1e-6);
}

void fields_cluster_velocity(const snapshot *s, double *vc)
{
    for (int i = 0; i < s->nn; i++) {
        vc[2 * i] = s->v[2 * i];
        vc[2 * i + 1] = s->v[2 * i + 1] - s->V;
    }
}

void fields_log_coef(const snapshot *s, double *f)
{
    for (int i = 0; i < s->nn; i++) f[i] = log10(fmax(s->eta_t[i], 1e-300));
}

double fields_magnitude(int nn, const double *u, double *mag)
{
    double mx = 0;
    for (int i = 0; i < nn; i++) mx = fmax(mx, mag[i] = hypot(u[2 * i], u[2 * i + 1]));
    return mx;
}

void fields_bbox(const snapshot *s, double b[4])
{
    b[0] = b[2] = HUGE_VAL;
    b[1] = b[3] = -HUGE_VAL;
    for (int i = 0; i < s->nn; i++) {
        b[0] = fmin(b[0], s->x[2 * i]);
        b[1] = fmax(b[1], s->x[2 * i]);
        b[2] = fmin(b[2], s->x[2 * i + 1]);
        b[3] = fmax(b[3], s->x[2 * i + 1]);
    }
}
