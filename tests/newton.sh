#!/bin/sh
# Newton on the steady equations (steady.method = auto) must not move the
# panel's values and must solve every continued point in at most 2
# factorisations: the curve nu0.2 of the CI Fig. 2(a) panel (uniform
# friction, zeta swept) solved by pseudo-time (steady.method = pseudo, the
# large first step of continue.sh) and by auto (Newton from every
# continuation point, the cold first point by pseudo-time), on the panel
# mesh only (sweep.coarsen = 0).  Both stop at steady.tol_* of the panel;
# V and E must agree to 100 tol relative, every continued point must be
# Newton's (column newton = 1) and the first pseudo-time's (0).
#   newton.sh BUILD
set -u
sweep=$1/ffsweep
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
sed 's/^coarsen = .*/coarsen = 0/' params/ci_fig2a.ini > "$tmp/panel.ini"
tol=$(awk '/^\[/ { s = $0 } s == "[steady]" && $1 == "tol_V" { print $3 }' params/ci_fig2a.ini)
run() { # NAME METHOD
    "$sweep" "$tmp/panel.ini" --curve nu0.2 -o "$tmp/$1.h5" -q \
        -s steady.method="$2" ||
        { echo "newton: FAIL ffsweep $1 exit $?"; exit 1; }
}
run pseudo pseudo
run auto auto
/usr/bin/python3 - "$tmp/pseudo.h5" "$tmp/auto.h5" "$tol" <<'PY'
import sys, h5py, numpy as np
a, b = (h5py.File(p, "r")["nu0.2"] for p in sys.argv[1:3])
bound = 100 * float(sys.argv[3])
bad = 0
if not (a["converged"][:].all() and b["converged"][:].all()):
    print("newton: FAIL a point did not converge"); sys.exit(1)
for q in ("V", "E"):
    r = np.abs(a[q][:] - b[q][:]) / np.abs(a[q][:])
    print("newton: %s relative difference, pseudo-time against Newton: max %.2e "
          "(bound %.0e)" % (q, r.max(), bound))
    bad |= r.max() > bound
fa, fb, nw = a["factorizations"][:], b["factorizations"][:], b["newton"][:]
print("newton: factorisations per continued point: pseudo-time %.2f, Newton %.2f "
      "(max %d)" % (fa[1:].mean(), fb[1:].mean(), fb[1:].max()))
bad |= fb[1:].max() > 2 or nw[0] != 0 or not (nw[1:] == 1).all()
bad |= (a["newton"][:] != 0).any()
print("newton: %s" % ("FAIL" if bad else "ok"))
sys.exit(1 if bad else 0)
PY
