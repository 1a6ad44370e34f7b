#!/bin/sh
# With pseudo-time steps (steady.method = pseudo), a continuation point's
# large first step (steady.dt0_continue) must not
# move the panel's values: the curve nu0.2 of the CI Fig. 2(a) panel
# (uniform friction, zeta swept) solved with dt0_continue = 0 (every
# point by the steady.dt0 ramp, the path before) and with the panel's
# setting, on the panel mesh only (sweep.coarsen = 0).  Both solves stop
# when the relative steady residuals are below steady.tol_* = 1e-8; the
# states then differ by at most that residual times the norm of the
# inverse of the steady Jacobian, so V and E must agree to 1e-6 relative
# (100 tol).  Also: the large step must lower the factorisations of every
# continued point, and every continued point must record start >= 1.
#   continue.sh BUILD
set -u
sweep=$1/ffsweep
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
sed 's/^coarsen = .*/coarsen = 0/' params/ci_fig2a.ini > "$tmp/panel.ini"
tol=$(awk '/^\[/ { s = $0 } s == "[steady]" && $1 == "tol_V" { print $3 }' params/ci_fig2a.ini)
run() { # NAME DT0_CONTINUE
    "$sweep" "$tmp/panel.ini" --curve nu0.2 -o "$tmp/$1.h5" -q \
        -s steady.method=pseudo -s steady.dt0_continue="$2" ||
        { echo "continue: FAIL ffsweep $1 exit $?"; exit 1; }
}
run ramp 0
run large 1000
/usr/bin/python3 - "$tmp/ramp.h5" "$tmp/large.h5" "$tol" <<'PY'
import sys, h5py, numpy as np
a, b = (h5py.File(p, "r")["nu0.2"] for p in sys.argv[1:3])
bound = 100 * float(sys.argv[3])
bad = 0
if not (a["converged"][:].all() and b["converged"][:].all()):
    print("continue: FAIL a point did not converge"); sys.exit(1)
for q in ("V", "E"):
    r = np.abs(a[q][:] - b[q][:]) / np.abs(a[q][:])
    print("continue: %s relative difference, ramp against large first step: max %.2e "
          "(bound %.0e)" % (q, r.max(), bound))
    bad |= r.max() > bound
fa, fb, st = a["factorizations"][:], b["factorizations"][:], b["start"][:]
print("continue: factorisations per continued point: ramp %.2f, large first step %.2f"
      % (fa[1:].mean(), fb[1:].mean()))
bad |= not (fb[1:] < fa[1:]).all() or st[0] != 0 or not (st[1:] >= 1).all()
print("continue: %s" % ("FAIL" if bad else "ok"))
sys.exit(1 if bad else 0)
PY
