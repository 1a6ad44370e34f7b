/* ffsim: simulate one scene in time and write its HDF5 result.
 *
 *   ffsim SCENE.ini -o OUT.h5 [-s section.key=value]... [-q] [-v] [-S]
 *   ffsim SCENE.ini --check [-s section.key=value]...
 *
 * -q: no progress lines and no summary line on stderr; -v: also trace the
 * steady-state driver (every pseudo-time step, residuals labelled), each
 * frame written by a transient run with output.snapshot_every > 0 and each
 * checkpoint; -S: one key=value line on stdout saying how the run ended
 * (make stability collects them); --check: read and check the scene, write
 * and compute nothing.  Progress (ff_monitor.h): a transient run prints a
 * line every 10 s, a steady solve one line at its end.
 *
 * Beside OUT.h5 the run writes OUT.xdmf, its XDMF sidecar (ParaView:
 * open OUT.xdmf), and while it goes the checkpoint OUT.ckpt.h5 (+ .xdmf),
 * a complete result file of the run so far renamed into place every
 * output.checkpoint_every steps or output.checkpoint_wall seconds
 * (ff_ckpt.h), removed when OUT.h5 is committed.  time.init = OUT.ckpt.h5
 * resumes a killed run from it (ff_state.h).
 *
 * Exit status (ff_exit_status): 0 success, 2 bad input (nothing written),
 * 3 library or system failure, 4 numerical failure: no output file for a
 * failed step or set-up; a steady run that does not converge writes its
 * last accepted (finite) state with /steady converged = 0 and its reason,
 * and exits 4; 128 + N when stopped by signal N (any signal that ends a
 * process, ff_tmp.h: the temporary output is removed first); a write to
 * a closed pipe or beyond the file size limit is a failed write, exit 3
 * (SIGPIPE and SIGXFSZ are ignored).  Any -o path, its sidecar, its
 * checkpoint that exists and is not a regular file, or that another run
 * is writing (OUT.lock), is refused with exit 2. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "ff_ckpt.h"
#include "ff_h5.h"
#include "ff_monitor.h"
#include "ff_names.h"
#include "ff_restart.h"
#include "ff_scene.h"
#include "ff_sim.h"
#include "ff_state.h"
#include "ff_tmp.h"
#include "ff_xdmf.h"

/* a transient step that fails is split in two, at most this many times
 * (dt / 64) */
#define SUBSTEP_DEPTH 6
#include "ff_snap.h"
#include "ff_stab.h"
#include "ff_steady.h"

static const char *const columns[] = {
    "t", "dt", "V", "Vgeo", "Vx", "Xc", "Yc", "N", "area", "radius", "E",
    "vc_max", "v_max", "res_rho", "res_shape", "res_V", "force_ratio",
    "rho_min", "rho_max", "quality", "iters"};
#define NCOL ((int)(sizeof columns / sizeof columns[0]))

static void series_row(const ff_diag *d, double *row)
{
    double r[NCOL] = {d->t, d->dt, d->V, d->Vgeo, d->Vx, d->Xc, d->Yc, d->N,
                      d->area, d->radius, d->E, d->vc_max, d->v_max,
                      d->res_rho, d->res_shape, d->res_V, d->force_ratio,
                      d->rho_min, d->rho_max, d->quality, d->iters};
    memcpy(row, r, sizeof r);
}

static int usage(void)
{
    fprintf(stderr, "usage: ffsim SCENE.ini -o OUT.h5 [-s section.key=value]... "
                    "[-q] [-v] [-S]\n"
                    "       ffsim SCENE.ini --check [-s section.key=value]...\n"
                    "  -S       print one key=value summary line of the run on stdout\n"
                    "  --check  only check the scene (exit 0 or 2), compute nothing\n");
    return FF_EINPUT;
}

/* The end state in the snapshot layout (ff_snap.h: a restart can start
 * from it), its step count and the run's timing. */
static int write_final(ff_h5 *h, ff_sim *sim, ff_err *err)
{
    FF_TRY(ff_snap_write(h, "final", sim, err));
    FF_TRY(ff_h5_attr_int(h, "final", "steps", sim->step, err));
    FF_TRY(ff_h5_attr_real(h, "/", "R_star", sim->R_star, err));
    FF_TRY(ff_h5_attr_real(h, "/", "rho_star", sim->rho_star, err));
    const ff_timing *tm = &sim->time;
    FF_TRY(ff_h5_attr_real(h, "timing", "assemble", tm->assemble, err));
    FF_TRY(ff_h5_attr_real(h, "timing", "factor", tm->factor, err));
    FF_TRY(ff_h5_attr_real(h, "timing", "solve", tm->solve, err));
    FF_TRY(ff_h5_attr_real(h, "timing", "mesh", tm->mesh, err));
    FF_TRY(ff_h5_attr_real(h, "timing", "density", tm->density, err));
    FF_TRY(ff_h5_attr_int(h, "timing", "factorizations",
                          ff_sim_factorizations(sim), err));
    return FF_OK;
}

/* /final complete = 1 and reason "" when a transient run reached time.t_end;
 * complete = 0 and the reason (short_of) when it stopped before. */
static int write_complete(ff_h5 *h, const char *short_of, ff_err *err)
{
    FF_TRY(ff_h5_attr_int(h, "final", "complete", !short_of[0], err));
    return ff_h5_attr_str(h, "final", "reason", short_of, err);
}

/* What a checkpoint adds to the copy of the run so far: the state in
 * /checkpoint, the pseudo-time step a steady solve takes next, and the
 * root attributes. */
typedef struct {
    ff_sim *sim;
    double dt_next; /* steady: the next pseudo-time step; 0: transient */
} ckpt_state;

static int fill_checkpoint(ff_h5 *c, void *vctx, ff_err *err)
{
    ckpt_state *k = vctx;
    FF_TRY(ff_snap_write(c, "checkpoint", k->sim, err));
    if (k->dt_next > 0)
        FF_TRY(ff_h5_attr_real(c, "checkpoint", "dt_next", k->dt_next, err));
    FF_TRY(ff_h5_attr_real(c, "/", "R_star", k->sim->R_star, err));
    return ff_h5_attr_real(c, "/", "rho_star", k->sim->rho_star, err);
}

/* The checkpoint now, and a line about it with -v. */
static int checkpoint(ff_ckpt *ck, ff_h5 *h, ff_sim *sim, double dt_next,
                      ff_monitor *mon, int verbose, ff_err *err)
{
    ckpt_state k = {sim, dt_next};
    FF_TRY(ff_ckpt_write(ck, h, fill_checkpoint, &k, err));
    if (verbose)
        ff_monitor_say(mon, "checkpoint %s at step %ld, t = %g", ck->path,
                       sim->step, sim->t);
    return FF_OK;
}

/* The steady driver's hook: a checkpoint when one is due. */
typedef struct {
    ff_ckpt *ck;
    ff_h5 *h;
    ff_monitor *mon;
    int verbose;
} steady_ctx;

static int steady_hook(void *vctx, ff_sim *sim, const ff_steady_report *rep,
                       double dt_next, ff_err *err)
{
    steady_ctx *c = vctx;
    if (!ff_ckpt_due(c->ck, rep->steps)) return FF_OK;
    return checkpoint(c->ck, c->h, sim, dt_next, c->mon, c->verbose, err);
}

static int write_steady(ff_h5 *h, const ff_steady_report *r, ff_err *err)
{
    FF_TRY(ff_h5_attr_int(h, "steady", "converged", r->converged, err));
    FF_TRY(ff_h5_attr_str(h, "steady", "reason", r->converged ? "" : r->reason, err));
    FF_TRY(ff_h5_attr_int(h, "steady", "steps", r->steps, err));
    FF_TRY(ff_h5_attr_int(h, "steady", "rejected", r->rejected, err));
    FF_TRY(ff_h5_attr_int(h, "steady", "iterations", r->iters, err));
    FF_TRY(ff_h5_attr_int(h, "steady", "factorizations", r->factorizations, err));
    FF_TRY(ff_h5_attr_real(h, "steady", "wall", r->wall, err));
    FF_TRY(ff_h5_attr_real(h, "steady", "res_rho", r->res_rho, err));
    FF_TRY(ff_h5_attr_real(h, "steady", "res_shape", r->res_shape, err));
    FF_TRY(ff_h5_attr_real(h, "steady", "res_V", r->res_V, err));
    FF_TRY(ff_h5_attr_int(h, "steady", "newton", r->newton ? 1 : r->newton_failed ? 2 : 0, err));
    FF_TRY(ff_h5_attr_str(h, "steady", "newton_reason", r->newton_reason, err));
    return ff_h5_attr_real(h, "steady", "dt_last", r->dt_last, err);
}

/* /stability of a converged steady state (ff_stab.h): the eigenvalues
 * nearest stability.shift and the leading mode on the /final mesh. */
static int write_stability(ff_h5 *h, ff_sim *sim, ff_err *err)
{
    ff_stab_result r;
    int rc = ff_stab_compute(sim, &r, err);
    int nn = sim->mesh.nn;
    if (!rc) rc = ff_h5_write_array(h, "stability", "lambda_re", r.re, r.n, 1, err);
    if (!rc) rc = ff_h5_write_array(h, "stability", "lambda_im", r.im, r.n, 1, err);
    if (!rc) rc = ff_h5_write_array(h, "stability", "lambda_res", r.res, r.n, 1, err);
    if (!rc) rc = ff_h5_write_array(h, "stability", "mode_rho", r.mode_rho, nn, 1, err);
    if (!rc) rc = ff_h5_write_array(h, "stability", "mode_y", r.mode_y, nn, 2, err);
    if (!rc) rc = ff_h5_write_array(h, "stability", "mode_v", r.mode_v, nn, 2, err);
    if (!rc) rc = ff_h5_attr_int(h, "stability", "unstable", r.n_unstable, err);
    if (!rc) rc = ff_h5_attr_real(h, "stability", "shift", sim->scene->stab_shift, err);
    if (!rc) rc = ff_h5_attr_int(h, "stability", "factorizations", (int)r.factorizations, err);
    if (!rc) rc = ff_h5_attr_int(h, "stability", "solves", r.nops, err);
    if (!rc) rc = ff_h5_attr_real(h, "stability", "wall", r.wall, err);
    if (!rc && sim->verbose)
        fprintf(stderr, "stability: %d modes, leading lambda = %.6g %+.6gi, %d "
                "unstable, %ld factorisation, %d solves, %.2f s\n", r.n,
                r.re[0], r.im[0], r.n_unstable, r.factorizations, r.nops, r.wall);
    ff_stab_free(&r);
    return rc;
}

/* Frame K of a transient run: the fields (ff_snap.h), and the count of
 * frames so far on /frames (so a checkpoint is complete). */
static int write_frame(ff_h5 *h, int k, int every, ff_sim *sim, ff_err *err)
{
    char g[64];
    snprintf(g, sizeof g, FF_FRAME_GROUP, k);
    FF_TRY(ff_snap_write(h, g, sim, err));
    FF_TRY(ff_h5_attr_int(h, "frames", "count", k + 1, err));
    return ff_h5_attr_int(h, "frames", "every", every, err);
}

/* One line of key=value pairs describing how the run ended (-S). */
typedef struct {
    int on, converged, have_rep;
    double N0;
    ff_steady_report rep;
} summary;

static void print_summary(const summary *sm, const ff_sim *sim, int rc,
                          const ff_err *err)
{
    const ff_diag *d = &sim->diag;
    const ff_steady_report *r = &sm->rep;
    printf("converged=%d steps=%ld iterations=%ld rejected=%ld res_rho=%.2e "
           "res_shape=%.2e res_V=%.2e N_drift=%.1e rho_min=%.4f rho_max=%.4f "
           "quality=%.3f wall=%.1f V=%.4e E=%.4e factorizations=%ld newton=%d",
           !rc && sm->converged, sm->have_rep ? r->steps : sim->step,
           sm->have_rep ? r->iters : 0L, sm->have_rep ? r->rejected : 0L,
           sm->have_rep ? r->res_rho : d->res_rho, sm->have_rep ? r->res_shape : d->res_shape,
           sm->have_rep ? r->res_V : d->res_V, fabs(d->N - sm->N0) / sm->N0, d->rho_min,
           d->rho_max, d->quality, sm->have_rep ? r->wall : 0.0, d->V, d->E,
           sm->have_rep ? r->factorizations : 0L,
           sm->have_rep ? (r->newton ? 1 : r->newton_failed ? 2 : 0) : 0);
    if (rc) printf(" reason=%s\n", err->msg);
    else if (sm->have_rep && !sm->converged) printf(" reason=%s\n", r->reason);
    else printf("\n");
}

static int run(const ff_scene *s, const char *out, int argc, char **argv,
               int quiet, int verbose, int want_summary, ff_err *err)
{
    ff_sim sim;
    ff_h5 *h = NULL;
    ff_ckpt ck;
    ff_monitor mon;
    char name[4200];
    summary sm = {want_summary, 0, 0, 0, {0}};
    /* the output first: a path that cannot be written, or that another
     * run is writing, fails before the meshing */
    int rc = ff_ckpt_init(&ck, out, s, err);
    if (!rc) rc = ff_h5_open(&h, out, err);
    if (!rc) rc = ff_sim_init(&sim, s, err);
    if (rc) {
        if (want_summary) printf("converged=0 reason=%s\n", err->msg);
        ff_h5_abort(h);
        ff_ckpt_release(&ck);
        return rc;
    }
    snprintf(name, sizeof name, "ffsim %s", out);
    ff_monitor_init(&mon, stderr, name, quiet);
    sm.N0 = sim.diag.N;
    sim.verbose = verbose;
    int every = s->mode == FF_MODE_TRANSIENT ? s->snapshot_every : 0;
    long rows = 0, frames = 0;
    rc = ff_h5_write_scene(h, s, err);
    if (!rc) rc = ff_h5_write_provenance(h, argc, argv, err);
    if (!rc) rc = ff_h5_series_begin(h, "series", NCOL, columns, err);
    if (!rc) rc = ff_ckpt_resume(h, s, every > 0, &rows, &frames, err);
    if (!rc && (rows || frames))
        ff_monitor_say(&mon, "resuming at step %ld, t = %g from %s: %ld series "
                       "rows and %ld frames taken over", sim.step, sim.t,
                       s->init_file, rows, frames);
    double row[NCOL];
    if (!rc && !rows) {
        series_row(&sim.diag, row);
        rc = ff_h5_series_append(h, row, err);
    }
    ff_steady_report rep;
    int unconverged = 0;
    if (!rc && s->mode == FF_MODE_STEADY) {
        steady_ctx sc = {&ck, h, &mon, verbose};
        /* a saved state (time.init = FILE) is a warm start: steady.method
         * = auto takes Newton from it; a checkpoint of this run (its
         * series rows taken over) resumes the pseudo-time steps instead,
         * so that a resumed run equals the uninterrupted one */
        ff_steady_opts o = {sim.dt_resume, steady_hook, &sc,
                            s->init == FF_INIT_FILE && !rows};
        rc = ff_steady_run(&sim, &o, &rep, err);
        if (!rc) {
            sm.have_rep = 1;
            sm.rep = rep;
            sm.converged = rep.converged;
            ff_monitor_point(&mon, 0, 0, NULL, 0, &rep, sim.diag.V, sim.diag.E);
        }
        if (!rc) rc = write_steady(h, &rep, err);
        if (!rc && rep.converged && s->stab_modes > 0 && s->solver == FF_SOLVER_COUPLED)
            rc = write_stability(h, &sim, err);
        if (!rc) {
            series_row(&sim.diag, row);
            rc = ff_h5_series_append(h, row, err);
        }
        unconverged = !rc && !rep.converged;
    }
    int nframe = (int)frames;
    if (!rc && every > 0 && !frames) rc = write_frame(h, nframe++, every, &sim, err);
    while (!rc && s->mode == FF_MODE_TRANSIENT && sim.t < s->t_end * (1 - 1e-12) &&
           sim.step < s->steps_max) {
        double dt = fmin(s->dt, s->t_end - sim.t);
        rc = ff_sim_advance(&sim, dt, SUBSTEP_DEPTH, err);
        int last = sim.t >= s->t_end * (1 - 1e-12) || sim.step >= s->steps_max;
        if (!rc && (sim.step % s->series_every == 0 || last)) {
            series_row(&sim.diag, row);
            rc = ff_h5_series_append(h, row, err);
        }
        int framed = !rc && every > 0 && (sim.step % every == 0 || last);
        if (framed) rc = write_frame(h, nframe++, every, &sim, err);
        if (!rc && verbose && framed)
            ff_monitor_say(&mon, "frame %d at step %ld, t = %g, V = %.6e, "
                           "res_rho %.2e res_shape %.2e", nframe - 1, sim.step,
                           sim.t, sim.diag.V, sim.diag.res_rho, sim.diag.res_shape);
        if (!rc && !last && ff_ckpt_due(&ck, sim.step))
            rc = checkpoint(&ck, h, &sim, 0.0, &mon, verbose, err);
        if (!rc)
            ff_monitor_step(&mon, sim.step, sim.t, s->t_end, sim.diag.V,
                            sim.diag.E, verbose > 1);
    }
    ff_monitor_done(&mon);
    char short_of[512] = "";
    if (!rc && s->mode == FF_MODE_TRANSIENT && sim.t < s->t_end * (1 - 1e-12))
        snprintf(short_of, sizeof short_of, "time.steps_max = %d steps reached "
                 "at t = %.17g, before time.t_end = %g", s->steps_max, sim.t,
                 s->t_end);
    if (!rc) rc = write_final(h, &sim, err);
    if (!rc && s->mode == FF_MODE_TRANSIENT)
        rc = write_complete(h, short_of, err);
    if (!rc) {
        rc = ff_h5_commit(h, err);
        h = NULL;
    }
    if (!rc) rc = ff_xdmf_write(out, err);
    if (!rc) ff_ckpt_remove(&ck);
    /* an unconverged steady run reports that instead (exit 4) */
    if (!rc && !quiet && !unconverged && !short_of[0])
        fprintf(stderr, "ffsim: %s: %ld steps to t = %g, V = %.6e, E = %.6e, "
                "%d nodes\n", out, sim.step, sim.t, sim.diag.V, sim.diag.E,
                sim.mesh.nn);
    if (sm.on) print_summary(&sm, &sim, rc, err);
    if (!rc && short_of[0])
        rc = ff_err_set(err, FF_ENUM, "%s: stopped short (marked in /final "
                        "complete = 0): %s", out, short_of);
    if (!rc && unconverged) {
        rc = ff_err_set(err, FF_ENUM, "%s: steady state not reached (marked "
                        "in /steady): %s", out, rep.reason);
    }
    ff_h5_abort(h);
    ff_ckpt_release(&ck);
    ff_sim_free(&sim);
    return rc;
}

/* The scene file and the output must differ: -o SCENE would replace the
 * scene by the result. */
static int same_file(const char *a, const char *b)
{
    struct stat sa, sb;
    return stat(a, &sa) == 0 && stat(b, &sb) == 0 && sa.st_dev == sb.st_dev &&
           sa.st_ino == sb.st_ino;
}

/* FF_EINPUT when -o names the file time.init reads (same device and
 * inode): the commit would replace the saved state by the new result. */
static int check_init_not_out(const ff_scene *s, const char *out, ff_err *err)
{
    char file[600], group[256];
    if (s->init != FF_INIT_FILE) return FF_OK;
    FF_TRY(ff_state_spec(s->init_file, file, sizeof file, group, sizeof group,
                         err));
    if (!same_file(file, out)) return FF_OK;
    return ff_err_set(err, FF_EINPUT, "command line: -o %s is the file "
                      "time.init = %s reads: the result would replace the "
                      "saved state (write to another file)", out, s->init_file);
}

int main(int argc, char **argv)
{
    const char *scene_path = NULL, *out = NULL;
    char *over[64];
    int n_over = 0, quiet = 0, verbose = 0, want_summary = 0, check = 0;
    ff_err err = {0, ""};
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "-o") && i + 1 < argc) {
            if (out) {
                fprintf(stderr, "ffsim: command line: -o given twice\n");
                return ff_exit_status(FF_EINPUT);
            }
            out = argv[++i];
        } else if (!strcmp(argv[i], "-s") && i + 1 < argc) {
            if (n_over == 64) {
                fprintf(stderr, "ffsim: command line: more than 64 -s\n");
                return ff_exit_status(FF_EINPUT);
            }
            over[n_over++] = argv[++i];
        }
        else if (!strcmp(argv[i], "-q")) quiet = 1;
        else if (!strcmp(argv[i], "-v")) verbose++;
        else if (!strcmp(argv[i], "-S")) want_summary = 1;
        else if (!strcmp(argv[i], "--check")) check = 1;
        else if (argv[i][0] != '-' && !scene_path) scene_path = argv[i];
        else return ff_exit_status(usage());
    }
    if (!scene_path || (!out && !check)) return ff_exit_status(usage());
    if (out && !*out) {
        fprintf(stderr, "ffsim: command line: -o: empty file name\n");
        return ff_exit_status(FF_EINPUT);
    }
    if (out && same_file(scene_path, out)) {
        fprintf(stderr, "ffsim: command line: -o %s is the scene file\n", out);
        return ff_exit_status(FF_EINPUT);
    }
    int rc = ff_tmp_catch_signals(&err);
    if (rc) {
        fprintf(stderr, "ffsim: %s\n", err.msg);
        return ff_exit_status(rc);
    }
    ff_scene s;
    rc = ff_scene_load(&s, scene_path, over, n_over, &err);
    if (!rc && out) rc = check_init_not_out(&s, out, &err);
    if (!rc && check) rc = ff_sim_precheck(&s, &err);
    if (!rc && !check) rc = run(&s, out, argc, argv, quiet, verbose, want_summary, &err);
    if (!rc) rc = ff_tmp_std_streams(&err); /* a closed pipe: SIGPIPE ignored */
    if (rc) fprintf(stderr, "ffsim: %s\n", err.msg);
    ff_scene_free(&s);
    return ff_exit_status(rc);
}
