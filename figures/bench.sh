#!/bin/sh
# make bench: recompute each figure panel under make -j2 and print its
# wall time beside the per-curve cost read from the panel file (points,
# converged, mean pseudo-time steps and factorisations per steady state,
# solver seconds, error estimates).
#   bench.sh MAKE BUILD PANEL...
set -eu
mk=$1 build=$2
shift 2
total0=$(date +%s.%N)
for p in "$@"; do
    t0=$(date +%s.%N)
    $mk --no-print-directory -j2 -W "params/$p.ini" "$build/$p.h5" >/dev/null 2>&1 ||
        { echo "bench: $p failed" >&2; exit 1; }
    t1=$(date +%s.%N)
    awk -v p="$p" -v a="$t0" -v b="$t1" \
        'BEGIN { printf "== %s: %.1f s wall (fine + coarse, make -j2)\n", p, b - a }'
    "$build/ffplot" stats "$build/$p.h5"
done
echo "== steady solver per panel (figures/bench_steady.py)"
/usr/bin/python3 figures/bench_steady.py $(for p in "$@"; do echo "$build/$p.h5"; done)
total1=$(date +%s.%N)
awk -v a="$total0" -v b="$total1" \
    'BEGIN { printf "== all panels, one after the other: %.1f s wall\n", b - a }'
