/* ff_density: the density step's linear system (ff_density.h). */
#include "ff_density.h"

#include <stdlib.h>
#include <string.h>

int ff_density_init(ff_density *de, const ff_mesh *m, const ff_cip *cip,
                    ff_err *err)
{
    memset(de, 0, sizeof *de);
    de->b = calloc((size_t)m->nn, sizeof(double));
    if (!de->b) return ff_err_set(err, FF_ENOMEM, "ff_density_init: out of memory");
    if (cip) FF_TRY(ff_cip_pattern(cip, m, &de->D, err));
    else FF_TRY(ff_csc_mesh(&de->D, m, 1, 0, err));
    de->at_tri = malloc(sizeof *de->at_tri * 9 * (size_t)(m->nt > 0 ? m->nt : 1));
    if (cip) de->at_cip = malloc(sizeof *de->at_cip * 16 * (size_t)(cip->ne > 0 ? cip->ne : 1));
    if (!de->at_tri || (cip && !de->at_cip))
        return ff_err_set(err, FF_ENOMEM, "ff_density_init: out of memory");
    for (int t = 0; t < m->nt; t++)
        for (int a = 0; a < 3; a++)
            for (int b = 0; b < 3; b++)
                FF_TRY(ff_csc_index(&de->D, m->tri[3 * t + a], m->tri[3 * t + b],
                                    de->at_tri + 9 * t + 3 * a + b,
                                    "ff_density_init", err));
    for (int e = 0; cip && e < cip->ne; e++)
        for (int a = 0; a < 4; a++)
            for (int b = 0; b < 4; b++)
                FF_TRY(ff_csc_index(&de->D, cip->node[4 * e + a], cip->node[4 * e + b],
                                    de->at_cip + 16 * e + 4 * a + b,
                                    "ff_density_init", err));
    return ff_lu_analyze(&de->lu, &de->D, err);
}

void ff_density_free(ff_density *de)
{
    ff_lu_free(&de->lu);
    ff_csc_free(&de->D);
    free(de->at_tri); free(de->at_cip);
    free(de->b);
    memset(de, 0, sizeof *de);
}

int ff_density_solve(ff_density *de, double *rho, ff_err *err)
{
    FF_TRY(ff_lu_factor(&de->lu, &de->D, err));
    return ff_lu_solve(&de->lu, &de->D, de->b, rho, err);
}
