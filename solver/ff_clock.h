/* ff_clock: wall-clock time for the solver's timings, progress lines and
 * checkpoint intervals. */
#ifndef FF_CLOCK_H
#define FF_CLOCK_H

/* Seconds on the monotonic clock (CLOCK_MONOTONIC: unaffected by changes
 * of the system time), from an arbitrary origin. */
double ff_clock_now(void);

#endif
