/* Scene reading, strictly (issue 12): decimal numbers only; lines up to
 * libinih's 197 bytes and no control bytes, counted by newlines; cross-key
 * rules repeatable after overrides; which swept keys start every point
 * cold.  The command-line behaviour is tests/robust.sh. */
#include "tutil.h"

#include "ff_sweep.h"

static void test_numbers(void **state)
{
    (void)state;
    const char *good[] = {"1", "-1.5e-3", " 2 ", ".5", "5.", "+3E+2", "1e308", "0",
                          "-0", "2.2250738585072014e-308"};
    const double val[] = {1, -1.5e-3, 2, 0.5, 5, 300, 1e308, 0, 0,
                          2.2250738585072014e-308};
    for (size_t k = 0; k < sizeof good / sizeof good[0]; k++) {
        double x = -7;
        const char *why = ff_parse_real(good[k], &x);
        if (why) fail_msg("'%s' refused: %s", good[k], why);
        assert_true(x == val[k]);
    }
    const char *bad[] = {"0x10", "inf", "nan", "-inf", "1e-400", "1e-320", "1e400", "",
                         "-", "e5", "1e", "1.0x", "1 2", "1,5", "--1", "."};
    for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        double x;
        const char *why = ff_parse_real(bad[k], &x);
        if (!why) fail_msg("'%s' accepted as %g", bad[k], x);
        printf("  '%s': %s\n", bad[k], why);
    }
}

/* Load text as a scene file; returns the status, message in err. */
static int load(const char *text, size_t len, ff_err *err)
{
    char path[] = "/tmp/ff_t07_XXXXXX";
    int fd = mkstemp(path);
    assert_true(fd >= 0);
    assert_true(write(fd, text, len) == (ssize_t)len);
    close(fd);
    ff_scene s;
    int rc = ff_scene_load(&s, path, NULL, 0, err);
    ff_scene_free(&s);
    unlink(path);
    return rc;
}

static const char *base = "[model]\nnu = 0.2\nalpha = 0.5\nzeta = 1\n"
                          "[mesh]\nh = 0.25\n[time]\ndt = 0.5\nt_end = 2\n";

static void test_lines(void **state)
{
    (void)state;
    char text[2048];
    ff_err err = {0, ""};
    /* a comment of exactly 197 bytes on line 2 is fine, 198 is not */
    for (int n = 197; n <= 198; n++) {
        char c[256];
        memset(c, '#', (size_t)n);
        c[n] = '\0';
        snprintf(text, sizeof text, "[model]\n%s\nnu = 0.2\nalpha = 0.5\nzeta = 1\n"
                 "[mesh]\nh = 0.25\n[time]\ndt = 0.5\nt_end = 2\n", c);
        int rc = load(text, strlen(text), &err);
        assert_int_equal(rc, n == 197 ? FF_OK : FF_EINPUT);
        if (rc) assert_non_null(strstr(err.msg, ":2: line longer than 197 bytes"));
    }
    /* a NUL byte on line 4 and the line after it */
    snprintf(text, sizeof text, "%s", base);
    char *z = strstr(text, "zeta = 1");
    z[7] = '\0';
    assert_int_equal(load(text, strlen(base), &err), FF_EINPUT);
    assert_non_null(strstr(err.msg, ":4: control byte 0x00 at column 8"));
    /* an indented key is the key, not a continuation of alpha */
    snprintf(text, sizeof text, "[model]\nnu = 0.2\nalpha = 0.5\n  zeta = 1\n\t[mesh]\n"
             "h = 0.25\r\n[time]\ndt = 0.5\nt_end = 2\n");
    assert_int_equal(load(text, strlen(text), &err), FF_OK);
    /* an error after a long comment is reported at its own line */
    snprintf(text, sizeof text, "[model]\n# %s\nnu = 0.2\nalpha = 0.5\nzeta = -1\n",
             "a comment that is long but within the limit of the reader's buffer, "
             "a comment that is long but within the limit");
    assert_int_equal(load(text, strlen(text), &err), FF_EINPUT);
    assert_non_null(strstr(err.msg, ":5: model.zeta: -1 is outside"));
}

static void test_check_again(void **state)
{
    (void)state;
    ff_scene s;
    ff_err err = {0, ""};
    tu_scene(&s, base, NULL);
    assert_true(s.h_edge == 0.25); /* derived from h */
    assert_int_equal(ff_scene_set(&s, "mesh.h=0.1", &err), FF_OK);
    assert_int_equal(ff_scene_check(&s, &err), FF_OK);
    assert_true(s.h_edge == 0.1); /* derived again */
    assert_int_equal(ff_scene_set(&s, "model.alpha=1.5", &err), FF_OK);
    assert_int_equal(ff_scene_check(&s, &err), FF_EINPUT);
    assert_non_null(strstr(err.msg, "command line: model.alpha: |alpha| = 1.5 > 1"));
    assert_int_equal(ff_scene_set(&s, "model.alpha=0.5", &err), FF_OK);
    assert_int_equal(ff_scene_set(&s, "mesh.h=1e-4", &err), FF_OK);
    assert_int_equal(ff_scene_check(&s, &err), FF_EINPUT);
    assert_non_null(strstr(err.msg, "mesh.max_nodes = 200000"));
    ff_scene_free(&s);
}

static void test_cold(void **state)
{
    (void)state;
    static ff_sweep w;
    const char *cold[] = {"mesh.h", "mesh.h_edge", "mesh.seed", "time.solver",
                          "time.anderson", "model.friction", "friction.recover",
                          "time.cip"};
    const char *warm[] = {"model.zeta", "model.nu", "friction.vstar", "steady.dt_max",
                          "time.implicit"};
    for (size_t k = 0; k < sizeof cold / sizeof cold[0]; k++) {
        snprintf(w.param, sizeof w.param, "%s", cold[k]);
        assert_int_equal(ff_sweep_cold(&w), 1);
    }
    for (size_t k = 0; k < sizeof warm / sizeof warm[0]; k++) {
        snprintf(w.param, sizeof w.param, "%s", warm[k]);
        assert_int_equal(ff_sweep_cold(&w), 0);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_numbers),
        cmocka_unit_test(test_lines),
        cmocka_unit_test(test_check_again),
        cmocka_unit_test(test_cold),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
