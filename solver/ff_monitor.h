/* ff_monitor: the progress lines of ffsim and ffsweep on stderr.
 *
 * Every line is complete (ends in a newline and is flushed at once), so
 * it reaches a log under make, CI, nohup or a batch queue as it happens,
 * and lines of programs run in parallel interleave whole; each names what
 * it is about (the output file, or the panel and curve).
 *   sweep point  one line per steady state of a sweep (both passes) and
 *                per ffsim steady solve: swept value, converged or the
 *                reason, steps, factorisations, V, E, wall time
 *   transient    a line every `every` seconds of wall time (10 s) with the
 *                step, t / t_end, V, E and the time left
 *   -q           none of these; -v adds the drivers' own traces
 * When stderr is a terminal, a status line (rewritten in place, cleared
 * before every complete line) also shows the overall progress: for a
 * sweep both passes, fine and coarse, and a time left that counts them. */
#ifndef FF_MONITOR_H
#define FF_MONITOR_H

#include <stdio.h>

#include "ff_steady.h"

typedef struct {
    FILE *out;
    char name[256];   /* "ffsweep fig2a a1", "ffsim build/x.h5"     */
    int quiet, tty;
    double t0, last;  /* wall clock at start and at the last line   */
    double every;     /* seconds between transient lines            */
    int status;       /* a status line is showing                   */
    /* sweeps: two passes (fine, coarse) of n points each            */
    int n, done[2];
    double wall[2];   /* wall time spent in each pass               */
    double coarse_guess; /* cost of a coarse point / a fine one, until
                            one is measured (0: no coarse pass)     */
} ff_monitor;

/* Start monitoring on out; name prefixes every line. */
void ff_monitor_init(ff_monitor *m, FILE *out, const char *name, int quiet);

/* A sweep of n points per pass; coarse_guess as above (0: one pass). */
void ff_monitor_sweep(ff_monitor *m, int n, double coarse_guess);

/* Point i (0-based) of pass (0 fine, 1 coarse) done: param = value (param
 * NULL: an ffsim steady solve), its report, V and E. */
void ff_monitor_point(ff_monitor *m, int pass, int i, const char *param,
                      double value, const ff_steady_report *rep, double V,
                      double E);

/* A transient run at step, time t of t_end, V, E: a line when `every`
 * seconds passed since the last one (force: now). */
void ff_monitor_step(ff_monitor *m, long step, double t, double t_end,
                     double V, double E, int force);

/* A free-form line (printf) with the name in front, unless quiet. */
void ff_monitor_say(ff_monitor *m, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* Clear the status line. */
void ff_monitor_done(ff_monitor *m);

#endif
