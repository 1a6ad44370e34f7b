/* ff_tmp: remove the temporary output file on SIGINT, SIGTERM, SIGHUP. */
#define _POSIX_C_SOURCE 200809L

#include "ff_tmp.h"

#include <errno.h>
#include <limits.h>
#include <signal.h>
#include <string.h>
#include <unistd.h>

/* The only process-wide state of the solver: what the signal handler needs,
 * and it can reach nothing else.  armed is cleared before path changes, so
 * the handler never reads a half-written path. */
static char tmp_path[PATH_MAX];
static volatile sig_atomic_t tmp_armed;

/* Async-signal-safe: unlink and _exit only. */
static void on_signal(int sig)
{
    if (tmp_armed) unlink(tmp_path);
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

int ff_tmp_arm(const char *path, ff_err *err)
{
    size_t n = strlen(path);
    tmp_armed = 0;
    if (n >= sizeof tmp_path)
        return ff_err_set(err, FF_EINPUT, "%.100s...: path longer than %zu "
                          "bytes", path, sizeof tmp_path - 1);
    memcpy(tmp_path, path, n + 1);
    tmp_armed = 1;
    return FF_OK;
}

void ff_tmp_disarm(void)
{
    tmp_armed = 0;
}
