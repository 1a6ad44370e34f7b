#!/bin/sh
# viewers.sh BUILD: results as the tools of the field open them (issue 14).
# Makes a transient run with frames and a merged two-curve panel, then
#   - h5py (tests/h5_layout.py): frames in time order, units, dimension
#     scales, integer counts, per-curve provenance;
#   - ParaView, when pvpython and xvfb-run are installed (make deps installs
#     them): figures/pvview.py opens each OUT.xdmf headless, checks the time
#     steps, points and arrays against the HDF5 file and saves a picture.
bin=${1:-build}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
py=/usr/bin/python3
cat > "$tmp/run.ini" <<'INI'
[model]
nu = 0.2
alpha = 0.5
zeta = 1
[mesh]
h = 0.25
[time]
dt = 0.5
t_end = 6
[output]
snapshot_every = 1
INI
cat > "$tmp/panel.ini" <<'INI'
[model]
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
tol_V = 1e-6
[sweep]
param = model.zeta
values = 0.3 1 3
coarsen = 1.5
[curve c1]
label = nu = 0.2, alpha = 0.5
snapshots = all best
[curve c2]
label = nu = 0.3, alpha = 0.5
model.nu = 0.3
snapshots = 1 best
INI
set -e
"$bin/ffsim" "$tmp/run.ini" -o "$tmp/run.h5" -q
"$bin/ffsweep" "$tmp/panel.ini" --curve c1 -o "$tmp/c1.h5" -q
"$bin/ffsweep" "$tmp/panel.ini" --curve c2 -o "$tmp/c2.h5" -q
sh figures/merge.sh "$tmp/panel.h5" "$tmp/c1.h5" "$tmp/c2.h5"
"$bin/ffxdmf" "$tmp/panel.h5"
set +e
fails=0
if "$py" -c 'import h5py' 2>/dev/null; then
    "$py" tests/h5_layout.py "$tmp/run.h5" "$tmp/panel.h5" || fails=$((fails + 1))
else
    echo "viewers: h5py missing (apt-get install python3-h5py): layout check skipped"
fi
# one virtual X server (24-bit: ParaView's GLX needs it) for all pictures,
# with -noreset: by default Xvfb resets when its last client leaves, and a
# pvpython connecting during that reset (slow on a loaded machine) fails
# with "bad X server connection"; started again once if it was not up
# (xvfb-run -a can lose the race for a display number to another X server
# starting at the same moment)
pv_all() {
    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" sh -c '
        for r in run panel c1; do
            pvpython figures/pvview.py "$1/$r.xdmf" "$1/$r.png" --check || exit 1
        done' sh "$tmp" 2>"$tmp/pv.err"
}
if command -v pvpython >/dev/null && command -v xvfb-run >/dev/null; then
    if ! pv_all && grep -q "bad X server connection" "$tmp/pv.err"; then
        echo "viewers: the virtual X server was not up; trying once more"
        pv_all
    fi || { grep -v '^ *[0-9]* *0x' "$tmp/pv.err" | tail -20; fails=$((fails + 1)); }
    for r in run panel c1; do
        size=$(wc -c < "$tmp/$r.png" 2>/dev/null || echo 0)
        if [ "$size" -lt 10000 ]; then
            echo "viewers: FAIL $r.png is $size bytes"; fails=$((fails + 1))
        fi
    done
else
    echo "viewers: pvpython or xvfb-run missing: ParaView check skipped"
fi
[ "$fails" -eq 0 ] && echo "viewers: all passed" || echo "viewers: $fails failed"
[ "$fails" -eq 0 ]
