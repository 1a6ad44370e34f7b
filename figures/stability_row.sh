#!/bin/sh
# One row of the stability table: run ffsim on params/stability.ini with
# the row's overrides, print "name|what|exit status|summary".
#   stability_row.sh FFSIM ROWS.tsv NAME OUTDIR [TIMEOUT_S (600)]
set -u
ffsim=$1 rows=$2 name=$3 out=$4 limit=${5:-600}
line=$(awk -F'\t' -v n="$name" '$1 == n' "$rows")
[ -n "$line" ] || { echo "stability_row.sh: $rows: no row $name" >&2; exit 2; }
what=$(printf '%s\n' "$line" | cut -f2)
set --
for o in $(printf '%s\n' "$line" | cut -f3); do set -- "$@" -s "$o"; done
sum=$(timeout "$limit" "$ffsim" params/stability.ini -o "$out/$name.h5" -q -S "$@" 2>"$out/$name.err")
rc=$?
[ -n "$sum" ] || sum="converged=0 reason=$(tail -n 1 "$out/$name.err")"
[ $rc -eq 124 ] && sum="$sum reason=killed after $limit s"
printf '%s|%s|%s|%s\n' "$name" "$what" "$rc" "$sum"
