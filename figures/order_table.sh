#!/bin/sh
# The observed order of convergence of V and E along refinement sequences
# of steady states (make order-study), as a Markdown table.
#   order_table.sh SEQUENCES.tsv ROWDIR
# SEQUENCES.tsv: name, what is refined, row names from coarse to fine
# (ratio c = sqrt(2) per level).  ROWDIR/NAME.row as written by
# stability_row.sh ("name|what|exit|key=value ...").  For successive
# differences d_k = |Q_k - Q_{k+1}| the observed order is
#     p = log(d_k / d_{k+1}) / log(c);
# the estimate the panels use (p = 2 between L0 and L1) is d_0 / (c^2 - 1),
# the tail of a geometric sequence of differences with the last measured
# ratio r = d_{n-1} / d_{n-2} estimates the error of L0 as
#     |Q_0 - Q_n| + d_{n-1} r / (1 - r)   (r < 1),
# and |Q_0 - Q_n| (finest row) is a lower bound of L0's error.
set -u
seq=$1 dir=$2
echo "| sequence | level | converged | V | E | p(V) | p(E) |"
echo "|---|---|---|---|---|---|---|"
summ=$(mktemp) || exit 1
trap 'rm -f "$summ"' EXIT
grep -v '^#' "$seq" | while IFS='	' read -r name what rows; do
    [ -n "$name" ] || continue
    for r in $rows; do
        if [ -f "$dir/$r.row" ]; then cat "$dir/$r.row"; else echo "$r|missing|9|converged=0"; fi
    done | awk -F'|' -v seqname="$name" -v what="$what" -v sf="$summ" '
    function val(s, k,   a, i, n) {
        n = split(s, a, " ")
        for (i = 1; i <= n; i++) if (index(a[i], k "=") == 1) return substr(a[i], length(k) + 2)
        return ""
    }
    function abs(x) { return x < 0 ? -x : x }
    { n++; row[n] = $1; conv[n] = val($4, "converged"); V[n] = val($4, "V"); E[n] = val($4, "E") }
    END {
        c = sqrt(2)
        for (k = 1; k <= n; k++) {
            pv = pe = ""
            if (k >= 3 && conv[k] == 1 && conv[k-1] == 1 && conv[k-2] == 1) {
                dv1 = abs(V[k-2] - V[k-1]); dv2 = abs(V[k-1] - V[k])
                de1 = abs(E[k-2] - E[k-1]); de2 = abs(E[k-1] - E[k])
                pv = (dv1 > 0 && dv2 > 0) ? sprintf("%.2f", log(dv1 / dv2) / log(c)) : "-"
                pe = (de1 > 0 && de2 > 0) ? sprintf("%.2f", log(de1 / de2) / log(c)) : "-"
            }
            printf("| %s (%s) | %s | %s | %s | %s | %s | %s |\n", seqname, what, row[k],
                   conv[k], V[k], E[k], pv, pe)
        }
        ok = n >= 3
        for (k = 1; k <= n; k++) if (conv[k] != 1) ok = 0
        if (!ok) { printf("%s: not every level converged, no estimate\n", seqname) >> sf; exit }
        split("V E", q, " ")
        for (j = 1; j <= 2; j++) {
            for (k = 1; k <= n; k++) Q[k] = (j == 1) ? V[k] : E[k]
            d0 = abs(Q[1] - Q[2]); dl = abs(Q[n-1] - Q[n]); dp = abs(Q[n-2] - Q[n-1])
            r = dp > 0 ? dl / dp : 0
            low = abs(Q[1] - Q[n])
            tail = (r < 1) ? low + dl * r / (1 - r) : -1
            printf("%s %s: panel estimate (p = 2) %.3g%%, |L0 - finest| %.3g%%, " \
                   "geometric tail (r = %.2f) %s\n", seqname, q[j],
                   100 * d0 / (c * c - 1) / abs(Q[1]), 100 * low / abs(Q[1]), r,
                   tail >= 0 ? sprintf("%.3g%%", 100 * tail / abs(Q[1])) : "none (no contraction)") >> sf
        }
    }'
done
echo
sed 's/^/    /' "$summ"
