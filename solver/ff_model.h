/* ff_model: the constitutive pieces of the active-cluster model, each a
 * per-scene choice behind a small interface (dimensionless units
 * R0 = k = mu = rho0 = 1):
 *   equation of state   g(rho) = 1 - rho^p         (sigma = g I + 2 eps(v))
 *   friction law        f_fr(v; x, rho)            (force balance
 *                                                   div sigma + f_fr = 0)
 *     uniform     -eta v
 *     density     -eta rho v
 *     stickslip   -f(|v|) v/|v|,  f' = eta1 below v1 = (1-c) v*, eta2
 *                 above v*, f' = eta1 + (eta2 - eta1) S((|v|-v1)/(v*-v1))
 *                 between, S(t) = 3t^2 - 2t^3 (f is C2, concave, f(0) = 0)
 *     patterned   -eta(d) v, d the distance to the edge:
 *                 eta = eta_i + (eta_p - eta_i) S((b + w/2 - d)/w),
 *                 b the band width, w the transition width
 *     propelled   -eta (v - v0), v0 = -beta [1 - S((b + w/2 - d)/w)] grad rho:
 *                 self-propulsion of the interior cells down the density
 *                 gradient, switched off in the peripheral band; its
 *                 passive part is -eta v
 *   edge activity       gamma(s) = (1 - lambda) nu [1 + f(s)]
 *                       F(s)     = lambda F0 [1 - f(s)],
 *                       f(s) = 2 alpha (y(s) - Yc) / Ly. */
#ifndef FF_MODEL_H
#define FF_MODEL_H

#include "ff_err.h"
#include "ff_scene.h"

/* ---- equation of state ---------------------------------------------- */

typedef struct {
    double p; /* exponent: 1.5 for g, 2 for g2 */
} ff_eos;

/* g(rho) = 1 - rho^p */
double ff_eos_g(const ff_eos *e, double rho);
/* g'(rho) = -p rho^(p-1) */
double ff_eos_dg(const ff_eos *e, double rho);
/* uniform rest density of a disk under edge stress: solves
 * g(rho*) = sigma_nn with rho* = 1/R*^2, i.e. returns rho for g(rho) = s. */
double ff_eos_inverse(const ff_eos *e, double s);

/* ---- friction laws -------------------------------------------------- */

/* What a friction law may depend on at a quadrature point. */
typedef struct {
    double x, y; /* position                                  */
    double rho;  /* density                                   */
    double d;    /* distance to the edge (laws with uses_distance) */
    double grho[2]; /* density gradient (laws with uses_gradient)  */
} ff_fpoint;

typedef struct ff_friction ff_friction;

/* A friction law: the traction f(v) and its tangent K = -df/dv (2x2,
 * row-major, symmetric positive semi-definite for the isotropic laws). */
struct ff_friction {
    const char *name;
    int linear; /* f linear in v: a step needs one Newton iteration */
    void (*eval)(const ff_friction *fr, const ff_fpoint *p, const double v[2],
                 double f[2], double K[4]);
    /* the friction used by the Lighthill efficiency (the passive part for
     * laws with an active part); NULL means eval */
    void (*passive)(const ff_friction *fr, const ff_fpoint *p,
                    const double v[2], double f[2]);
    /* dissipation potential phi(v), f = -d phi/dv (convex) */
    double (*potential)(const ff_friction *fr, const ff_fpoint *p,
                        const double v[2]);
    /* tangent coefficient d|f|/d|v| (the linear laws: their eta) */
    double (*coef)(const ff_friction *fr, const ff_fpoint *p, const double v[2]);
    int uses_distance; /* eval needs ff_fpoint.d                       */
    int uses_gradient; /* eval needs ff_fpoint.grho                    */
    int uses_density;  /* eval needs ff_fpoint.rho                     */
    int recover;       /* grho from the recovered nodal field (else the
                          element gradient)                            */
    /* self-propulsion velocity v0 at p (NULL: none) */
    void (*v0)(const ff_friction *fr, const ff_fpoint *p, double v0[2]);
    double eta;  /* friction coefficient zeta (dimensionless eta)       */
    double eta1, eta2, vstar, v1; /* stick-slip                         */
    double eta_p, band, width;    /* patterned (eta_i = eta); band and
                                     width also of propelled           */
    double beta;                  /* propelled                          */
};

/* Build the scene's friction law. */
int ff_friction_init(ff_friction *fr, const ff_scene *s, ff_err *err);

/* Stick-slip magnitude f(s), slope f'(s) and potential phi(s) = int_0^s f
 * at the speed s >= 0 (phi may be NULL). */
void ff_stickslip(const ff_friction *fr, double s, double *f, double *df,
                  double *phi);

/* Patterned coefficient eta at distance d from the edge. */
double ff_patterned_eta(const ff_friction *fr, double d);

/* Traction of the passive friction at v (eval when passive is NULL). */
void ff_friction_passive(const ff_friction *fr, const ff_fpoint *p,
                         const double v[2], double f[2]);

/* ---- edge activity -------------------------------------------------- */

typedef struct {
    double tension;  /* (1 - lambda) nu: mean line tension on the edge  */
    double traction; /* lambda F0: mean normal traction on the edge     */
    double alpha;    /* gradient                                        */
    int symmetric;   /* L_y = 2 max |y - Yc| (else max - min of y)      */
} ff_edge;

void ff_edge_init(ff_edge *ed, const ff_scene *s);

/* L_y of an edge whose y spans [ymin, ymax], centroid Yc: the span
 * ymax - ymin, or (symmetric) 2 max(ymax - Yc, Yc - ymin), the span of the
 * interval symmetric about Yc that holds the edge, so |f| <= |alpha|. */
static inline double ff_edge_extent(const ff_edge *ed, double ymin,
                                    double ymax, double Yc)
{
    if (!ed->symmetric) return ymax - ymin;
    return 2.0 * (ymax - Yc > Yc - ymin ? ymax - Yc : Yc - ymin);
}

/* f(y) = 2 alpha (y - Yc) / Ly */
static inline double ff_edge_f(const ff_edge *ed, double y, double Yc,
                               double Ly)
{
    return 2.0 * ed->alpha * (y - Yc) / Ly;
}

#endif
