"""h5_layout: a result file as h5py sees it (issue 14).

    /usr/bin/python3 tests/h5_layout.py RUN.h5 PANEL.h5

RUN.h5 is an ffsim run with frames, PANEL.h5 a merged sweep panel.
Checks: h5py lists the frames in time order and the snapshots in sweep
order; every dataset has non-empty units and description attributes; the
series columns have t as their dimension scale; a curve's counts are integers; given_keys is a list of strings; every
snapshot names its swept key.  Prints one line per file; exit 1 on the
first failure.
"""
import sys

import h5py
import numpy as np


def fail(msg):
    print("h5_layout: FAIL " + msg)
    sys.exit(1)


def every_dataset(f):
    out = []
    f.visititems(lambda n, o: out.append(o) if isinstance(o, h5py.Dataset) else None)
    return out


def units(f, path):
    sets = every_dataset(f)
    for d in sets:
        for a in ("units", "description"):
            v = d.attrs.get(a)
            if v is None or (isinstance(v, (bytes, str)) and not len(v)):
                fail("%s:%s has no %s" % (path, d.name, a))
    return len(sets)


def run_file(path):
    f = h5py.File(path, "r")
    names = list(f["frames"])
    t = [f["frames"][n].attrs["t"] for n in names]
    if len(t) < 10 or any(b <= a for a, b in zip(t, t[1:])):
        fail("%s: frames listed as %s with t = %s" % (path, names, t))
    scale = f["series/V"].dims[0]
    if len(scale) != 1 or scale[0].name != "/series/t":
        fail("%s: /series/V has no dimension scale t" % path)
    given = f["scene"].attrs["given_keys"]
    if not (isinstance(given, np.ndarray) and all(isinstance(k, str) for k in given)):
        fail("%s: given_keys %r is not a list of strings" % (path, given))
    n = units(f, path)
    print("h5_layout: %s: %d frames in time order (t = %g .. %g), %d datasets with "
          "units, series against t, given_keys %s" % (path, len(names), t[0], t[-1], n,
                                                    list(given)))


def panel_file(path):
    f = h5py.File(path, "r")
    curves = [g for g in f.values() if isinstance(g, h5py.Group) and "param" in g.attrs]
    if len(curves) < 2:
        fail("%s: %d curves" % (path, len(curves)))
    for c in curves:
        snaps = [k for k in c if k.startswith("snap_")]
        idx = [c[k].attrs["index"] for k in snaps if not c[k].attrs["best"]]
        if idx != sorted(idx):
            fail("%s: %s snapshots listed as %s (sweep indices %s)" % (path, c.name, snaps, idx))
        for k in snaps:
            if c[k].attrs.get("param") != c.attrs["param"]:
                fail("%s: %s/%s does not name its swept key" % (path, c.name, k))
        for k in ("converged", "steps", "rejected", "iterations", "factorizations",
                  "factorizations_coarse"):
            if not np.issubdtype(c[k].dtype, np.integer):
                fail("%s: %s/%s is %s, not an integer type" % (path, c.name, k, c[k].dtype))
        if c.attrs["param"] == "model.zeta" and not np.isnan(c.attrs["zeta"]):
            fail("%s: %s attribute zeta %g in a zeta sweep" % (path, c.name, c.attrs["zeta"]))
        for g in ("scene", "provenance"):
            if g not in c:
                fail("%s: %s has no %s of its own" % (path, c.name, g))
    n = units(f, path)
    print("h5_layout: %s: %d curves, snapshots in sweep order naming %s, integer counts, "
          "%d datasets with units" % (path, len(curves), curves[0].attrs["param"], n))


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.stderr.write(__doc__)
        sys.exit(2)
    run_file(sys.argv[1])
    panel_file(sys.argv[2])
