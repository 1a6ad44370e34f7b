#include "ff_model.h"

#include <math.h>
#include <stddef.h>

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

int ff_friction_init(ff_friction *fr, const ff_scene *s, ff_err *err)
{
    fr->eta = s->zeta;
    fr->passive = NULL;
    switch (s->friction) {
    case FF_FRICTION_UNIFORM:
        fr->name = "uniform";
        fr->linear = 1;
        fr->eval = uniform_eval;
        return FF_OK;
    case FF_FRICTION_DENSITY:
        fr->name = "density";
        fr->linear = 1;
        fr->eval = density_eval;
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
    ed->traction = s->lambda * s->F0;
    ed->alpha = s->alpha;
}
