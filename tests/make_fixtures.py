"""Reduce the CI figure panels to the small fixtures of the figure layout
test (tests/figures.sh): every curve's sweep data as they are, the two
snapshots a figure shows (float32, compressed), nothing else.  The
snapshot groups are named snap_KKKK, the current layout (solver/ff_names.h).

    /usr/bin/python3 tests/make_fixtures.py BUILD_DIR OUT_DIR

(make: BUILD/figure_layout/data, rebuilt when a CI panel changes)

reads BUILD_DIR/ci_KIND.h5 for each figure kind and writes OUT_DIR/KIND.h5,
and OUT_DIR/convergence.h5, a layout-only stand-in for the work-precision
study (convergence_fixture)."""
import os
import re
import subprocess
import sys

import h5py
import numpy as np

# each figure kind and the snapshot fields its maps draw (ffplot.c)
BASE = ["x", "tri", "bnd", "v", "rho"]
KINDS = {"fig2a": BASE, "fig2b": BASE + ["eta_t", "f_fr"], "fig2c": BASE + ["eta_t", "f_fr"],
         "fig3a": BASE + ["eta_t", "f_fr"], "fig3b": BASE + ["v0"], "eos": BASE}
# the per-curve datasets the figures read (figures/panel.c)
CURVE = {"value", "V", "E", "V_err", "E_err", "converged", "factorizations", "wall",
         "steps", "wall_coarse", "origin"}
CURVE_ATTRS = ["label", "nu", "alpha", "zeta", "F0"]


def copy_attrs(src, dst):
    for k, v in src.attrs.items():
        dst.attrs[k] = v


def small(dst, name, data):
    """A dataset compressed: floats kept to 5 decimals (HDF5's scale-offset
    filter; ample for a picture of fields of order 10^-2 to 10^2), then
    deflated."""
    a = np.asarray(data)
    if a.dtype.kind == "f":
        return dst.create_dataset(name, data=a, scaleoffset=5, compression="gzip",
                                  compression_opts=9)
    return dst.create_dataset(name, data=a, compression="gzip", compression_opts=9,
                              shuffle=True)


def reduce(src_path, dst_path, fields):
    with h5py.File(src_path, "r") as src, h5py.File(dst_path + ".tmp", "w",
                                                             libver="latest") as dst:
        kept = 0
        for cname, cg in src.items():
            if cname in ("scene", "provenance") or not isinstance(cg, h5py.Group):
                continue
            out = dst.create_group(cname)
            for k in CURVE_ATTRS:
                if k in cg.attrs:
                    out.attrs[k] = cg.attrs[k]
            snaps = sorted(k for k in cg if re.fullmatch(r"snap_\d+", k))
            for k, obj in cg.items():
                if k in snaps:
                    continue
                if isinstance(obj, h5py.Dataset) and k in CURVE:  # compact: no chunk index
                    sp = h5py.h5s.create_simple(obj.shape)
                    pl = h5py.h5p.create(h5py.h5p.DATASET_CREATE)
                    pl.set_layout(h5py.h5d.COMPACT)
                    a = np.ascontiguousarray(obj[()])
                    tid = h5py.h5t.py_create(a.dtype)
                    ds = h5py.h5d.create(out.id, k.encode(), tid, sp, pl)
                    ds.write(h5py.h5s.ALL, h5py.h5s.ALL, a)
                elif re.fullmatch(r"optimum_[EV]", k):
                    copy_attrs(obj, out.create_group(k))
            for j, k in enumerate(snaps):
                if kept >= 2:
                    break
                g = out.create_group("snap_%04d" % j)
                copy_attrs(cg[k], g)
                for f, obj in cg[k].items():
                    if isinstance(obj, h5py.Dataset) and f in fields:
                        small(g, f, obj[()])
                kept += 1
    # h5repack (hdf5-tools) rewrites the object headers without their
    # preallocated free space: a third smaller
    subprocess.run(["h5repack", dst_path + ".tmp", dst_path + ".tmp2"], check=True)
    os.remove(dst_path + ".tmp")
    os.replace(dst_path + ".tmp2", dst_path)


def convergence_fixture(path):
    """A layout fixture for the work-precision diagram (ffplot
    convergence), NOT a result: the layout of ffconv's OUT.h5 with wall
    times and errors of the magnitudes README.md reports (levels 0, 2, 3;
    level 1 between them; the finest level has error 0)."""
    rows = {0.01: ([2.0, 3.0, 5.0, 10.0, 20.0], [5.3e-4, 5.0e-4, 4.7e-4, 3.9e-4, 0],
                   [1.1e-2, 5.0e-3, 2.3e-3, 9.0e-4, 0]),
            1.0: ([1.5, 2.5, 4.0, 8.0, 16.0], [1.4e-3, 5.0e-4, 2.0e-4, 3.6e-4, 0],
                  [1.1e-2, 5.0e-3, 2.5e-3, 8.4e-4, 0]),
            100.0: ([3.0, 5.0, 9.0, 25.0, 48.0], [2.1e-2, 1.1e-2, 6.1e-3, 2.3e-3, 0],
                    [4.5e-2, 2.8e-2, 1.7e-2, 1.3e-3, 0])}
    with h5py.File(path + ".tmp", "w", libver="latest") as f:
        for z, (wall, ev, ee) in rows.items():
            g = f.create_group("zeta_%g" % z)
            g["wall"], g["err_V"], g["err_E"] = wall, ev, ee
            g["nodes"] = [436, 600, 762, 1042, 1398]
            g["V"] = g["E"] = np.zeros(5)
    os.replace(path + ".tmp", path)


if __name__ == "__main__":
    build, out = sys.argv[1], sys.argv[2]
    for kind, fields in KINDS.items():
        reduce("%s/ci_%s.h5" % (build, kind), "%s/%s.h5" % (out, kind), fields)
    convergence_fixture("%s/convergence.h5" % out)
