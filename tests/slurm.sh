#!/bin/sh
# tests/slurm.sh [BUILD]  (make slurm-check; part of make check)
#
# The SLURM back end (SLURM=1, figures/slurm_step.sh, figures/make.sbatch) against a
# real single-node SLURM cluster started here: munged with its own key,
# slurmctld and slurmd (2 CPUs, jobs recorded by jobcomp/filetxt, which
# sacct -c reads), every file of theirs in one temporary directory, their
# ports chosen free.  On the panel params/ci_slurm.ini (3 curves):
#   1. plain make (no SLURM) makes the reference panel;
#   2. sbatch -n 2 figures/make.sbatch makes it again, each curve a job step;
#      once a curve has been committed and another is mid-run, the whole
#      job is cancelled (scancel, as a time limit would end it): the job
#      is CANCELLED, no panel, no temporary, no file of the cancelled curve;
#   3. the same submission again: only the missing curves are recomputed
#      (the committed ones keep their inode and mtime), every curve's
#      stderr log names a step of one of the two jobs and ends with the
#      solver's summary, and V, E, value, V_err, E_err, converged of every
#      curve equal the plain make's (relative 1e-12, absolute 1e-300);
#   4. make SLURM=1 outside any allocation (the login-node form): the one
#      curve removed is recomputed as a job of its own, recorded COMPLETED
#      under its name, and the panel again equals the reference;
#   5. with that curve's lock held (a concurrent writer), make SLURM=1
#      refuses to start it and submits nothing;
#   6. figures/slurm_step.sh passes a task's stdout back, puts its stderr in the
#      step log and returns its exit status.
# The daemons are stopped and the directory removed on every exit
# (failure, signal); the test's outputs under BUILD are removed too.
# Needs root (slurmd starts jobs) and the Debian packages slurm-wlm, munge
# (make deps); not root: SKIP, exit 0.
set -u
B=${1:-build}
MAKE=${MAKE:-make}
PANEL=ci_slurm
NTASKS=${FF_SLURM_NTASKS:-2}   # CPUs of the node, tasks of the job
t0=$(date +%s)

say() { echo "slurm.sh: $*"; }
fail() { echo "slurm.sh: FAIL: $*" >&2; exit 1; }

if [ "$(id -u)" != 0 ]; then
    say "SKIP: needs root (slurmd runs the jobs); run make slurm-check as root"
    exit 0
fi
for c in munged slurmctld slurmd srun sbatch scancel squeue sacct sinfo; do
    command -v "$c" >/dev/null 2>&1 ||
        fail "$c not found: install slurm-wlm and munge (make deps as root)"
done
[ -x "$B/ffsweep" ] && [ -x "$B/ffxdmf" ] || fail "$B/ffsweep, $B/ffxdmf: build them first (make)"
[ -f params/$PANEL.ini ] || fail "run from the repository's top directory"

# A SLURM environment around us (CI inside a job) must not leak into ours.
for v in $(env | sed -n 's/^\(SLURM_[A-Za-z0-9_]*\)=.*/\1/p'); do unset "$v"; done

T=$(mktemp -d /tmp/ffslurm.XXXXXX) || fail "mktemp"
# munged wants its socket's directories searchable by all, its key private
chmod 711 "$T"
mkdir -p "$T/key" "$T/run" "$T/state" "$T/spool" "$T/log" || fail "mkdir $T"
chmod 700 "$T/key"
chmod 755 "$T/run"

# Stop what we started, by the PIDs their pid files hold: jobs first (so
# no slurmstepd outlives slurmd), then slurmd, slurmctld, munged; SIGKILL
# after 10 s.  Then the directory and the test's outputs.
stop_pid() { # PIDFILE
    [ -s "$1" ] || return 0
    p=$(cat "$1")
    kill "$p" 2>/dev/null || return 0
    i=0
    while kill -0 "$p" 2>/dev/null && [ $i -lt 50 ]; do sleep 0.2; i=$((i + 1)); done
    kill -9 "$p" 2>/dev/null
    return 0
}
cleanup() {
    rc=$?
    trap - EXIT INT TERM HUP
    if [ -s "$T/run/slurmctld.pid" ]; then
        scancel --partition=ffcheck >/dev/null 2>&1
        i=0
        while [ -n "$(squeue -h -p ffcheck 2>/dev/null)" ] && [ $i -lt 50 ]; do
            sleep 0.2; i=$((i + 1))
        done
    fi
    stop_pid "$T/run/slurmd.pid"
    stop_pid "$T/run/slurmctld.pid"
    stop_pid "$T/run/munged.pid"
    if [ $rc -ne 0 ]; then
        for f in "$T"/log/slurmctld.log "$T"/log/slurmd.log "$T"/make*.out; do
            [ -f "$f" ] && { echo "---- $f (end)" >&2; tail -n 15 "$f" >&2; }
        done
    fi
    rm -rf "$T"
    rm -rf "$B/$PANEL" "$B/$PANEL.h5" "$B/$PANEL.xdmf" "$B"/slurm/*."$PANEL":*.err \
        "$B"/slurm/"$PANEL":*.lock
    exit $rc
}
trap cleanup EXIT
trap 'exit 130' INT TERM HUP   # dash runs the EXIT trap only on exit

# ---- the cluster ----------------------------------------------------------
H=$(hostname -s)
ports=$(/usr/bin/python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])') || fail "no free ports"
set -- $ports
dd if=/dev/urandom of="$T/key/munge.key" bs=1024 count=1 2>/dev/null || fail "munge key"
chmod 400 "$T/key/munge.key"
munged --key-file="$T/key/munge.key" --socket="$T/run/munge.socket" \
    --pid-file="$T/run/munged.pid" --log-file="$T/log/munged.log" \
    --seed-file="$T/key/seed" || fail "munged did not start ($T/log/munged.log)"
cat > "$T/slurm.conf" <<EOF
ClusterName=ffcheck
SlurmctldHost=$H(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$T/run/munge.socket
SlurmctldPort=$1
SlurmdPort=$2
StateSaveLocation=$T/state
SlurmdSpoolDir=$T/spool
SlurmctldPidFile=$T/run/slurmctld.pid
SlurmdPidFile=$T/run/slurmd.pid
SlurmctldLogFile=$T/log/slurmctld.log
SlurmdLogFile=$T/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobCompType=jobcomp/filetxt
JobCompLoc=$T/log/jobcomp.txt
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
MpiDefault=none
KillWait=5
ReturnToService=2
SlurmdParameters=config_overrides
NodeName=$H NodeAddr=127.0.0.1 CPUs=$NTASKS RealMemory=4096 State=UNKNOWN
PartitionName=ffcheck Nodes=$H Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$T/slurm.conf"
slurmctld -i || fail "slurmctld did not start"
slurmd || fail "slurmd did not start"
i=0
until [ "$(sinfo -h -p ffcheck -o %t 2>/dev/null)" = idle ]; do
    i=$((i + 1))
    [ $i -lt 100 ] || fail "the node is not idle after 20 s: $(sinfo -h -o '%t %E' 2>&1)"
    sleep 0.2
done
say "cluster up: $H, $NTASKS CPUs, ports $1 $2, state in $T ($(( $(date +%s) - t0 )) s)"

# ---- helpers --------------------------------------------------------------
curves=$(sed -n 's/^\[curve \(.*\)\]/\1/p' params/$PANEL.ini)
ncurves=$(echo $curves | wc -w)
clean_outputs() {
    rm -rf "$B/$PANEL" "$B/$PANEL.h5" "$B/$PANEL.xdmf" "$B"/slurm/*."$PANEL":*.err
}
job_state() { # JOB: its final state in the job completion record
    sacct -c -n -X -j "$1" -o State%20 2>/dev/null | awk 'NF {print $1; exit}'
}
wait_job() { # JOB: until it left the queue (120 s at most)
    i=0
    while [ -n "$(squeue -h -j "$1" 2>/dev/null)" ]; do
        i=$((i + 1))
        [ $i -lt 600 ] || fail "job $1 still queued after 120 s"
        sleep 0.2
    done
    # the completion record follows the job's end
    i=0
    while [ -z "$(job_state "$1")" ] && [ $i -lt 50 ]; do sleep 0.2; i=$((i + 1)); done
}
stamp() { stat -c '%i %Y' "$1"; }   # inode and mtime: rewritten or not
# compare_panels A B: every curve group of A and B, the same curves, same
# lengths, values equal to relative 1e-12
compare_panels() {
    /usr/bin/python3 - "$1" "$2" <<'EOF'
import sys, h5py, numpy as np
a, b = (h5py.File(f, "r") for f in sys.argv[1:3])
ca = sorted(k for k in a if k not in ("scene", "provenance"))
cb = sorted(k for k in b if k not in ("scene", "provenance"))
if ca != cb:
    sys.exit("curves differ: %s / %s" % (ca, cb))
worst = 0.0
for c in ca:
    for d in ("value", "V", "E", "V_err", "E_err", "converged"):
        x, y = a[c][d][()], b[c][d][()]
        if x.shape != y.shape:
            sys.exit("%s/%s: shapes %s / %s" % (c, d, x.shape, y.shape))
        if not np.all(np.isfinite(x)) or not np.all(np.isfinite(y)):
            sys.exit("%s/%s: not finite" % (c, d))
        r = np.abs(x - y) / np.maximum(np.abs(y), 1e-300)
        r[(x == y)] = 0.0
        if r.max() > 1e-12:
            sys.exit("%s/%s: relative difference %.3g > 1e-12" % (c, d, r.max()))
        worst = max(worst, float(r.max()))
    if int(a[c].attrs["complete"]) != 1 or int(b[c].attrs["complete"]) != 1:
        sys.exit("%s: not complete" % c)
print("%d curves, %d points each, max relative difference of V, E, value, "
      "V_err, E_err: %.3g" % (len(ca), a[ca[0]]["V"].shape[0], worst))
EOF
}
leftovers() { # [+panel] COMMITTED...: every file of the panel but those
    # curves' results (and the merged panel's, with +panel)
    allow=""
    [ "${1:-}" = +panel ] && { allow="$B/$PANEL.h5 $B/$PANEL.xdmf"; shift; }
    for f in $(find "$B/$PANEL" -type f 2>/dev/null) $(ls -d "$B/$PANEL".* 2>/dev/null); do
        ok=""
        for a in $allow; do [ "$f" = "$a" ] && ok=1; done
        for c in "$@"; do
            [ "$f" = "$B/$PANEL/$c.h5" ] || [ "$f" = "$B/$PANEL/$c.xdmf" ] && ok=1
        done
        # a checkpoint (and its XDMF sidecar) is a complete file, renamed
        # into place, kept on purpose by an interrupted ffsweep: not
        # partial if HDF5 reads it
        case $f in
            *.ckpt.h5) h5ls "$f" >/dev/null 2>&1 && ok=1 ;;
            *.ckpt.xdmf) [ -f "${f%.xdmf}.h5" ] && ok=1 ;;
        esac
        [ -n "$ok" ] || echo "$f"
    done
}

# ---- 1. the reference: plain make -------------------------------------------
clean_outputs
s=$(date +%s)
$MAKE --no-print-directory -s BUILD="$B" "$B/$PANEL.h5" > "$T/plain.log" 2>&1 ||
    { tail -n 20 "$T/plain.log" >&2; fail "plain make $B/$PANEL.h5 failed"; }
grep -q 'srun\|step.sh' "$T/plain.log" && fail "plain make went through SLURM"
cp "$B/$PANEL.h5" "$T/plain.h5"
say "1. plain make: $B/$PANEL.h5, $ncurves curves ($(( $(date +%s) - s )) s)"
clean_outputs

# ---- 2. through SLURM, cancelled mid-run ------------------------------------
submit() { # LOG: sbatch -n NTASKS figures/make.sbatch PANEL, prints the job id
    sbatch --parsable -n $NTASKS -o "$1" figures/make.sbatch BUILD="$B" "$B/$PANEL.h5"
}
s=$(date +%s)
j1=$(submit "$T/make1.out") || fail "sbatch failed"
# wait for: one curve committed and another with its first point done
# and still in its fine pass
victim=""
i=0
while [ -z "$victim" ]; do
    i=$((i + 1))
    [ $i -lt 600 ] || fail "job $j1: no curve committed with another mid-run after 120 s"
    [ -n "$(squeue -h -j "$j1")" ] || fail "job $j1 ended before it could be cancelled"
    done_one=""
    for c in $curves; do [ -f "$B/$PANEL/$c.h5" ] && done_one=$c; done
    if [ -n "$done_one" ]; then
        for c in $curves; do
            [ -f "$B/$PANEL/$c.h5" ] && continue
            ls "$B"/slurm/"$j1".*."$PANEL:$c".err >/dev/null 2>&1 || continue
            # in its fine pass: its whole coarse pass (seconds) still to go,
            # so it cannot commit before the scancel lands
            log=$(ls "$B"/slurm/"$j1".*."$PANEL:$c".err)
            grep -q ': fine 1/' "$log" && ! grep -q ': coarse ' "$log" &&
                { victim=$c; break; }
        done
    fi
    [ -n "$victim" ] || sleep 0.2
done
scancel "$j1" || fail "scancel $j1"
wait_job "$j1"
st=$(job_state "$j1")
[ "$st" = CANCELLED ] || fail "job $j1 after scancel: state '$st', not CANCELLED"
committed=""
for c in $curves; do [ -f "$B/$PANEL/$c.h5" ] && committed="$committed $c"; done
[ -f "$B/$PANEL/$victim.h5" ] && fail "$victim (cancelled mid-run) has a result file"
grep -q 'points converged' "$B"/slurm/"$j1".*."$PANEL:$victim".err &&
    fail "$victim's step log says it finished: not cancelled mid-run"
[ -f "$B/$PANEL.h5" ] && fail "the panel exists after the cancelled job"
left=$(leftovers $committed)
[ -z "$left" ] || fail "the cancelled job left: $left"
for c in $committed; do
    eval "stamp_$(echo "$c" | tr -c 'A-Za-z0-9\n' _)='$(stamp "$B/$PANEL/$c.h5")'"
done
kept=""
[ -f "$B/$PANEL/$victim.ckpt.h5" ] && kept=", $victim's checkpoint kept (complete)"
say "2. sbatch -n $NTASKS figures/make.sbatch: job $j1 cancelled while $victim ran (committed:$committed): CANCELLED, no partial file$kept ($(( $(date +%s) - s )) s)"

# ---- 3. the same submission again -------------------------------------------
s=$(date +%s)
j2=$(submit "$T/make2.out") || fail "sbatch failed"
wait_job "$j2"
st=$(job_state "$j2")
[ "$st" = COMPLETED ] || { cat "$T/make2.out" >&2; fail "job $j2: state '$st', not COMPLETED"; }
[ -f "$B/$PANEL.h5" ] || fail "job $j2 completed without $B/$PANEL.h5"
for c in $committed; do
    v=$(eval echo "\$stamp_$(echo "$c" | tr -c 'A-Za-z0-9\n' _)")
    [ "$(stamp "$B/$PANEL/$c.h5")" = "$v" ] || fail "$c was committed by job $j1 and recomputed by $j2"
    ls "$B"/slurm/"$j2".*."$PANEL:$c".err >/dev/null 2>&1 && fail "job $j2 ran a step for $c, which was done"
done
for c in $curves; do
    n=$(ls "$B"/slurm/"$j1".*."$PANEL:$c".err "$B"/slurm/"$j2".*."$PANEL:$c".err 2>/dev/null | wc -l)
    [ "$n" -ge 1 ] || fail "$c: no SLURM step log of job $j1 or $j2"
    last=$(ls -t "$B"/slurm/"$j1".*."$PANEL:$c".err "$B"/slurm/"$j2".*."$PANEL:$c".err 2>/dev/null | head -n 1)
    grep -q "$B/$PANEL/$c.h5: 3 of 3 points converged on both meshes" "$last" ||
        fail "$c: its step log $last does not end with the solver's summary"
done
missing=""
for c in $curves; do
    case " $committed " in *" $c "*) ;; *) missing="$missing $c" ;; esac
done
for c in $missing; do
    ls "$B"/slurm/"$j2".*."$PANEL:$c".err >/dev/null 2>&1 ||
        fail "$c, missing after job $j1, was not computed by job $j2"
done
left=$(leftovers +panel $curves)
[ -z "$left" ] || fail "job $j2 left: $left"
cmp=$(compare_panels "$B/$PANEL.h5" "$T/plain.h5") || fail "SLURM panel differs from plain make's: $cmp"
steps=$(ls "$B"/slurm/*."$PANEL":*.err | sed 's|.*/||' | tr '\n' ' ')
say "3. resubmitted: job $j2 COMPLETED, computed only the missing:$missing; step logs (JOB.STEP.NAME): $steps"
say "   panel = plain make's: $cmp ($(( $(date +%s) - s )) s)"

# ---- 4. a job per curve, from outside an allocation -------------------------
s=$(date +%s)
redo=$(echo $curves | awk '{print $1}')
rm -f "$B/$PANEL/$redo.h5" "$B/$PANEL/$redo.xdmf" "$B/$PANEL.h5"
$MAKE --no-print-directory -s -j $NTASKS BUILD="$B" SLURM=1 "$B/$PANEL.h5" > "$T/make3.out" 2>&1 ||
    { cat "$T/make3.out" >&2; fail "make SLURM=1 $B/$PANEL.h5 failed"; }
# jobs recorded under a name (sacct -c ignores --name: filtered here)
named() { sacct -c -n -X -o JobID,JobName%40,State,NodeList | awk -v n="$1" '$2 == n'; }
rec=$(named "$PANEL:$redo")
[ "$(echo "$rec" | wc -l)" = 1 ] || fail "$PANEL:$redo: expected one job record, got: $rec"
echo "$rec" | grep -q COMPLETED || fail "$PANEL:$redo: $rec"
for c in $curves; do
    [ "$c" = "$redo" ] && continue
    [ -z "$(named "$PANEL:$c")" ] || fail "$c was recomputed"
done
cmp=$(compare_panels "$B/$PANEL.h5" "$T/plain.h5") || fail "SLURM panel differs from plain make's: $cmp"
say "4. make SLURM=1 (a job per curve): $(echo $rec | tr -s ' ') ; panel = plain make's ($(( $(date +%s) - s )) s)"

# ---- 5. one writer per target -------------------------------------------------
# another make holding the target's lock (as a concurrent job would): this
# one must refuse before submitting anything
rm -f "$B/$PANEL/$redo.h5" "$B/$PANEL/$redo.xdmf" "$B/$PANEL.h5"
exec 8>"$B/slurm/$PANEL:$redo.lock" || fail "cannot open the lock"
flock -n 8 || fail "cannot take $B/slurm/$PANEL:$redo.lock"
n0=$(sacct -c -n -X -o JobID | awk NF | wc -l)
$MAKE --no-print-directory -s BUILD="$B" SLURM=1 "$B/$PANEL.h5" > "$T/make4.out" 2>&1 &&
    fail "make SLURM=1 started a second writer of $redo"
grep -q "another job is making it" "$T/make4.out" ||
    { cat "$T/make4.out" >&2; fail "the refusal does not say why"; }
n1=$(sacct -c -n -X -o JobID | awk NF | wc -l)
[ "$n1" = "$n0" ] || fail "a job was submitted while $redo was locked"
[ -f "$B/$PANEL/$redo.h5" ] && fail "$redo was written while locked"
exec 8>&-
say "5. a second writer of $PANEL/$redo.h5 (its lock held): refused, no job submitted"

# ---- 6. what step.sh passes back ----------------------------------------------
# stdout comes back to make (the stability rows read it), stderr goes to
# the step's log, and a failing task's exit status is step.sh's
out=$(sh figures/slurm_step.sh "$T/b/slurm" "$T/b/x/probe.h5" -- sh -c 'echo to-stdout; echo to-stderr >&2') ||
    fail "step.sh with a succeeding task failed"
[ "$out" = to-stdout ] || fail "step.sh: stdout came back as '$out'"
grep -qx to-stderr "$T"/b/slurm/*.x:probe.err || fail "step.sh: stderr not in the step log"
sh figures/slurm_step.sh "$T/b/slurm" "$T/b/x/fail.h5" -- sh -c 'echo broken >&2; exit 3' 2> "$T/step.err"
rc=$?
[ $rc -eq 3 ] || fail "step.sh: a task exiting 3 gave $rc"
grep -q broken "$T/step.err" || fail "step.sh: a failing task's log is not shown"
say "6. step.sh: stdout passed back, stderr in JOB.STEP.NAME.err, exit status 3 kept"
say "PASS ($(( $(date +%s) - t0 )) s)"
