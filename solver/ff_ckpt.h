/* ff_ckpt: checkpoints of a run in progress, and the history a restart
 * takes over.
 *
 * A checkpoint is a complete result file OUT.ckpt.h5 (ff_h5_checkpoint:
 * everything written so far, the series up to now, the current state in
 * /checkpoint in the snapshot layout, ff_snap.h) with its XDMF sidecar
 * OUT.ckpt.xdmf, each written under a temporary name and renamed into
 * place: at any moment the file under that name is the last complete
 * checkpoint, readable while the run goes on and after it is killed.  The
 * sidecar follows its checkpoint; each checkpoint holds everything the
 * previous one did, so a sidecar one checkpoint old still resolves.  It
 * is written every output.checkpoint_every steps (ffsim) or points
 * (ffsweep) and whenever output.checkpoint_wall seconds passed since the
 * last one, and removed when the run commits its result (which holds all
 * of it).  Restart: time.init = OUT.ckpt.h5 (ff_state.h). */
#ifndef FF_CKPT_H
#define FF_CKPT_H

#include "ff_h5.h"
#include "ff_scene.h"
#include "ff_tmp.h"

typedef struct {
    char path[4096]; /* OUT.ckpt.h5                                  */
    int every;       /* steps or points between checkpoints (0: off) */
    double wall;     /* seconds between checkpoints (0: off)         */
    double last;     /* wall clock of the last one (or of the start) */
    long written;
    ff_tmp_id id_h5, id_xdmf; /* the files the last checkpoint made */
    ff_tmp_lock lock_out, lock_ckpt; /* OUT.lock, OUT.ckpt.h5.lock   */
} ff_ckpt;

/* Checkpoints of the run writing out, with the scene's output keys, and
 * the claim of that run on its files, before any work: out, its sidecar,
 * the checkpoint and its sidecar are each absent or a regular file
 * (ff_tmp_target), and the run holds the locks of out and of the
 * checkpoint (ff_tmp_lock_take: a second run writing either is refused,
 * FF_EINPUT) until ff_ckpt_release.  On failure nothing is held. */
int ff_ckpt_init(ff_ckpt *c, const char *out, const ff_scene *s, ff_err *err);

/* Releases what ff_ckpt_init holds (safe twice, and after a failed
 * ff_ckpt_init). */
void ff_ckpt_release(ff_ckpt *c);

/* 1 when a checkpoint is due after step (or point) n. */
int ff_ckpt_due(const ff_ckpt *c, long n);

/* Write the checkpoint of h (fill adds the state) and its sidecar. */
int ff_ckpt_write(ff_ckpt *c, ff_h5 *h, ff_h5_fill fill, void *ctx,
                  ff_err *err);

/* Remove the checkpoint and its sidecar after the result is committed:
 * only the files this run's last checkpoint made and that are still
 * there (ff_tmp_remove); a file another run or the user put under those
 * names is left alone. */
void ff_ckpt_remove(const ff_ckpt *c);

/* A run started from a saved state (time.init = FILE) that is the end of
 * a saved history (group /checkpoint or /final, the default) takes the
 * history over: the series rows (*rows of them) and, when snapshots is
 * set, the frames group (*frames members); both 0 otherwise. */
int ff_ckpt_resume(ff_h5 *h, const ff_scene *s, int snapshots, long *rows,
                   long *frames, ff_err *err);

#endif
