/* ff_clock: the monotonic clock in seconds. */
#include "ff_clock.h"

#include <time.h>

double ff_clock_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}
