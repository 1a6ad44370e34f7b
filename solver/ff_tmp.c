/* ff_tmp: output files, their temporaries, locks and signals; see ff_tmp.h. */
#define _POSIX_C_SOURCE 200809L
#define _DEFAULT_SOURCE 1

#include "ff_tmp.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <string.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

/* The only process-wide state of the solver: what the signal handler needs,
 * and it can reach nothing else.  A slot's armed flag is cleared before its
 * path changes, so the handler never reads a half-written path.  Several
 * files can be armed at once (a result and its checkpoint being written). */
static char tmp_path[FF_TMP_SLOTS][PATH_MAX];
static volatile sig_atomic_t tmp_armed[FF_TMP_SLOTS];

/* Signals that end the process by default and can be caught: the
 * asynchronous ones (exit 128 + N after the cleanup) ... */
static const int stop_sigs[] = {
    SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGALRM, SIGUSR1, SIGUSR2, SIGXCPU,
    SIGVTALRM, SIGPROF,
#ifdef SIGPOLL
    SIGPOLL,
#endif
#ifdef SIGPWR
    SIGPWR,
#endif
#ifdef SIGSTKFLT
    SIGSTKFLT,
#endif
};
/* ... and the faults (the default action after the cleanup: a core). */
static const int fault_sigs[] = {SIGILL, SIGABRT, SIGFPE, SIGSEGV, SIGBUS,
                                 SIGSYS, SIGTRAP};
/* Ignored: the failed write is reported by its caller instead. */
static const int ignored_sigs[] = {SIGPIPE, SIGXFSZ};

#define NELEM(a) (sizeof(a) / sizeof((a)[0]))

static int is_fault(int sig)
{
    for (size_t k = 0; k < NELEM(fault_sigs); k++)
        if (fault_sigs[k] == sig) return 1;
    return 0;
}

/* Async-signal-safe: unlink, sigaction, raise and _exit only. */
static void on_signal(int sig)
{
    for (int k = 0; k < FF_TMP_SLOTS; k++)
        if (tmp_armed[k]) unlink(tmp_path[k]);
    if (is_fault(sig)) { /* delivered again on return, by default */
        struct sigaction sa;
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = SIG_DFL;
        sigemptyset(&sa.sa_mask);
        sigaction(sig, &sa, NULL);
        raise(sig);
        return;
    }
    _exit(128 + sig);
}

/* Sets sig's action to handler when its current action is the default
 * one (an ignored or already handled signal is kept). */
static int set_if_default(int sig, void (*handler)(int), ff_err *err)
{
    struct sigaction old, sa;
    if (sigaction(sig, NULL, &old) != 0)
        return ff_err_set(err, FF_ELIB, "sigaction(%d): %s", sig,
                          strerror(errno));
    if (old.sa_handler != SIG_DFL || (old.sa_flags & SA_SIGINFO)) return FF_OK;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = handler;
    sigfillset(&sa.sa_mask); /* no second signal inside the handler */
    if (sigaction(sig, &sa, NULL) != 0)
        return ff_err_set(err, FF_ELIB, "sigaction(%d): %s", sig,
                          strerror(errno));
    return FF_OK;
}

int ff_tmp_catch_signals(ff_err *err)
{
    for (size_t k = 0; k < NELEM(stop_sigs); k++)
        FF_TRY(set_if_default(stop_sigs[k], on_signal, err));
    for (size_t k = 0; k < NELEM(fault_sigs); k++)
        FF_TRY(set_if_default(fault_sigs[k], on_signal, err));
    for (size_t k = 0; k < NELEM(ignored_sigs); k++)
        if (signal(ignored_sigs[k], SIG_IGN) == SIG_ERR)
            return ff_err_set(err, FF_ELIB, "signal(%d): %s", ignored_sigs[k],
                              strerror(errno));
    return FF_OK;
}

int ff_tmp_std_streams(ff_err *err)
{
    errno = 0;
    int flush_failed = fflush(stdout) != 0;
    int e = flush_failed ? errno : 0;
    if (flush_failed || ferror(stdout))
        return ff_err_set(err, FF_EIO, "standard output: write failed: %s",
                          e ? strerror(e) : "an earlier write failed");
    if (ferror(stderr))
        return ff_err_set(err, FF_EIO, "standard error: write failed");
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

/* ---- where an output may go ------------------------------------------ */

static const char *kind_of(mode_t m)
{
    if (S_ISDIR(m)) return "a directory";
    if (S_ISFIFO(m)) return "a FIFO";
    if (S_ISCHR(m)) return "a character device";
    if (S_ISBLK(m)) return "a block device";
    if (S_ISSOCK(m)) return "a socket";
    return "not a regular file";
}

int ff_tmp_target(const char *path, ff_err *err)
{
    struct stat st;
    if (lstat(path, &st) != 0) {
        if (errno == ENOENT) return FF_OK; /* a new file */
        return ff_err_set(err, FF_EINPUT, "%s: %s", path, strerror(errno));
    }
    if (S_ISREG(st.st_mode)) return FF_OK;
    if (S_ISLNK(st.st_mode)) { /* the rename replaces the link itself */
        if (stat(path, &st) != 0 || S_ISREG(st.st_mode)) return FF_OK;
        return ff_err_set(err, FF_EINPUT, "%s: a link to %s, not a regular "
                          "file: refused as output", path, kind_of(st.st_mode));
    }
    return ff_err_set(err, FF_EINPUT, "%s: is %s, not a regular file: refused "
                      "as output", path, kind_of(st.st_mode));
}

/* The temporary of final: FINAL.tmp.PID into buf of n bytes. */
static int tmp_name(const char *final, char *buf, size_t n, ff_err *err)
{
    int r = snprintf(buf, n, "%s.tmp.%ld", final, (long)getpid());
    if (r < 0 || (size_t)r >= n)
        return ff_err_set(err, FF_EINPUT, "%.100s...: path longer than %zu "
                          "bytes", final, n - 16);
    return FF_OK;
}

int ff_tmp_check(const char *final, ff_err *err)
{
    char tmp[PATH_MAX];
    struct stat st;
    FF_TRY(ff_tmp_target(final, err));
    FF_TRY(tmp_name(final, tmp, sizeof tmp, err));
    if (lstat(tmp, &st) == 0)
        return ff_err_set(err, FF_EINPUT, "%s: its temporary %s exists already "
                          "(not made by this run): refused", final, tmp);
    return FF_OK;
}

void ff_tmp_identify(const char *path, ff_tmp_id *id)
{
    struct stat st;
    memset(id, 0, sizeof *id);
    if (lstat(path, &st) != 0) return;
    id->dev = st.st_dev;
    id->ino = st.st_ino;
    id->valid = 1;
}

int ff_tmp_remove(const char *path, const ff_tmp_id *id)
{
    ff_tmp_id now;
    if (!id->valid) return 0;
    ff_tmp_identify(path, &now);
    if (!now.valid || now.dev != id->dev || now.ino != id->ino) return 0;
    return unlink(path) == 0;
}

/* ---- temporaries ------------------------------------------------------ */

void ff_tmp_init(ff_tmp *t)
{
    t->final[0] = t->tmp[0] = '\0';
    t->slot = -1;
    t->armed = t->created = 0;
    memset(&t->id, 0, sizeof t->id);
}

/* The status of a failed creation: bad input when the path is at fault. */
static int create_status(int e)
{
    return e == ENOENT || e == ENOTDIR || e == EACCES || e == EPERM ||
                   e == EEXIST || e == ELOOP || e == EISDIR || e == EROFS ||
                   e == ENAMETOOLONG
               ? FF_EINPUT
               : FF_EIO;
}

int ff_tmp_open(ff_tmp *t, const char *final, int *fd, ff_err *err)
{
    ff_tmp_init(t);
    if (fd) *fd = -1;
    if (!final || !*final)
        return ff_err_set(err, FF_EINPUT, "output: empty file name");
    FF_TRY(tmp_name(final, t->tmp, sizeof t->tmp, err));
    memcpy(t->final, final, strlen(final) + 1);
    FF_TRY(ff_tmp_target(final, err));
    FF_TRY(ff_tmp_arm(t->tmp, &t->slot, err));
    t->armed = 1;
    int d = open(t->tmp, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC,
                 0666);
    if (d < 0) {
        int e = errno;
        ff_tmp_discard(t);
        return ff_err_set(err, create_status(e), "%s: cannot create %s: %s",
                          final, t->tmp, strerror(e));
    }
    t->created = 1;
    if (fd) {
        *fd = d;
        return FF_OK;
    }
    if (close(d) != 0) {
        int e = errno;
        ff_tmp_discard(t);
        return ff_err_set(err, FF_EIO, "%s: %s: %s", final, t->tmp, strerror(e));
    }
    return FF_OK;
}

FILE *ff_tmp_fopen(ff_tmp *t, const char *final, int *rc, ff_err *err)
{
    int fd;
    if ((*rc = ff_tmp_open(t, final, &fd, err))) return NULL;
    FILE *f = fdopen(fd, "w");
    if (!f) {
        int e = errno;
        close(fd);
        ff_tmp_discard(t);
        *rc = ff_err_set(err, FF_EIO, "%s: %s", t->tmp, strerror(e));
    }
    return f;
}

int ff_tmp_commit(ff_tmp *t, ff_err *err)
{
    int rc = ff_tmp_target(t->final, err);
    ff_tmp_id id;
    ff_tmp_identify(t->tmp, &id);
    if (!rc && rename(t->tmp, t->final) != 0)
        rc = ff_err_set(err, FF_EIO, "%s: rename to %s: %s", t->tmp, t->final,
                        strerror(errno));
    if (!rc) {
        t->created = 0;
        t->id = id;
    }
    ff_tmp_discard(t);
    return rc;
}

void ff_tmp_discard(ff_tmp *t)
{
    if (t->created) unlink(t->tmp);
    t->created = 0;
    if (t->armed) ff_tmp_disarm(t->slot);
    t->armed = 0;
    t->slot = -1;
}

/* ---- the lock of a run ------------------------------------------------ */

void ff_tmp_lock_init(ff_tmp_lock *lk)
{
    lk->path[0] = '\0';
    lk->fd = lk->slot = -1;
    lk->held = lk->created = 0;
}

/* 1 when descriptor fd is the file path names now (not unlinked or
 * replaced by the run that released it since we opened it). */
static int still_named(int fd, const char *path)
{
    struct stat a, b;
    return fstat(fd, &a) == 0 && lstat(path, &b) == 0 && a.st_dev == b.st_dev &&
           a.st_ino == b.st_ino;
}

/* One attempt: 0 with the lock held, 1 to try again (the file went away
 * under us), else an error status. */
static int lock_once(ff_tmp_lock *lk, const char *final, ff_err *err)
{
    int created = 1;
    int fd = open(lk->path, O_RDWR | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC,
                  0666);
    if (fd < 0 && errno == EEXIST) {
        created = 0;
        fd = open(lk->path, O_RDWR | O_NOFOLLOW | O_CLOEXEC);
        if (fd < 0 && errno == ENOENT) return 1;
    }
    if (fd < 0)
        return ff_err_set(err, create_status(errno), "%s: cannot create its "
                          "lock %s: %s", final, lk->path, strerror(errno));
    if (flock(fd, LOCK_EX | LOCK_NB) != 0) {
        int e = errno;
        if (e == ENOLCK || e == EOPNOTSUPP || e == ENOSYS) { /* unlocked */
            lk->fd = fd;
            lk->held = 1;
            lk->created = 0;
            return FF_OK;
        }
        close(fd);
        if (e == EWOULDBLOCK)
            return ff_err_set(err, FF_EINPUT, "%s: another run is writing it "
                              "(%s is locked)", final, lk->path);
        return ff_err_set(err, FF_EIO, "%s: flock: %s", lk->path, strerror(e));
    }
    if (!still_named(fd, lk->path)) {
        close(fd);
        return 1;
    }
    lk->fd = fd;
    lk->held = 1;
    lk->created = created;
    int rc = created ? ff_tmp_arm(lk->path, &lk->slot, err) : FF_OK;
    if (rc) ff_tmp_lock_drop(lk);
    return rc;
}

int ff_tmp_lock_take(ff_tmp_lock *lk, const char *final, ff_err *err)
{
    ff_tmp_lock_init(lk);
    int n = snprintf(lk->path, sizeof lk->path, "%s.lock", final);
    if (n < 0 || (size_t)n >= sizeof lk->path)
        return ff_err_set(err, FF_EINPUT, "%.100s...: path longer than %zu "
                          "bytes", final, sizeof lk->path - 6);
    FF_TRY(ff_tmp_target(lk->path, err));
    for (int k = 0; k < 5; k++) {
        int rc = lock_once(lk, final, err);
        if (rc != 1) return rc;
    }
    return ff_err_set(err, FF_EIO, "%s: its lock %s keeps disappearing", final,
                      lk->path);
}

void ff_tmp_lock_drop(ff_tmp_lock *lk)
{
    if (!lk->held || lk->fd < 0) return;
    /* unlinked while still held: no other run can hold this file now */
    if (lk->created && still_named(lk->fd, lk->path)) unlink(lk->path);
    ff_tmp_disarm(lk->slot);
    close(lk->fd);
    ff_tmp_lock_init(lk);
}
