#!/bin/sh
# Command-line contract of ffsim: a bad scene stops before any work with
# "FILE:LINE: key: what is wrong", exit status 2 and no output file; a good
# run leaves exactly one HDF5 file with the documented groups.
ffsim=${1:-build/ffsim}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0

good='[model]
nu = 0.2
alpha = 0.5
zeta = 1
[mesh]
h = 0.25
[time]
dt = 0.5
t_end = 2'

# expect NAME STATUS PATTERN SCENE-TEXT [ffsim args...]
expect() {
    name=$1 status=$2 pattern=$3 text=$4
    shift 4
    printf '%s\n' "$text" > "$tmp/$name.ini"
    "$ffsim" "$tmp/$name.ini" -o "$tmp/$name.h5" "$@" 2> "$tmp/$name.err"
    rc=$?
    msg=$(cat "$tmp/$name.err")
    if [ "$rc" -ne "$status" ]; then
        echo "FAIL $name: exit $rc, expected $status ($msg)"; fails=$((fails + 1))
    elif ! grep -q -- "$pattern" "$tmp/$name.err"; then
        echo "FAIL $name: message '$msg' lacks '$pattern'"; fails=$((fails + 1))
    elif [ "$status" -ne 0 ] && ls "$tmp/$name.h5"* >/dev/null 2>&1; then
        echo "FAIL $name: output left behind"; fails=$((fails + 1))
    else
        echo "ok   $name: $msg"
    fi
}

expect unknown 2 "unknown.ini:4: model.zetta: unknown key" \
    "$(printf '%s\n' "$good" | sed 's/^zeta/zetta/')"
expect missing 2 "missing.ini:0: model.zeta: required key missing" \
    "$(printf '%s\n' "$good" | sed '/^zeta/d')"
expect malformed 2 "malformed.ini:4: model.zeta: '1.0x' is not a finite number" \
    "$(printf '%s\n' "$good" | sed 's/^zeta = 1/zeta = 1.0x/')"
expect zeta0 2 "zeta0.ini:4: model.zeta: 0 is outside \[1e-06, 1e+08\]" \
    "$(printf '%s\n' "$good" | sed 's/^zeta = 1/zeta = 0/')"
expect nuneg 2 "nuneg.ini:2: model.nu: -0.1 is outside" \
    "$(printf '%s\n' "$good" | sed 's/^nu = 0.2/nu = -0.1/')"
expect alpha 2 "alpha.ini:3: model.alpha: |alpha| = 1.5 > 1" \
    "$(printf '%s\n' "$good" | sed 's/^alpha = 0.5/alpha = -1.5/')"
expect h0 2 "h0.ini:6: mesh.h: 0 is outside (0, 1]" \
    "$(printf '%s\n' "$good" | sed 's/^h = 0.25/h = 0/')"
expect choice 2 "choice.ini:5: model.edge: 'tensile' is not one of: tension, traction, mixed" \
    "$(printf '%s\n' "$good" | sed 's/^\[mesh\]/edge = tensile\n[mesh]/')"
expect twice 2 "twice.ini:5: model.nu: given twice (first on line 2)" \
    "$(printf '%s\n' "$good" | sed 's/^\[mesh\]/nu = 0.3\n[mesh]/')"
expect override 2 "command line: model.zeta: -1 is outside" "$good" -s model.zeta=-1
expect syntax 2 "syntax.ini:3: syntax error" \
    "$(printf '%s\n' "$good" | sed 's/^alpha = 0.5/alpha 0.5/')"
expect good 0 "steps to t = 2" "$good"

# bad output directory: library error, nothing written
printf '%s\n' "$good" > "$tmp/dir.ini"
"$ffsim" "$tmp/dir.ini" -o "$tmp/nodir/x.h5" -q 2> "$tmp/dir.err"
rc=$?
if [ "$rc" -eq 0 ] || ls "$tmp"/nodir* >/dev/null 2>&1; then
    echo "FAIL baddir: exit $rc"; fails=$((fails + 1))
else
    echo "ok   baddir: exit $rc: $(cat "$tmp/dir.err")"
fi

# a good run: exactly one file, no temporary left, the documented groups
if [ -f "$tmp/good.h5" ] && [ "$(ls "$tmp"/good.h5* | wc -l)" -eq 1 ]; then
    for g in /scene /provenance /series /final; do
        h5dump -n "$tmp/good.h5" | grep -q " group *$g\$" ||
            { echo "FAIL layout: no group $g"; fails=$((fails + 1)); }
    done
    h5dump -a /scene/model.zeta "$tmp/good.h5" | grep -q '(0): 1$' ||
        { echo "FAIL layout: /scene model.zeta"; fails=$((fails + 1)); }
    echo "ok   layout"
else
    echo "FAIL good: output missing or temporary left"; fails=$((fails + 1))
fi

[ "$fails" -eq 0 ] && echo "cli: all passed" || echo "cli: $fails failed"
[ "$fails" -eq 0 ]
