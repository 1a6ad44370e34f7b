/* ff_ckpt: checkpoints and the history of a restart; see ff_ckpt.h. */
#define _POSIX_C_SOURCE 200809L

#include "ff_ckpt.h"

#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "ff_clock.h"
#include "ff_state.h"
#include "ff_xdmf.h"

/* Every file the run may write must be absent or regular, and the
 * names of their temporaries free. */
static int check_targets(const char *out, const char *ckpt, ff_err *err)
{
    char x[4200];
    FF_TRY(ff_tmp_check(out, err));
    FF_TRY(ff_xdmf_name(out, x, sizeof x, err));
    FF_TRY(ff_tmp_check(x, err));
    FF_TRY(ff_tmp_check(ckpt, err));
    FF_TRY(ff_xdmf_name(ckpt, x, sizeof x, err));
    return ff_tmp_check(x, err);
}

int ff_ckpt_init(ff_ckpt *c, const char *out, const ff_scene *s, ff_err *err)
{
    memset(c, 0, sizeof *c);
    ff_tmp_lock_init(&c->lock_out);
    ff_tmp_lock_init(&c->lock_ckpt);
    c->every = s->checkpoint_every;
    c->wall = s->checkpoint_wall;
    c->last = ff_clock_now();
    int rc = ff_state_checkpoint_name(out, c->path, sizeof c->path, err);
    if (!rc) rc = check_targets(out, c->path, err);
    if (!rc) rc = ff_tmp_lock_take(&c->lock_out, out, err);
    if (!rc) rc = ff_tmp_lock_take(&c->lock_ckpt, c->path, err);
    if (rc) ff_ckpt_release(c);
    return rc;
}

void ff_ckpt_release(ff_ckpt *c)
{
    ff_tmp_lock_drop(&c->lock_ckpt);
    ff_tmp_lock_drop(&c->lock_out);
}

int ff_ckpt_due(const ff_ckpt *c, long n)
{
    return (c->every > 0 && n > 0 && n % c->every == 0) ||
           (c->wall > 0 && ff_clock_now() - c->last >= c->wall);
}

int ff_ckpt_write(ff_ckpt *c, ff_h5 *h, ff_h5_fill fill, void *ctx,
                  ff_err *err)
{
    char x[4200];
    FF_TRY(ff_xdmf_name(c->path, x, sizeof x, err));
    FF_TRY(ff_h5_checkpoint(h, c->path, fill, ctx, err));
    /* what now stands under the names is ours (both are locked) */
    ff_tmp_identify(c->path, &c->id_h5);
    FF_TRY(ff_xdmf_write(c->path, err));
    ff_tmp_identify(x, &c->id_xdmf);
    c->written++;
    c->last = ff_clock_now();
    return FF_OK;
}

void ff_ckpt_remove(const ff_ckpt *c)
{
    char x[4200];
    ff_err e = {0, ""};
    if (!c->written) return;
    ff_tmp_remove(c->path, &c->id_h5);
    if (!ff_xdmf_name(c->path, x, sizeof x, &e)) ff_tmp_remove(x, &c->id_xdmf);
}

int ff_ckpt_resume(ff_h5 *h, const ff_scene *s, int snapshots, long *rows,
                   long *frames, ff_err *err)
{
    char file[600], group[256];
    *rows = *frames = 0;
    if (s->init != FF_INIT_FILE) return FF_OK;
    FF_TRY(ff_state_spec(s->init_file, file, sizeof file, group, sizeof group,
                         err));
    /* the end of a history: its rows and frames all precede the state */
    if (group[0] && strcmp(group, "/checkpoint") && strcmp(group, "/final"))
        return FF_OK;
    FF_TRY(ff_h5_series_import(h, file, rows, err));
    if (snapshots) {
        FF_TRY(ff_h5_import(h, file, "/frames", frames, err));
        if (*frames < 0) *frames = 0;
    }
    return FF_OK;
}
