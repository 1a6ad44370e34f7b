/* panel: reading a figure panel's HDF5 file (written by ffsweep and
 * gathered by merge.sh): its curves and their snapshots. */
#ifndef PANEL_H
#define PANEL_H

#include <hdf5.h>

#define MAXC 32
#define MAXN 128

typedef struct {
    char name[64], label[128];
    int n;
    double x[MAXN], V[MAXN], E[MAXN], Ve[MAXN], Ee[MAXN], conv[MAXN];
    double fact[MAXN], wall[MAXN], steps[MAXN], wall_coarse[MAXN];
    int has_snap;
    int n_snap;  /* snapshots snap_0 .. snap_{n_snap-1} */
    double nu, alpha, zeta, F0; /* the curve's model numbers (NAN: absent) */
} curve;

typedef struct {
    int nn, nt, nb;
    double *x, *v, *rho;
    double *f_fr, *eta_t, *v0; /* NULL when the file has none */
    int *tri, *bnd;
    double value, V, E, rho_star;
    int best;             /* the curve's point of largest E */
} snapshot;

/* Open a panel file read-only; exits with a message naming the file. */
hid_t panel_open(const char *file);
/* All curves of the panel (at most MAXC); returns their number. */
int panel_curves(hid_t f, const char *file, curve *cs);
/* Snapshot k of curve name. */
void panel_snapshot(hid_t f, const char *file, const char *name, int k, snapshot *s);
void panel_snapshot_free(snapshot *s);
/* Index of the curve whose label is "nu = NU, alpha = ALPHA", or -1. */
int panel_find(const curve *cs, int nc, double nu, double alpha);

#endif
