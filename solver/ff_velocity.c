/* ff_velocity: the velocity problem's workspace (ff_velocity.h). */
#include "ff_velocity.h"

#include <stdlib.h>
#include <string.h>

int ff_velocity_init(ff_velocity *ve, const ff_mesh *m, ff_err *err)
{
    size_t nn = (size_t)m->nn;
    memset(ve, 0, sizeof *ve);
    ve->R = calloc(2 * nn, sizeof(double));
    ve->load = calloc(2 * nn, sizeof(double));
    ve->g = calloc(nn, sizeof(double));
    if (!ve->R || !ve->load || !ve->g)
        return ff_err_set(err, FF_ENOMEM, "ff_velocity_init: out of memory");
    FF_TRY(ff_csc_mesh(&ve->K, m, 2, 1, err));
    FF_TRY(ff_chol_init(&ve->chol, err));
    return ff_chol_analyze(&ve->chol, &ve->K, err);
}

void ff_velocity_free(ff_velocity *ve)
{
    ff_chol_free(&ve->chol);
    ff_csc_free(&ve->K);
    free(ve->R); free(ve->load); free(ve->g);
    memset(ve, 0, sizeof *ve);
}
