#!/bin/sh
# tests/heat.sh BUILD: ffheat (the map figures) on panels built here with
# h5py in the layout ffsweep writes, with numbers whose answer is known:
#   a 3-row map (alpha 0.2, 0.5, 1 given out of order, 4 zeta, one point
#   unconverged, E largest inside the sweep on one row) draws a PDF and a
#   PNG and tabulates, per row in increasing alpha, the zeta of the largest
#   converged E, that E, its error and the converged count;
#   curves varying in two numbers, curves on different grids, one curve, a
#   missing file and a file that is not HDF5 each stop with exit status 3,
#   a message naming the file, and write nothing.
set -u
B=${1:-build}
H=$B/ffheat
T=$(mktemp -d /tmp/ffheat.XXXXXX) || exit 1
trap 'rm -rf "$T"' EXIT
trap 'exit 130' INT TERM HUP
fails=0
bad() { echo "heat.sh: FAIL: $*" >&2; fails=$((fails + 1)); }
[ -x "$H" ] || { echo "heat.sh: $H not built" >&2; exit 1; }

# make_panel FILE KIND: KIND good | two (nu and alpha vary) | grid (a
# different zeta grid) | one (a single curve)
make_panel() {
    /usr/bin/python3 - "$1" "$2" <<'EOF'
import sys, h5py, numpy as np
out, kind = sys.argv[1:3]
z = np.array([0.01, 0.1, 1.0, 10.0])
rows = [("a1", 1.0, 0.2), ("a0.2", 0.2, 0.2), ("a0.5", 0.5, 0.2)]
if kind == "two":
    rows[1] = ("a0.2", 0.2, 0.4)
if kind == "one":
    rows = rows[:1]
with h5py.File(out, "w") as f:
    f.create_group("scene")
    f.create_group("provenance")
    for k, (name, alpha, nu) in enumerate(rows):
        g = f.create_group(name)
        g.attrs["param"] = "model.zeta"
        g.attrs["alpha"] = alpha
        g.attrs["nu"] = nu
        g.attrs["zeta"] = np.nan
        g.attrs["F0"] = np.nan
        zz = z * 2 if (kind == "grid" and k == 2) else z
        E = alpha**4 * np.array([1.0, 2.0, 0.5, 0.1]) if name == "a0.5" \
            else alpha**4 * np.array([1.0, 0.5, 0.2, 0.1])
        conv = np.array([1, 1, 1, 1], dtype=np.int32)
        if name == "a1":
            conv[0] = 0            # the largest E of the row is not converged
        g["value"] = zz
        g["E"] = E
        g["V"] = -alpha**3 * np.ones(4)
        g["E_err"] = 0.01 * E
        g["converged"] = conv
EOF
}

# the good map
make_panel "$T/good.h5" good || { echo "heat.sh: h5py failed" >&2; exit 1; }
if "$H" "$T/good.h5" "$T/good" > "$T/out" 2> "$T/err"; then
    for e in pdf png txt; do [ -s "$T/good.$e" ] || bad "good map: no $T/good.$e"; done
    # rows in increasing alpha: 0.2 max at zeta 0.01 (an end), 0.5 at 0.1
    # (inside), 1 at 0.1 (its zeta 0.01 is unconverged: 3/4)
    got=$(awk '!/^#/ && NR > 2 {print $1, $2, $5}' "$T/good.txt" | tr '\n' ';')
    [ "$got" = "0.2 0.01 4/4;0.5 0.1 4/4;1 0.1 3/4;" ] || bad "good map table: $got"
    e05=$(awk '$1 == "0.5" {print $3}' "$T/good.txt")
    /usr/bin/python3 -c "import sys; sys.exit(abs(float('$e05') - 2 * 0.5**4) > 1e-9)" ||
        bad "good map: E max of alpha 0.5 is $e05, not 0.125"
    grep -q '^0.2 .*(at an end of the sweep)' "$T/good.txt" || bad "row 0.2 not marked at an end"
    grep -q '^0.5 .*(at an end' "$T/good.txt" && bad "row 0.5 marked at an end"
    ls "$T" | grep -q '\.tmp\.' && bad "temporaries left"
else
    bad "good map: exit $? ($(cat "$T/err"))"
fi

# bad inputs: exit 3, a message naming the file and the fault, no output
expect_fail() { # FILE WHAT-IN-MESSAGE
    rm -f "$T/o.pdf" "$T/o.png" "$T/o.txt"
    "$H" "$1" "$T/o" > /dev/null 2> "$T/err"
    rc=$?
    [ $rc -eq 3 ] || bad "$1: exit $rc, not 3"
    grep -q "^ffheat: $1: .*$2" "$T/err" || bad "$1: message '$(cat "$T/err")' lacks '$2'"
    ls "$T"/o.* >/dev/null 2>&1 && bad "$1: wrote $(ls "$T"/o.*)"
}
make_panel "$T/two.h5" two && expect_fail "$T/two.h5" "differ in both nu and alpha"
make_panel "$T/grid.h5" grid && expect_fail "$T/grid.h5" "values differ from"
make_panel "$T/one.h5" one && expect_fail "$T/one.h5" "at least two curves"
expect_fail "$T/none.h5" "No such file"
echo "not hdf5" > "$T/text.h5"
expect_fail "$T/text.h5" "not HDF5"

[ $fails -eq 0 ] || { echo "heat.sh: $fails failure(s)" >&2; exit 1; }
echo "heat.sh: ffheat: a 3 x 4 map (table, PDF, PNG) and 5 bad inputs (exit 3, nothing written): PASS"
