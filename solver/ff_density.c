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
    return ff_lu_analyze(&de->lu, &de->D, err);
}

void ff_density_free(ff_density *de)
{
    ff_lu_free(&de->lu);
    ff_csc_free(&de->D);
    free(de->b);
    memset(de, 0, sizeof *de);
}

int ff_density_solve(ff_density *de, double *rho, ff_err *err)
{
    FF_TRY(ff_lu_factor(&de->lu, &de->D, err));
    return ff_lu_solve(&de->lu, &de->D, de->b, rho, err);
}
