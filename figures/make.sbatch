#!/bin/sh
# sbatch [SBATCH_OPTION...] figures/make.sbatch [MAKE_ARG...]   (default: figures)
#
# The pipeline on a SLURM cluster: one batch job holding N tasks (sbatch
# -n N) runs make -j N in the directory it was submitted from, and every
# solver run becomes one job step of one CPU in the allocation (SLURM=1,
# Makefile "where the solver runs"), so N curves compute at once on
# whichever nodes SLURM gave; merging and plotting run in this script's
# own step.  Re-submitting the same command after a time limit, a
# pre-emption or an scancel computes only what is missing: every result
# is written under a temporary name and renamed, so a killed run leaves
# no file make would take as done.  Build the programs first where the
# compiler is (make), as the compute nodes may lack one.
#SBATCH --job-name=ffmake
#SBATCH --mem-per-cpu=1G
cd "${SLURM_SUBMIT_DIR:-.}" || exit 2
[ -f Makefile ] && [ -f figures/slurm_step.sh ] ||
    { echo "make.sbatch: submit from the repository's top directory ($(pwd) is not)" >&2; exit 2; }
n=${SLURM_NTASKS:-1}
[ $# -gt 0 ] || set -- figures
echo "make.sbatch: job ${SLURM_JOB_ID:-?} on ${SLURM_JOB_NODELIST:-?}: make -j $n SLURM=1 $*"
exec make -j "$n" SLURM=1 "$@"
