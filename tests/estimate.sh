#!/bin/sh
# The panels' error estimate against a finer solve at two stiff points
# (issue 11, item 5): uniform friction, nu 0.2, zeta 100 (friction length
# 0.1 R0), alpha 0.5 and alpha 1, with the order and floor that
# params/fig2a.ini gives its curves nu0.2 and a1 (figures/orders.py rule);
# steady states on the Fig. 2(a) mesh (h 0.08, h_edge 0.025), on the
# sweeps' coarse twin (sizes x sqrt(2)) and on the mesh finer by 2.  The
# estimate ffsweep writes,
#     err(Q) = max(|Q_h - Q_{c h}| / (c^p - 1), f |Q_h|),   c = sqrt(2),
# must be at least |Q_h - Q_{h/2}|, a lower bound of the panel mesh's
# error.
#   estimate.sh BUILD
set -u
ffsim=$1/ffsim
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
solve() { # NAME ALPHA H H_EDGE -> "V E"
    "$ffsim" params/stability.ini -o "$tmp/$1.h5" -q -S -s model.alpha="$2" \
        -s model.zeta=100 -s steady.steps_max=1000 -s mesh.h="$3" \
        -s mesh.h_edge="$4" |
        awk '{ for (i = 1; i <= NF; i++) { split($i, a, "="); v[a[1]] = a[2] }
               if (v["converged"] != 1) { print "unconverged"; exit }
               print v["V"], v["E"] }'
}
ini() { # SECTION KEY: the value in params/fig2a.ini
    awk -v sec="[$1]" -v key="$2" '
        /^\[/ { in_sec = ($0 == sec) }
        in_sec && $1 == key && $2 == "=" { print $3; exit }' params/fig2a.ini
}
floor=$(ini sweep err_floor)
check() { # ALPHA P
    c=$(solve coarse "$1" 0.11313708498984761 0.035355339059327376)
    m=$(solve panel "$1" 0.08 0.025)
    f=$(solve fine "$1" 0.04 0.0125)
    echo "estimate: alpha $1: V E on the coarse twin: $c; panel mesh: $m; mesh finer by 2: $f"
    printf '%s\n%s\n%s\n' "$c" "$m" "$f" | awk -v alpha="$1" -v p="$2" -v fl="$floor" '
        { V[NR] = $1; E[NR] = $2; if ($1 == "unconverged") bad = 1 }
        function abs(x) { return x < 0 ? -x : x }
        END {
            if (bad || NR != 3) { print "estimate: FAIL a solve did not converge"; exit 1 }
            ok = 1
            split("V E", name, " ")
            for (j = 1; j <= 2; j++) {
                for (k = 1; k <= 3; k++) q[k] = (j == 1) ? V[k] : E[k]
                est = abs(q[2] - q[1]) / (exp(p * log(sqrt(2))) - 1)
                if (est < fl * abs(q[2])) est = fl * abs(q[2])
                low = abs(q[2] - q[3])
                printf("estimate: alpha %s, p = %s, floor %s: %s: estimate %.3g%%, |panel - finer by 2| %.3g%% (ratio %.2f)\n",
                       alpha, p, fl, name[j], 100 * est / abs(q[2]), 100 * low / abs(q[2]), est / low)
                if (!(est >= low)) ok = 0
            }
            if (ok) print "estimate: alpha " alpha ": the estimate bounds the difference to the finer mesh"
            else { print "estimate: FAIL alpha " alpha ": the estimate is below the difference to the finer mesh"; exit 1 }
        }'
}
p_nu02=$(ini "curve nu0.2" order)
p_a1=$(ini "curve a1" order)
[ -n "$floor" ] && [ -n "$p_nu02" ] && [ -n "$p_a1" ] ||
    { echo "estimate: FAIL params/fig2a.ini: no sweep.err_floor or curve order"; exit 1; }
check 0.5 "$p_nu02" && check 1 "$p_a1"
