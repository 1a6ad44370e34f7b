/* ff_mesh: release and copy of a mesh (the type is in ff_mesh.h; gmsh
 * meshing in ff_gmsh.c, geometry on node positions in ff_geom.c). */
#include "ff_mesh.h"

#include <stdlib.h>
#include <string.h>

/* Release all arrays and zero m. */
void ff_mesh_free(ff_mesh *m)
{
    free(m->x);
    free(m->tri);
    free(m->bnd);
    free(m->bpos);
    memset(m, 0, sizeof *m);
}

/* malloc'd copy of n bytes at p (a 1-byte block when n = 0). */
static void *memdup(const void *p, size_t n)
{
    void *q = malloc(n ? n : 1);
    if (q && n) memcpy(q, p, n);
    return q;
}

/* dst := src with its own arrays (dst's previous contents are not freed). */
int ff_mesh_copy(const ff_mesh *src, ff_mesh *dst, ff_err *err)
{
    size_t nn = (size_t)src->nn, nt = (size_t)src->nt, nb = (size_t)src->nb;
    ff_mesh c = {src->nn, src->nt, src->nb,
                 memdup(src->x, 2 * nn * sizeof *src->x),
                 memdup(src->tri, 3 * nt * sizeof *src->tri),
                 memdup(src->bnd, nb * sizeof *src->bnd),
                 memdup(src->bpos, nn * sizeof *src->bpos)};

    if (!c.x || !c.tri || !c.bnd || !c.bpos) {
        ff_mesh_free(&c);
        return ff_err_set(err, FF_ENOMEM, "ff_mesh_copy: out of memory (%d nodes)", src->nn);
    }
    *dst = c;
    return 0;
}

/* Lexicographic order on (lo, hi). */
static int side_cmp(const void *p, const void *q)
{
    const ff_mesh_side *e = p, *f = q;
    if (e->lo != f->lo) return e->lo < f->lo ? -1 : 1;
    if (e->hi != f->hi) return e->hi < f->hi ? -1 : 1;
    return 0;
}

int ff_mesh_sides(const ff_mesh *m, ff_mesh_side **out, ff_err *err)
{
    ff_mesh_side *e = malloc(3 * (size_t)m->nt * sizeof *e);
    *out = e;
    if (!e) return ff_err_set(err, FF_ENOMEM, "ff_mesh_sides: out of memory");
    for (int t = 0; t < m->nt; t++)
        for (int k = 0; k < 3; k++) {
            int a = m->tri[3 * t + k], b = m->tri[3 * t + (k + 1) % 3];
            e[3 * t + k] = (ff_mesh_side){a < b ? a : b, a < b ? b : a, a, b,
                                          m->tri[3 * t + (k + 2) % 3]};
        }
    qsort(e, 3 * (size_t)m->nt, sizeof *e, side_cmp);
    return FF_OK;
}
