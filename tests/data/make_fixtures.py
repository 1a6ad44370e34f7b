"""Reduce the CI figure panels to the small fixtures of the figure layout
test (tests/figures.sh): every curve's sweep data as they are, the two
snapshots a figure shows (float32, compressed), nothing else.  The
snapshot groups are named snap_KKKK, the current layout (solver/ff_names.h).

    /usr/bin/python3 tests/data/make_fixtures.py BUILD_DIR OUT_DIR

reads BUILD_DIR/ci_KIND.h5 for each figure kind and writes OUT_DIR/KIND.h5."""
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


if __name__ == "__main__":
    build, out = sys.argv[1], sys.argv[2]
    for kind, fields in KINDS.items():
        reduce("%s/ci_%s.h5" % (build, kind), "%s/%s.h5" % (out, kind), fields)
