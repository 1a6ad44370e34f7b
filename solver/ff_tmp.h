/* ff_tmp: the output files of a program: where they may go, their
 * temporaries, their renaming into place, the lock that keeps a second
 * writer away, and their removal when the program is stopped by a signal.
 *
 * Every output (a result, a sidecar, a checkpoint, a picture, a table) is
 * written as "OUT.tmp.PID" next to OUT and renamed at the end, so a failed
 * run leaves nothing under OUT.  Rules every writer follows through this
 * module, not by itself:
 *   - OUT must be absent, a regular file, or a symbolic link to one (the
 *     rename replaces the link, never what it names): a device, FIFO,
 *     socket or directory under that name is refused as bad input, before
 *     any work and again at the rename (ff_tmp_target);
 *   - the temporary is created with O_CREAT | O_EXCL | O_NOFOLLOW, so a
 *     file or symbolic link planted under its name is refused, never
 *     followed or truncated (ff_tmp_open);
 *   - a run holds an advisory lock (flock) on OUT.lock for its duration,
 *     and a second run writing the same OUT is refused (ff_tmp_lock);
 *   - a file is deleted only when it is the one this process made
 *     (ff_tmp_remove compares device and inode).
 * The signal handler unlinks every armed path (static copies: it must not
 * allocate) and _exits with 128 + the signal number, as a shell reports a
 * killed job.  SIGKILL cannot be caught: `make clean-tmp` removes what it
 * leaves. */
#ifndef FF_TMP_H
#define FF_TMP_H

#include <limits.h>
#include <stdio.h>
#include <sys/types.h>

#include "ff_err.h"

/* Install the handler on every catchable signal whose default action
 * ends the process: INT, TERM, HUP, QUIT, ALRM, USR1, USR2, XCPU,
 * VTALRM, PROF, POLL, PWR, STKFLT (temporaries removed, exit 128 + N), and
 * ILL, ABRT, FPE, SEGV, BUS, SYS, TRAP (temporaries removed, then the
 * default action, core dump included).  A signal ignored when the program
 * started (nohup, a background job of a non-interactive shell) or already
 * handled (a sanitizer's handler) is left as it is.  SIGPIPE and SIGXFSZ
 * are ignored: the write fails with EPIPE or EFBIG and the caller reports
 * it (exit 3) instead of being killed with its temporaries left. */
int ff_tmp_catch_signals(ff_err *err);

/* FF_EIO (one line) when a write to stdout or stderr failed so far (a
 * closed pipe: SIGPIPE is ignored), after flushing stdout. */
int ff_tmp_std_streams(ff_err *err);

/* At most this many files armed at once (a result, its sidecar, its
 * checkpoint, the locks). */
#define FF_TMP_SLOTS 8

/* A file a signal must remove from now on, in *slot (-1 on failure).
 * FF_EINPUT if the path is longer than PATH_MAX, FF_ELIB when every slot
 * is taken. */
int ff_tmp_arm(const char *path, int *slot, ff_err *err);

/* Slot's file needs no removal any more (it was renamed or deleted); a
 * slot of -1 is ignored. */
void ff_tmp_disarm(int slot);

/* FF_OK when path is absent, a regular file or a symbolic link to a
 * regular file or to nothing; FF_EINPUT, "PATH: is a FIFO, not a regular
 * file" (a directory, a device, a socket, ...), otherwise. */
int ff_tmp_target(const char *path, ff_err *err);

/* ff_tmp_target, and the name of final's temporary (FINAL.tmp.PID) is
 * free: FF_EINPUT when something, a planted link included, is there
 * already.  For a run to check all its outputs before any work;
 * ff_tmp_open refuses the same again (O_EXCL) when it is time to write. */
int ff_tmp_check(const char *final, ff_err *err);

/* Which file a path named: device and inode (valid = 0: none). */
typedef struct {
    dev_t dev;
    ino_t ino;
    int valid;
} ff_tmp_id;

/* The file path names now (lstat: a link itself); valid = 0 if none. */
void ff_tmp_identify(const char *path, ff_tmp_id *id);

/* Unlink path only when it still names the file id records (made by this
 * process); 1 when it was removed, 0 when left alone. */
int ff_tmp_remove(const char *path, const ff_tmp_id *id);

/* One output being written: FINAL.tmp.PID, renamed to FINAL at commit. */
typedef struct {
    char final[PATH_MAX];
    char tmp[PATH_MAX];
    int slot;    /* signal slot removing tmp, or -1                   */
    int armed;   /* slot is valid (a zeroed t holds nothing)          */
    int created; /* tmp exists and is ours to unlink                  */
    ff_tmp_id id;/* of the file renamed into place by ff_tmp_commit   */
} ff_tmp;

/* Checks final (ff_tmp_target), arms and creates its temporary with
 * O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, mode 0666 less the
 * umask.  *fd is the open descriptor (the caller closes it), or when fd is
 * NULL it is closed here (a library such as HDF5 or PLplot reopens the
 * file by name).  On failure nothing is left on disk: FF_EINPUT for a bad
 * path (missing directory, permission, a planted file), FF_EIO else. */
int ff_tmp_open(ff_tmp *t, const char *final, int *fd, ff_err *err);

/* ff_tmp_open, the descriptor as a stdio stream for writing (NULL and
 * *rc set on failure, nothing left). */
FILE *ff_tmp_fopen(ff_tmp *t, const char *final, int *rc, ff_err *err);

/* Renames the complete temporary to its final name, after checking the
 * final name again (ff_tmp_target: it may have changed during the run);
 * records in t->id the file now under that name.  On failure the
 * temporary is removed.  Disarms either way. */
int ff_tmp_commit(ff_tmp *t, ff_err *err);

/* Removes the temporary if it is still ours and disarms; safe twice, on
 * a t only ff_tmp_init filled and on a zeroed t. */
void ff_tmp_discard(ff_tmp *t);

/* A t that holds nothing (ff_tmp_discard does nothing on it). */
void ff_tmp_init(ff_tmp *t);

/* An advisory lock held on FINAL.lock for the duration of a run. */
typedef struct {
    char path[PATH_MAX];
    int held;    /* fd is open (a zeroed lock holds nothing)          */
    int fd;      /* -1: not held                                      */
    int slot;    /* signal slot removing the lock file, or -1         */
    int created; /* this process created the lock file (removes it)   */
} ff_tmp_lock;

/* Takes flock(LOCK_EX | LOCK_NB) on FINAL.lock (created with O_EXCL |
 * O_NOFOLLOW when absent; the file holds nothing).  FF_EINPUT, "FINAL:
 * another run is writing it (FINAL.lock is locked)", when another process
 * holds it; FF_EINPUT also for a lock path that cannot be created or is
 * not a regular file.  On a file system without flock (ENOLCK,
 * EOPNOTSUPP) the run goes on unlocked (fd kept, nothing refused). */
int ff_tmp_lock_take(ff_tmp_lock *lk, const char *final, ff_err *err);

/* Releases the lock; the lock file is removed when this process created
 * it and it is still the same file.  Safe twice, on a lock only
 * ff_tmp_lock_init filled and on a zeroed lock. */
void ff_tmp_lock_drop(ff_tmp_lock *lk);

/* A lock that is not held (ff_tmp_lock_drop does nothing on it). */
void ff_tmp_lock_init(ff_tmp_lock *lk);

#endif
