/* t32_xdmf: the XDMF sidecars resolve.  For an ffsim run with frames, a
 * small two-curve panel (ffsweep per curve, figures/merge.sh, ffxdmf) and
 * a steady run, each OUT.xdmf is parsed by libxml2 and checked against the
 * HDF5 file beside it: XDMF 3 root, one Spatial collection; every
 * DataItem of Format HDF names OUT.h5:/path of an existing dataset whose
 * dimensions and number type are those stated; every grid's Topology
 * counts the triangles of its tri, its node attributes have one row per
 * node of its x and carry the .vtu names (figures/vtk.c); the frames
 * collection lists every frame with Time = its t, in order; a curve's
 * collection every non-best snapshot with Time = its swept value and names
 * the swept key; /final is a grid at its t.  Also: every dataset of the
 * files has non-empty units and description attributes, and frames and
 * snapshots are listed by name in the order written; a sweep without
 * snapshots succeeds without a sidecar.
 * The programs are taken from $FF_BUILD (default build/). */
#define _POSIX_C_SOURCE 200809L

#include "tutil.h"

#include <hdf5.h>
#include <hdf5_hl.h>
#include <libxml/parser.h>
#include <libxml/tree.h>
#include <sys/wait.h>

static char dir[64];
static const char *bin = "build";

static const char *run_ini =
    "[model]\nnu = 0.2\nalpha = 0.5\nzeta = 1\n[mesh]\nh = 0.25\n"
    "[time]\ndt = 0.5\nt_end = 6\n[output]\nsnapshot_every = 1\n";

static const char *steady_ini =
    "[model]\nnu = 0.2\nalpha = 0.5\nzeta = 1\n[mesh]\nh = 0.25\n"
    "[time]\ndt = 0.5\nt_end = 1\nmode = steady\n"
    "[steady]\ntol_rho = 1e-6\ntol_shape = 1e-6\ntol_V = 1e-6\n";

static const char *panel_ini =
    "[model]\nnu = 0.2\nalpha = 0.5\nzeta = 1\nfriction = propelled\n"
    "[friction]\nbeta = 0.1\n[mesh]\nh = 0.25\n"
    "[time]\ndt = 0.5\nt_end = 1\nmode = steady\n"
    "[steady]\ntol_rho = 1e-6\ntol_shape = 1e-6\ntol_V = 1e-6\n"
    "[sweep]\nparam = model.zeta\nvalues = 0.3 1 3\ncoarsen = 0\n"
    "[curve c1]\nlabel = nu = 0.2, alpha = 0.5\nsnapshots = all best\n"
    "[curve c2]\nlabel = nu = 0.3, alpha = 0.5\nmodel.nu = 0.3\nsnapshots = 1 best\n";

/* the point arrays of the .vtu series */
static const char *const vtu_names[] = {
    "density", "density / rho*", "velocity", "velocity_cluster_frame",
    "friction_traction", "eta_t", "v0"};
#define NVTU ((int)(sizeof vtu_names / sizeof vtu_names[0]))

/* ---- helpers ------------------------------------------------------- */

static int run(const char *fmt, ...)
{
    char cmd[2048], full[2300];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(cmd, sizeof cmd, fmt, ap);
    va_end(ap);
    snprintf(full, sizeof full, "%s 2> %s/err.txt", cmd, dir);
    int rc = system(full);
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

static void write_text(const char *path, const char *text)
{
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
}

static xmlNode *child(xmlNode *n, const char *name)
{
    for (xmlNode *c = n ? n->children : NULL; c; c = c->next)
        if (c->type == XML_ELEMENT_NODE && !xmlStrcmp(c->name, (const xmlChar *)name))
            return c;
    return NULL;
}

static char *prop(xmlNode *n, const char *name)
{
    return (char *)xmlGetProp(n, (const xmlChar *)name);
}

static int prop_is(xmlNode *n, const char *name, const char *want)
{
    char *v = prop(n, name);
    int r = v && !strcmp(v, want);
    xmlFree(v);
    return r;
}

static double prop_num(xmlNode *n, const char *name)
{
    char *v = prop(n, name);
    if (!v) fail_msg("<%s> has no attribute %s", (const char *)n->name, name);
    double x = strtod(v, NULL);
    xmlFree(v);
    return x;
}

static double h5attr(hid_t f, const char *obj, const char *name)
{
    double x = NAN;
    if (H5LTget_attribute_double(f, obj, name, &x) < 0)
        fail_msg("no attribute %s of %s", name, obj);
    return x;
}

/* Checks a DataItem against the dataset it names; returns its first
 * dimension and sets *cols (1 for rank 1). */
static long check_item(xmlNode *di, hid_t f, const char *base, int *cols)
{
    char *fmt = prop(di, "Format"), *dims = prop(di, "Dimensions");
    char *nt = prop(di, "NumberType"), *pr = prop(di, "Precision");
    char *text = (char *)xmlNodeGetContent(di);
    assert_non_null(fmt);
    assert_string_equal(fmt, "HDF");
    const char *colon = strchr(text, ':');
    if (!colon) fail_msg("DataItem '%s' is not FILE:/path", text);
    assert_int_equal((int)(colon - text), (int)strlen(base));
    assert_memory_equal(text, base, strlen(base));
    const char *path = colon + 1;
    hsize_t d[2] = {0, 0};
    H5T_class_t cls;
    size_t sz;
    int rank;
    if (H5LTget_dataset_ndims(f, path, &rank) < 0 ||
        H5LTget_dataset_info(f, path, d, &cls, &sz) < 0)
        fail_msg("%s: the sidecar names %s, which is not a dataset", base, path);
    long a = -1, b = -1;
    int n = sscanf(dims, "%ld %ld", &a, &b);
    assert_int_equal(n, rank);
    assert_int_equal(a, (long)d[0]);
    if (rank == 2) assert_int_equal(b, (long)d[1]);
    assert_string_equal(nt, cls == H5T_FLOAT ? "Float" : "Int");
    assert_int_equal(atoi(pr), (int)sz);
    *cols = rank == 2 ? (int)d[1] : 1;
    xmlFree(fmt);
    xmlFree(dims);
    xmlFree(nt);
    xmlFree(pr);
    xmlFree(text);
    return a;
}

/* A Uniform grid: topology, geometry and attributes resolve and agree;
 * returns its Time (NaN when none) and counts its HDF references. */
static double check_grid(xmlNode *g, hid_t f, const char *base, int *refs)
{
    int cols;
    assert_true(prop_is(g, "GridType", "Uniform"));
    xmlNode *top = child(g, "Topology"), *geo = child(g, "Geometry");
    assert_non_null(top);
    assert_non_null(geo);
    assert_true(prop_is(top, "TopologyType", "Triangle"));
    assert_true(prop_is(geo, "GeometryType", "XY"));
    long nt = check_item(child(top, "DataItem"), f, base, &cols);
    assert_int_equal(cols, 3);
    assert_int_equal((long)prop_num(top, "NumberOfElements"), nt);
    long nn = check_item(child(geo, "DataItem"), f, base, &cols);
    assert_int_equal(cols, 2);
    *refs += 2;
    int seen[NVTU] = {0}, grid_attrs = 0;
    for (xmlNode *a = g->children; a; a = a->next) {
        if (a->type != XML_ELEMENT_NODE || xmlStrcmp(a->name, (const xmlChar *)"Attribute"))
            continue;
        char *name = prop(a, "Name");
        if (prop_is(a, "Center", "Grid")) { /* inline field data */
            assert_true(prop_is(child(a, "DataItem"), "Format", "XML"));
            grid_attrs++;
            xmlFree(name);
            continue;
        }
        assert_true(prop_is(a, "Center", "Node"));
        int k = 0;
        while (k < NVTU && strcmp(name, vtu_names[k])) k++;
        if (k == NVTU) fail_msg("%s: node attribute '%s' is not a .vtu name", base, name);
        seen[k]++;
        long rows = check_item(child(a, "DataItem"), f, base, &cols);
        (*refs)++;
        assert_int_equal(rows, nn);
        assert_int_equal(cols, prop_is(a, "AttributeType", "Vector") ? 3 : 1);
        xmlFree(name);
    }
    for (int k = 0; k < 6; k++)
        if (seen[k] != 1) fail_msg("%s: grid without node attribute %s", base, vtu_names[k]);
    assert_true(grid_attrs >= 4); /* t, V, E, rho_star at least */
    xmlNode *t = child(g, "Time");
    return t ? prop_num(t, "Value") : NAN;
}

/* Parses dir/NAME.xdmf: the root and the top collection. */
static xmlDoc *open_xdmf(const char *name, xmlNode **top)
{
    char p[256];
    snprintf(p, sizeof p, "%s/%s.xdmf", dir, name);
    xmlDoc *doc = xmlReadFile(p, NULL, XML_PARSE_NONET);
    if (!doc) fail_msg("%s: not well-formed XML", p);
    xmlNode *root = xmlDocGetRootElement(doc);
    assert_string_equal((const char *)root->name, "Xdmf");
    assert_true(prop_is(root, "Version", "3.0"));
    *top = child(child(root, "Domain"), "Grid");
    assert_non_null(*top);
    assert_true(prop_is(*top, "GridType", "Collection"));
    assert_true(prop_is(*top, "CollectionType", "Spatial"));
    return doc;
}

static hid_t h5(const char *name)
{
    char p[256];
    snprintf(p, sizeof p, "%s/%s.h5", dir, name);
    hid_t f = H5Fopen(p, H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f < 0) fail_msg("%s: cannot open", p);
    return f;
}

/* Every dataset has non-empty units and description. */
typedef struct {
    int n, bad;
    char first[256];
} units_ctx;

static herr_t units_one(hid_t root, const char *name, const H5L_info_t *info, void *vctx)
{
    units_ctx *c = vctx;
    (void)info;
    hid_t o = H5Oopen(root, name, H5P_DEFAULT);
    if (o >= 0 && H5Iget_type(o) == H5I_DATASET) {
        const char *need[2] = {"units", "description"};
        c->n++;
        for (int k = 0; k < 2; k++) {
            char *s = NULL;
            int ok = 0;
            hid_t a = H5Aexists(o, need[k]) > 0 ? H5Aopen(o, need[k], H5P_DEFAULT) : -1;
            if (a >= 0) {
                hid_t t = H5Tcopy(H5T_C_S1);
                H5Tset_size(t, H5T_VARIABLE);
                H5Tset_cset(t, H5T_CSET_UTF8);
                ok = H5Aread(a, t, &s) >= 0 && s && s[0];
                if (s) H5free_memory(s);
                H5Tclose(t);
                H5Aclose(a);
            }
            if (!ok && !c->bad++) snprintf(c->first, sizeof c->first, "/%s (%s)", name, need[k]);
        }
    }
    if (o >= 0) H5Oclose(o);
    return 0;
}

static void check_units(const char *name)
{
    hid_t f = h5(name);
    units_ctx c = {0, 0, ""};
    assert_true(H5Lvisit(f, H5_INDEX_NAME, H5_ITER_INC, units_one, &c) >= 0);
    printf("  %s.h5: %d datasets, %d lack units or description%s%s\n", name, c.n,
           c.bad, c.bad ? ", first " : "", c.first);
    assert_true(c.n > 10);
    assert_int_equal(c.bad, 0);
    H5Fclose(f);
}

/* Collects the names of a group's links in iteration order. */
static herr_t name_at(hid_t g, const char *name, const H5L_info_t *info, void *op)
{
    (void)g; (void)info;
    char (*names)[64] = op;
    int k = 0;
    while (names[k][0]) k++;
    if (k < 255) snprintf(names[k], 64, "%s", name);
    return 0;
}

/* The links of group whose names start with prefix (frames, snapshots)
 * are in the same order by name as by creation. */
static void check_order(hid_t f, const char *group, const char *prefix)
{
    static char by_name[256][64], by_crt[256][64];
    memset(by_name, 0, sizeof by_name);
    memset(by_crt, 0, sizeof by_crt);
    hid_t g = H5Gopen2(f, group, H5P_DEFAULT);
    assert_true(g >= 0);
    assert_true(H5Literate(g, H5_INDEX_NAME, H5_ITER_INC, NULL, name_at, by_name) >= 0);
    assert_true(H5Literate(g, H5_INDEX_CRT_ORDER, H5_ITER_INC, NULL, name_at, by_crt) >= 0);
    H5Gclose(g);
    size_t n = strlen(prefix);
    int i = 0, j = 0, m = 0;
    for (;; i++, j++, m++) {
        while (by_name[i][0] && strncmp(by_name[i], prefix, n)) i++;
        while (by_crt[j][0] && strncmp(by_crt[j], prefix, n)) j++;
        if (!by_name[i][0] || !by_crt[j][0]) break;
        assert_string_equal(by_name[i], by_crt[j]);
    }
    assert_true(!by_name[i][0] && !by_crt[j][0]);
    assert_true(m > 0);
}

/* ---- tests ----------------------------------------------------------- */

/* The transient run: /final at t_end and the frames collection in order. */
static void test_run(void **state)
{
    (void)state;
    xmlNode *top;
    xmlDoc *doc = open_xdmf("run", &top);
    hid_t f = h5("run");
    int refs = 0, frames = 0, finals = 0;
    long count = (long)h5attr(f, "/frames", "count");
    assert_int_equal(count, 13);
    for (xmlNode *g = top->children; g; g = g->next) {
        if (g->type != XML_ELEMENT_NODE) continue;
        char *name = prop(g, "Name");
        if (!strcmp(name, "final")) {
            finals++;
            assert_true(check_grid(g, f, "run.h5", &refs) == h5attr(f, "/final", "t"));
        } else if (!strcmp(name, "frames")) {
            assert_true(prop_is(g, "CollectionType", "Temporal"));
            for (xmlNode *m = g->children; m; m = m->next) {
                if (m->type != XML_ELEMENT_NODE || xmlStrcmp(m->name, (const xmlChar *)"Grid"))
                    continue;
                char grp[64];
                snprintf(grp, sizeof grp, "/frames/frame_%04d", frames);
                double t = check_grid(m, f, "run.h5", &refs);
                assert_true(t == h5attr(f, grp, "t"));
                frames++;
            }
        } else {
            fail_msg("unexpected grid %s", name);
        }
        xmlFree(name);
    }
    printf("  run.xdmf: %d frames, %d final, %d HDF references resolved\n", frames,
           finals, refs);
    assert_int_equal(frames, count);
    assert_int_equal(finals, 1);
    check_order(f, "/frames", "frame_");
    H5Fclose(f);
    xmlFreeDoc(doc);
    check_units("run");
}

/* The merged panel: per curve a collection over the swept values and its
 * best snapshot; the curves' own scene and provenance survive the merge. */
static void test_panel(void **state)
{
    (void)state;
    xmlNode *top;
    xmlDoc *doc = open_xdmf("panel", &top);
    hid_t f = h5("panel");
    int refs = 0, curves = 0, bests = 0;
    for (xmlNode *g = top->children; g; g = g->next) {
        if (g->type != XML_ELEMENT_NODE) continue;
        char *name = prop(g, "Name");
        char curve[16];
        snprintf(curve, sizeof curve, "%.2s", name);
        if (prop_is(g, "GridType", "Uniform")) { /* the best snapshot */
            assert_non_null(strstr(name, " best ("));
            check_grid(g, f, "panel.h5", &refs);
            bests++;
            xmlFree(name);
            continue;
        }
        assert_true(prop_is(g, "CollectionType", "Temporal"));
        assert_string_equal(name + 2, ": time = model.zeta");
        xmlNode *info = child(g, "Information");
        assert_true(prop_is(info, "Name", "time") && prop_is(info, "Value", "model.zeta"));
        int k = 0;
        for (xmlNode *m = g->children; m; m = m->next) {
            if (m->type != XML_ELEMENT_NODE || xmlStrcmp(m->name, (const xmlChar *)"Grid"))
                continue;
            char grp[64];
            snprintf(grp, sizeof grp, "/%s/snap_%04d", curve, k++);
            double t = check_grid(m, f, "panel.h5", &refs);
            assert_true(t == h5attr(f, grp, "value"));
            assert_true(h5attr(f, grp, "best") == 0);
        }
        assert_int_equal(k, !strcmp(curve, "c1") ? 3 : 1);
        char p[64];
        snprintf(p, sizeof p, "/%s/provenance", curve);
        assert_true(H5Lexists(f, p, H5P_DEFAULT) > 0);
        snprintf(p, sizeof p, "/%s/scene", curve);
        assert_true(H5Lexists(f, p, H5P_DEFAULT) > 0);
        check_order(f, curve, "snap_");
        curves++;
        xmlFree(name);
    }
    printf("  panel.xdmf: %d curves, %d best snapshots, %d HDF references resolved\n",
           curves, bests, refs);
    assert_int_equal(curves, 2);
    assert_int_equal(bests, 2);
    H5Fclose(f);
    xmlFreeDoc(doc);
    check_units("panel");
}

/* A steady run: the sidecar has /final alone. */
static void test_steady(void **state)
{
    (void)state;
    xmlNode *top;
    xmlDoc *doc = open_xdmf("steady", &top);
    hid_t f = h5("steady");
    int refs = 0, n = 0;
    for (xmlNode *g = top->children; g; g = g->next) {
        if (g->type != XML_ELEMENT_NODE) continue;
        assert_true(prop_is(g, "Name", "final"));
        check_grid(g, f, "steady.h5", &refs);
        n++;
    }
    assert_int_equal(n, 1);
    H5Fclose(f);
    xmlFreeDoc(doc);
    check_units("steady");
}

/* A sweep without snapshots: nothing for a mesh viewer, no sidecar. */
static void test_no_snapshots(void **state)
{
    (void)state;
    char p[160];
    snprintf(p, sizeof p, "%s/nosnap.ini", dir);
    write_text(p, "[model]\nnu = 0.2\nalpha = 0.5\nzeta = 1\n[mesh]\nh = 0.25\n"
                  "[time]\ndt = 0.5\nt_end = 1\nmode = steady\n"
                  "[sweep]\nparam = model.zeta\nvalues = 1\ncoarsen = 0\n"
                  "[curve n]\nlabel = n\n");
    assert_int_equal(run("%s/ffsweep %s --curve n -o %s/n.h5 -q", bin, p, dir), 0);
    snprintf(p, sizeof p, "%s/n.h5", dir);
    assert_int_equal(access(p, F_OK), 0);
    snprintf(p, sizeof p, "%s/n.xdmf", dir);
    assert_int_not_equal(access(p, F_OK), 0);
    assert_int_equal(run("%s/ffxdmf %s/n.h5", bin, dir), 0);
    assert_int_not_equal(access(p, F_OK), 0);
}

static int setup(void **state)
{
    (void)state;
    const char *b = getenv("FF_BUILD");
    if (b && *b) bin = b;
    snprintf(dir, sizeof dir, "/tmp/ff_t32_XXXXXX");
    if (!mkdtemp(dir)) return -1;
    H5Eset_auto2(H5E_DEFAULT, NULL, NULL);
    char p[128];
    snprintf(p, sizeof p, "%s/run.ini", dir);
    write_text(p, run_ini);
    snprintf(p, sizeof p, "%s/steady.ini", dir);
    write_text(p, steady_ini);
    snprintf(p, sizeof p, "%s/panel.ini", dir);
    write_text(p, panel_ini);
    if (run("%s/ffsim %s/run.ini -o %s/run.h5 -q", bin, dir, dir) ||
        run("%s/ffsim %s/steady.ini -o %s/steady.h5 -q", bin, dir, dir) ||
        run("%s/ffsweep %s/panel.ini --curve c1 -o %s/c1.h5 -q", bin, dir, dir) ||
        run("%s/ffsweep %s/panel.ini --curve c2 -o %s/c2.h5 -q", bin, dir, dir) ||
        run("sh figures/merge.sh %s/panel.h5 %s/c1.h5 %s/c2.h5", dir, dir, dir) ||
        run("%s/ffxdmf %s/panel.h5", bin, dir)) {
        fprintf(stderr, "making the inputs failed (see %s/err.txt)\n", dir);
        return -1;
    }
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    char cmd[128];
    if (getenv("FF_T32_KEEP")) {
        printf("kept %s\n", dir);
        return 0;
    }
    snprintf(cmd, sizeof cmd, "rm -rf %s", dir);
    return system(cmd) == 0 ? 0 : -1;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_run),
        cmocka_unit_test(test_panel),
        cmocka_unit_test(test_steady),
        cmocka_unit_test(test_no_snapshots),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
