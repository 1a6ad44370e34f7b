/* ff_gmsh: gmsh meshing of the disk (ff_gmsh.h): gmsh's nodes and
 * triangles, the boundary loop, the boundary snapped to the circle, the
 * mirror image and the jiggle. */
#include "ff_gmsh.h"

#include <gmshc.h>

#include <limits.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "ff_geom.h"

/* Run a gmsh call that sets ierr; if nonzero, record the error and leave. */
#define GMSH(call)                         \
    do {                                   \
        call;                              \
        if (ierr) {                        \
            rc = gmsh_error(err, #call);   \
            goto done;                     \
        }                                  \
    } while (0)

/* FF_ELIB "gmsh: <function name of call>: <last gmsh error message>". */
static int gmsh_error(ff_err *err, const char *call)
{
    char *msg = NULL;
    int ierr = 0;
    gmshLoggerGetLastError(&msg, &ierr);
    ff_err_set(err, FF_ELIB, "gmsh: %.*s: %s", (int)strcspn(call, " ("), call,
               (!ierr && msg && *msg) ? msg : "unknown error");
    gmshFree(msg);
    return FF_ELIB;
}

/* gmsh output: node tags, xyz (3 a node), triangle tags, triangle node tags (3 a triangle). */
typedef struct {
    size_t *ntag, nntag;
    double *xyz;
    size_t nxyz;
    double *uv;
    size_t nuv;
    size_t *etag, netag;
    size_t *enode, nenode;
} raw_mesh;

/* Free every gmsh-allocated array in r and zero it. */
static void raw_free(raw_mesh *r)
{
    gmshFree(r->ntag);
    gmshFree(r->xyz);
    gmshFree(r->uv);
    gmshFree(r->etag);
    gmshFree(r->enode);
    memset(r, 0, sizeof *r);
}

/* Whether the spec asks for size h_edge < h within `layer` of the circle. */
static int refined(const ff_gmsh_spec *s)
{
    return s->h_edge < s->h && s->layer > 0;
}

/* Intervals per quarter arc: max(2, ceil((pi R / 2) / h_b)), h_b the boundary size. */
static double arc_intervals(const ff_gmsh_spec *s)
{
    double n = ceil(0.5 * 3.14159265358979323846 * s->R / (refined(s) ? s->h_edge : s->h));
    return n < 2 ? 2 : n;
}

/* a in {1,2,5,6,7,9}: gmsh 4.8.4 segfaults on 8, stops at the boundary on 3, maps others to 1. */
static int algorithm_ok(int a)
{
    return a == 1 || a == 2 || a == 5 || a == 6 || a == 7 || a == 9;
}

/* Disk |x| <= R (or its half x >= 0 when mirrored): quarter arcs of n+1
 * nodes, size h_edge + (h - h_edge) min(1, d / layer) or h. */
static int gmsh_disk(const ff_gmsh_spec *s, raw_mesh *r, ff_err *err)
{
    int ierr = 0, rc = 0, live = 1, refine = refined(s);
    double h_bnd = refine ? s->h_edge : s->h;
    int n = (int)arc_intervals(s);
    int arcs[4] = {1, 2, 3, 4}, loop = 1;
    double curves[4] = {1, 2, 3, 4};
    size_t ncurves = 4;

    memset(r, 0, sizeof *r);
    GMSH(gmshInitialize(0, NULL, 0, &ierr));
    GMSH(gmshOptionSetNumber("General.Terminal", 0, &ierr));
    GMSH(gmshOptionSetNumber("General.ExpertMode", 1, &ierr));
    GMSH(gmshOptionSetNumber("General.NumThreads", 1, &ierr));
    GMSH(gmshOptionSetNumber("Mesh.RandomSeed", s->seed, &ierr));
    GMSH(gmshOptionSetNumber("Mesh.Algorithm", s->algorithm, &ierr));
    GMSH(gmshOptionSetNumber("Mesh.MeshSizeExtendFromBoundary", 0, &ierr));
    GMSH(gmshOptionSetNumber("Mesh.MeshSizeFromPoints", 0, &ierr));
    GMSH(gmshOptionSetNumber("Mesh.MeshSizeFromCurvature", 0, &ierr));
    GMSH(gmshOptionSetNumber("Mesh.MeshSizeMin", refine ? s->h_edge : s->h, &ierr));
    GMSH(gmshOptionSetNumber("Mesh.MeshSizeMax", s->h, &ierr));
    GMSH(gmshModelAdd("disk", &ierr));

    GMSH(gmshModelGeoAddPoint(0, 0, 0, s->h, 5, &ierr));
    GMSH(gmshModelGeoAddPoint(s->R, 0, 0, h_bnd, 1, &ierr));
    GMSH(gmshModelGeoAddPoint(0, s->R, 0, h_bnd, 2, &ierr));
    GMSH(gmshModelGeoAddPoint(-s->R, 0, 0, h_bnd, 3, &ierr));
    GMSH(gmshModelGeoAddPoint(0, -s->R, 0, h_bnd, 4, &ierr));
    if (s->mirror) {
        /* right half: arcs 4 -> 1 -> 2 and the axis segment 2 -> 4 */
        int half[3] = {4, 1, 5};
        GMSH(gmshModelGeoAddCircleArc(4, 5, 1, 4, 0, 0, 0, &ierr));
        GMSH(gmshModelGeoAddCircleArc(1, 5, 2, 1, 0, 0, 0, &ierr));
        GMSH(gmshModelGeoAddLine(2, 4, 5, &ierr));
        GMSH(gmshModelGeoAddCurveLoop(half, 3, loop, 0, &ierr));
        GMSH(gmshModelGeoAddPlaneSurface(&loop, 1, 1, &ierr));
        GMSH(gmshModelGeoMeshSetTransfiniteCurve(4, n + 1, "Progression", 1, &ierr));
        GMSH(gmshModelGeoMeshSetTransfiniteCurve(1, n + 1, "Progression", 1, &ierr));
        curves[0] = 4;
        curves[1] = 1;
        ncurves = 2;
    } else {
        for (int k = 0; k < 4; k++)
            GMSH(gmshModelGeoAddCircleArc(k + 1, 5, (k + 1) % 4 + 1, k + 1, 0, 0, 0, &ierr));
        GMSH(gmshModelGeoAddCurveLoop(arcs, 4, loop, 0, &ierr));
        GMSH(gmshModelGeoAddPlaneSurface(&loop, 1, 1, &ierr));
        for (int k = 0; k < 4; k++)
            GMSH(gmshModelGeoMeshSetTransfiniteCurve(k + 1, n + 1, "Progression", 1, &ierr));
    }
    GMSH(gmshModelGeoSynchronize(&ierr));

    if (refine) {
        GMSH(gmshModelMeshFieldAdd("Distance", 1, &ierr));
        GMSH(gmshModelMeshFieldSetNumbers(1, "CurvesList", curves, ncurves, &ierr));
        GMSH(gmshModelMeshFieldSetNumber(1, "NumPointsPerCurve", 400, &ierr));
        GMSH(gmshModelMeshFieldAdd("Threshold", 2, &ierr));
        GMSH(gmshModelMeshFieldSetNumber(2, "InField", 1, &ierr));
        GMSH(gmshModelMeshFieldSetNumber(2, "SizeMin", s->h_edge, &ierr));
        GMSH(gmshModelMeshFieldSetNumber(2, "SizeMax", s->h, &ierr));
        GMSH(gmshModelMeshFieldSetNumber(2, "DistMin", 0, &ierr));
        GMSH(gmshModelMeshFieldSetNumber(2, "DistMax", s->layer, &ierr));
        GMSH(gmshModelMeshFieldSetAsBackgroundMesh(2, &ierr));
    }

    GMSH(gmshModelMeshGenerate(2, &ierr));
    GMSH(gmshModelMeshGetNodes(&r->ntag, &r->nntag, &r->xyz, &r->nxyz,
         &r->uv, &r->nuv, -1, -1, 0, 0, &ierr));
    GMSH(gmshModelMeshGetElementsByType(2, &r->etag, &r->netag,
         &r->enode, &r->nenode, -1, 0, 1, &ierr));
    live = 0;
    GMSH(gmshFinalize(&ierr));
done:
    if (live) gmshFinalize(&ierr);
    if (rc) raw_free(r);
    return rc;
}

/* bnd: edges a -> b of one CCW triangle only, chained from the min-(y, x) node. */
static int build_loop(ff_mesh *m, ff_err *err)
{
    int ne = 3 * m->nt, nb = 0, rc = 0, start = -1;
    ff_mesh_side *e = NULL;
    int *next = malloc((size_t)m->nn * sizeof *next);
    int *nin = calloc((size_t)m->nn, sizeof *nin);

    if (!next || !nin) {
        rc = ff_err_set(err, FF_ENOMEM, "ff_gmsh_disk: out of memory");
        goto done;
    }
    if ((rc = ff_mesh_sides(m, &e, err))) goto done;
    for (int i = 0; i < m->nn; i++) next[i] = -1;
    for (int i = 0, j; i < ne; i = j) {
        for (j = i + 1; j < ne && ff_mesh_same_edge(&e[i], &e[j]); j++) {}
        if (j - i > 2) {
            rc = ff_err_set(err, FF_ELIB, "ff_gmsh_disk: edge (%d,%d) shared by %d triangles",
                            e[i].lo, e[i].hi, j - i);
            goto done;
        }
        if (j - i == 2) continue;
        if (next[e[i].a] >= 0) {
            rc = ff_err_set(err, FF_ELIB, "ff_gmsh_disk: boundary node %d has two successors",
                            e[i].a);
            goto done;
        }
        next[e[i].a] = e[i].b;
        nin[e[i].b]++;
        nb++;
    }
    for (int i = 0; i < m->nn; i++) {
        if ((next[i] >= 0) != (nin[i] == 1) || nin[i] > 1) {
            rc = ff_err_set(err, FF_ELIB,
                            "ff_gmsh_disk: node %d is not on a simple boundary loop", i);
            goto done;
        }
        if (next[i] < 0) continue;
        if (start < 0 || m->x[2 * i + 1] < m->x[2 * start + 1]
            || (m->x[2 * i + 1] == m->x[2 * start + 1] && m->x[2 * i] < m->x[2 * start]))
            start = i;
    }
    if (nb < 3) {
        rc = ff_err_set(err, FF_ELIB, "ff_gmsh_disk: %d boundary edges", nb);
        goto done;
    }
    m->nb = nb;
    m->bnd = malloc((size_t)nb * sizeof *m->bnd);
    if (!m->bnd) {
        rc = ff_err_set(err, FF_ENOMEM, "ff_gmsh_disk: out of memory");
        goto done;
    }
    for (int i = 0; i < m->nn; i++) m->bpos[i] = -1;
    for (int k = 0, v = start; k < nb; k++, v = next[v]) {
        if (m->bpos[v] >= 0) {
            rc = ff_err_set(err, FF_ELIB,
                            "ff_gmsh_disk: boundary loop closes after %d of %d nodes", k, nb);
            goto done;
        }
        m->bnd[k] = v;
        m->bpos[v] = k;
    }
done:
    free(e);
    free(next);
    free(nin);
    return rc;
}

/* x(bnd[q n + j]) := rot90^q R (sin phi, -cos phi), phi = pi j / 2n (gmsh is off by ~1e-9 R). */
static int snap_boundary(ff_mesh *m, double R, int n, ff_err *err)
{
    if (m->nb != 4 * n)
        return ff_err_set(err, FF_ELIB, "ff_gmsh_disk: %d boundary nodes, expected %d",
                          m->nb, 4 * n);
    for (int k = 0; k < m->nb; k++) {
        double phi = 0.5 * 3.14159265358979323846 * (k % n) / n;
        double p[2] = {R * sin(phi), -R * cos(phi)};
        double *x = m->x + 2 * m->bnd[k];
        for (int q = 0; q < k / n; q++) {
            double t = p[0];
            p[0] = -p[1];
            p[1] = t;
        }
        if (!(hypot(x[0] - p[0], x[1] - p[1]) <= 1e-6 * R))
            return ff_err_set(err, FF_ELIB, "ff_gmsh_disk: boundary node %d at (%g, %g), "
                              "expected (%g, %g)", k, x[0], x[1], p[0], p[1]);
        x[0] = p[0];
        x[1] = p[1];
    }
    for (int t = 0; t < m->nt; t++)
        if (!(ff_geom_tri_area(m, m->x, t) > 0))
            return ff_err_set(err, FF_ELIB, "ff_gmsh_disk: triangle %d inverted by snapping", t);
    return 0;
}

/* Reflect the half mesh x >= 0 about x = 0: nodes off the axis get a
 * mirror image, nodes on it (|x| <= 1e-10 R, snapped to x = 0) are shared,
 * every triangle gets a mirrored twin. */
static int mirror_half(ff_mesh *m, double R, ff_err *err)
{
    int nn = m->nn, nt = m->nt, add = 0;
    int *img = malloc((size_t)nn * sizeof *img);
    if (!img) return ff_err_set(err, FF_ENOMEM, "ff_gmsh_disk: out of memory");
    for (int i = 0; i < nn; i++) {
        double x = m->x[2 * i];
        if (x < -1e-10 * R) {
            free(img);
            return ff_err_set(err, FF_ELIB, "ff_gmsh_disk: half mesh has node "
                              "%d at x = %g < 0", i, x);
        }
        img[i] = x <= 1e-10 * R ? i : nn + add++;
        if (img[i] == i) m->x[2 * i] = 0.0;
    }
    double *x = realloc(m->x, 2 * (size_t)(nn + add) * sizeof *x);
    if (x) m->x = x;
    int *tri = x ? realloc(m->tri, 6 * (size_t)nt * sizeof *tri) : NULL;
    if (tri) m->tri = tri;
    int *bpos = tri ? realloc(m->bpos, (size_t)(nn + add) * sizeof *bpos) : NULL;
    if (bpos) m->bpos = bpos;
    if (!bpos) {
        free(img);
        return ff_err_set(err, FF_ENOMEM, "ff_gmsh_disk: out of memory");
    }
    for (int i = 0; i < nn; i++)
        if (img[i] != i) {
            m->x[2 * img[i]] = -m->x[2 * i];
            m->x[2 * img[i] + 1] = m->x[2 * i + 1];
        }
    for (int t = 0; t < nt; t++) {
        const int *v = m->tri + 3 * t;
        int *w = m->tri + 3 * (nt + t);
        w[0] = img[v[0]];
        w[1] = img[v[2]];
        w[2] = img[v[1]];
    }
    m->nn = nn + add;
    m->nt = 2 * nt;
    free(img);
    return FF_OK;
}

/* A number in [-1, 1) from the node position (|x|, y) and the seed: the
 * same for a node and its mirror image (splitmix64 of the rounded
 * coordinates). */
static double jiggle_random(double ax, double y, unsigned long seed, int k)
{
    uint64_t z = (uint64_t)llround(ax * 1e9) * 0x9E3779B97F4A7C15ULL ^
                 (uint64_t)llround(y * 1e9 + 4e9) * 0xBF58476D1CE4E5B9ULL ^
                 ((uint64_t)seed << 1 | (uint64_t)k);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    z ^= z >> 31;
    return (double)(z >> 11) / 4503599627370496.0 - 1.0; /* / 2^52 */
}

/* mesh.seed > 0: move every interior node by a pseudo-random offset of at
 * most 0.1 times its shortest edge (gmsh's own RandomSeed does not change
 * the Frontal-Delaunay mesh), mirror-symmetric when the mesh is, so a
 * result can be checked against another mesh of the same sizes.  Nodes on
 * the axis x = 0 move along it only. */
static int jiggle(ff_mesh *m, const ff_gmsh_spec *s, ff_err *err)
{
    double *len = malloc((size_t)m->nn * sizeof *len);
    if (!len) return ff_err_set(err, FF_ENOMEM, "ff_gmsh_disk: out of memory");
    for (int i = 0; i < m->nn; i++) len[i] = HUGE_VAL;
    for (int t = 0; t < m->nt; t++)
        for (int k = 0; k < 3; k++) {
            int a = m->tri[3 * t + k], b = m->tri[3 * t + (k + 1) % 3];
            double l = hypot(m->x[2 * a] - m->x[2 * b],
                             m->x[2 * a + 1] - m->x[2 * b + 1]);
            len[a] = fmin(len[a], l);
            len[b] = fmin(len[b], l);
        }
    for (int i = 0; i < m->nn; i++) {
        if (m->bpos[i] >= 0) continue;
        double *x = m->x + 2 * i, ax = fabs(x[0]);
        double sx = s->mirror ? (x[0] > 0) - (x[0] < 0) : 1;
        double dx = jiggle_random(s->mirror ? ax : x[0], x[1], (unsigned long)s->seed, 0);
        double dy = jiggle_random(s->mirror ? ax : x[0], x[1], (unsigned long)s->seed, 1);
        x[0] += 0.1 * len[i] * dx * sx;
        x[1] += 0.1 * len[i] * dy;
    }
    free(len);
    for (int t = 0; t < m->nt; t++)
        if (!(ff_geom_tri_area(m, m->x, t) > 0))
            return ff_err_set(err, FF_ENUM, "ff_gmsh_disk: mesh.seed = %d "
                              "inverts triangle %d", s->seed, t);
    return FF_OK;
}

/* m from gmsh output: nodes of triangles renumbered 0.. in gmsh order, triangles CCW. */
static int build_mesh(const ff_gmsh_spec *s, const raw_mesh *r, ff_mesh *m, ff_err *err)
{
    size_t maxtag = 0;
    int *idx = NULL, rc = 0;

    if (r->netag == 0 || r->nenode != 3 * r->netag || r->nxyz != 3 * r->nntag)
        return ff_err_set(err, FF_ELIB, "ff_gmsh_disk: gmsh returned %zu nodes, %zu triangles",
                          r->nntag, r->netag);
    if (r->nntag > (size_t)(INT_MAX / 3) || r->netag > (size_t)(INT_MAX / 3))
        return ff_err_set(err, FF_ELIB, "ff_gmsh_disk: mesh too large");
    for (size_t i = 0; i < r->nntag; i++)
        if (r->ntag[i] > maxtag) maxtag = r->ntag[i];
    idx = malloc((maxtag + 1) * sizeof *idx);
    m->nt = (int)r->netag;
    m->tri = malloc(r->nenode * sizeof *m->tri);
    m->x = malloc(2 * r->nntag * sizeof *m->x);
    m->bpos = malloc(r->nntag * sizeof *m->bpos);
    if (!idx || !m->tri || !m->x || !m->bpos) {
        rc = ff_err_set(err, FF_ENOMEM, "ff_gmsh_disk: out of memory");
        goto done;
    }
    for (size_t t = 0; t <= maxtag; t++) idx[t] = -1;
    for (size_t i = 0; i < r->nenode; i++) {
        if (r->enode[i] > maxtag) {
            rc = ff_err_set(err, FF_ELIB, "ff_gmsh_disk: triangle node tag %zu unknown",
                            r->enode[i]);
            goto done;
        }
        idx[r->enode[i]] = -2;
    }
    for (size_t i = 0; i < r->nntag; i++) {
        size_t tag = r->ntag[i];
        if (idx[tag] != -2) continue;
        idx[tag] = m->nn;
        m->x[2 * m->nn] = r->xyz[3 * i];
        m->x[2 * m->nn + 1] = r->xyz[3 * i + 1];
        m->nn++;
    }
    for (size_t i = 0; i < r->nenode; i++) {
        if (idx[r->enode[i]] < 0) {
            rc = ff_err_set(err, FF_ELIB, "ff_gmsh_disk: triangle node tag %zu has no coordinates",
                            r->enode[i]);
            goto done;
        }
        m->tri[i] = idx[r->enode[i]];
    }
    if (s->mirror && (rc = mirror_half(m, s->R, err))) goto done;
    for (int t = 0; t < m->nt; t++) {
        int *v = m->tri + 3 * t;
        double a = ff_geom_tri_area(m, m->x, t);
        if (a < 0) {
            int w = v[1];
            v[1] = v[2];
            v[2] = w;
        } else if (!(a > 0)) {
            rc = ff_err_set(err, FF_ELIB, "ff_gmsh_disk: triangle %d has area %g", t, a);
            goto done;
        }
    }
    rc = build_loop(m, err);
    if (!rc) rc = snap_boundary(m, s->R, (int)arc_intervals(s), err);
    if (!rc && s->seed > 0) rc = jiggle(m, s, err);
done:
    free(idx);
    return rc;
}

/* Triangulated disk |x| <= R (see ff_gmsh_spec). */
/* Nodes of the triangulation: 2/sqrt(3) per h^2 of area (equilateral
 * triangles of side h), integrated over rings at distance d from the edge
 * with gmsh_disk's size h(d) (midpoint rule, separately over the layer and
 * the bulk), plus the boundary's nodes.  An estimate, not a bound. */
double ff_gmsh_node_estimate(const ff_gmsh_spec *s)
{
    const double pi = 3.14159265358979323846;
    const int n = 200;
    double R = s->R, L = refined(s) ? fmin(s->layer, R) : 0, sum = 0;
    for (int part = 0; part < 2; part++) {
        double a = part ? L : 0, b = part ? R : L, dd = (b - a) / n;
        for (int k = 0; dd > 0 && k < n; k++) {
            double d = a + (k + 0.5) * dd;
            double h = refined(s) ? s->h_edge + (s->h - s->h_edge) *
                                        fmin(1, d / s->layer) : s->h;
            sum += 2 * pi * (R - d) * dd / (h * h);
        }
    }
    return 2 / sqrt(3.0) * sum + 4 * arc_intervals(s);
}

int ff_gmsh_disk(const ff_gmsh_spec *spec, ff_mesh *m, ff_err *err)
{
    raw_mesh r;
    int rc;

    memset(m, 0, sizeof *m);
    if (!(spec->R > 0) || !(spec->h > 0) || !isfinite(spec->R) || !isfinite(spec->h))
        return ff_err_set(err, FF_EINPUT, "ff_gmsh_disk: need R > 0 and h > 0 (R = %g, h = %g)",
                          spec->R, spec->h);
    if (refined(spec) && !(spec->h_edge > 0))
        return ff_err_set(err, FF_EINPUT, "ff_gmsh_disk: need h_edge > 0 (h_edge = %g)",
                          spec->h_edge);
    if (!(arc_intervals(spec) <= 1e6))
        return ff_err_set(err, FF_EINPUT, "ff_gmsh_disk: boundary size too small for R = %g",
                          spec->R);
    if (!algorithm_ok(spec->algorithm))
        return ff_err_set(err, FF_EINPUT,
                          "ff_gmsh_disk: Mesh.Algorithm %d not one of 1, 2, 5, 6, 7, 9",
                          spec->algorithm);
    rc = gmsh_disk(spec, &r, err);
    if (rc) return rc;
    rc = build_mesh(spec, &r, m, err);
    raw_free(&r);
    if (rc) ff_mesh_free(m);
    return rc;
}
