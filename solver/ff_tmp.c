/* ff_tmp: remove the temporary output file on SIGINT, SIGTERM, SIGHUP. */
#define _POSIX_C_SOURCE 200809L

#include "ff_tmp.h"

#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <string.h>
#include <unistd.h>

/* The only process-wide state of the solver: what the signal handler needs,
 * and it can reach nothing else.  A slot's armed flag is cleared before its
 * path changes, so the handler never reads a half-written path.  Several
 * files can be armed at once (a result and its checkpoint being written). */
static char tmp_path[FF_TMP_SLOTS][PATH_MAX];
static volatile sig_atomic_t tmp_armed[FF_TMP_SLOTS];

/* Async-signal-safe: unlink and _exit only. */
static void on_signal(int sig)
{
    for (int k = 0; k < FF_TMP_SLOTS; k++)
        if (tmp_armed[k]) unlink(tmp_path[k]);
    _exit(128 + sig);
}

int ff_tmp_catch_signals(ff_err *err)
{
    static const int sigs[] = {SIGINT, SIGTERM, SIGHUP};
    for (size_t k = 0; k < sizeof sigs / sizeof sigs[0]; k++) {
        struct sigaction old, sa;
        if (sigaction(sigs[k], NULL, &old) != 0)
            return ff_err_set(err, FF_ELIB, "sigaction(%d): %s", sigs[k],
                              strerror(errno));
        if (old.sa_handler == SIG_IGN) continue;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_signal;
        sigfillset(&sa.sa_mask); /* no second signal inside the handler */
        if (sigaction(sigs[k], &sa, NULL) != 0)
            return ff_err_set(err, FF_ELIB, "sigaction(%d): %s", sigs[k],
                              strerror(errno));
    }
    return FF_OK;
}

int ff_tmp_arm(const char *path, int *slot, ff_err *err)
{
    size_t n = strlen(path);
    *slot = -1;
    if (n >= sizeof tmp_path[0])
        return ff_err_set(err, FF_EINPUT, "%.100s...: path longer than %zu "
                          "bytes", path, sizeof tmp_path[0] - 1);
    for (int k = 0; k < FF_TMP_SLOTS; k++)
        if (!tmp_armed[k]) {
            memcpy(tmp_path[k], path, n + 1);
            tmp_armed[k] = 1;
            *slot = k;
            return FF_OK;
        }
    return ff_err_set(err, FF_ELIB, "%s: more than %d temporary files open "
                      "at once", path, FF_TMP_SLOTS);
}

void ff_tmp_disarm(int slot)
{
    if (slot >= 0 && slot < FF_TMP_SLOTS) tmp_armed[slot] = 0;
}
