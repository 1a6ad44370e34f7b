/* t30_movie: the movie pipeline on small inputs made here -- a three-point
 * sweep panel (ffsweep, h = 0.3, snapshots = all, coarsen = 0), a short
 * transient run writing frames (ffsim, output.snapshot_every), and a
 * hand-written self-propulsion panel with a v0 field and an unconverged
 * point (ff_h5).  Checks: the sweep keywords, the frames' times, PPM
 * headers and sizes, every .vtu parsed as XML by libxml2 with arrays of
 * the mesh's node and cell counts and the density of the HDF5 file, the
 * .pvd listing every frame with its time or swept value, a frame rendered
 * twice byte-identical, the still a 1280x720 PNG, and a missing, corrupt
 * or mismatched input failing with a message naming the file and leaving
 * no output.  The programs are taken from $FF_BUILD (default build/). */
#define _POSIX_C_SOURCE 200809L

#include "tutil.h"

#include <hdf5.h>
#include <hdf5_hl.h>
#include <libxml/parser.h>
#include <libxml/tree.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include "ff_h5.h"
#include "ff_names.h"
#include "ff_sweep.h"

#define W 1280
#define H 720

static char dir[64];
static const char *bin = "build";

/* ---- helpers ------------------------------------------------------- */

/* Run a shell command, stderr into dir/err.txt; returns its exit status. */
static int run(const char *fmt, ...)
{
    char cmd[4096], full[4400];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(cmd, sizeof cmd, fmt, ap);
    va_end(ap);
    snprintf(full, sizeof full, "%s 2> %s/err.txt", cmd, dir);
    int rc = system(full);
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

/* The stderr of the last run(). */
static const char *last_err(void)
{
    static char buf[8192];
    char p[128];
    snprintf(p, sizeof p, "%s/err.txt", dir);
    FILE *f = fopen(p, "r");
    size_t n = f ? fread(buf, 1, sizeof buf - 1, f) : 0;
    if (f) fclose(f);
    buf[n] = 0;
    return buf;
}

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static char *slurp(const char *path, size_t *n)
{
    FILE *f = fopen(path, "rb");
    if (!f) fail_msg("cannot open %s", path);
    fseek(f, 0, SEEK_END);
    long len = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *buf = malloc((size_t)len + 1);
    assert_non_null(buf);
    assert_int_equal(fread(buf, 1, (size_t)len, f), (size_t)len);
    fclose(f);
    buf[len] = 0;
    *n = (size_t)len;
    return buf;
}

static int exists(const char *path)
{
    struct stat st;
    return stat(path, &st) == 0;
}

/* Number of regular entries in directory d whose name starts with prefix. */
static int count_files(const char *d, const char *prefix)
{
    char cmd[512];
    snprintf(cmd, sizeof cmd, "ls -A %s 2>/dev/null | grep -c '^%s'", d, prefix);
    FILE *p = popen(cmd, "r");
    int n = 0;
    if (p) {
        if (fscanf(p, "%d", &n) != 1) n = 0;
        pclose(p);
    }
    return n;
}

/* Rows of dataset path (its first dimension). */
static int h5_rows(const char *file, const char *path)
{
    hid_t f = H5Fopen(file, H5F_ACC_RDONLY, H5P_DEFAULT);
    assert_true(f >= 0);
    hsize_t dims[2] = {0, 0};
    H5T_class_t cls;
    size_t sz;
    assert_true(H5LTget_dataset_info(f, path, dims, &cls, &sz) >= 0);
    H5Fclose(f);
    return (int)dims[0];
}

static double *h5_doubles(const char *file, const char *path, int *n)
{
    hid_t f = H5Fopen(file, H5F_ACC_RDONLY, H5P_DEFAULT);
    assert_true(f >= 0);
    hsize_t dims[2] = {0, 1};
    H5T_class_t cls;
    size_t sz;
    int rank;
    assert_true(H5LTget_dataset_ndims(f, path, &rank) >= 0);
    assert_true(H5LTget_dataset_info(f, path, dims, &cls, &sz) >= 0);
    size_t count = (size_t)dims[0] * (rank == 2 ? (size_t)dims[1] : 1);
    double *a = malloc((count + 1) * sizeof *a);
    assert_true(H5LTread_dataset_double(f, path, a) >= 0);
    H5Fclose(f);
    *n = (int)count;
    return a;
}

static double h5_attr(const char *file, const char *obj, const char *name)
{
    hid_t f = H5Fopen(file, H5F_ACC_RDONLY, H5P_DEFAULT);
    assert_true(f >= 0);
    double x = NAN;
    assert_true(H5LTget_attribute_double(f, obj, name, &x) >= 0);
    H5Fclose(f);
    return x;
}

/* ---- checks of the outputs ----------------------------------------- */

/* A P6 file of W x H pixels: exact header and size. */
static void check_ppm(const char *path)
{
    size_t n;
    char *b = slurp(path, &n);
    const char head[] = "P6\n1280 720\n255\n";
    assert_true(n > sizeof head);
    assert_memory_equal(b, head, sizeof head - 1);
    assert_int_equal(n, sizeof head - 1 + (size_t)W * H * 3);
    /* something was drawn: not a blank page */
    size_t dark = 0;
    for (size_t i = sizeof head - 1; i < n; i++) dark += (unsigned char)b[i] < 128;
    assert_true(dark > 1000);
    free(b);
}

static xmlNode *child(xmlNode *n, const char *name)
{
    for (xmlNode *c = n ? n->children : NULL; c; c = c->next)
        if (c->type == XML_ELEMENT_NODE && !xmlStrcmp(c->name, (const xmlChar *)name))
            return c;
    return NULL;
}

static long attr_long(xmlNode *n, const char *name)
{
    xmlChar *v = xmlGetProp(n, (const xmlChar *)name);
    if (!v) fail_msg("<%s> has no attribute %s", (const char *)n->name, name);
    long x = strtol((const char *)v, NULL, 10);
    xmlFree(v);
    return x;
}

/* Tokens of an ASCII DataArray, parsed as numbers into a (may be NULL). */
static long array_values(xmlNode *da, double *a, long max)
{
    xmlChar *text = xmlNodeGetContent(da);
    long n = 0;
    char *p = (char *)text, *end;
    for (;;) {
        double x = strtod(p, &end);
        if (end == p) break;
        if (a && n < max) a[n] = x;
        n++;
        p = end;
    }
    while (*p == ' ' || *p == '\n' || *p == '\t') p++;
    assert_int_equal(*p, 0); /* nothing but numbers */
    xmlFree(text);
    return n;
}

/* A .vtu: XML that libxml2 parses, an UnstructuredGrid piece with the node
 * and cell counts of group g of the HDF5 file, every array of the right
 * length, the density equal to the file's rho, the expected field names. */
static void check_vtu(const char *path, const char *h5, const char *g, int want_v0)
{
    char p[256];
    snprintf(p, sizeof p, "%s/x", g);
    int nn = h5_rows(h5, p);
    snprintf(p, sizeof p, "%s/tri", g);
    int nt = h5_rows(h5, p);
    xmlDoc *doc = xmlReadFile(path, NULL, XML_PARSE_NONET);
    if (!doc) fail_msg("%s: not well-formed XML", path);
    xmlNode *root = xmlDocGetRootElement(doc);
    assert_string_equal((const char *)root->name, "VTKFile");
    xmlChar *type = xmlGetProp(root, (const xmlChar *)"type");
    assert_string_equal((const char *)type, "UnstructuredGrid");
    xmlFree(type);
    xmlNode *piece = child(child(root, "UnstructuredGrid"), "Piece");
    assert_non_null(piece);
    assert_int_equal(attr_long(piece, "NumberOfPoints"), nn);
    assert_int_equal(attr_long(piece, "NumberOfCells"), nt);
    xmlNode *pts = child(child(piece, "Points"), "DataArray");
    assert_non_null(pts);
    assert_int_equal(array_values(pts, NULL, 0), 3L * nn);
    int have[4] = {0, 0, 0, 0}; /* connectivity, offsets, types */
    for (xmlNode *c = child(piece, "Cells")->children; c; c = c->next) {
        if (c->type != XML_ELEMENT_NODE) continue;
        xmlChar *name = xmlGetProp(c, (const xmlChar *)"Name");
        long n = array_values(c, NULL, 0);
        if (!xmlStrcmp(name, (const xmlChar *)"connectivity")) { assert_int_equal(n, 3L * nt); have[0] = 1; }
        if (!xmlStrcmp(name, (const xmlChar *)"offsets")) { assert_int_equal(n, nt); have[1] = 1; }
        if (!xmlStrcmp(name, (const xmlChar *)"types")) { assert_int_equal(n, nt); have[2] = 1; }
        xmlFree(name);
    }
    assert_true(have[0] && have[1] && have[2]);
    const char *need[] = {"density", "velocity", "velocity_cluster_frame",
                          "friction_traction", "eta_t", "v0"};
    int found[8] = {0}; /* need[], density, density / rho* */
    double *a = malloc(3 * (size_t)nn * sizeof *a);
    for (xmlNode *c = child(piece, "PointData")->children; c; c = c->next) {
        if (c->type != XML_ELEMENT_NODE) continue;
        xmlChar *name = xmlGetProp(c, (const xmlChar *)"Name");
        long nc = attr_long(c, "NumberOfComponents");
        assert_true(nc == 1 || nc == 3);
        assert_int_equal(array_values(c, a, 3L * nn), nc * nn);
        for (int k = 0; k < 6; k++)
            if (!xmlStrcmp(name, (const xmlChar *)need[k])) found[k] = 1;
        int rel = !xmlStrcmp(name, (const xmlChar *)"density / rho*");
        if (rel || !xmlStrcmp(name, (const xmlChar *)"density")) {
            /* the file's rho, and rho / rho* */
            int n;
            double rs = rel ? h5_attr(h5, g, "rho_star") : 1.0;
            snprintf(p, sizeof p, "%s/rho", g);
            double *rho = h5_doubles(h5, p, &n);
            assert_int_equal(n, nn);
            for (int i = 0; i < nn; i++) assert_true(fabs(a[i] - rho[i] / rs) <= 1e-15 * a[i]);
            free(rho);
            found[6 + rel] = 1;
        }
        xmlFree(name);
    }
    for (int k = 0; k < 5; k++)
        if (!found[k]) fail_msg("%s: no point array %s", path, need[k]);
    assert_int_equal(found[5], want_v0);
    assert_true(found[6] && found[7]);
    /* field data: the frame's own numbers, V and E as in the HDF5 file */
    const char *fd[] = {"TimeValue", "param", "value", "V", "E", "rho_star"};
    int have_fd[6] = {0};
    xmlNode *fdn = child(child(root, "UnstructuredGrid"), "FieldData");
    if (!fdn) fail_msg("%s: no FieldData", path);
    for (xmlNode *c = fdn->children; c; c = c->next) {
        if (c->type != XML_ELEMENT_NODE) continue;
        xmlChar *name = xmlGetProp(c, (const xmlChar *)"Name");
        for (int k = 0; k < 6; k++)
            if (!xmlStrcmp(name, (const xmlChar *)fd[k])) have_fd[k] = 1;
        if (!xmlStrcmp(name, (const xmlChar *)"V") || !xmlStrcmp(name, (const xmlChar *)"E")) {
            double x;
            assert_int_equal(array_values(c, &x, 1), 1);
            assert_true(x == h5_attr(h5, g, (const char *)name));
        }
        xmlFree(name);
    }
    for (int k = 0; k < 6; k++)
        if (!have_fd[k]) fail_msg("%s: no field data %s", path, fd[k]);
    free(a);
    xmlFreeDoc(doc);
}

/* A .pvd listing n frames frame_KKKK.vtu (all present in d) with
 * timesteps key[]. */
static void check_pvd(const char *path, const char *d, int n, const double *key)
{
    xmlDoc *doc = xmlReadFile(path, NULL, XML_PARSE_NONET);
    if (!doc) fail_msg("%s: not well-formed XML", path);
    xmlNode *root = xmlDocGetRootElement(doc);
    xmlChar *type = xmlGetProp(root, (const xmlChar *)"type");
    assert_string_equal((const char *)type, "Collection");
    xmlFree(type);
    int k = 0;
    for (xmlNode *c = child(root, "Collection")->children; c; c = c->next) {
        if (c->type != XML_ELEMENT_NODE) continue;
        assert_string_equal((const char *)c->name, "DataSet");
        xmlChar *file = xmlGetProp(c, (const xmlChar *)"file");
        xmlChar *ts = xmlGetProp(c, (const xmlChar *)"timestep");
        char want[32], p[256];
        snprintf(want, sizeof want, "frame_%04d.vtu", k);
        assert_string_equal((const char *)file, want);
        snprintf(p, sizeof p, "%s/%s", d, want);
        assert_true(exists(p));
        assert_true(k < n);
        assert_true(strtod((const char *)ts, NULL) == key[k]);
        xmlFree(file);
        xmlFree(ts);
        k++;
    }
    assert_int_equal(k, n);
    xmlFreeDoc(doc);
}

/* A PNG of W x H pixels (signature and IHDR). */
static void check_png(const char *path)
{
    size_t n;
    unsigned char *b = (unsigned char *)slurp(path, &n);
    assert_true(n > 24);
    assert_memory_equal(b, "\x89PNG\r\n\x1a\n", 8);
    assert_memory_equal(b + 12, "IHDR", 4);
    unsigned w = (unsigned)b[16] << 24 | b[17] << 16 | b[18] << 8 | b[19];
    unsigned h = (unsigned)b[20] << 24 | b[21] << 16 | b[22] << 8 | b[23];
    assert_int_equal(w, W);
    assert_int_equal(h, H);
    free(b);
}

static void same_bytes(const char *a, const char *b)
{
    size_t na, nb;
    char *x = slurp(a, &na), *y = slurp(b, &nb);
    assert_int_equal(na, nb);
    assert_memory_equal(x, y, na);
    free(x);
    free(y);
}

/* ---- the inputs ---------------------------------------------------- */

static char sweep_h5[128], run_h5[128], prop_h5[128];

static const char *panel_ini =
    "[model]\nnu = 0.4\nalpha = 1\nzeta = 0.01\n"
    "[mesh]\nh = 0.3\n"
    "[time]\ndt = 0.5\nt_end = 1\nmode = steady\n"
    "[steady]\ntol_rho = 1e-5\ntol_shape = 1e-5\ntol_V = 1e-5\ndt_max = 0.5\n"
    "[sweep]\nparam = model.zeta\nvalues = 0.01 0.1 1\ncoarsen = 0\n"
    "[curve m2]\nlabel = nu = 0.4, alpha = 1\nsnapshots = all\n";

static const char *run_ini =
    "[model]\nnu = 0.4\nalpha = 1\nzeta = 0.01\n"
    "[mesh]\nh = 0.3\n"
    "[time]\ndt = 0.1\nt_end = 0.5\n"
    "[output]\nsnapshot_every = 2\n";

/* A self-propulsion panel by hand: the mesh of a real scene, made-up
 * fields, three points of which the middle one did not converge. */
static void write_propelled(const char *path)
{
    ff_scene s;
    tu_scene(&s, "[model]\nnu = 0.4\nalpha = 1\nzeta = 1\n[mesh]\nh = 0.3\n"
                 "[time]\ndt = 1\nt_end = 1\n", NULL);
    ff_sim sim;
    tu_init(&sim, &s);
    const ff_mesh *m = &sim.mesh;
    int nn = m->nn;
    double *v = malloc(8 * (size_t)nn * sizeof *v), *f = v + 2 * nn, *v0 = f + 2 * nn,
           *rho = v0 + 2 * nn, *eta = rho + nn;
    ff_h5 *h;
    ff_err err = {0, ""};
    assert_int_equal(ff_h5_open(&h, path, &err), 0);
    assert_int_equal(ff_h5_write_scene(h, &s, &err), 0);
    double beta[3] = {0, 0.5, 1}, V[3], E[3], conv[3] = {1, 0, 1}, zero[3] = {0, 0, 0};
    for (int k = 0; k < 3; k++) {
        char g[32];
        snprintf(g, sizeof g, FF_SNAP_GROUP, "m6", k);
        for (int i = 0; i < nn; i++) {
            double x = m->x[2 * i], y = m->x[2 * i + 1];
            rho[i] = 1 + 0.2 * y;
            v0[2 * i] = 0;               /* -beta grad rho */
            v0[2 * i + 1] = -0.2 * beta[k];
            v[2 * i] = 0.01 * x;
            v[2 * i + 1] = -0.01 * (1 + beta[k]) + 0.005 * y;
            f[2 * i] = -(v[2 * i] - v0[2 * i]);
            f[2 * i + 1] = -(v[2 * i + 1] - v0[2 * i + 1]);
            eta[i] = 1;
        }
        V[k] = -0.01 * (1 + beta[k]);
        E[k] = 0.1 * (1 + beta[k]);
        assert_int_equal(ff_h5_write_mesh(h, g, m, &err), 0);
        assert_int_equal(ff_h5_write_array(h, g, "v", v, nn, 2, &err), 0);
        assert_int_equal(ff_h5_write_array(h, g, "rho", rho, nn, 1, &err), 0);
        assert_int_equal(ff_h5_write_array(h, g, "f_fr", f, nn, 2, &err), 0);
        assert_int_equal(ff_h5_write_array(h, g, "eta_t", eta, nn, 1, &err), 0);
        assert_int_equal(ff_h5_write_array(h, g, "v0", v0, nn, 2, &err), 0);
        assert_int_equal(ff_h5_attr_real(h, g, "value", beta[k], &err), 0);
        assert_int_equal(ff_h5_attr_real(h, g, "V", V[k], &err), 0);
        assert_int_equal(ff_h5_attr_real(h, g, "E", E[k], &err), 0);
        assert_int_equal(ff_h5_attr_real(h, g, "rho_star", 1.0, &err), 0);
        assert_int_equal(ff_h5_attr_int(h, g, "converged", (long)conv[k], &err), 0);
    }
    const char *cols[] = {"value", "V", "E", "V_err", "E_err", "converged",
                          "factorizations", "wall", "steps", "wall_coarse"};
    const double *data[] = {beta, V, E, zero, zero, conv, zero, zero, zero, zero};
    for (int c = 0; c < 10; c++)
        assert_int_equal(ff_h5_write_array(h, "m6", cols[c], data[c], 3, 1, &err), 0);
    assert_int_equal(ff_h5_attr_str(h, "m6", "label", "nu = 0.4, alpha = 1", &err), 0);
    assert_int_equal(ff_h5_attr_str(h, "m6", "param", "friction.beta", &err), 0);
    assert_int_equal(ff_h5_commit(h, &err), 0);
    free(v);
    ff_sim_free(&sim);
    ff_scene_free(&s);
}

static int setup(void **state)
{
    (void)state;
    const char *b = getenv("FF_BUILD");
    if (b && *b) bin = b;
    snprintf(dir, sizeof dir, "/tmp/ff_t30_XXXXXX");
    if (!mkdtemp(dir)) return -1;
    char ini[128];
    snprintf(ini, sizeof ini, "%s/panel.ini", dir);
    write_text(ini, panel_ini);
    snprintf(sweep_h5, sizeof sweep_h5, "%s/m2.h5", dir);
    if (run("%s/ffsweep %s --curve m2 -o %s", bin, ini, sweep_h5)) {
        fprintf(stderr, "ffsweep failed: %s\n", last_err());
        return -1;
    }
    snprintf(ini, sizeof ini, "%s/run.ini", dir);
    write_text(ini, run_ini);
    snprintf(run_h5, sizeof run_h5, "%s/run.h5", dir);
    if (run("%s/ffsim %s -o %s -q", bin, ini, run_h5)) {
        fprintf(stderr, "ffsim failed: %s\n", last_err());
        return -1;
    }
    snprintf(prop_h5, sizeof prop_h5, "%s/m6.h5", dir);
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    if (!getenv("FF_T30_KEEP")) run("rm -rf %s", dir);
    return 0;
}

/* ---- tests --------------------------------------------------------- */

/* The sweep keywords: snapshots = all writes every point; coarsen = 0 skips
 * the coarse solve (zero error estimates, NaN coarse values); coarsen in
 * (0, 1] is still refused. */
static void test_sweep_keywords(void **state)
{
    (void)state;
    int n;
    double *Verr = h5_doubles(sweep_h5, "/m2/V_err", &n);
    assert_int_equal(n, 3);
    double *Vc = h5_doubles(sweep_h5, "/m2/V_coarse", &n);
    double *conv = h5_doubles(sweep_h5, "/m2/converged", &n);
    for (int i = 0; i < 3; i++) {
        assert_true(Verr[i] == 0);
        assert_true(isnan(Vc[i]));
        assert_true(conv[i] == 1);
        char g[32];
        snprintf(g, sizeof g, FF_SNAP_GROUP, "m2", i);
        assert_true(h5_attr(sweep_h5, g, "index") == i);
        assert_true(h5_attr(sweep_h5, g, "value") == (i == 0 ? 0.01 : i == 1 ? 0.1 : 1));
    }
    free(Verr);
    free(Vc);
    free(conv);
    char ini[128];
    snprintf(ini, sizeof ini, "%s/bad.ini", dir);
    char text[2048];
    snprintf(text, sizeof text, "%s", panel_ini);
    char *c = strstr(text, "coarsen = 0");
    memcpy(c, "coarsen = 1", 11);
    write_text(ini, text);
    static ff_sweep w;
    ff_scene s;
    ff_err err = {0, ""};
    assert_int_equal(ff_sweep_load(&w, &s, ini, &err), FF_EINPUT);
    assert_non_null(strstr(err.msg, "sweep.coarsen"));
}

/* Frames of a transient run: step 0, every snapshot_every steps and the
 * last step, with their times. */
static void test_transient_frames(void **state)
{
    (void)state;
    assert_int_equal(run("%s/ffmovie count movie1 %s > %s/count.txt", bin, run_h5, dir), 0);
    char p[256];
    snprintf(p, sizeof p, "%s/count.txt", dir);
    size_t n;
    char *txt = slurp(p, &n);
    int frames = 0, fps = 0;
    assert_int_equal(sscanf(txt, "%d %d", &frames, &fps), 2);
    free(txt);
    assert_int_equal(frames, 4); /* steps 0, 2, 4, 5 */
    double want[4] = {0, 0.2, 0.4, 0.5};
    for (int k = 0; k < 4; k++) {
        char g[32];
        snprintf(g, sizeof g, FF_FRAME_GROUP, k);
        assert_true(fabs(h5_attr(run_h5, g, "t") - want[k]) < 1e-12);
    }
    char out[128];
    snprintf(out, sizeof out, "%s/movie1", dir);
    mkdir(out, 0755);
    double key[4];
    for (int k = 0; k < 4; k++) {
        assert_int_equal(run("%s/ffmovie frame movie1 %s %d %s", bin, run_h5, k, out), 0);
        char f[160], g[32];
        snprintf(f, sizeof f, "%s/frame_%04d.ppm", out, k);
        check_ppm(f);
        snprintf(f, sizeof f, "%s/frame_%04d.vtu", out, k);
        snprintf(g, sizeof g, FF_FRAME_GROUP, k);
        check_vtu(f, run_h5, g, 0);
        key[k] = h5_attr(run_h5, g, "t");
    }
    assert_int_equal(run("%s/ffmovie index movie1 %s %s", bin, run_h5, out), 0);
    snprintf(p, sizeof p, "%s/movie1.pvd", out);
    check_pvd(p, out, 4, key);
    snprintf(p, sizeof p, "%s/still.png", out);
    assert_int_equal(run("%s/ffmovie still movie1 %s %s", bin, run_h5, p), 0);
    check_png(p);
}

/* A sweep movie through movies/frames.mk (as make movies runs it): every
 * frame, the .pvd with the swept values, the still, the mp4 when ffmpeg
 * is installed; one frame rendered again is byte-identical. */
static void test_sweep_movie(void **state)
{
    (void)state;
    char out[128], p[256];
    snprintf(out, sizeof out, "%s/movie2", dir);
    int have_ffmpeg = system("command -v ffmpeg > /dev/null 2>&1") == 0;
    assert_int_equal(run("make -s --no-print-directory -j2 -f movies/frames.mk MOVIE=movie2 "
                         "IN=%s OUT=%s N=3 FPS=4 FFMOVIE=%s/ffmovie > %s/make.txt",
                         sweep_h5, out, bin, dir), 0);
    double key[3];
    for (int k = 0; k < 3; k++) {
        char g[32];
        snprintf(p, sizeof p, "%s/frame_%04d.ppm", out, k);
        check_ppm(p);
        snprintf(p, sizeof p, "%s/frame_%04d.vtu", out, k);
        snprintf(g, sizeof g, FF_SNAP_GROUP, "m2", k);
        check_vtu(p, sweep_h5, g, 0);
        key[k] = h5_attr(sweep_h5, g, "value");
    }
    snprintf(p, sizeof p, "%s/movie2.pvd", out);
    check_pvd(p, out, 3, key);
    snprintf(p, sizeof p, "%s/movie2.png", out);
    check_png(p);
    snprintf(p, sizeof p, "%s/movie2.mp4", out);
    assert_int_equal(exists(p), have_ffmpeg);
    /* progress: one line per frame */
    snprintf(p, sizeof p, "%s/make.txt", dir);
    size_t n;
    char *log = slurp(p, &n);
    assert_non_null(strstr(log, "movie2: frame 1/3"));
    assert_non_null(strstr(log, "movie2: frame 3/3"));
    free(log);
    /* rendered twice: the same bytes */
    char again[128];
    snprintf(again, sizeof again, "%s/again", dir);
    mkdir(again, 0755);
    assert_int_equal(run("%s/ffmovie frame movie2 %s 1 %s", bin, sweep_h5, again), 0);
    char a[256];
    snprintf(p, sizeof p, "%s/frame_0001.ppm", out);
    snprintf(a, sizeof a, "%s/frame_0001.ppm", again);
    same_bytes(p, a);
    snprintf(p, sizeof p, "%s/frame_0001.vtu", out);
    snprintf(a, sizeof a, "%s/frame_0001.vtu", again);
    same_bytes(p, a);
}

/* Movie 6 reads the optional v0 field and skips the unconverged point. */
static void test_propelled(void **state)
{
    (void)state;
    write_propelled(prop_h5);
    char out[128], p[256];
    snprintf(out, sizeof out, "%s/movie6", dir);
    mkdir(out, 0755);
    assert_int_equal(run("%s/ffmovie count movie6 %s > %s/count.txt", bin, prop_h5, dir), 0);
    snprintf(p, sizeof p, "%s/count.txt", dir);
    size_t n;
    char *txt = slurp(p, &n);
    assert_int_equal(atoi(txt), 2);
    free(txt);
    const char *g[2] = {"/m6/snap_0000", "/m6/snap_0002"};
    for (int k = 0; k < 2; k++) {
        assert_int_equal(run("%s/ffmovie frame movie6 %s %d %s", bin, prop_h5, k, out), 0);
        snprintf(p, sizeof p, "%s/frame_%04d.ppm", out, k);
        check_ppm(p);
        snprintf(p, sizeof p, "%s/frame_%04d.vtu", out, k);
        check_vtu(p, prop_h5, g[k], 1);
    }
    assert_int_equal(run("%s/ffmovie frame movie6 %s 2 %s", bin, prop_h5, out), 2);
    assert_int_equal(run("%s/ffmovie index movie6 %s %s", bin, prop_h5, out), 0);
    double key[2] = {0, 1};
    snprintf(p, sizeof p, "%s/movie6.pvd", out);
    check_pvd(p, out, 2, key);
}

/* A missing, a truncated, a non-HDF5 and a mismatched input: non-zero
 * exit, a message naming the file, nothing written. */
static void test_bad_input(void **state)
{
    (void)state;
    char out[128], bad[128];
    snprintf(out, sizeof out, "%s/bad", dir);
    mkdir(out, 0755);
    snprintf(bad, sizeof bad, "%s/missing.h5", dir);
    assert_int_not_equal(run("%s/ffmovie frame movie2 %s 0 %s", bin, bad, out), 0);
    assert_non_null(strstr(last_err(), bad));
    /* truncated copy of a good panel */
    size_t n;
    char *b = slurp(sweep_h5, &n);
    snprintf(bad, sizeof bad, "%s/truncated.h5", dir);
    FILE *f = fopen(bad, "wb");
    fwrite(b, 1, n / 2, f);
    fclose(f);
    free(b);
    assert_int_not_equal(run("%s/ffmovie frame movie2 %s 0 %s", bin, bad, out), 0);
    assert_non_null(strstr(last_err(), bad));
    assert_int_not_equal(run("%s/ffmovie still movie2 %s %s/s.png", bin, bad, out), 0);
    assert_non_null(strstr(last_err(), bad));
    /* not HDF5 at all */
    snprintf(bad, sizeof bad, "%s/text.h5", dir);
    write_text(bad, "this is not an HDF5 file\n");
    assert_int_not_equal(run("%s/ffmovie index movie2 %s %s", bin, bad, out), 0);
    assert_non_null(strstr(last_err(), bad));
    /* a transient run given to a sweep movie, a sweep of the wrong key */
    assert_int_not_equal(run("%s/ffmovie frame movie2 %s 0 %s", bin, run_h5, out), 0);
    assert_non_null(strstr(last_err(), run_h5));
    assert_int_not_equal(run("%s/ffmovie frame movie3 %s 0 %s", bin, sweep_h5, out), 0);
    assert_non_null(strstr(last_err(), "model.zeta"));
    assert_int_equal(count_files(out, ""), 0); /* not even a temporary */
    /* through frames.mk: the make fails too */
    assert_int_not_equal(run("make -s --no-print-directory -f movies/frames.mk MOVIE=movie2 "
                             "IN=%s OUT=%s N=1 FPS=4 FFMOVIE=%s/ffmovie FFMPEG= > /dev/null",
                             bad, out, bin), 0);
    assert_non_null(strstr(last_err(), bad));
    assert_int_equal(count_files(out, "frame_"), 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_sweep_keywords),
        cmocka_unit_test(test_transient_frames),
        cmocka_unit_test(test_sweep_movie),
        cmocka_unit_test(test_propelled),
        cmocka_unit_test(test_bad_input),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
