#!/bin/sh
# merge.sh OUT.h5 CURVE.h5...: gather the curve groups of a panel into one
# HDF5 file (h5copy), written under a temporary name and renamed.
set -e
out=$1
shift
tmp="$out.tmp.$$"
rm -f "$tmp"
trap 'rm -f "$tmp"' EXIT
trap 'exit 143' INT TERM HUP   # a killed merge (scancel) runs the EXIT trap too
for f in "$@"; do
    c=$(basename "$f" .h5)
    h5copy -i "$f" -o "$tmp" -s "/$c" -d "/$c"
done
h5copy -i "$1" -o "$tmp" -s /scene -d /scene
h5copy -i "$1" -o "$tmp" -s /provenance -d /provenance
mv "$tmp" "$out"
trap - EXIT
