#!/bin/sh
# step.sh LOGDIR TARGET [SRUN_OPTION...] -- COMMAND [ARG...]
#
# Runs COMMAND, the solver run that makes TARGET, as one SLURM task (the
# Makefile's LAUNCH under SLURM=1): one task, one CPU (-n1 -c1 --exact, so
# that make -j N fills an allocation of N tasks with N concurrent steps).
# Inside an allocation (sbatch, salloc) it is a job step; outside, srun
# asks for a job of its own.  The task is named after TARGET (build/ and
# .h5 dropped, / as :, e.g. fig2a:a1), so squeue -s and sacct show which
# curve runs; its stderr (the solver's progress and errors) goes to
# LOGDIR/JOB.STEP.NAME.err, written by SLURM on the node that runs it;
# stdout is passed through (the stability rows read it).  Exit status:
# the task's, so make stops on a failed, cancelled or timed-out run as on
# a local one; the run's own temporary-name writes (solver/ff_tmp.h) leave
# nothing under TARGET then.
# One writer per target across jobs and nodes: while the task runs, this
# script holds flock(1) on LOGDIR/NAME.lock; a second make (another job,
# another node, a re-submission while the first still runs) that reaches
# the same target stops with exit status 75 before submitting anything.
# A file system without flock support gets a warning and no lock.
set -u
[ $# -ge 3 ] || { echo "usage: step.sh LOGDIR TARGET [SRUN_OPTION...] -- COMMAND..." >&2; exit 2; }
logdir=$1 target=$2
shift 2
opts=""
while [ $# -gt 0 ] && [ "$1" != "--" ]; do
    opts="$opts $1"   # SRUN_OPTS words (make splits them, as the shell does)
    shift
done
[ $# -ge 2 ] || { echo "step.sh: $target: no COMMAND after --" >&2; exit 2; }
shift
command -v srun >/dev/null 2>&1 ||
    { echo "step.sh: $target: srun not found (SLURM=1 needs SLURM's client commands)" >&2; exit 2; }
name=${target#"${logdir%/slurm}"/}   # the target under BUILD (LOGDIR is BUILD/slurm)
name=${name%.h5}
name=$(printf '%s' "$name" | tr '/' ':')
mkdir -p "$logdir" || exit 2
if command -v flock >/dev/null 2>&1; then
    lock="$logdir/$name.lock"
    exec 9>"$lock" || exit 2
    flock -n -E 75 9
    case $? in
    0) ;;
    75) echo "step.sh: $target: another job is making it ($lock is locked); not starting a second writer" >&2
        exit 75 ;;
    *) echo "step.sh: warning: $lock: cannot lock (no flock on this file system?): going on unlocked" >&2 ;;
    esac
fi
# stdin: none (the solvers read none, and many sruns of a background make
# must not compete for a terminal)
# shellcheck disable=SC2086  # $opts: the user's options, one word each
srun --exact -n1 -c1 -J "$name" -e "$logdir/%j.%s.$name.err" $opts "$@" < /dev/null
rc=$?
if [ $rc -ne 0 ]; then
    log=$(ls -t "$logdir"/*."$name".err 2>/dev/null | head -n 1)
    echo "step.sh: $target: SLURM task exited with status $rc; its stderr, $log, ends:" >&2
    [ -n "$log" ] && tail -n 5 "$log" >&2
fi
exit $rc
