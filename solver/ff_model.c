#include "ff_model.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

double ff_eos_g(const ff_eos *e, double rho) { return 1.0 - pow(rho, e->p); }

double ff_eos_dg(const ff_eos *e, double rho)
{
    return -e->p * pow(rho, e->p - 1.0);
}

double ff_eos_inverse(const ff_eos *e, double s) { return pow(1.0 - s, 1.0 / e->p); }

/* Uniform linear friction f = -eta v. */
static void uniform_eval(const ff_friction *fr, const ff_fpoint *p,
                         const double v[2], double f[2], double K[4])
{
    (void)p;
    f[0] = -fr->eta * v[0];
    f[1] = -fr->eta * v[1];
    K[0] = K[3] = fr->eta;
    K[1] = K[2] = 0.0;
}

/* Density-weighted friction f = -eta rho v. */
static void density_eval(const ff_friction *fr, const ff_fpoint *p,
                         const double v[2], double f[2], double K[4])
{
    double e = fr->eta * p->rho;
    f[0] = -e * v[0];
    f[1] = -e * v[1];
    K[0] = K[3] = e;
    K[1] = K[2] = 0.0;
}

/* S(t) = 3t^2 - 2t^3 on [0, 1], 0 below, 1 above; its integral
 * I(t) = t^3 - t^4/2 */
static double smoothstep(double t)
{
    if (t <= 0) return 0;
    if (t >= 1) return 1;
    return t * t * (3.0 - 2.0 * t);
}

/* Below v1: f = eta1 s, phi = eta1 s^2/2.  On the corner, t = (s-v1)/w,
 * w = v* - v1: f = eta1 s + de w I(t), phi = eta1 s^2/2 + de w^2 (t^4/4 -
 * t^5/10), de = eta2 - eta1.  Above v*: f = f(v*) + eta2 (s - v*). */
void ff_stickslip(const ff_friction *fr, double s, double *f, double *df,
                  double *phi)
{
    double w = fr->vstar - fr->v1, de = fr->eta2 - fr->eta1, ph;
    if (s <= fr->v1) {
        *f = fr->eta1 * s;
        *df = fr->eta1;
        ph = 0.5 * fr->eta1 * s * s;
    } else if (s < fr->vstar) {
        double t = (s - fr->v1) / w, t3 = t * t * t;
        *f = fr->eta1 * s + de * w * t3 * (1.0 - 0.5 * t);
        *df = fr->eta1 + de * smoothstep(t);
        ph = 0.5 * fr->eta1 * s * s + de * w * w * t3 * t * (0.25 - 0.1 * t);
    } else {
        double fs = fr->eta1 * fr->vstar + 0.5 * de * w, ds = s - fr->vstar;
        *f = fs + fr->eta2 * ds;
        *df = fr->eta2;
        ph = 0.5 * fr->eta1 * fr->vstar * fr->vstar + 0.15 * de * w * w +
             fs * ds + 0.5 * fr->eta2 * ds * ds;
    }
    if (phi) *phi = ph;
}

/* Stick-slip f = -f(s) e, s = |v|, e = v/s; tangent
 * K = f'(s) e e^T + (f(s)/s)(I - e e^T), SPD since f' > 0 and f(s)/s >= f'
 * (f concave); below v1 the law is exactly -eta1 v. */
static void stickslip_eval(const ff_friction *fr, const ff_fpoint *p,
                           const double v[2], double f[2], double K[4])
{
    (void)p;
    double s = hypot(v[0], v[1]), fs, dfs;
    if (s <= fr->v1) {
        f[0] = -fr->eta1 * v[0];
        f[1] = -fr->eta1 * v[1];
        K[0] = K[3] = fr->eta1;
        K[1] = K[2] = 0.0;
        return;
    }
    ff_stickslip(fr, s, &fs, &dfs, NULL);
    double e[2] = {v[0] / s, v[1] / s}, sec = fs / s;
    f[0] = -fs * e[0];
    f[1] = -fs * e[1];
    K[0] = sec + (dfs - sec) * e[0] * e[0];
    K[3] = sec + (dfs - sec) * e[1] * e[1];
    K[1] = K[2] = (dfs - sec) * e[0] * e[1];
}

static double stickslip_coef(const ff_friction *fr, const ff_fpoint *p,
                             const double v[2])
{
    (void)p;
    double fs, dfs;
    ff_stickslip(fr, hypot(v[0], v[1]), &fs, &dfs, NULL);
    return dfs;
}

static double stickslip_potential(const ff_friction *fr, const ff_fpoint *p,
                                  const double v[2])
{
    (void)p;
    double fs, dfs, phi;
    ff_stickslip(fr, hypot(v[0], v[1]), &fs, &dfs, &phi);
    return phi;
}

double ff_patterned_eta(const ff_friction *fr, double d)
{
    double t = (fr->band + 0.5 * fr->width - d) / fr->width;
    return fr->eta + (fr->eta_p - fr->eta) * smoothstep(t);
}

/* Patterned f = -eta(d) v. */
static void patterned_eval(const ff_friction *fr, const ff_fpoint *p,
                           const double v[2], double f[2], double K[4])
{
    double e = ff_patterned_eta(fr, p->d);
    f[0] = -e * v[0];
    f[1] = -e * v[1];
    K[0] = K[3] = e;
    K[1] = K[2] = 0.0;
}

static double patterned_coef(const ff_friction *fr, const ff_fpoint *p,
                             const double v[2])
{
    (void)v;
    return ff_patterned_eta(fr, p->d);
}

/* phi = coef |v|^2 / 2 for the linear isotropic laws */
static double linear_potential(const ff_friction *fr, const ff_fpoint *p,
                               const double v[2])
{
    return 0.5 * fr->coef(fr, p, v) * (v[0] * v[0] + v[1] * v[1]);
}

/* v0 = -beta chi(d) grad rho, chi = 1 - S((b + w/2 - d)/w) */
static void propelled_v0(const ff_friction *fr, const ff_fpoint *p, double v0[2])
{
    double chi = 1.0 - smoothstep((fr->band + 0.5 * fr->width - p->d) / fr->width);
    v0[0] = -fr->beta * chi * p->grho[0];
    v0[1] = -fr->beta * chi * p->grho[1];
}

/* f = -eta (v - v0(x, rho)); tangent eta I (v0 does not depend on v) */
static void propelled_eval(const ff_friction *fr, const ff_fpoint *p,
                           const double v[2], double f[2], double K[4])
{
    double v0[2];
    propelled_v0(fr, p, v0);
    f[0] = -fr->eta * (v[0] - v0[0]);
    f[1] = -fr->eta * (v[1] - v0[1]);
    K[0] = K[3] = fr->eta;
    K[1] = K[2] = 0.0;
}

static void propelled_passive(const ff_friction *fr, const ff_fpoint *p,
                              const double v[2], double f[2])
{
    (void)p;
    f[0] = -fr->eta * v[0];
    f[1] = -fr->eta * v[1];
}

/* phi = eta |v - v0|^2 / 2 */
static double propelled_potential(const ff_friction *fr, const ff_fpoint *p,
                                  const double v[2])
{
    double v0[2];
    propelled_v0(fr, p, v0);
    double a = v[0] - v0[0], b = v[1] - v0[1];
    return 0.5 * fr->eta * (a * a + b * b);
}

static double uniform_coef(const ff_friction *fr, const ff_fpoint *p,
                           const double v[2])
{
    (void)p;
    (void)v;
    return fr->eta;
}

static double density_coef(const ff_friction *fr, const ff_fpoint *p,
                           const double v[2])
{
    (void)v;
    return fr->eta * p->rho;
}

int ff_friction_init(ff_friction *fr, const ff_scene *s, ff_err *err)
{
    memset(fr, 0, sizeof *fr);
    fr->eta = s->zeta;
    fr->linear = 1;
    fr->potential = linear_potential;
    switch (s->friction) {
    case FF_FRICTION_UNIFORM:
        fr->name = "uniform";
        fr->eval = uniform_eval;
        fr->coef = uniform_coef;
        return FF_OK;
    case FF_FRICTION_DENSITY:
        fr->name = "density";
        fr->eval = density_eval;
        fr->coef = density_coef;
        fr->uses_density = 1;
        return FF_OK;
    case FF_FRICTION_STICKSLIP:
        fr->name = "stickslip";
        fr->linear = 0;
        fr->eval = stickslip_eval;
        fr->coef = stickslip_coef;
        fr->potential = stickslip_potential;
        fr->eta1 = s->zeta_stick;
        fr->eta2 = s->zeta_slip;
        fr->vstar = s->vstar;
        fr->v1 = (1.0 - s->corner) * s->vstar;
        if (fr->eta2 > fr->eta1)
            return ff_err_set(err, FF_EINPUT, "friction.zeta_slip %g > "
                              "friction.zeta_stick %g: the law must be concave",
                              fr->eta2, fr->eta1);
        return FF_OK;
    case FF_FRICTION_PATTERNED:
        fr->name = "patterned";
        fr->eval = patterned_eval;
        fr->coef = patterned_coef;
        fr->uses_distance = 1;
        fr->eta_p = s->contrast * s->zeta;
        fr->band = s->band;
        fr->width = s->transition;
        return FF_OK;
    case FF_FRICTION_PROPELLED:
        fr->name = "propelled";
        fr->eval = propelled_eval;
        fr->passive = propelled_passive;
        fr->potential = propelled_potential;
        fr->coef = uniform_coef;
        fr->v0 = propelled_v0;
        fr->uses_distance = 1;
        fr->uses_gradient = s->beta > 0;
        fr->recover = s->recover;
        fr->beta = s->beta;
        fr->band = s->band;
        fr->width = s->transition;
        return FF_OK;
    }
    return ff_err_set(err, FF_EINPUT, "friction law %d unknown", (int)s->friction);
}

void ff_friction_passive(const ff_friction *fr, const ff_fpoint *p,
                         const double v[2], double f[2])
{
    if (fr->passive) {
        fr->passive(fr, p, v, f);
    } else {
        double K[4];
        fr->eval(fr, p, v, f, K);
    }
}

void ff_edge_init(ff_edge *ed, const ff_scene *s)
{
    ed->tension = (1.0 - s->lambda) * s->nu;
    ed->traction = s->lambda * ff_scene_F0(s);
    ed->alpha = s->alpha;
    ed->symmetric = s->extent == FF_EXTENT_SYMMETRIC;
}
