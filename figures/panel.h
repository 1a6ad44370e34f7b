/* panel: reading the solver's HDF5 results for pictures: a figure panel
 * (written by ffsweep and gathered by merge.sh) with its curves and their
 * snapshots /CURVE/snap_KKKK, and a transient run (ffsim) with its time
 * series /series and its frames /frames/frame_KKKK.  Snapshots and frames
 * share one layout (solver/ff_snap.h).
 *
 * Every reader exits with status 3 and the message "FILE: cannot read
 * WHAT" on stderr when the file is missing, is not HDF5 or lacks or has a
 * malformed object it needs: programs read all they need before writing
 * anything, so a bad input leaves no output. */
#ifndef PANEL_H
#define PANEL_H

#include <hdf5.h>

#define MAXC 32
#define MAXN 256

typedef struct {
    char name[64], label[128];
    int n;
    double x[MAXN], V[MAXN], E[MAXN], Ve[MAXN], Ee[MAXN], conv[MAXN];
    double fact[MAXN], wall[MAXN], steps[MAXN], wall_coarse[MAXN];
    int has_snap;
    int n_snap;  /* snapshots snap_0000 .. (FF_SNAP_GROUP) */
    double nu, alpha, zeta, F0; /* the curve's model numbers (NAN: absent) */
    double origin[MAXN];  /* 0 grid, 1 inserted by refinement, 2 by a search */
    /* the located maxima of E (opt[0]) and |V| (opt[1]) (ffsweep's
     * optimum_E / optimum_V groups): found = 0 when absent */
    struct {
        int found, bracketed, converged, index;
        double x, x_lo, x_hi, V, E, Ve, Ee;
    } opt[2];
} curve;

typedef struct {
    int nn, nt, nb;
    double *x, *v, *rho;
    double *f_fr, *eta_t; /* NULL when the file has none */
    double *v0;           /* self-propulsion velocity (nn x 2), NULL: none */
    int *tri, *bnd;
    double value, V, E, rho_star;
    double t, Yc;         /* NAN when the file has none */
    int best;             /* the curve's point of largest E */
    int converged;        /* 0 for an unconverged sweep point (else 1) */
} snapshot;

/* Open a panel file read-only; exits with a message naming the file. */
hid_t panel_open(const char *file);
/* All curves of the panel (at most MAXC); returns their number. */
int panel_curves(hid_t f, const char *file, curve *cs);
/* Snapshot k of curve name. */
void panel_snapshot(hid_t f, const char *file, const char *name, int k, snapshot *s);
void panel_snapshot_free(snapshot *s);
/* The fields of any snapshot-layout group (e.g. "/frames/frame_0003"). */
void panel_fields(hid_t f, const char *file, const char *group, snapshot *s);
/* Number of frames /frames/frame_0000 ... of a transient run (0: none). */
int panel_frame_count(hid_t f, const char *file);
/* Frame k of a transient run. */
void panel_frame(hid_t f, const char *file, int k, snapshot *s);
/* The time-series column /series/NAME (malloc'd, *n entries). */
double *panel_series(hid_t f, const char *file, const char *name, int *n);
/* A string attribute of object path into buf (n bytes); 0, or -1 when
 * absent (no exit: callers decide). */
int panel_attr_str(hid_t f, const char *path, const char *name, char *buf, size_t n);
/* A numeric attribute of /scene (the scene key "section.key"). */
double panel_scene_real(hid_t f, const char *file, const char *key);
/* Index of the curve whose label is "nu = NU, alpha = ALPHA", or -1. */
int panel_find(const curve *cs, int nc, double nu, double alpha);

#endif
