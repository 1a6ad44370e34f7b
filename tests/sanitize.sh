#!/bin/sh
# Runs programs built with -fsanitize=address,undefined (make sanitize,
# make sanitize-quick) and fails on any sanitizer report.  Reports go to
# files (log_path), so runs that are meant to fail (exit 2, 3, 130, ...)
# are checked too.  tests/lsan.supp lists the leaks inside libraries that
# are not ours, each with its reason.
#   sh tests/sanitize.sh BUILD_DIR quick   the CLI and robustness scripts
#   sh tests/sanitize.sh BUILD_DIR full    also the unit suite and steady
#                                          runs of every friction law, a
#                                          sweep and a movie frame
B=${1:?usage: sanitize.sh BUILD_DIR quick|full}
mode=${2:-quick}
logs=$(mktemp -d)
work=$(mktemp -d)
trap 'rm -rf "$logs" "$work"' EXIT
supp=$(cd "$(dirname "$0")" && pwd)/lsan.supp
export ASAN_OPTIONS="log_path=$logs/asan:detect_leaks=1:abort_on_error=0"
export LSAN_OPTIONS="suppressions=$supp:print_suppressions=0"
export UBSAN_OPTIONS="log_path=$logs/ubsan:print_stacktrace=1:halt_on_error=1"
export FF_BUILD=$B
fails=0

step() { # NAME EXPECTED-STATUS COMMAND...
    name=$1 want=$2
    shift 2
    "$@" > "$work/$name.out" 2>&1
    rc=$?
    if [ "$rc" -ne "$want" ]; then
        echo "FAIL $name: exit $rc, expected $want"; tail -5 "$work/$name.out"
        fails=$((fails + 1))
    else
        echo "ok   $name"
    fi
}

if [ "$mode" = full ]; then
    for t in "$B"/tests/t*; do step "$(basename "$t")" 0 "$t"; done
    base=params/stability.ini
    fast="-s mesh.h=0.2 -s mesh.h_edge=0.08"
    step uniform 0 "$B/ffsim" $base -o "$work/uniform.h5" -q $fast
    step stickslip 0 "$B/ffsim" $base -o "$work/stickslip.h5" -q $fast -s model.friction=stickslip
    step patterned 0 "$B/ffsim" $base -o "$work/patterned.h5" -q $fast -s model.friction=patterned \
        -s friction.contrast=10
    step propelled 0 "$B/ffsim" $base -o "$work/propelled.h5" -q $fast -s model.friction=propelled \
        -s friction.beta=0.05
    printf '%s\n' "$(cat $base)" "[sweep]" "param = model.zeta" "values = 0.1 1" \
        "coarsen = 1.4142135623730951" "[curve a]" "label = a" "snapshots = all best" > "$work/panel.ini"
    step sweep 0 "$B/ffsweep" "$work/panel.ini" --curve a -o "$work/sweep.h5" $fast
    mkdir -p "$work/frames"
    step frame 0 "$B/ffmovie" frame movie2 "$work/sweep.h5" 1 "$work/frames"
    step still 0 "$B/ffmovie" still movie2 "$work/sweep.h5" "$work/frames/still.png"
fi
step cli 0 sh tests/cli.sh "$B/ffsim"
step robust 0 sh tests/robust.sh "$B"

reports=$(ls "$logs" | wc -l)
for f in "$logs"/*; do
    [ -f "$f" ] || continue
    echo "== sanitizer report $(basename "$f")"; head -40 "$f"
done
[ "$reports" -eq 0 ] || fails=$((fails + 1))
echo "sanitize ($mode): $reports sanitizer reports, $fails failed steps"
[ "$fails" -eq 0 ]
