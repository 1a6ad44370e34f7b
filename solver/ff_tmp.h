/* ff_tmp: the temporary output file of a program, removed when the program
 * is stopped by SIGINT, SIGTERM or SIGHUP.
 *
 * A result file is written as "OUT.tmp.PID" next to OUT and renamed at the
 * end (ff_h5.c), so a failed run leaves nothing under OUT; without this
 * module an interrupted run would leave the temporary behind.  The handler
 * unlinks every armed path (static copies: it must not allocate) and
 * _exits with 128 + the signal number, as a shell reports a killed job.
 * SIGKILL cannot be caught: `make clean-tmp` removes what it leaves. */
#ifndef FF_TMP_H
#define FF_TMP_H

#include "ff_err.h"

/* Install the handler for SIGINT, SIGTERM and SIGHUP, except for a signal
 * ignored when the program started (nohup, a background job of a
 * non-interactive shell): that choice of the caller is kept. */
int ff_tmp_catch_signals(ff_err *err);

/* At most this many files armed at once (a result, its checkpoint). */
#define FF_TMP_SLOTS 4

/* A file a signal must remove from now on, in *slot (-1 on failure).
 * FF_EINPUT if the path is longer than PATH_MAX, FF_ELIB when every slot
 * is taken. */
int ff_tmp_arm(const char *path, int *slot, ff_err *err);

/* Slot's file needs no removal any more (it was renamed or deleted); a
 * slot of -1 is ignored. */
void ff_tmp_disarm(int slot);

#endif
