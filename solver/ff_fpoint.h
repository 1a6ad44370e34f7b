/* ff_fpoint: the nodal fields a friction law's point data (ff_fpoint,
 * ff_model.h) are interpolated from, p = sum_a l_a p_a at barycentric
 * coordinates l: the distance d_a of node a to the edge (laws with
 * uses_distance) and the recovered density gradient
 *     G_a = sum_{T ni a} |T| grad rho|_T / sum_{T ni a} |T|
 * (uses_gradient with recover), computed once per set of positions by
 * ff_fpoint_prepare (ff_parts.h, which also has ff_fpoint_at). */
#ifndef FF_FPOINT_H
#define FF_FPOINT_H

#include "ff_err.h"

typedef struct {
    double *dist;    /* nn distance to the edge, of the positions last
                        passed to ff_fpoint_prepare                        */
    double *grho;    /* 2 nn recovered density gradient, likewise          */
    double *wsum;    /* nn the recovery's weights sum_{T ni a} |T|         */
} ff_fpoint_nodal;

/* Zeroed fields for nn nodes. */
int ff_fpoint_init(ff_fpoint_nodal *fp, int nn, ff_err *err);
void ff_fpoint_free(ff_fpoint_nodal *fp);

#endif
