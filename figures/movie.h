/* movie: what a movie is made of, read from the solver's HDF5 results --
 * the list of its frames (the frames /frames/frame_KKKK of a transient run,
 * or the converged snapshots /CURVE/snap_KKKK of a sweep's single curve, in
 * sweep order), the curve or time series drawn in its insets, and the
 * colour ranges and windows shared by all its frames (so that colours and
 * scales mean the same in every frame).  Reading goes through panel.c:
 * a missing or malformed input exits with a message naming the file. */
#ifndef MOVIE_H
#define MOVIE_H

#include <hdf5.h>

#include "panel.h"

typedef struct {
    const char *file;   /* the HDF5 input                                 */
    hid_t f;
    int transient;      /* 1: frames of a transient run; 0: a sweep       */
    int n;              /* frames                                         */
    char (*group)[128]; /* n: the HDF5 group of each frame                */
    double *key;        /* n: its time (transient) or swept value (sweep) */
    double *E, *V;      /* n: its efficiency and velocity                 */
    int has_v0;         /* some frame has a v0 field                      */
    /* insets: the sweep's points (unconverged ones flagged), or the time
     * series */
    int nc;
    double *cx, *cE, *cV, *cY; /* cY: transient centre Yc(t), else NULL   */
    int *cok;           /* nc: 1 converged (every row of a time series)   */
    char param[64];     /* the swept key "section.key"; "t" transient    */
    /* ranges over all frames */
    double rlo, rhi;    /* rho / rho*                                     */
    double clo, chi;    /* log10 eta_t (when the frames have eta_t)       */
    double half;        /* half width of a square window holding any frame
                           around its own centre                          */
    double box[4];      /* xmin, xmax, ymin, ymax over all frames (lab)   */
    double Xc0, Yc0;    /* transient: the centre of the first frame       */
} movie;

/* Read the frame list, insets and ranges of the results file; transient
 * selects the kind of input expected (exits with a message otherwise, or
 * when there is no frame). */
void movie_open(movie *m, const char *file, int transient);

/* The fields of frame k (0 <= k < m->n). */
void movie_frame(const movie *m, int k, snapshot *s);

/* The frame shown as the movie's still: the last frame of a transient run
 * (the steady state), the middle frame of a sweep. */
int movie_still_frame(const movie *m);

void movie_close(movie *m);

#endif
