/* ff_assemble: the weak forms, P1 velocity and P1 density on triangles.
 *
 * Velocity.  For every P1 test field w the backward-Euler residual is
 *   R(v; w) = int 2 eps(v):eps(w)                 viscous
 *           - int f_fr(v) . w                     friction
 *           + int g(rho^{n+1}) div w              pressure at the new density
 *           + L(x^{n+1}) . w                      edge load on the new edge
 * with the integrals over the new mesh x^{n+1} (fully implicit: with the
 * geometry lagged to x^n the steady state is unstable for large dt), and
 * the edge
 * load L(x) . w = sum_e gamma_e t_e . (w_b - w_a) - int_e F n . w ds.
 * rho^{n+1} and x^{n+1} depend on v through the density step and the mesh
 * motion; ff_step.c iterates on them.  The matrix used for that iteration
 * is symmetric positive definite:
 *   K = viscous + friction tangent
 *     + theta dt int c div v div w,                  c = -g'(rho) rho > 0
 *     + theta dt sum_e (gamma_e/|e|) [(v_b - v_a).n_e] [(w_b - w_a).n_e],
 * the last two the linear responses of pressure and tension to the motion
 * over one step.  They only steer the iteration: a converged step solves
 * R = 0 whatever theta, so steady states do not depend on dt.  Both vanish
 * for a constant w, so the discrete total friction force equals the total
 * edge load at every iterate.
 *
 * Quadrature: the viscous and divergence terms have constant integrands
 * (exact with one point); friction uses the degree-4 rule (exact for
 * -eta v and -eta rho v); edge loads are exact (gamma linear along an edge,
 * F linear: the P1 load integrals are closed-form). */
#include <math.h>
#include <string.h>

#include "ff_cip.h"
#include "ff_geom.h"
#include "ff_p1.h"
#include "ff_quad.h"
#include "ff_parts.h"

/* Friction on one triangle with the degree-4 rule: adds the tangent
 * int K phi_a phi_b to Ke and, if re is not NULL, -int f(v) . w to re;
 * x the node positions, rho the nodal density, ve the element velocities. */
static void friction_element(const ff_sim *sim, const double *x, const int *tn,
                             double area, const double ve[6], const double *rho,
                             double Ke[6][6], double re[6])
{
    const ff_quad_tri *q = ff_quad_tri_rule(4);
    for (int k = 0; k < q->n; k++) {
        const double *l = q->l[k];
        double wq = q->w[k] * area, vq[2] = {0, 0}, f[2], Kq[4];
        ff_fpoint p;
        ff_fpoint_at(sim, x, rho, tn, l, &p);
        for (int a = 0; a < 3; a++) {
            vq[0] += l[a] * ve[2 * a];
            vq[1] += l[a] * ve[2 * a + 1];
        }
        sim->friction.eval(&sim->friction, &p, vq, f, Kq);
        for (int a = 0; a < 3; a++) {
            if (re) {
                re[2 * a] -= wq * l[a] * f[0];
                re[2 * a + 1] -= wq * l[a] * f[1];
            }
            for (int b = 0; b < 3; b++)
                for (int c = 0; c < 2; c++)
                    for (int d = 0; d < 2; d++)
                        Ke[2 * a + c][2 * b + d] += wq * l[a] * l[b] * Kq[2 * c + d];
        }
    }
}

static void add_block(ff_csc *K, const int *node, int nloc, const double *Ke)
{
    int n = 2 * nloc;
    for (int i = 0; i < n; i++) {
        int r = 2 * node[i / 2] + i % 2;
        for (int j = 0; j < n; j++) {
            int c = 2 * node[j / 2] + j % 2;
            if (r <= c) ff_csc_add(K, r, c, Ke[i * n + j]);
        }
    }
}

int ff_assemble_velocity(ff_sim *sim, const double *x, const double *rho,
                         double dt, const double *v, const double *g_new,
                         const double *load_new, double *R, int with_matrix,
                         ff_err *err)
{
    const ff_mesh *m = &sim->mesh;
    const double theta = sim->scene->implicit;
    if (with_matrix) ff_csc_zero(&sim->vel.K);
    for (int i = 0; i < 2 * m->nn; i++) R[i] = load_new[i];
    ff_fpoint_prepare(sim, x, rho);

    for (int t = 0; t < m->nt; t++) {
        const int *tn = m->tri + 3 * t;
        double g[3][2], Ke[6][6], ve[6];
        double area = ff_p1_gradients(x + 2 * tn[0], x + 2 * tn[1],
                                      x + 2 * tn[2], g);
        if (!(area > 0))
            return ff_err_set(err, FF_ENUM, "triangle %d inverted (area %g)",
                              t, area);
        for (int a = 0; a < 3; a++)
            for (int c = 0; c < 2; c++) ve[2 * a + c] = v[2 * tn[a] + c];
        ff_p1_viscous(area, g, Ke);
        double re[6];
        for (int i = 0; i < 6; i++) {
            re[i] = 0;
            for (int j = 0; j < 6; j++) re[i] += Ke[i][j] * ve[j];
        }
        /* pressure: g P1, div w constant on T */
        double gbar = (g_new[tn[0]] + g_new[tn[1]] + g_new[tn[2]]) / 3.0;
        double cbar = 0;
        for (int a = 0; a < 3; a++) {
            double r = rho[tn[a]];
            cbar += -ff_eos_dg(&sim->eos, r) * r / 3.0;
        }
        double kd = theta * dt * cbar * area;
        for (int i = 0; i < 6; i++) {
            double gi = g[i / 2][i % 2];
            re[i] += area * gbar * gi;
            for (int j = 0; j < 6; j++) Ke[i][j] += kd * gi * g[j / 2][j % 2];
        }
        /* friction: -int f(v) . w and its tangent int K phi_a phi_b */
        friction_element(sim, x, tn, area, ve, rho, Ke, re);
        for (int a = 0; a < 3; a++) {
            R[2 * tn[a]] += re[2 * a];
            R[2 * tn[a] + 1] += re[2 * a + 1];
        }
        if (with_matrix) add_block(&sim->vel.K, tn, 3, &Ke[0][0]);
    }

    /* implicit tension on each edge: theta dt gamma_e/|e| n_e n_e^T on the
     * jump of v across the edge */
    double Yc, Ly, ymin, ymax, ctr[2];
    ff_geom_area(m, x, ctr);
    Yc = ctr[1];
    ff_geom_extent_y(m, x, &ymin, &ymax);
    Ly = ff_edge_extent(&sim->edge, ymin, ymax, Yc);
    if (with_matrix && sim->edge.tension > 0 && theta > 0) {
        for (int k = 0; k < m->nb; k++) {
            int e[2] = {m->bnd[k], m->bnd[(k + 1) % m->nb]};
            const double *xa = x + 2 * e[0], *xb = x + 2 * e[1];
            double d[2] = {xb[0] - xa[0], xb[1] - xa[1]};
            double L = hypot(d[0], d[1]);
            double nx = d[1] / L, ny = -d[0] / L;
            double gam = sim->edge.tension *
                         (1.0 + ff_edge_f(&sim->edge, 0.5 * (xa[1] + xb[1]), Yc, Ly));
            double s = theta * dt * gam / L;
            double nn[2][2] = {{nx * nx, nx * ny}, {ny * nx, ny * ny}};
            double Ke[4][4];
            for (int i = 0; i < 4; i++)
                for (int j = 0; j < 4; j++) {
                    double sgn = ((i < 2) == (j < 2)) ? 1.0 : -1.0;
                    Ke[i][j] = sgn * s * nn[i % 2][j % 2];
                }
            add_block(&sim->vel.K, e, 2, &Ke[0][0]);
        }
    }
    for (int i = 0; i < 2 * m->nn; i++)
        if (!isfinite(R[i]))
            return ff_err_set(err, FF_ENUM, "velocity residual not finite at "
                              "node %d", i / 2);
    return FF_OK;
}

void ff_edge_load(const ff_sim *sim, const double *x, double *load)
{
    double ctr[2], ymin, ymax;
    ff_geom_area(&sim->mesh, x, ctr);
    ff_geom_extent_y(&sim->mesh, x, &ymin, &ymax);
    ff_edge_load_at(sim, x, ctr[1], ff_edge_extent(&sim->edge, ymin, ymax, ctr[1]),
                    load);
}

void ff_edge_load_at(const ff_sim *sim, const double *x, double Yc, double Ly,
                     double *load)
{
    const ff_mesh *m = &sim->mesh;
    memset(load, 0, sizeof *load * 2 * (size_t)m->nn);
    for (int k = 0; k < m->nb; k++) {
        int a = m->bnd[k], b = m->bnd[(k + 1) % m->nb];
        const double *xa = x + 2 * a, *xb = x + 2 * b;
        double d[2] = {xb[0] - xa[0], xb[1] - xa[1]};
        double L = hypot(d[0], d[1]);
        double t[2] = {d[0] / L, d[1] / L}, n[2] = {t[1], -t[0]};
        if (sim->edge.tension != 0) {
            /* int_e gamma t . d_s w ds = gamma(midpoint) t . (w_b - w_a) */
            double gam = sim->edge.tension *
                         (1.0 + ff_edge_f(&sim->edge, 0.5 * (xa[1] + xb[1]), Yc, Ly));
            for (int c = 0; c < 2; c++) {
                load[2 * a + c] -= gam * t[c];
                load[2 * b + c] += gam * t[c];
            }
        }
        if (sim->edge.traction != 0) {
            /* -int_e F n . w ds, F linear on e: L (2 F_a + F_b)/6 at a */
            double Fa = sim->edge.traction * (1.0 - ff_edge_f(&sim->edge, xa[1], Yc, Ly));
            double Fb = sim->edge.traction * (1.0 - ff_edge_f(&sim->edge, xb[1], Yc, Ly));
            for (int c = 0; c < 2; c++) {
                load[2 * a + c] -= L * (2 * Fa + Fb) / 6.0 * n[c];
                load[2 * b + c] -= L * (Fa + 2 * Fb) / 6.0 * n[c];
            }
        }
    }
}

/* The CIP rows (ff_cip.h) of the density step, gamma |w_e| K_e added
 * to M->x at at[16 e + 4 a + b]: the density matrix (map ff_density.at_cip)
 * or the density block of the coupled Jacobian (ff_coupled.at_cip).
 * |w_e| and K_e from the state the step starts from: the velocity sim->v
 * at the edge's midpoint relative to the frame velocity sim->Vf e_y, the
 * positions x_old. */
static void cip_rows(const ff_sim *sim, const double *x_old,
                     ff_csc *M, const int *at)
{
    const ff_cip *c = &sim->cip;
    const double gamma = sim->scene->cip;
    for (int e = 0; e < c->ne; e++) {
        const int *n = c->node + 4 * e;
        double wx = 0.5 * (sim->v[2 * n[0]] + sim->v[2 * n[1]]);
        double wy = 0.5 * (sim->v[2 * n[0] + 1] + sim->v[2 * n[1] + 1]) - sim->Vf;
        double f = gamma * hypot(wx, wy), K[4][4];
        if (!(f > 0)) continue;
        ff_cip_edge(c, e, x_old, K);
        const int *ae = at + 16 * e;
        for (int a = 0; a < 4; a++)
            for (int b = 0; b < 4; b++) M->x[ae[4 * a + b]] += f * K[a][b];
    }
}

/* Triangle tn on the density flux's mesh (ff_flux_point): its vertices xm
 * and the velocity relative to the mesh, w = v - u, at its vertices. */
static void flux_element(const ff_sim *sim, const int *tn, const double *x_old,
                         const double *x_new, const double *v, const double *u,
                         double xm[3][2], double w[3][2])
{
    for (int a = 0; a < 3; a++)
        for (int c = 0; c < 2; c++) {
            xm[a][c] = ff_flux_point(sim, x_old[2 * tn[a] + c], x_new[2 * tn[a] + c]);
            w[a][c] = v[2 * tn[a] + c] - u[2 * tn[a] + c];
        }
}

/* Density step, ALE conservative form with test functions moving with the
 * mesh, the rows divided by dt (s = 1/dt; s = 0 the steady rows):
 *   s int_{x_new} rho^{n+1} q - int_{x_f} rho^{n+1} (v - u) . grad q
 *        = s int_{x_old} rho^n q,
 * on the flux mesh x_f = (1 - theta) x_old + theta x_new (ff_flux_point).
 * Physical time, theta = 1/2: areas change linearly in time along a linear
 * mesh motion, so the midpoint flux keeps a uniform density uniform exactly
 * (geometric conservation).  The steady driver, theta = 1: at a steady
 * state x_old and x_new differ by a translation, so the steady equations
 * are the same, and the map between long pseudo-time steps contracts
 * (with theta = 1/2 it kept half of the old shape at any dt and wandered;
 * with theta = 0 the large-dt steady state is unstable; both measured,
 * README).  The relative flux through the edge is zero (kinematic condition), and
 * sum_i grad phi_i = 0 makes q = 1 conserve N exactly.  Consistent mass
 * |T|/12 (1 + delta_ab); C_ab = grad phi_a . int_T phi_b (v - u), with
 * int_T phi_b phi_k = |T|/12 (1 + delta_bk).  With time.cip > 0 the
 * left side also holds the CIP rows (ff_cip.h), which keep N and the first
 * moment of rho. */
void ff_assemble_density(ff_sim *sim, double s, const double *x_old,
                         const double *x_new, const double *v, const double *u,
                         const double *rho_old, double *b)
{
    const ff_mesh *m = &sim->mesh;
    double *Dx = sim->dens.D.x;
    ff_csc_zero(&sim->dens.D);
    memset(b, 0, sizeof *b * (size_t)m->nn);
    for (int t = 0; t < m->nt; t++) {
        const int *tn = m->tri + 3 * t, *at = sim->dens.at_tri + 9 * t;
        double xm[3][2], g[3][2], gd[3][2], w[3][2];
        flux_element(sim, tn, x_old, x_new, v, u, xm, w);
        double Am = ff_p1_gradients(xm[0], xm[1], xm[2], g);
        double An = ff_p1_gradients(x_new + 2 * tn[0], x_new + 2 * tn[1],
                                    x_new + 2 * tn[2], gd);
        double Ao = ff_p1_gradients(x_old + 2 * tn[0], x_old + 2 * tn[1],
                                    x_old + 2 * tn[2], gd);
        for (int a = 0; a < 3; a++) {
            double bo = 0;
            for (int bb = 0; bb < 3; bb++) {
                double mass = (a == bb ? 2.0 : 1.0) / 12.0;
                bo += s * Ao * mass * rho_old[tn[bb]];
                /* int phi_b w = Am/12 (w_b + sum_k w_k) */
                double iw[2];
                for (int c = 0; c < 2; c++)
                    iw[c] = Am / 12.0 *
                            (w[bb][c] + w[0][c] + w[1][c] + w[2][c]);
                double cab = g[a][0] * iw[0] + g[a][1] * iw[1];
                Dx[at[3 * a + bb]] += s * An * mass - cab;
            }
            b[tn[a]] += bo;
        }
    }
    if (sim->scene->cip > 0) cip_rows(sim, x_old, &sim->dens.D, sim->dens.at_cip);
}

/* The parts of the coupled step's Jacobian at fixed node positions
 * x^{n+1} (ff_coupled.c has the unknowns and the rest), into
 * sim->coupled.J with FF_ZB unknowns per node (v_x, v_y, rho first):
 *   d R_v / d v     viscous + friction tangent,
 *   d R_v / d rho_b g'(rho_b) int_T phi_b d_c phi_a + the friction's
 *                   density dependence (rho and, for self-propulsion, the
 *                   element gradient of rho; the recovered gradient's wider
 *                   stencil is approximated by the element's),
 *   d R_rho / d rho s M(x^{n+1}) - C(x_f, v - u) (+ the CIP rows),
 *   d R_rho / d v_b -d_c phi_a int_T rho phi_b          (on x_f),
 * the density rows divided by dt (s = 1/dt, ff_assemble_density); dt
 * (0 for s = 0) only in the velocity's SPD terms, which J does not hold.
 * x_f the flux mesh of ff_assemble_density.
 * The matrix is zeroed first.  Quadrature as for the residuals. */
int ff_assemble_coupled(ff_sim *sim, double s, const double *v,
                        const double *rho, const double *x_new,
                        const double *u, ff_err *err)
{
    const ff_mesh *m = &sim->mesh;
    const double *x_old = m->x;
    const ff_friction *fr = &sim->friction;
    ff_csc *J = &sim->coupled.J;
    ff_csc_zero(J);
    ff_fpoint_prepare(sim, x_new, rho);
    const ff_quad_tri *q = ff_quad_tri_rule(4);
    for (int t = 0; t < m->nt; t++) {
        const int *tn = m->tri + 3 * t;
        double g[3][2], Ke[6][6], ve[6], r[3], gp[3];
        double area = ff_p1_gradients(x_new + 2 * tn[0], x_new + 2 * tn[1],
                                      x_new + 2 * tn[2], g);
        if (!(area > 0))
            return ff_err_set(err, FF_ENUM, "triangle %d inverted (area %g)", t, area);
        for (int a = 0; a < 3; a++) {
            ve[2 * a] = v[2 * tn[a]];
            ve[2 * a + 1] = v[2 * tn[a] + 1];
            r[a] = rho[tn[a]];
            gp[a] = ff_eos_dg(&sim->eos, r[a]);
        }
        ff_p1_viscous(area, g, Ke);
        friction_element(sim, x_new, tn, area, ve, rho, Ke, NULL);
        /* d(-int f . phi_a e_c)/d rho_b, f depending on rho at the point
         * (l_b) and on grad rho (g_b): one-sided differences per point */
        double Kr[6][3] = {{0}};
        if (fr->uses_gradient || fr->uses_density) {
            for (int k = 0; k < q->n; k++) {
                const double *l = q->l[k];
                double wq = q->w[k] * area, vq[2] = {0, 0}, f0[2], f1[2], Kq[4];
                ff_fpoint p, pp;
                ff_fpoint_at(sim, x_new, rho, tn, l, &p);
                for (int a = 0; a < 3; a++) {
                    vq[0] += l[a] * ve[2 * a];
                    vq[1] += l[a] * ve[2 * a + 1];
                }
                fr->eval(fr, &p, vq, f0, Kq);
                double dfr[2], dfg[2][2];
                double hr = 1e-7 * fmax(1.0, fabs(p.rho));
                pp = p; pp.rho += hr;
                fr->eval(fr, &pp, vq, f1, Kq);
                for (int c = 0; c < 2; c++) dfr[c] = (f1[c] - f0[c]) / hr;
                for (int e = 0; e < 2; e++) {
                    dfg[e][0] = dfg[e][1] = 0;
                    if (!fr->uses_gradient) continue;
                    double hg = 1e-7 * fmax(1.0, fabs(p.grho[e]));
                    pp = p; pp.grho[e] += hg;
                    fr->eval(fr, &pp, vq, f1, Kq);
                    for (int c = 0; c < 2; c++) dfg[e][c] = (f1[c] - f0[c]) / hg;
                }
                for (int a = 0; a < 3; a++)
                    for (int c = 0; c < 2; c++)
                        for (int b = 0; b < 3; b++) {
                            double df = dfr[c] * l[b] + dfg[0][c] * g[b][0] +
                                        dfg[1][c] * g[b][1];
                            Kr[2 * a + c][b] -= wq * l[a] * df;
                        }
            }
        }
        /* at[27 a + 9 b + 3 c + d]: J(FF_ZB tn[a] + c, FF_ZB tn[b] + d) */
        const int *at = sim->coupled.at_tri + 81 * t;
        double *Jx = J->x;
        for (int a = 0; a < 3; a++)
            for (int c = 0; c < 2; c++)
                for (int b = 0; b < 3; b++) {
                    const int *ab = at + 27 * a + 9 * b + 3 * c;
                    for (int d = 0; d < 2; d++) Jx[ab[d]] += Ke[2 * a + c][2 * b + d];
                    Jx[ab[2]] += gp[b] * area / 3.0 * g[a][c] + Kr[2 * a + c][b];
                }
        /* density rows on the mid-step and new meshes */
        double xm[3][2], gm[3][2], gd[3][2], w[3][2];
        flux_element(sim, tn, x_old, x_new, v, u, xm, w);
        double Am = ff_p1_gradients(xm[0], xm[1], xm[2], gm);
        double An = ff_p1_gradients(x_new + 2 * tn[0], x_new + 2 * tn[1],
                                    x_new + 2 * tn[2], gd);
        double rsum = r[0] + r[1] + r[2];
        for (int a = 0; a < 3; a++) {
            for (int b = 0; b < 3; b++) {
                const int *ab = at + 27 * a + 9 * b + 6; /* row FF_ZB tn[a] + 2 */
                double mass = (a == b ? 2.0 : 1.0) / 12.0, iw[2];
                for (int c = 0; c < 2; c++)
                    iw[c] = Am / 12.0 * (w[b][c] + w[0][c] + w[1][c] + w[2][c]);
                double cab = gm[a][0] * iw[0] + gm[a][1] * iw[1];
                Jx[ab[2]] += s * An * mass - cab;
                /* -d_c phi_a int rho phi_b */
                double irb = Am / 12.0 * (r[b] + rsum);
                for (int c = 0; c < 2; c++) Jx[ab[c]] += -gm[a][c] * irb;
            }
        }
    }
    if (sim->scene->cip > 0) cip_rows(sim, x_old, J, sim->coupled.at_cip);
    return FF_OK;
}

