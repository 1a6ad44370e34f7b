#!/bin/sh
# Bad input, interruptions and write failures (issue 12): one check per
# item of the issue.  Each bad input must stop with exit status 2 and a
# message "FILE:LINE: ..." before any work and leave no file; an
# interrupted run exits 128 + N and removes its temporary; a failed write
# exits 3 with one line.  Usage: sh tests/robust.sh [BUILD_DIR]
bin=${1:-build}
ffsim=$bin/ffsim ffsweep=$bin/ffsweep ffmovie=$bin/ffmovie
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fails=0 passes=0

good='[model]
nu = 0.2
alpha = 0.5
zeta = 1
[mesh]
h = 0.25
[time]
dt = 0.5
t_end = 2'

steady='[model]
nu = 0.2
alpha = 0.5
zeta = 1
[mesh]
h = 0.25
[time]
dt = 0.5
t_end = 1
mode = steady
[steady]
tol_rho = 1e-6
tol_shape = 1e-6
tol_V = 1e-6'

pass() { echo "ok   $1"; passes=$((passes + 1)); }
fail() { echo "FAIL $1"; fails=$((fails + 1)); }

# check NAME STATUS PATTERN: the last command's status ($rc), its stderr
# ($tmp/NAME.err) and no file $tmp/NAME.h5* left unless STATUS is 0
check() {
    name=$1 status=$2 pattern=$3
    msg=$(cat "$tmp/$name.err")
    if [ "$rc" -ne "$status" ]; then fail "$name: exit $rc, expected $status ($msg)"
    elif [ -n "$pattern" ] && ! grep -q -- "$pattern" "$tmp/$name.err"; then fail "$name: '$msg' lacks '$pattern'"
    elif [ "$status" -ne 0 ] && ls "$tmp/$name".h5* >/dev/null 2>&1; then fail "$name: output left behind"
    else pass "$name: $msg"
    fi
}

# sim NAME STATUS PATTERN SCENE-TEXT [ffsim args...]
sim() {
    name=$1 status=$2 pattern=$3 text=$4
    shift 4
    printf '%s\n' "$text" > "$tmp/$name.ini"
    "$ffsim" "$tmp/$name.ini" -o "$tmp/$name.h5" -q "$@" 2> "$tmp/$name.err"
    rc=$?
    check "$name" "$status" "$pattern"
}

# sweep NAME STATUS PATTERN PANEL-TEXT [ffsweep args...] (curve a)
sweep() {
    name=$1 status=$2 pattern=$3 text=$4
    shift 4
    printf '%s\n' "$text" > "$tmp/$name.ini"
    "$ffsweep" "$tmp/$name.ini" --curve a -o "$tmp/$name.h5" "$@" 2> "$tmp/$name.err"
    rc=$?
    check "$name" "$status" "$pattern"
}

# attr FILE PATH: the first value h5dump prints for dataset or attribute
# the first value of a dataset (-A 0: not its attributes' values)
attr() { h5dump -A 0 -d "$2" "$1" 2>/dev/null | sed -n 's/^ *(0): \([^,]*\).*/\1/p' | head -1; }
x197=$(printf '%197s' '' | tr ' ' x)

echo "-- 1: lines longer than inih's buffer"
sim long_comment 2 "long_comment.ini:4: line longer than 197 bytes" \
    "$(printf '%s\n' "$good" | sed "s/^zeta = 1/# ${x197}zeta = 7/")"
sim long_value 2 "long_value.ini:2: line longer than 197 bytes" \
    "$(printf '%s\n' "$good" | sed "s/^nu = 0.2/nu = 0.2$(printf '%200s' '' | tr ' ' 0)/")"
sim long_ok 0 "" "$(printf '%s\n' "$good" | sed "s/^\[mesh\]/#$(printf '%196s' '' | tr ' ' y)\n[mesh]/")"

echo "-- 2: interrupted runs remove their temporary"
# perl resets the SIGINT a non-interactive shell ignores in background jobs,
# and the SIGHUP that nohup leaves ignored
interrupt() { # NAME SIGNAL STATUS PROGRAM ARGS...
    name=$1 sig=$2 status=$3
    shift 3
    perl -e '$SIG{INT} = $SIG{HUP} = "DEFAULT"; exec @ARGV' "$@" -o "$tmp/$name.h5" 2> "$tmp/$name.err" &
    pid=$!
    n=0
    while ! ls "$tmp/$name".h5.tmp.* >/dev/null 2>&1 && [ $n -lt 600 ]; do sleep 0.1; n=$((n + 1)); done
    kill -"$sig" $pid
    wait $pid
    rc=$?
    echo "stopped by $sig" >> "$tmp/$name.err"
    check "$name" "$status" "stopped by"
}
printf '%s\n' "$good" | sed 's/^t_end = 2/t_end = 1e5/' > "$tmp/long.ini"  # 2e5 steps: within time.steps_max
interrupt sig_int INT 130 "$ffsim" "$tmp/long.ini" -q
interrupt sig_term TERM 143 "$ffsim" "$tmp/long.ini" -q
interrupt sig_hup HUP 129 "$ffsim" "$tmp/long.ini" -q
printf '%s\n[sweep]\nparam = model.zeta\nvalues = 1 2 3 4 5 6 7 8\ncoarsen = 0\n[curve a]\nlabel = a\n' \
    "$steady" > "$tmp/longsweep.ini"
# pseudo-time from the ramp at every point: Newton finishes the 8 points
# before the signal arrives
interrupt sig_sweep INT 130 "$ffsweep" "$tmp/longsweep.ini" --curve a -s steady.method=pseudo -s steady.dt0_continue=0

echo "-- 3: a failed write: exit 3, one line, nothing left"
printf '%s\n' "$steady" | sed 's/^h = 0.25/h = 0.12/' > "$tmp/big.ini"
(trap '' XFSZ; ulimit -f 20; "$ffsim" "$tmp/big.ini" -o "$tmp/fsize.h5" -q) 2> "$tmp/fsize.err"
rc=$?
check fsize 3 "fsize.h5: .*failed: File too large"
[ "$(wc -l < "$tmp/fsize.err")" -eq 1 ] && pass "fsize: one line" || fail "fsize: $(wc -l < "$tmp/fsize.err") lines"
# ffsweep failing while writing snapshots (the error path of a live sweep)
printf '%s\nsnapshots = all\n' "$(cat "$tmp/longsweep.ini" | sed 's/^h = 0.25/h = 0.12/')" > "$tmp/fsweep.ini"
(trap '' XFSZ; ulimit -f 20; "$ffsweep" "$tmp/fsweep.ini" --curve a -o "$tmp/fsweep.h5") 2> "$tmp/fsweep.err"
rc=$?
check fsweep 3 "File too large"

echo "-- 4: ffsweep checks every point and curve before computing"
panel="$steady
[sweep]
param = model.zeta
values = 1 2
coarsen = 0
[curve a]
label = a"
sweep sw_alpha 2 "sw_alpha.ini:21: model.alpha: |alpha| = 1.5 > 1" "$panel
model.alpha = 1.5"
sweep sw_hedge 2 "sw_hedge.ini:21: mesh.h_edge: 0.5 must lie in (0, mesh.h = 0.25]" "$panel
mesh.h_edge = 0.5"
sweep sw_lambda 2 "sw_lambda.ini:21: model.lambda: only meaningful with model.edge = mixed" "$panel
model.lambda = 0.5"
sweep sw_value 2 "sw_value.ini:17: model.zeta: -1 is outside \[1e-06, 1e+08\] (point 2 of 2" \
    "$(printf '%s\n' "$panel" | sed 's/^values = 1 2/values = 1 -1/')"
sweep sw_other 2 "sw_other.ini:22: model.alpha: |alpha| = 3 > 1.*curve b" "$panel
[curve b]
model.alpha = 3"
sweep sw_cmdline 2 "command line: model.alpha: |alpha| = 2 > 1" "$panel" -s model.alpha=2
sweep sw_coarse 2 "sweep.coarsen: the coarse mesh.h" \
    "$(printf '%s\n' "$panel" | sed 's/^coarsen = 0/coarsen = 5/')"
sweep sw_param 2 "sw_param.ini:16: sweep.param: 'model.zetta' is not a scene key" \
    "$(printf '%s\n' "$panel" | sed 's/^param = model.zeta/param = model.zetta/')"

echo "-- 5: sweeping a mesh key remeshes every point"
sweep sw_mesh 0 "" "$(printf '%s\n' "$panel" | sed 's/^param = model.zeta/param = mesh.h/; s/^values = 1 2/values = 0.3 0.15/')"
sweep sw_mesh1 0 "" "$(printf '%s\n' "$panel" | sed 's/^h = 0.25/h = 0.15/; s/^values = 1 2/values = 1/')"
v2=$(h5dump -A 0 -d /a/V "$tmp/sw_mesh.h5" | sed -n 's/^ *(0): [^,]*, *\(.*\)/\1/p')
v1=$(attr "$tmp/sw_mesh1.h5" /a/V)
v0=$(attr "$tmp/sw_mesh.h5" /a/V)
if [ -n "$v1" ] && [ "$v2" = "$v1" ] && [ "$v0" != "$v1" ]; then pass "mesh sweep: V(h = 0.15) = $v2 as alone, V(h = 0.3) = $v0"
else fail "mesh sweep: V(h = 0.15) = '$v2' in the sweep, '$v1' alone, V(0.3) = '$v0'"; fi

echo "-- 6: error paths free everything: see make sanitize (LSan over this script)"

echo "-- 7: a mesh too fine is refused before meshing"
(ulimit -t 60; exec "$ffsim" "$tmp/big.ini" -o "$tmp/fine.h5" -q -s mesh.h=1e-4) 2> "$tmp/fine.err"
rc=$?
check fine 2 "command line: mesh.h: about 3.6.e+08 nodes expected.*mesh.max_nodes = 200000"
sim fine_ok 0 "" "$good" -s mesh.h=0.2 -s mesh.max_nodes=200

echo "-- 8: exit statuses on the one table"
mkdir "$tmp/adir"
"$ffsim" "$tmp/big.ini" -o "$tmp/adir" -q 2> "$tmp/odir.err"; rc=$?
check odir 2 "adir: is a directory"
"$ffsim" "$tmp/big.ini" -o "$tmp/nodir/x.h5" -q 2> "$tmp/nodir.err"; rc=$?
check nodir 2 "nodir/x.h5: cannot create .*: No such file or directory"
"$ffsim" 2> "$tmp/usage.err"; rc=$?
check usage 2 "usage: ffsim"
if [ -f "$tmp/sw_mesh.h5" ]; then
    h5=$tmp/sw_mesh.h5
    "$ffmovie" still movie2 "$h5" "$tmp/nodir/x.png" 2> "$tmp/still.err"; rc=$?
    check still 2 "ffmovie: .*nodir: No such file or directory"
    [ "$(wc -l < "$tmp/still.err")" -eq 1 ] && pass "still: one line" || fail "still: $(wc -l < "$tmp/still.err") lines"
fi

echo "-- 9: no lenient parsing"
sim s_long 2 "command line: model.nu: '0.2000.*x' is not a finite number" "$good" \
    -s "model.nu=0.2$(printf '%300s' '' | tr ' ' 0)x"
sim hex 2 "hex.ini:4: model.zeta: '0x10' is not a finite number" \
    "$(printf '%s\n' "$good" | sed 's/^zeta = 1/zeta = 0x10/')"
sim under 2 "under.ini:4: model.zeta: '1e-400' underflows" \
    "$(printf '%s\n' "$good" | sed 's/^zeta = 1/zeta = 1e-400/')"
sim denormal 2 "denormal.ini:4: model.zeta: '1e-320' underflows" \
    "$(printf '%s\n' "$good" | sed 's/^zeta = 1/zeta = 1e-320/')"
sim infinite 2 "infinite.ini:4: model.zeta: 'inf' is not a finite number" \
    "$(printf '%s\n' "$good" | sed 's/^zeta = 1/zeta = inf/')"
printf '%s\n' "$good" | sed 's/^zeta = 1/zeta = 1@junk/' | tr '@' '\000' > "$tmp/nul.ini"
"$ffsim" "$tmp/nul.ini" -o "$tmp/nul.h5" -q 2> "$tmp/nul.err"; rc=$?
check nul 2 "nul.ini:4: control byte 0x00 at column 9"
sim ctrl 2 "ctrl.ini:2: control byte 0x01" "$(printf '%s\n' "$good" | sed 's/^nu = 0.2/nu = 0.\x012/')"
sweep sw_longover 2 "sw_longover.ini:21: model.nu: '0.2000.*x' is not a finite number" "$panel
model.nu = 0.2$(printf '%150s' '' | tr ' ' 0)x"
if [ -f "$tmp/sw_mesh.h5" ]; then
    "$ffmovie" frame movie2 "$tmp/sw_mesh.h5" 4294967297 "$tmp" 2> "$tmp/wrap.err"; rc=$?
    check wrap 2 "frame '4294967297' out of range"
fi

echo "-- 10: messages that say what happened"
sim indent 0 "" "$(printf '%s\n' "$good" | sed 's/^zeta = 1/  zeta = 1/')"
sim plain 0 "" "$good"
[ -f "$tmp/indent.h5" ] && [ "$(attr "$tmp/indent.h5" /series/V)" = "$(attr "$tmp/plain.h5" /series/V)" ] &&
    [ "$(h5dump -a /final/V "$tmp/indent.h5" | grep '(0)')" = "$(h5dump -a /final/V "$tmp/plain.h5" | grep '(0)')" ] &&
    pass "indent: the same run as unindented" || fail "indent: differs from the unindented run"
sim cross 2 "cross.ini:7: mesh.h_edge: 0.1 must lie in (0, mesh.h = 0.05\] (mesh.h from the command line)" \
    "$(printf '%s\n' "$good" | sed 's/^h = 0.25/h = 0.25\nh_edge = 0.1/')" -s mesh.h=0.05
sim eos 2 "eos.ini:3: model.eos_exponent: 0.1 < 0.5" \
    "$(printf '%s\n' "$good" | sed 's/^alpha = 0.5/eos_exponent = 0.1\nalpha = 0.5/')"
printf '%s\n' "$steady" > "$tmp/unconv.ini"
"$ffsim" "$tmp/unconv.ini" -o "$tmp/unconv.h5" -s steady.steps_max=1 2> "$tmp/unconv.err"; rc=$?
# two lines: the progress line of the solve (ff_monitor) and the error
if [ $rc -eq 4 ] && ! grep -q "steps to t" "$tmp/unconv.err" && grep -q "steady state not reached" "$tmp/unconv.err" &&
   grep -q "steady state: NOT converged" "$tmp/unconv.err" &&
   [ "$(wc -l < "$tmp/unconv.err")" -eq 2 ]; then pass "unconverged: exit 4, progress and error lines: $(tail -n 1 "$tmp/unconv.err")"
else fail "unconverged: exit $rc: $(cat "$tmp/unconv.err")"; fi

echo "-- 11: mesh.seed gives another mesh of the same sizes"
printf '%s\n' "$good" | sed 's/^h = 0.25/h = 0.12/; s/^t_end = 2/t_end = 0.5/' > "$tmp/seed.ini"
for sd in 0 1 2; do
    "$ffsim" "$tmp/seed.ini" -o "$tmp/seed$sd.h5" -q -s mesh.seed=$sd 2>/dev/null
done
"$ffsim" "$tmp/seed.ini" -o "$tmp/seedd.h5" -q 2>/dev/null
nn() { h5dump -a /final/nn "$1" 2>/dev/null | sed -n 's/^ *(0): //p'; }
if h5diff -q "$tmp/seed0.h5" "$tmp/seedd.h5" /final/x /final/x && ! h5diff -q "$tmp/seed1.h5" "$tmp/seed2.h5" /final/x /final/x &&
   ! h5diff -q "$tmp/seed0.h5" "$tmp/seed1.h5" /final/x /final/x && [ -n "$(nn "$tmp/seed1.h5")" ] &&
   [ "$(nn "$tmp/seed1.h5")" = "$(nn "$tmp/seed0.h5")" ]; then
    pass "seed: 0 is gmsh's mesh, 1 and 2 move its $(nn "$tmp/seed1.h5") nodes differently"
else fail "seed: meshes of seeds 0, 1, 2 and the default not as expected"; fi

echo "-- 12: -o must be a new file, once"
printf '%s\n' "$good" > "$tmp/self.ini"
cp "$tmp/self.ini" "$tmp/self.bak"
"$ffsim" "$tmp/self.ini" -o "$tmp/self.ini" -q 2> "$tmp/self.err"; rc=$?
check self 2 "command line: -o .*self.ini is the scene file"
cmp -s "$tmp/self.ini" "$tmp/self.bak" && pass "self: scene intact" || fail "self: scene changed"
"$ffsim" "$tmp/self.ini" -o "$tmp/twice.h5" -o "$tmp/twice2.h5" -q 2> "$tmp/twice.err"; rc=$?
check twice 2 "command line: -o given twice"
[ -e "$tmp/twice2.h5" ] && fail "twice: wrote the second -o"
"$ffsweep" "$tmp/longsweep.ini" --curve a -o "$tmp/longsweep.ini" 2> "$tmp/swself.err"; rc=$?
check swself 2 "is the panel file"

echo "-- 13: the error estimate's floor (sweep.err_floor, [curve] err_floor)"
sweep floor_neg 2 "floor_neg.ini:[0-9]*: sweep.err_floor: '-0.1' must be a number in \[0, 1)" \
    "$(printf '%s\n[sweep]\nparam = model.zeta\nvalues = 1\nerr_floor = -0.1\n[curve a]\nlabel = a\n' "$steady")" --check
sweep floor_curve 2 "floor_curve.ini:[0-9]*: curve a.err_floor: 'x' must be a number in \[0, 1)" \
    "$(printf '%s\n[sweep]\nparam = model.zeta\nvalues = 1\n[curve a]\nerr_floor = x\n' "$steady")" --check
# err = max(|Q_h - Q_ch| / (c^p - 1), f |Q_h|): with f = 0.5 the floor wins
sweep floor_run 0 "" \
    "$(printf '%s\n[sweep]\nparam = model.zeta\nvalues = 1\nerr_floor = 0.5\n[curve a]\nlabel = a\n' "$steady")" -q
V=$(attr "$tmp/floor_run.h5" /a/V) Ve=$(attr "$tmp/floor_run.h5" /a/V_err)
awk -v V="$V" -v e="$Ve" 'BEGIN { d = e - 0.5 * (V < 0 ? -V : V); exit !(V != "" && d >= 0 && d <= 1e-12 * e) }' &&
    pass "floor_run: V_err = 0.5 |V| ($Ve, V $V)" || fail "floor_run: V_err $Ve, V $V"

# issue 26: input validation
echo "-- issue 26: input validation (items 2-5, 9, 10, 12)"
poke=$bin/tests/h5poke
# chk NAME STATUS PATTERN SCENE-TEXT [ffsim args...]: ffsim --check
chk() {
    name=$1 status=$2 pattern=$3 text=$4
    shift 4
    printf '%s\n' "$text" > "$tmp/$name.ini"
    "$ffsim" "$tmp/$name.ini" --check "$@" 2> "$tmp/$name.err"
    rc=$?
    check "$name" "$status" "$pattern"
}
tr6=$(printf '%s\n' "$good" | sed 's/^t_end = 2/t_end = 6/')
sim i26_steps 2 "command line: time.steps_max: time.dt = 0.5 needs 12 steps.*more than time.steps_max = 10" \
    "$tr6" -s time.steps_max=10
sim i26_tiny_dt 2 "command line: time.dt: time.dt = 1e-300 needs 6e+300 steps" "$tr6" -s time.dt=1e-300
chk i26_check_steps 2 "time.steps_max = 10" "$tr6" -s time.steps_max=10
# a saved run to restart from, with frames
printf '%s\n' "$good" | sed 's/^t_end = 2/t_end = 3/' > "$tmp/i26_base.ini"
"$ffsim" "$tmp/i26_base.ini" -o "$tmp/i26src.h5" -q -s output.snapshot_every=2 2> "$tmp/i26src.err"
[ $? -eq 0 ] && pass "i26 base run for the restarts" || fail "i26 base run: $(cat "$tmp/i26src.err")"
# item 2: -o is the file time.init reads
cp "$tmp/i26src.h5" "$tmp/i26_self_src.h5"
"$ffsim" "$tmp/i26_base.ini" -o "$tmp/i26_self_src.h5" -q -s time.init="$tmp/i26_self_src.h5" \
    -s time.t_end=4 2> "$tmp/i26_self.err"; rc=$?
check i26_self 2 "command line: -o .*i26_self_src.h5 is the file time.init"
cmp -s "$tmp/i26src.h5" "$tmp/i26_self_src.h5" && ! ls "$tmp"/i26_self_src.h5.* >/dev/null 2>&1 &&
    pass "i26_self: the saved state intact" || fail "i26_self: the saved state changed"
# item 4: restarts from another scene or a hand-edited checkpoint
# rst NAME PATTERN [h5poke args after FILE] -- [ffsim args]: exit 2, nothing left
rst() {
    name=$1 pattern=$2
    shift 2
    cp "$tmp/i26src.h5" "$tmp/src_$name.h5"
    if [ "$1" != -- ]; then "$poke" "$tmp/src_$name.h5" "$@" 2>/dev/null || fail "$name: h5poke $*"; fi
    while [ $# -gt 0 ] && [ "$1" != -- ]; do shift; done
    [ $# -gt 0 ] && shift
    "$ffsim" "$tmp/i26_base.ini" -o "$tmp/$name.h5" -q -s time.t_end=6 -s output.snapshot_every=2 \
        -s time.init="$tmp/src_$name.h5" "$@" 2> "$tmp/$name.err"
    rc=$?
    check "$name" 2 "$pattern"
}
rst i26_other "saved by another scene: 2 keys differ: model.nu = 0.8 (saved 0.2), model.friction = stickslip (saved uniform)" \
    -- -s model.nu=0.8 -s model.friction=stickslip
rst i26_step_big "attribute step = 1.09951e+12 is not an integer" attr /final step 1099511627776
rst i26_step_neg "attribute step = -100 is not an integer" attr /final step -100
rst i26_step_frac "attribute step = 3.7 is not an integer" attr /final step 3.7
rst i26_step_off "step = 60 is not consistent with t = 3" attr /final step 60
rst i26_t_late "time.t_end: the state in .* is at t = 1000000, not before time.t_end = 6" attr /final t 1e6
rst i26_t_nan "/final: attribute t = nan is not a finite number" attr /final t nan
rst i26_series_nan "/series/V row 2 is nan" elem /series/V 2 nan
rst i26_frames "/frames holds 3 frames, not its attribute count" unlink /frames/frame_0002
rst i26_rref "R_ref = 1e+06 is not a disk radius" attr /final R_ref 1e6
# a restart differing only in output and stopping keys runs
"$ffsim" "$tmp/i26_base.ini" -o "$tmp/i26_okr.h5" -q -s time.t_end=6 -s output.snapshot_every=2 \
    -s time.init="$tmp/i26src.h5" -s time.steps_max=100 -s output.checkpoint_wall=0 2> "$tmp/i26_okr.err"
rc=$?
check i26_okr 0 ""
# item 5: --check runs the run's checks
echo junk > "$tmp/notH5.h5"
chk i26_check_init 2 "notH5.h5: cannot open as HDF5 (time.init)" "$good" -s time.init="$tmp/notH5.h5"
chk i26_check_restart 2 "saved by another scene: 1 key differs: model.zeta = 2 (saved 1)" "$good" \
    -s time.init="$tmp/i26src.h5" -s model.zeta=2 -s time.t_end=6
chk i26_check_mixed 2 "command line: model.F0: lambda F0 = 0.5 \* 10 = 5 >= 1" "$good" \
    -s model.edge=mixed -s model.lambda=0.5 -s model.F0=10
sim i26_run_mixed 2 "command line: model.F0: lambda F0" "$good" -s model.edge=mixed -s model.lambda=0.5 -s model.F0=10
sweep i26_sw_mixed 2 "i26_sw_mixed.ini:23: model.F0: lambda F0 = 0.5 \* 10 = 5 >= 1" "$panel
model.edge = mixed
model.lambda = 0.5
model.F0 = 10" --check
# item 10: ranges the solver resolves
sim i26_zeta 2 "command line: model.zeta: 1e+300 is outside \[1e-06, 1e+08\]" "$good" -s model.zeta=1e300
sim i26_nu 2 "command line: model.nu: 1e+06 is outside \[0, 10\]" "$good" -s model.nu=1e6
sim i26_stick 2 "command line: friction.zeta_stick: 1e+09 is outside" "$good" -s model.friction=stickslip \
    -s friction.zeta_stick=1e9
sim i26_band 2 "command line: friction.contrast: 1e+08 makes the band's friction" "$good" \
    -s model.friction=patterned -s model.zeta=10 -s friction.contrast=1e8
# item 9: an infinite bound printed open
sim i26_inf 2 "command line: steady.dt0: -1 is outside (0, inf)" "$good" -s steady.dt0=-1
# items 9 and 12: the mesh key from the command line is named; memory budget
sim i26_hedge 2 "command line: mesh.h_edge: about .* nodes expected" "$good" -s mesh.h_edge=0.00001 -s mesh.layer=1
sim i26_memory 2 "command line: mesh.h_edge: about 5.39e+04 nodes .* need about 1[0-9][0-9][0-9] MB and .* s per step, more than mesh.max_memory = 1000 MB" \
    "$good" -s mesh.h_edge=0.0005 -s mesh.layer=1
chk i26_check_memory 2 "mesh.max_memory = 1000 MB" "$good" -s mesh.h_edge=0.0005 -s mesh.layer=1
# item 11: ffplot stats on an incomplete sweep checkpoint says the estimates are missing
printf '%s\n[output]\ncheckpoint_every = 1\n[sweep]\nparam = model.zeta\nvalues = 1 2 3 4 5 6 7 8 9 10 11 12\ncoarsen = 0\n[curve a]\nlabel = a\n' \
    "$steady" > "$tmp/i26sw.ini"
"$ffsweep" "$tmp/i26sw.ini" --curve a -o "$tmp/i26sw.h5" -q -s steady.method=pseudo \
    -s steady.dt0_continue=0 2>/dev/null & pid=$!  # pseudo-time: slow enough to kill
n=0; while [ ! -f "$tmp/i26sw.ckpt.h5" ] && [ $n -lt 600 ]; do sleep 0.1; n=$((n + 1)); done
kill $pid; wait $pid
"$bin/ffplot" stats "$tmp/i26sw.ckpt.h5" > "$tmp/i26_stats.out" 2>&1
grep -q "error estimates missing: 1 curve incomplete" "$tmp/i26_stats.out" && ! grep -q "worst error estimate" "$tmp/i26_stats.out" &&
    pass "i26_stats: $(tail -n 1 "$tmp/i26_stats.out")" || fail "i26_stats: $(cat "$tmp/i26_stats.out")"

# item 9: a panel given to ffsim, an empty -o, and one comment rule
"$ffsim" params/ci_fig2a.ini -o "$tmp/i26_panel.h5" 2> "$tmp/i26_panel.err"; rc=$?
check i26_panel 2 "ci_fig2a.ini:[0-9]*: \[sweep\]: a panel's section: this is a panel file, run it with ffsweep"
"$ffsim" params/uniform.ini -o "" 2> "$tmp/i26_empty.err"; rc=$?
check i26_empty 2 "command line: -o: empty file name"
"$ffsweep" params/ci_fig2a.ini --curve a1 -o "" 2> "$tmp/i26_empty_sw.err"; rc=$?
check i26_empty_sw 2 "command line: -o: empty file name"
semi=$(printf '%s\n' "$good" | sed 's/^nu = \(.*\)/nu = \1 ; a comment/')
hash=$(printf '%s\n' "$good" | sed 's/^nu = \(.*\)/nu = \1 # a comment/')
sim i26_semi 2 "i26_semi.ini:[0-9]*: ';' at column [0-9]* starts a comment inside a line: comments take whole lines" "$semi"
sim i26_hash 2 "i26_hash.ini:[0-9]*: '#' at column [0-9]* starts a comment inside a line: comments take whole lines" "$hash"

# issue 26: file safety
echo "-- 14 (issue 26): outputs that are not regular files, planted temporaries, signals, a second writer"
# Every case runs in the scratch directory $fs and checks, beside its exit
# status and message, that nothing there changed but the run's own files.
fs=$tmp/fs
mkdir "$fs" "$fs/frames" "$fs/out"
printf '%s\n' "$good" > "$tmp/fs.ini"
# state: every entry of $fs with its type, inode, size and mtime, sorted
state() { (cd "$fs" && find . -mindepth 1 -printf '%p %y %i %s %T@\n' | sort); }
# one NAME: stderr of case NAME is one line
one() { [ "$(wc -l < "$tmp/$1.err")" -eq 1 ] && pass "$1: one line" || fail "$1: $(wc -l < "$tmp/$1.err") lines"; }
# refuse NAME PATTERN CMD...: exit 2, one line matching PATTERN, $fs unchanged
refuse() {
    name=$1 pattern=$2
    shift 2
    state > "$tmp/$name.before"
    "$@" > /dev/null 2> "$tmp/$name.err"
    rc=$?
    check "$name" 2 "$pattern"
    one "$name"
    state > "$tmp/$name.after"
    cmp -s "$tmp/$name.before" "$tmp/$name.after" && pass "$name: nothing in the directory changed" ||
        fail "$name: the directory changed: $(diff "$tmp/$name.before" "$tmp/$name.after" | tr '\n' ' ')"
}
# left NAME EXPECTED: the entries $fs/NAME* are exactly EXPECTED (sorted names)
left() {
    got=$(cd "$fs" && ls -d "$1"* 2>/dev/null | tr '\n' ' ')
    [ "$got" = "$2" ] && pass "$1: left on disk: '${got:-nothing}'" || fail "$1: left on disk: '$got', expected '$2'"
}

# 1: an existing -o, sidecar or checkpoint that is not a regular file
mkfifo "$fs/fifo.h5" "$fs/side.xdmf" "$fs/ck.ckpt.h5" "$fs/cx.ckpt.xdmf" "$fs/still.png" \
    "$fs/frames/frame_0000.ppm" "$fs/plot.pdf"
mkdir "$fs/dir.xdmf"
ln -s fifo.h5 "$fs/lnk.h5"
/usr/bin/python3 -c 'import socket, sys; socket.socket(socket.AF_UNIX).bind(sys.argv[1])' "$fs/sock.h5"
cp "$tmp/plain.h5" "$fs/x.h5" && mkfifo "$fs/x.xdmf"
refuse fifo_out "fifo.h5: is a FIFO, not a regular file" "$ffsim" "$tmp/fs.ini" -o "$fs/fifo.h5" -q
refuse fifo_xdmf "side.xdmf: is a FIFO" "$ffsim" "$tmp/fs.ini" -o "$fs/side.h5" -q
refuse fifo_ckpt "ck.ckpt.h5: is a FIFO" "$ffsim" "$tmp/fs.ini" -o "$fs/ck.h5" -q
refuse fifo_ckxdmf "cx.ckpt.xdmf: is a FIFO" "$ffsim" "$tmp/fs.ini" -o "$fs/cx.h5" -q
refuse dir_xdmf "dir.xdmf: is a directory" "$ffsim" "$tmp/fs.ini" -o "$fs/dir.h5" -q
refuse sock_out "sock.h5: is a socket" "$ffsim" "$tmp/fs.ini" -o "$fs/sock.h5" -q
refuse link_fifo "lnk.h5: a link to a FIFO" "$ffsim" "$tmp/fs.ini" -o "$fs/lnk.h5" -q
refuse fifo_sweep "fifo.h5: is a FIFO" "$ffsweep" "$tmp/longsweep.ini" --curve a -o "$fs/fifo.h5" -q
refuse fifo_ffxdmf "x.xdmf: is a FIFO" "$bin/ffxdmf" "$fs/x.h5"
refuse fifo_plot "plot.pdf: is a FIFO" "$bin/ffplot" fig2a "$tmp/sw_mesh.h5" "$fs/plot"
refuse fifo_heat "plot.pdf: is a FIFO" "$bin/ffheat" "$tmp/sw_mesh.h5" "$fs/plot"
if [ -f "$tmp/sw_mesh.h5" ]; then
    refuse fifo_still "still.png: is a FIFO" "$ffmovie" still movie2 "$tmp/sw_mesh.h5" "$fs/still.png"
    refuse fifo_frame "frame_0000.ppm: is a FIFO" "$ffmovie" frame movie2 "$tmp/sw_mesh.h5" 0 "$fs/frames"
fi
[ -p "$fs/fifo.h5" ] && [ -p "$fs/plot.pdf" ] && [ -S "$fs/sock.h5" ] && pass "fifos: still FIFOs and a socket" ||
    fail "fifos: a special file was replaced"

# 6: a file or link planted under a temporary's name is refused, never followed
echo victim > "$fs/victim"
cp "$fs/victim" "$tmp/victim"
# plant NAME SUFFIX CMD...: a link out/r$SUFFIX.tmp.PID -> ../victim, then CMD
# (with PID its own) writing under out/: exit 2, victim intact, only the link left
plant() {
    name=$1 suffix=$2
    shift 2
    sh -c 'ln -s ../victim "$0/out/r$1.tmp.$$" && shift && exec "$@"' "$fs" "$suffix" "$@" \
        > /dev/null 2> "$tmp/$name.err"
    rc=$?
    check "$name" 2 "r$suffix.tmp.[0-9]*.* exists already"
    cmp -s "$fs/victim" "$tmp/victim" && pass "$name: victim intact" || fail "$name: victim changed"
    got=$(ls "$fs/out" | tr '\n' ' ')
    case $got in "r$suffix.tmp."[0-9]*" ") pass "$name: only the planted link in out/" ;;
    *) fail "$name: out/ holds '$got'" ;; esac
    rm -f "$fs/out/"*
}
plant plant_xdmf .xdmf "$ffsim" "$tmp/fs.ini" -o "$fs/out/r.h5" -q
plant plant_h5 .h5 "$ffsim" "$tmp/fs.ini" -o "$fs/out/r.h5" -q
plant plant_ckpt .ckpt.h5 "$ffsim" "$tmp/fs.ini" -o "$fs/out/r.h5" -q
plant plant_ckxdmf .ckpt.xdmf "$ffsim" "$tmp/fs.ini" -o "$fs/out/r.h5" -q
plant plant_sweep .ckpt.xdmf "$ffsweep" "$tmp/longsweep.ini" --curve a -o "$fs/out/r.h5" -q
plant plant_plot .pdf "$bin/ffplot" fig2a "$tmp/sw_mesh.h5" "$fs/out/r"
[ -f "$tmp/sw_mesh.h5" ] && plant plant_still .png "$ffmovie" still movie2 "$tmp/sw_mesh.h5" "$fs/out/r.png"

# 7: every terminating signal removes the temporaries (and the locks)
for s in QUIT:131 ALRM:142 USR1:138 USR2:140 XCPU:152; do
    sig=${s%:*} name=sig_${s%:*}
    perl -e '$SIG{$_} = "DEFAULT" for qw(INT HUP QUIT); exec @ARGV' "$ffsim" "$tmp/long.ini" -q \
        -o "$fs/$name.h5" 2> "$tmp/$name.err" &
    pid=$!
    n=0
    while ! ls "$fs/$name".h5.tmp.* >/dev/null 2>&1 && [ $n -lt 600 ]; do sleep 0.1; n=$((n + 1)); done
    kill -"$sig" $pid
    wait $pid
    rc=$?
    [ "$rc" -eq "${s#*:}" ] && pass "$name: exit $rc" || fail "$name: exit $rc, expected ${s#*:}"
    left "$name" ""
done
# SIGPIPE is ignored: a closed stdout (-S) or stderr (-v) is a failed write,
# exit 3; the run completes, its result is kept, no temporary is left
{ "$ffsim" "$tmp/fs.ini" -o "$fs/pipe.h5" -q -S 2> "$tmp/pipe.err"; echo $? > "$tmp/pipe.rc"; } | true
rc=$(cat "$tmp/pipe.rc")
check pipe 3 "standard output: write failed: Broken pipe"
one pipe
left pipe "pipe.h5 pipe.xdmf "
{ "$ffsim" "$tmp/unconv.ini" -o "$fs/pipe2.h5" -v 2>&1 > /dev/null; echo $? > "$tmp/pipe2.rc"; } | true
rc=$(cat "$tmp/pipe2.rc")
[ "$rc" -eq 3 ] && pass "pipe2: stderr closed before the first trace line: exit 3, not killed" ||
    fail "pipe2: exit $rc, expected 3"
left pipe2 "pipe2.h5 pipe2.xdmf "
# SIGXFSZ is ignored without the caller's trap: exit 3, one line, nothing left
(ulimit -f 20; exec "$ffsim" "$tmp/big.ini" -o "$fs/xfsz.h5" -q) 2> "$tmp/xfsz.err"
rc=$?
check xfsz 3 "xfsz.h5: .*failed: File too large"
one xfsz
left xfsz ""

# 8: one writer per output; a run deletes only the files it made
perl -e '$SIG{INT} = "DEFAULT"; exec @ARGV' "$ffsim" "$tmp/long.ini" -q -o "$fs/L.h5" 2> "$tmp/lockA.err" &
pid=$!
n=0
while ! ls "$fs"/L.h5.tmp.* >/dev/null 2>&1 && [ $n -lt 600 ]; do sleep 0.1; n=$((n + 1)); done
a_files="L.ckpt.h5.lock L.h5.lock L.h5.tmp.$pid "
"$ffsim" "$tmp/fs.ini" -o "$fs/L.h5" -q 2> "$tmp/lock_sim.err"; rc=$?
check lock_sim 2 "L.h5: another run is writing it (.*L.h5.lock is locked)"
one lock_sim
"$ffsweep" "$tmp/longsweep.ini" --curve a -o "$fs/L.h5" -q 2> "$tmp/lock_sweep.err"; rc=$?
check lock_sweep 2 "L.h5: another run is writing it"
"$ffsim" "$tmp/fs.ini" -o "$fs/L.ckpt.h5" -q 2> "$tmp/lock_ckpt.err"; rc=$?
check lock_ckpt 2 "L.ckpt.h5: another run is writing it"
left L "$a_files"
kill -INT $pid
wait $pid
rc=$?
[ $rc -eq 130 ] && pass "lock: first run stopped (exit $rc)" || fail "lock: first run exit $rc"
left L ""
# a checkpoint replaced by another file while the run goes on is left alone
printf '%s\n[output]\ncheckpoint_every = 21\n' \
    "$(printf '%s\n' "$good" | sed 's/^h = 0.25/h = 0.12/; s/^t_end = 2/t_end = 20/')" > "$tmp/ck21.ini"
"$ffsim" "$tmp/ck21.ini" -o "$fs/D.h5" -q 2> "$tmp/keep.err" &
pid=$!
n=0
while [ ! -e "$fs/D.ckpt.xdmf" ] && [ $n -lt 1200 ]; do sleep 0.05; n=$((n + 1)); done
cp "$tmp/plain.h5" "$fs/D.other" && mv "$fs/D.other" "$fs/D.ckpt.h5"
kill -0 $pid 2>/dev/null && swapped=1 || swapped=0
wait $pid
rc=$?
if [ $swapped -eq 0 ]; then fail "keep: the run ended before its checkpoint could be replaced"
elif [ $rc -eq 0 ] && cmp -s "$fs/D.ckpt.h5" "$tmp/plain.h5"; then pass "keep: exit 0, the other D.ckpt.h5 kept"
else fail "keep: exit $rc, D.ckpt.h5 $(cmp -s "$fs/D.ckpt.h5" "$tmp/plain.h5" && echo kept || echo deleted or changed)"; fi
left D "D.ckpt.h5 D.h5 D.xdmf "

echo "robust: $passes passed, $fails failed"
[ "$fails" -eq 0 ]
