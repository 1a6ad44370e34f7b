/* ff_ckpt: checkpoints and the history of a restart; see ff_ckpt.h. */
#define _POSIX_C_SOURCE 200809L

#include "ff_ckpt.h"

#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "ff_clock.h"
#include "ff_state.h"
#include "ff_xdmf.h"

int ff_ckpt_init(ff_ckpt *c, const char *out, const ff_scene *s, ff_err *err)
{
    memset(c, 0, sizeof *c);
    c->every = s->checkpoint_every;
    c->wall = s->checkpoint_wall;
    c->last = ff_clock_now();
    return ff_state_checkpoint_name(out, c->path, sizeof c->path, err);
}

int ff_ckpt_due(const ff_ckpt *c, long n)
{
    return (c->every > 0 && n > 0 && n % c->every == 0) ||
           (c->wall > 0 && ff_clock_now() - c->last >= c->wall);
}

int ff_ckpt_write(ff_ckpt *c, ff_h5 *h, ff_h5_fill fill, void *ctx,
                  ff_err *err)
{
    FF_TRY(ff_h5_checkpoint(h, c->path, fill, ctx, err));
    FF_TRY(ff_xdmf_write(c->path, err));
    c->written++;
    c->last = ff_clock_now();
    return FF_OK;
}

void ff_ckpt_remove(const ff_ckpt *c)
{
    char x[4200];
    ff_err e = {0, ""};
    if (!c->written) return;
    unlink(c->path);
    if (!ff_xdmf_name(c->path, x, sizeof x, &e)) unlink(x);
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
