/* fuzz_scene: a deterministic mutation fuzzer over the committed scene and
 * panel files, judged by an oracle that is independent of the parser.
 *
 *   fuzz_scene BUILD_DIR [SEED [CASES]]
 *
 * Each case takes one params file, applies one to three mutations to
 * distinct lines (delete, duplicate, garble a value, garble a key or a
 * section name, indent, over-long line, control byte, CRLF, insert a
 * comment) and knows from the mutations alone what must happen:
 *   - valid (only meaning-preserving mutations): ffsim runs
 *     params/stability.ini to the end (exit 0, the output file and nothing
 *     else); params/uniform.ini (minutes of run) passes ffsim --check and a
 *     panel (an hour) ffsweep --check (exit 0);
 *   - invalid: exit 2, one line on stderr naming FILE:LINE with LINE the
 *     first line a mutation broke (0 when a required key was deleted and
 *     nothing else broke), no output file and no temporary.
 * The oracle knows the format, not the code: which keys are required,
 * that a key may be given once, that numbers are decimal, that a line has
 * at most 197 bytes and no control bytes, that indentation and CRLF do not
 * matter.  Every case that runs is also given to ffsim --check first:
 * --check exit 0 must imply that the run does not exit 2.  Then CASES/5
 * mutated checkpoints (fuzz_checkpoints, through BUILD/tests/h5poke).
 * Prints the counts and "N passed, M failed". */
#define _POSIX_C_SOURCE 200809L

#include <dirent.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#define MAXL 256     /* lines of a file */
#define LINE_MAX_OK 197

typedef enum { L_BLANK, L_COMMENT, L_SECTION, L_KEY } line_kind;

typedef struct {
    char text[1024];   /* without the newline */
    line_kind kind;
    char section[128]; /* the section it lies in (or names) */
    char key[128];
    int bad;           /* a mutation made this line an error */
    int touched;       /* already mutated (or a copy): not again */
    int crlf;
} line;

typedef struct {
    line l[MAXL];
    int n;
    int missing;       /* a required key was deleted */
} file;

/* The base files: scenes run by ffsim, panels checked by ffsweep. */
static const char *const scenes[] = {"params/uniform.ini", "params/stability.ini",
                                     "params/stability.ini"};
static const char *const panels[] = {"params/ci_fig2a.ini", "params/ci_fig2b.ini",
                                     "params/ci_fig2c.ini", "params/ci_fig3a.ini",
                                     "params/ci_fig3b.ini", "params/ci_eos.ini"};

/* Required keys of the format (README, scene table). */
static const char *const required[] = {"model.nu", "model.alpha", "model.zeta",
                                       "mesh.h", "time.dt", "time.t_end",
                                       "sweep.param", "sweep.values",
                                       "sweep.logspace"};

static uint64_t rng;
static uint64_t next(void)
{
    rng ^= rng >> 12;
    rng ^= rng << 25;
    rng ^= rng >> 27;
    return rng * 0x2545F4914F6CDD1DULL;
}
static int pick(int n) { return (int)(next() % (uint64_t)n); }

static void trim(char *s)
{
    size_t n = strlen(s);
    while (n && (s[n - 1] == ' ' || s[n - 1] == '\t' || s[n - 1] == '\r')) s[--n] = '\0';
    size_t k = strspn(s, " \t");
    memmove(s, s + k, strlen(s + k) + 1);
}

static int load(const char *path, file *f)
{
    FILE *in = fopen(path, "r");
    char buf[1024], sec[128] = "";
    if (!in) return -1;
    memset(f, 0, sizeof *f);
    while (fgets(buf, sizeof buf, in) && f->n < MAXL) {
        line *l = &f->l[f->n++];
        buf[strcspn(buf, "\n")] = '\0';
        snprintf(l->text, sizeof l->text, "%s", buf);
        char t[1024];
        snprintf(t, sizeof t, "%s", buf);
        trim(t);
        if (!t[0]) l->kind = L_BLANK;
        else if (t[0] == '#' || t[0] == ';') l->kind = L_COMMENT;
        else if (t[0] == '[') {
            l->kind = L_SECTION;
            snprintf(sec, sizeof sec, "%.*s", (int)strcspn(t + 1, "]"), t + 1);
        } else {
            l->kind = L_KEY;
            snprintf(l->key, sizeof l->key, "%.*s", (int)strcspn(t, " =\t"), t);
        }
        snprintf(l->section, sizeof l->section, "%s", sec);
    }
    fclose(in);
    return 0;
}

static int is_required(const line *l)
{
    char k[300];
    snprintf(k, sizeof k, "%s.%s", l->section, l->key);
    for (size_t i = 0; i < sizeof required / sizeof required[0]; i++)
        if (!strcmp(k, required[i])) return 1;
    return 0;
}

static int in_curve(const line *l) { return !strncmp(l->section, "curve ", 6); }

/* Insert a copy of line at position at (shifting the rest). */
static void insert(file *f, int at, const line *l)
{
    if (f->n >= MAXL) return;
    memmove(&f->l[at + 1], &f->l[at], (size_t)(f->n - at) * sizeof f->l[0]);
    f->l[at] = *l;
    f->n++;
}

/* Replace the value of key line l (after '=') by v. */
static void set_value(line *l, const char *v)
{
    char *eq = strchr(l->text, '=');
    if (!eq) return;
    snprintf(eq + 1, sizeof l->text - (size_t)(eq + 1 - l->text), " %s", v);
}

enum { M_DELETE, M_DUP, M_VALUE, M_KEY, M_SECTION, M_INDENT, M_LONG, M_CTRL,
       M_CRLF, M_COMMENT, NMUT };
static const char *const mut_names[NMUT] = {"delete", "duplicate", "value", "key",
                                            "section", "indent", "long", "control",
                                            "crlf", "comment"};
static const int mut_valid[NMUT] = {-1, 0, 0, 0, 0, 1, 0, 0, 1, 1};

/* Apply mutation m to an untouched line; returns 0 if it found no line it
 * applies to.  Marks what it broke. */
static int mutate(file *f, int m)
{
    for (int tries = 0; tries < 50; tries++) {
        int i = pick(f->n);
        line *l = &f->l[i];
        if (l->touched) continue;
        switch (m) {
        case M_DELETE: /* blank, comment or required key lines only */
            if (l->kind == L_KEY && !is_required(l)) continue;
            if (l->kind == L_SECTION) continue;
            if (l->kind == L_KEY) f->missing = 1;
            memmove(l, l + 1, (size_t)(f->n - i - 1) * sizeof *l);
            f->n--;
            return 1;
        case M_DUP: { /* a key given twice, in any section */
            if (l->kind != L_KEY) continue;
            line c = *l;
            c.touched = 1;
            c.bad = 1;
            l->touched = 1;
            insert(f, i + 1, &c);
            return 1;
        }
        case M_VALUE: { /* a value no key accepts */
            static const char *const junk[] = {"1.0x", "0x10", "nan", "inf", "1e-400",
                                               "1e-320", "--1", "", "2 3x"};
            if (l->kind != L_KEY || !strcmp(l->key, "label")) continue;
            set_value(l, junk[pick(sizeof junk / sizeof junk[0])]);
            l->bad = l->touched = 1;
            return 1;
        }
        case M_KEY: { /* an unknown key */
            if (l->kind != L_KEY) continue;
            char *p = l->text + strspn(l->text, " \t") + strlen(l->key);
            char rest[1024];
            snprintf(rest, sizeof rest, "%s", p);
            snprintf(p, sizeof l->text - (size_t)(p - l->text), "zz%s", rest);
            l->bad = l->touched = 1;
            return 1;
        }
        case M_SECTION: { /* an unknown section: its first key is the error */
            if (l->kind != L_SECTION || in_curve(l)) continue;
            int j = i + 1;
            while (j < f->n && f->l[j].kind != L_KEY && f->l[j].kind != L_SECTION) j++;
            if (j >= f->n || f->l[j].kind != L_KEY || f->l[j].touched) continue;
            char name[160];
            snprintf(name, sizeof name, "[%szz]", l->section);
            snprintf(l->text, sizeof l->text, "%s", name);
            l->touched = 1;
            f->l[j].bad = f->l[j].touched = 1;
            return 1;
        }
        case M_INDENT: {
            char t[1024];
            snprintf(t, sizeof t, "%s%s", pick(2) ? "  " : "\t", l->text);
            snprintf(l->text, sizeof l->text, "%s", t);
            l->touched = 1;
            return 1;
        }
        case M_LONG: { /* past inih's buffer: a comment or trailing blanks */
            size_t n = strlen(l->text), want = LINE_MAX_OK + 1 + (size_t)pick(100);
            if (l->kind == L_KEY || l->kind == L_SECTION) {
                while (n < want) l->text[n++] = ' ';
            } else {
                if (!n) l->text[n++] = '#';
                while (n < want) l->text[n++] = 'x';
            }
            l->text[n] = '\0';
            l->bad = l->touched = 1;
            return 1;
        }
        case M_CTRL: { /* a control byte (NUL included) anywhere */
            static const char bytes[] = {0x00, 0x01, 0x07, 0x0b, 0x0c, 0x1b, 0x7f};
            size_t n = strlen(l->text), at = n ? (size_t)pick((int)n + 1) : 0;
            memmove(l->text + at + 1, l->text + at, n - at + 1);
            l->text[at] = bytes[pick(sizeof bytes)];
            /* the NUL is written by length: keep the rest */
            l->kind = l->kind; /* unchanged */
            l->bad = l->touched = 1;
            l->crlf = -(int)(n + 1); /* length with the byte */
            return 1;
        }
        case M_CRLF:
            if (l->crlf) continue;
            l->crlf = 1;
            l->touched = 1;
            return 1;
        case M_COMMENT: {
            line c = {0};
            snprintf(c.text, sizeof c.text, "%s inserted comment %d",
                     pick(2) ? "#" : ";", pick(1000));
            c.kind = L_COMMENT;
            c.touched = 1;
            insert(f, i, &c);
            return 1;
        }
        }
    }
    return 0;
}

static int save(const file *f, const char *path)
{
    FILE *out = fopen(path, "wb");
    if (!out) return -1;
    for (int i = 0; i < f->n; i++) {
        const line *l = &f->l[i];
        size_t n = l->crlf < 0 ? (size_t)-l->crlf : strlen(l->text);
        fwrite(l->text, 1, n, out);
        fputs(l->crlf > 0 ? "\r\n" : "\n", out);
    }
    return fclose(out);
}

/* Run argv with stdout to /dev/null and stderr to err; exit status or -1. */
static int run(char *const argv[], const char *err)
{
    fflush(stdout); /* else the child's freopen writes our buffer again */
    pid_t pid = fork();
    if (pid < 0) return -1;
    if (pid == 0) {
        struct rlimit cpu = {300, 300};
        setrlimit(RLIMIT_CPU, &cpu);
        if (!freopen("/dev/null", "w", stdout) || !freopen(err, "w", stderr)) _exit(127);
        execv(argv[0], argv);
        _exit(127);
    }
    int st;
    if (waitpid(pid, &st, 0) < 0) return -1;
    return WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
}

/* Files in dir whose name starts with prefix. */
static int count_prefix(const char *dir, const char *prefix)
{
    DIR *d = opendir(dir);
    int n = 0;
    struct dirent *e;
    if (!d) return -1;
    while ((e = readdir(d)))
        if (!strncmp(e->d_name, prefix, strlen(prefix))) n++;
    closedir(d);
    return n;
}

static int copy_file(const char *from, const char *to)
{
    FILE *a = fopen(from, "rb"), *b = a ? fopen(to, "wb") : NULL;
    char buf[1 << 16];
    size_t n;
    int rc = a && b ? 0 : -1;
    while (!rc && (n = fread(buf, 1, sizeof buf, a)) > 0)
        if (fwrite(buf, 1, n, b) != n) rc = -1;
    if (a) fclose(a);
    if (b && fclose(b)) rc = -1;
    return rc;
}

/* Mutated checkpoints: a saved transient run (7 series rows, frames 0..3)
 * edited by h5poke with one or two mutations that each break what a
 * restart reads (step not an integer >= 0 or inconsistent, t not finite
 * or outside [0, t_end), a non-finite series entry, a missing frame or
 * field, a radius that is no disk's); ffsim --check and the run with
 * time.init = that file must both exit 2 with one line and leave no
 * output.  Returns the failures; *n the cases. */
static int fuzz_checkpoints(const char *build, const char *dir, int cases, int *n)
{
    char sim[512], poke[512], ini[600], base[600];
    snprintf(sim, sizeof sim, "%s/ffsim", build);
    snprintf(poke, sizeof poke, "%s/tests/h5poke", build);
    snprintf(ini, sizeof ini, "%s/ck.ini", dir);
    snprintf(base, sizeof base, "%s/ck_base.h5", dir);
    FILE *f = fopen(ini, "w");
    if (!f) return 1;
    fputs("[model]\nnu = 0.2\nalpha = 0.5\nzeta = 1\n[mesh]\nh = 0.25\n"
          "[time]\ndt = 0.5\nt_end = 3\n[output]\nsnapshot_every = 2\n", f);
    if (fclose(f)) return 1;
    char err0[600];
    snprintf(err0, sizeof err0, "%s/ck_base.err", dir);
    char *a0[] = {sim, ini, "-o", base, "-q", NULL};
    if (run(a0, err0) != 0) { printf("FAIL checkpoint fuzz: the base run failed\n"); return 1; }
    static const char *const what[][4] = {
        {"attr", "/final", "step", "-5"},     {"attr", "/final", "step", "2.5"},
        {"attr", "/final", "step", "1e12"},   {"attr", "/final", "step", "nan"},
        {"attr", "/final", "step", "2"},      {"attr", "/final", "t", "nan"},
        {"attr", "/final", "t", "-1"},        {"attr", "/final", "t", "1e9"},
        {"attr", "/final", "t", "inf"},       {"attr", "/final", "R_ref", "0"},
        {"attr", "/final", "R_ref", "-1"},    {"attr", "/final", "R_ref", "nan"},
        {"attr", "/final", "R_ref", "1e6"},   {"elem", "/series/V", "*", "nan"},
        {"elem", "/series/t", "*", "nan"},    {"elem", "/series/t", "*", "inf"},
        {"unlink", "/frames/frame_000*", NULL, NULL},
        {"unlink", "/final/rho", NULL, NULL}, {"unlink", "/final/x", NULL, NULL},
        {"unlink", "/final/v", NULL, NULL}};
    int nw = (int)(sizeof what / sizeof what[0]), failed = 0;
    for (int c = 0; c < cases; c++) {
        char src[600], out[600], err[600], prefix[64], desc[256] = "", init[700];
        snprintf(src, sizeof src, "%s/ck%d_src.h5", dir, c);
        snprintf(out, sizeof out, "%s/ck%d.h5", dir, c);
        snprintf(err, sizeof err, "%s/ck%d.err", dir, c);
        snprintf(prefix, sizeof prefix, "ck%d.h5", c);
        snprintf(init, sizeof init, "time.init=%s", src);
        if (copy_file(base, src)) return failed + 1;
        int nm = 1 + pick(2);
        for (int k = 0; k < nm; k++) {
            const char *const *w = what[pick(nw)];
            char obj[64], idx[16];
            snprintf(obj, sizeof obj, "%s", w[1]);
            char *star = strchr(obj, '*');
            if (star) *star = (char)('0' + pick(4)); /* frames 0..3 */
            snprintf(idx, sizeof idx, "%d", pick(7)); /* series rows 0..6 */
            const char *field = w[2] && !strcmp(w[2], "*") ? idx : w[2];
            char *pa[] = {poke, src, (char *)w[0], obj, (char *)field, (char *)w[3], NULL};
            if (!w[2]) pa[4] = NULL;
            run(pa, err);
            snprintf(desc + strlen(desc), sizeof desc - strlen(desc), "%s %s %s %s; ",
                     w[0], obj, field ? field : "", w[3] ? w[3] : "");
        }
        char *ac[] = {sim, ini, "--check", "-s", init, "-s", "time.t_end=6", NULL};
        int rc_check = run(ac, err);
        char *ar[] = {sim, ini, "-o", out, "-q", "-s", init, "-s", "time.t_end=6", NULL};
        int rc = run(ar, err);
        FILE *e = fopen(err, "r");
        char msg[2048] = "";
        int lines = 0;
        if (e) {
            size_t m = fread(msg, 1, sizeof msg - 1, e);
            msg[m] = '\0';
            fclose(e);
            for (size_t i = 0; i < m; i++) lines += msg[i] == '\n';
        }
        int left = count_prefix(dir, prefix);
        if (rc_check == 2 && rc == 2 && lines == 1 && left == 0) {
            unlink(src);
        } else {
            failed++;
            printf("FAIL checkpoint case %d (%s): --check exit %d, run exit %d, %d "
                   "line(s), %d file(s) left\n  %s", c, desc, rc_check, rc, lines,
                   left, msg);
        }
        unlink(err);
    }
    *n = cases;
    unlink(ini);
    unlink(base);
    unlink(err0);
    return failed;
}

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: fuzz_scene BUILD_DIR [SEED [CASES]]\n");
        return 2;
    }
    const char *build = argv[1];
    unsigned long seed = argc > 2 ? strtoul(argv[2], NULL, 10) : 12;
    int cases = argc > 3 ? atoi(argv[3]) : 300;
    rng = 0x9E3779B97F4A7C15ULL ^ (seed * 0xBF58476D1CE4E5B9ULL);
    if (!rng) rng = 1;
    char dir[] = "/tmp/ff_fuzz_XXXXXX";
    if (!mkdtemp(dir)) { perror("mkdtemp"); return 3; }
    char sim[512], sweep[512];
    snprintf(sim, sizeof sim, "%s/ffsim", build);
    snprintf(sweep, sizeof sweep, "%s/ffsweep", build);
    int passed = 0, failed = 0, n_valid = 0, n_ran = 0, n_invalid = 0, used[NMUT] = {0};
    int n_pairs = 0; /* cases run after --check (the invariant) */
    for (int c = 0; c < cases; c++) {
        int panel = c % 3 != 0; /* two panels per scene: checks are cheap */
        const char *base = panel ? panels[pick(sizeof panels / sizeof panels[0])]
                                 : scenes[pick(sizeof scenes / sizeof scenes[0])];
        static file f;
        if (load(base, &f)) { fprintf(stderr, "fuzz: cannot read %s\n", base); return 3; }
        char curve[128] = "";
        for (int i = 0; i < f.n && !curve[0]; i++)
            if (f.l[i].kind == L_SECTION && in_curve(&f.l[i]))
                snprintf(curve, sizeof curve, "%s", f.l[i].section + 6);
        /* 2 cases in 5 only meaning-preserving mutations: valid files */
        int nm = 1 + pick(3), valid = 1, harmless = pick(5) < 2;
        char what[128] = "";
        for (int k = 0; k < nm; k++) {
            int m = pick(NMUT);
            while (harmless && mut_valid[m] != 1) m = pick(NMUT);
            if (!mutate(&f, m)) continue;
            used[m]++;
            if (mut_valid[m] == 0) valid = 0;
            strncat(what, mut_names[m], sizeof what - strlen(what) - 2);
            strncat(what, " ", sizeof what - strlen(what) - 1);
        }
        int expect_line = -1;
        for (int i = 0; i < f.n && expect_line < 0; i++)
            if (f.l[i].bad) expect_line = i + 1;
        if (expect_line < 0 && f.missing) expect_line = 0;
        valid = expect_line < 0;
        char ini[600], out[600], err[600], msg[2048] = "", prefix[64];
        snprintf(ini, sizeof ini, "%s/case%d.ini", dir, c);
        snprintf(out, sizeof out, "%s/case%d.h5", dir, c);
        snprintf(err, sizeof err, "%s/case%d.err", dir, c);
        snprintf(prefix, sizeof prefix, "case%d.h5", c);
        if (save(&f, ini)) { perror(ini); return 3; }
        char *av[8];
        /* stability.ini runs in seconds: run it; uniform.ini (minutes) and
         * the panels (an hour): check them */
        int check = panel || strcmp(base, "params/stability.ini");
        if (panel) {
            char *a[] = {sweep, ini, "--curve", curve, "--check", NULL};
            memcpy(av, a, sizeof a);
        } else if (check) {
            char *a[] = {sim, ini, "--check", NULL};
            memcpy(av, a, sizeof a);
        } else {
            char *a[] = {sim, ini, "-o", out, "-q", NULL};
            memcpy(av, a, sizeof a);
        }
        /* the invariant of --check: a scene it passes is not refused by the
         * run (exit 2); checked on every case that runs */
        int rc_check = -1;
        if (!check) {
            char *a[] = {sim, ini, "--check", NULL};
            rc_check = run(a, err);
        }
        int rc = run(av, err);
        FILE *e = fopen(err, "r");
        int lines = 0;
        if (e) {
            size_t n = fread(msg, 1, sizeof msg - 1, e);
            msg[n] = '\0';
            fclose(e);
            for (size_t i = 0; i < n; i++) lines += msg[i] == '\n';
        }
        char want[700];
        snprintf(want, sizeof want, ": %s:%d: ", ini, expect_line);
        int left = count_prefix(dir, prefix);
        int ok, broken = rc_check == 0 && rc == 2;
        n_pairs += rc_check >= 0;
        if (broken) {
            failed++;
            printf("FAIL case %d (%s; %s): --check exit 0, the run exit 2\n  %s",
                   c, base, what, msg);
            unlink(err);
            unlink(out);
            continue;
        }
        if (valid) {
            ok = rc == 0 && left == (check ? 0 : 1);
            n_valid++;
            n_ran += !check;
        } else {
            ok = rc == 2 && strstr(msg, want) && lines == 1 && left == 0;
            n_invalid++;
        }
        if (ok) {
            passed++;
            unlink(ini);
        } else {
            failed++;
            printf("FAIL case %d (%s; %s): %s, exit %d, %d file(s) left, expected %s%s\n  %s",
                   c, base, what, valid ? "valid" : "invalid", rc, left,
                   valid ? "exit 0" : "exit 2 with", valid ? "" : want, msg);
        }
        unlink(err);
        unlink(out);
    }
    printf("fuzz: seed %lu, %d cases: %d valid (%d run to the end, the others "
           "checked), %d invalid (refused); %d runs after --check, none refused "
           "where --check passed\n", seed, cases, n_valid, n_ran, n_invalid, n_pairs);
    printf("fuzz: mutations:");
    for (int m = 0; m < NMUT; m++) printf(" %s %d", mut_names[m], used[m]);
    printf("\n");
    int n_ck = 0, ck_failed = fuzz_checkpoints(build, dir, cases / 5, &n_ck);
    printf("fuzz: %d mutated checkpoints, %d refused at --check and at the run "
           "(exit 2, one line, nothing left)\n", n_ck, n_ck - ck_failed);
    failed += ck_failed;
    passed += n_ck - ck_failed;
    if (!failed) rmdir(dir);
    else printf("fuzz: failing inputs kept in %s\n", dir);
    printf("%d passed, %d failed\n", passed, failed);
    return failed ? 1 : 0;
}
