/* t31_restart: results survive a kill and a run resumes from them.
 *   - a transient run continued from the /final of a shorter one ends in
 *     the state of the uninterrupted run, to roundoff (in practice the
 *     same bits: the step is a function of the saved state alone), with
 *     the same series and frames;
 *   - a transient and a steady run killed with SIGTERM in mid-run leave
 *     their last checkpoint OUT.ckpt.h5, a complete HDF5 file (the groups
 *     of a result, /checkpoint at the step it was written) with its XDMF
 *     sidecar; restarting from it (time.init = OUT.ckpt.h5) reaches the
 *     uninterrupted run's final state (V, E to 1e-10, fields to 1e-12);
 *   - a sweep killed after some points leaves a checkpoint with the
 *     points done and their snapshots;
 *   - a restart from a frame starts there without the history;
 *   - a missing file, a missing group and a mesh that does not match stop
 *     with exit status 2 and a message saying so.
 * The programs are taken from $FF_BUILD (default build/). */
#define _POSIX_C_SOURCE 200809L

#include "tutil.h"

#include <fcntl.h>
#include <hdf5.h>
#include <hdf5_hl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>

static char dir[64];
static const char *bin = "build";

static const char *transient_ini =
    "[model]\nnu = 0.2\nalpha = 0.5\nzeta = 1\n"
    "[mesh]\nh = 0.15\n"
    "[time]\ndt = 0.5\nt_end = 20\n"
    "[output]\nsnapshot_every = 4\n";

static const char *steady_ini =
    "[model]\nnu = 0.2\nalpha = 0.5\nzeta = 1\n"
    "[mesh]\nh = 0.12\nh_edge = 0.04\nlayer = 0.3\n"
    "[time]\ndt = 0.5\nt_end = 1\nmode = steady\n"
    "[steady]\ndt0 = 0.5\ngrowth = 2\ntol_rho = 1e-6\ntol_shape = 1e-6\n"
    "tol_V = 1e-6\n";

/* ---- helpers ------------------------------------------------------- */

static void path_of(char *buf, size_t n, const char *name)
{
    snprintf(buf, n, "%s/%s", dir, name);
}

static void write_text(const char *name, const char *text)
{
    char p[256];
    path_of(p, sizeof p, name);
    FILE *f = fopen(p, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static int exists(const char *name)
{
    char p[256];
    path_of(p, sizeof p, name);
    return access(p, F_OK) == 0;
}

/* Start program prog of the build with args (NULL-terminated), in dir,
 * stderr into dir/NAME.err; returns its pid. */
static pid_t start(const char *prog, const char *errname, const char *const *args)
{
    char exe[256], err[256];
    snprintf(exe, sizeof exe, "%s/%s", bin, prog);
    if (exe[0] != '/') { /* relative to where the test runs, not dir */
        char cwd[200];
        assert_non_null(getcwd(cwd, sizeof cwd));
        snprintf(exe, sizeof exe, "%s/%s/%s", cwd, bin, prog);
    }
    path_of(err, sizeof err, errname);
    pid_t pid = fork();
    assert_true(pid >= 0);
    if (pid == 0) {
        const char *argv[32];
        int n = 0;
        argv[n++] = exe;
        while (args[n - 1] && n < 31) argv[n] = args[n - 1], n++;
        argv[n] = NULL;
        int fd = open(err, O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd < 0 || dup2(fd, 2) < 0 || chdir(dir) != 0) _exit(127);
        execv(exe, (char *const *)argv);
        _exit(127);
    }
    return pid;
}

/* Wait for pid; its exit status, or 128 + the signal that ended it. */
static int finish(pid_t pid)
{
    int st;
    assert_int_equal(waitpid(pid, &st, 0), pid);
    return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

static int run(const char *prog, const char *errname, const char *const *args)
{
    return finish(start(prog, errname, args));
}

static char *slurp(const char *name)
{
    static char buf[8192];
    char p[256];
    path_of(p, sizeof p, name);
    FILE *f = fopen(p, "r");
    size_t n = f ? fread(buf, 1, sizeof buf - 1, f) : 0;
    if (f) fclose(f);
    buf[n] = 0;
    return buf;
}

static hid_t h5open(const char *name)
{
    char p[256];
    path_of(p, sizeof p, name);
    hid_t f = H5Fopen(p, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) fail_msg("%s: not a readable HDF5 file", p);
    return f;
}

static double attr(hid_t f, const char *obj, const char *name)
{
    double x = NAN;
    if (H5LTget_attribute_double(f, obj, name, &x) < 0)
        fail_msg("no attribute %s of %s", name, obj);
    return x;
}

/* Dataset path read as doubles (malloc'd), *n values. */
static double *doubles(hid_t f, const char *path, int *n)
{
    hsize_t dims[2] = {0, 1};
    H5T_class_t cls;
    size_t sz;
    int rank;
    if (H5LTget_dataset_ndims(f, path, &rank) < 0 ||
        H5LTget_dataset_info(f, path, dims, &cls, &sz) < 0)
        fail_msg("no dataset %s", path);
    *n = (int)(dims[0] * (rank > 1 ? dims[1] : 1));
    double *a = malloc((size_t)*n * sizeof *a + 8);
    assert_true(H5LTread_dataset_double(f, path, a) >= 0);
    return a;
}

static long links(hid_t f, const char *group)
{
    H5G_info_t gi;
    hid_t g = H5Gopen2(f, group, H5P_DEFAULT);
    if (g < 0) fail_msg("no group %s", group);
    assert_true(H5Gget_info(g, &gi) >= 0);
    H5Gclose(g);
    return (long)gi.nlinks;
}

/* Largest |a - b| over dataset path of two files (same length). */
static double max_diff(hid_t a, hid_t b, const char *path)
{
    int na, nb;
    double *x = doubles(a, path, &na), *y = doubles(b, path, &nb), d = 0;
    assert_int_equal(na, nb);
    for (int i = 0; i < na; i++) d = fmax(d, fabs(x[i] - y[i]));
    free(x);
    free(y);
    return d;
}

/* The final states of two result files agree: fields to tol_field, V and
 * E relatively to 1e-10, the same time and step count. */
static void same_final(const char *fa, const char *fb, double tol_field)
{
    hid_t a = h5open(fa), b = h5open(fb);
    const char *fields[] = {"/final/x", "/final/v", "/final/rho"};
    for (int k = 0; k < 3; k++) {
        double d = max_diff(a, b, fields[k]);
        printf("  %s vs %s: max |%s difference| = %.3g\n", fa, fb, fields[k], d);
        assert_true(d <= tol_field);
    }
    const char *q[] = {"V", "E"};
    for (int k = 0; k < 2; k++) {
        double x = attr(a, "/final", q[k]), y = attr(b, "/final", q[k]);
        printf("  %s: %.17g vs %.17g\n", q[k], x, y);
        assert_true(fabs(x - y) <= 1e-10 * fabs(x));
    }
    assert_true(attr(a, "/final", "t") == attr(b, "/final", "t"));
    assert_true(attr(a, "/final", "step") == attr(b, "/final", "step"));
    H5Fclose(a);
    H5Fclose(b);
}

/* The series and the frames of two results agree. */
static void same_history(const char *fa, const char *fb)
{
    hid_t a = h5open(fa), b = h5open(fb);
    const char *cols[] = {"/series/t", "/series/V", "/series/E", "/series/N"};
    for (int k = 0; k < 4; k++) {
        double d = max_diff(a, b, cols[k]);
        assert_true(d <= 1e-12 * (k == 3 ? 10 : 1));
    }
    long n = links(a, "/frames");
    assert_int_equal(n, links(b, "/frames"));
    for (long k = 0; k < n; k++) {
        char g[64];
        snprintf(g, sizeof g, "/frames/frame_%04ld", k);
        assert_true(attr(a, g, "t") == attr(b, g, "t"));
    }
    H5Fclose(a);
    H5Fclose(b);
}

/* Start a run, wait for its first checkpoint, kill it with SIGTERM. */
static void run_killed(const char *ini, const char *out, const char *const *more)
{
    char ck[128]; /* the sidecar, written after the checkpoint itself */
    snprintf(ck, sizeof ck, "%.*s.ckpt.xdmf", (int)(strlen(out) - 3), out);
    const char *args[16] = {ini, "-o", out, "-q"};
    int n = 4;
    while (more && *more && n < 15) args[n++] = *more++;
    args[n] = NULL;
    pid_t pid = start("ffsim", "killed.err", args);
    struct timespec nap = {0, 20000000};
    for (int i = 0; i < 3000 && !exists(ck); i++) nanosleep(&nap, NULL);
    assert_true(exists(ck));
    kill(pid, SIGTERM);
    int rc = finish(pid);
    printf("  killed run: status %d (%s)\n", rc, slurp("killed.err"));
    assert_int_not_equal(rc, 0);
    assert_false(exists(out));
}

/* The checkpoint of a killed run: a complete result file. */
static long check_checkpoint(const char *ck, const char *xdmf, int frames)
{
    assert_true(exists(xdmf));
    hid_t f = h5open(ck);
    const char *groups[] = {"/scene", "/provenance", "/series", "/checkpoint"};
    for (int k = 0; k < 4; k++)
        if (H5Lexists(f, groups[k], H5P_DEFAULT) <= 0) fail_msg("%s: no %s", ck, groups[k]);
    if (frames) assert_true(links(f, "/frames") >= 1);
    long step = (long)attr(f, "/checkpoint", "step");
    int nt;
    double *t = doubles(f, "/series/t", &nt);
    printf("  %s: step %ld, t = %g, %d series rows\n", ck, step,
           attr(f, "/checkpoint", "t"), nt);
    assert_true(step >= 1);
    assert_true(t[nt - 1] <= attr(f, "/checkpoint", "t"));
    free(t);
    H5Fclose(f);
    return step;
}

/* ---- tests ----------------------------------------------------------- */

static void test_continue_transient(void **state)
{
    (void)state;
    const char *a[] = {"tr.ini", "-o", "whole.h5", "-q", NULL};
    assert_int_equal(run("ffsim", "whole.err", a), 0);
    const char *b[] = {"tr.ini", "-o", "first.h5", "-q", "-s", "time.t_end=8", NULL};
    assert_int_equal(run("ffsim", "first.err", b), 0);
    const char *c[] = {"tr.ini", "-o", "rest.h5", "-s", "time.init=first.h5", NULL};
    assert_int_equal(run("ffsim", "rest.err", c), 0);
    assert_non_null(strstr(slurp("rest.err"), "resuming at step 16, t = 8"));
    same_final("whole.h5", "rest.h5", 1e-12);
    same_history("whole.h5", "rest.h5");
}

static void test_killed_transient(void **state)
{
    (void)state;
    const char *more[] = {"-s", "output.checkpoint_every=2", NULL};
    run_killed("tr.ini", "k.h5", more);
    long step = check_checkpoint("k.ckpt.h5", "k.ckpt.xdmf", 1);
    assert_true(step % 2 == 0);
    const char *r[] = {"tr.ini", "-o", "kr.h5", "-q", "-s", "time.init=k.ckpt.h5", NULL};
    assert_int_equal(run("ffsim", "kr.err", r), 0);
    same_final("whole.h5", "kr.h5", 1e-12);
    same_history("whole.h5", "kr.h5");
    assert_true(exists("kr.xdmf"));
    assert_false(exists("kr.ckpt.h5")); /* its own checkpoint, removed */
}

static void test_killed_steady(void **state)
{
    (void)state;
    const char *a[] = {"st.ini", "-o", "sw.h5", "-q", NULL};
    assert_int_equal(run("ffsim", "sw.err", a), 0);
    const char *more[] = {"-s", "output.checkpoint_every=3", NULL};
    run_killed("st.ini", "sk.h5", more);
    check_checkpoint("sk.ckpt.h5", "sk.ckpt.xdmf", 0);
    hid_t f = h5open("sk.ckpt.h5");
    assert_true(attr(f, "/checkpoint", "dt_next") > 0);
    H5Fclose(f);
    const char *r[] = {"st.ini", "-o", "sr.h5", "-q", "-s", "time.init=sk.ckpt.h5", NULL};
    assert_int_equal(run("ffsim", "sr.err", r), 0);
    same_final("sw.h5", "sr.h5", 1e-12);
}

static const char *sweep_ini =
    "[model]\nnu = 0.2\nalpha = 0.5\nzeta = 1\n[mesh]\nh = 0.12\nh_edge = 0.04\n"
    "layer = 0.3\n[time]\ndt = 0.5\nt_end = 1\nmode = steady\n"
    "[steady]\ntol_rho = 1e-6\ntol_shape = 1e-6\ntol_V = 1e-6\n"
    "[sweep]\nparam = model.zeta\nvalues = 0.3 1 3 10 30\ncoarsen = 1.5\n"
    "[output]\ncheckpoint_every = 1\n"
    "[curve c]\nlabel = c\nsnapshots = all\n";

static void test_killed_sweep(void **state)
{
    (void)state;
    write_text("sw.ini", sweep_ini);
    const char *args[] = {"sw.ini", "--curve", "c", "-o", "c.h5", NULL};
    pid_t pid = start("ffsweep", "sweep.err", args);
    struct timespec nap = {0, 20000000};
    for (int i = 0; i < 3000 && !exists("c.ckpt.xdmf"); i++) nanosleep(&nap, NULL);
    assert_true(exists("c.ckpt.xdmf"));
    kill(pid, SIGTERM);
    assert_int_not_equal(finish(pid), 0);
    assert_false(exists("c.h5"));
    assert_true(exists("c.ckpt.xdmf"));
    /* one complete line per point done, naming the curve and the value */
    printf("  %s", slurp("sweep.err"));
    assert_non_null(strstr(slurp("sweep.err"), "ffsweep sw.ini c: fine 1/5, model.zeta = 0.3: converged"));
    hid_t f = h5open("c.ckpt.h5");
    long done = (long)attr(f, "/c", "points_fine");
    int n;
    double *V = doubles(f, "/c/V", &n);
    printf("  c.ckpt.h5: %ld points, V[0] = %g\n", done, V[0]);
    assert_true(done >= 1 && n == done);
    assert_true(attr(f, "/c", "complete") == 0);
    assert_true(H5Lexists(f, "/c/snap_0000", H5P_DEFAULT) > 0);
    assert_true(attr(f, "/c/snap_0000", "V") == V[0]);
    free(V);
    H5Fclose(f);
}

static void test_from_frame(void **state)
{
    (void)state;
    const char *r[] = {"tr.ini", "-o", "ff.h5", "-q", "-s",
                       "time.init=whole.h5:/frames/frame_0002", NULL};
    assert_int_equal(run("ffsim", "ff.err", r), 0);
    hid_t f = h5open("ff.h5");
    int n;
    double *t = doubles(f, "/series/t", &n);
    assert_true(t[0] == 4.0); /* frame 2 is step 8, t = 4: no earlier rows */
    assert_true(attr(f, "/final", "t") == 20.0);
    free(t);
    H5Fclose(f);
    same_final("whole.h5", "ff.h5", 1e-12);
}

static void test_bad_restart(void **state)
{
    (void)state;
    const char *a[] = {"tr.ini", "-o", "bad1.h5", "-q", "-s", "time.init=nowhere.h5", NULL};
    assert_int_equal(run("ffsim", "bad1.err", a), 2);
    assert_non_null(strstr(slurp("bad1.err"), "time.init: 'nowhere.h5' is not one of: "
                                              "rest, reference, nor a readable file"));
    const char *b[] = {"tr.ini", "-o", "bad2.h5", "-q", "-s", "time.init=first.h5:/nope", NULL};
    assert_int_equal(run("ffsim", "bad2.err", b), 2);
    assert_non_null(strstr(slurp("bad2.err"), "first.h5: no group /nope"));
    const char *c[] = {"tr.ini", "-o", "bad3.h5", "-q", "-s", "time.init=first.h5",
                       "-s", "mesh.h=0.2", NULL};
    assert_int_equal(run("ffsim", "bad3.err", c), 2);
    printf("  %s", slurp("bad3.err"));
    assert_non_null(strstr(slurp("bad3.err"), "was saved by another scene: 2 keys "
                                              "differ: mesh.h = 0.2 (saved 0.15), "
                                              "mesh.h_edge = 0.2 (saved 0.15)"));
    assert_false(exists("bad1.h5") || exists("bad2.h5") || exists("bad3.h5"));
}

static int setup(void **state)
{
    (void)state;
    const char *b = getenv("FF_BUILD");
    if (b && *b) bin = b;
    snprintf(dir, sizeof dir, "/tmp/ff_t31_XXXXXX");
    if (!mkdtemp(dir)) return -1;
    write_text("tr.ini", transient_ini);
    write_text("st.ini", steady_ini);
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    char cmd[128];
    if (getenv("FF_T31_KEEP")) {
        printf("kept %s\n", dir);
        return 0;
    }
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    return system(cmd) == 0 ? 0 : -1;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_continue_transient),
        cmocka_unit_test(test_killed_transient),
        cmocka_unit_test(test_killed_steady),
        cmocka_unit_test(test_killed_sweep),
        cmocka_unit_test(test_from_frame),
        cmocka_unit_test(test_bad_restart),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
