#!/usr/bin/python3
"""The steady solver's cost per panel (make bench): points, factorisations
per steady state for continued points (start >= 1) and cold ones (start 0),
how many continued points Newton solved (column newton 1) and how many fell
back to pseudo-time (2), and the unstable points where stability was
computed (column unstable >= 0).  Fine-mesh columns of every curve.
    bench_steady.py PANEL.h5...
"""
import sys

import h5py
import numpy as np

print("%-12s %6s %10s %6s %10s %7s %9s %9s" % (
    "panel", "points", "fact/cont", "max", "fact/cold", "newton", "fallback", "unstable"))
for path in sys.argv[1:]:
    with h5py.File(path, "r") as f:
        cont, cold, newton, back, unst, n = [], [], 0, 0, [], 0
        for name, g in f.items():
            if not isinstance(g, h5py.Group) or "factorizations" not in g:
                continue
            fa, st = g["factorizations"][:], g["start"][:]
            cont += list(fa[st > 0])
            cold += list(fa[st == 0])
            newton += int((g["newton"][:] == 1).sum())
            back += int((g["newton"][:] == 2).sum())
            u = g["unstable"][:]
            unst += list(u[u >= 0])
            n += len(fa)
    mean = lambda a: "%.2f" % np.mean(a) if a else "-"
    print("%-12s %6d %10s %6s %10s %7d %9d %9s" % (
        path.rsplit("/", 1)[-1][:-3], n, mean(cont), max(cont) if cont else "-",
        mean(cold), newton, back, sum(unst) if unst else "n/a"))
