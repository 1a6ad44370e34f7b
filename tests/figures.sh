#!/bin/sh
# Figure layout check (make figure-layout, part of make unit): every figure
# kind rendered from its small fixture (BUILD/figure_layout/data/KIND.h5,
# made by tests/make_fixtures.py from the CI panels) must give a PDF and a PNG,
# and its record of text and frame boxes (ffplot --boxes, figures/page.h)
# must show no text overlapping another text or a frame and nothing off
# the page (tests/boxes.awk), and every pixel of drawn text must lie in a
# recorded text box (ffplot ink: the page drawn with and without its text).
# fig2c_band has no fixture of its own: it is
# drawn from the EoS fixture (the same curves-only layout, a linear axis);
# the work-precision diagram from the stand-in data/convergence.h5.
#   sh tests/figures.sh BUILD
set -u
build=${1:-build}
out=$build/figure_layout
mkdir -p "$out"
fail=0
# the checker itself: an overlap and a box off the page must be found
printf 'P 0 0 0 100 100 page\nT 0 10 10 50 20 a\nT 0 40 15 60 25 b\n' > "$out/self.boxes"
printf 'P 0 0 0 100 100 page\nT 0 90 10 105 20 a\n' > "$out/self2.boxes"
if awk -f tests/boxes.awk "$out/self.boxes" >/dev/null ||
   awk -f tests/boxes.awk "$out/self2.boxes" >/dev/null; then
    echo "figures: tests/boxes.awk misses an overlap or a box off the page"; fail=1
fi
for spec in fig2a:fig2a fig2b:fig2b fig2c:fig2c fig3a:fig3a fig3b:fig3b eos:eos \
            fig2c_band:eos; do
    kind=${spec%%:*}
    data=$out/data/${spec#*:}.h5
    if ! "$build/ffplot" "$kind" "$data" "$out/$kind" --boxes "$out/$kind.boxes"; then
        echo "figures: $kind: ffplot failed"; fail=1; continue
    fi
    for e in pdf png; do
        [ -s "$out/$kind.$e" ] || { echo "figures: $kind: no $e"; fail=1; }
    done
    n=$(grep -c '^T' "$out/$kind.boxes")
    if awk -f tests/boxes.awk "$out/$kind.boxes"; then
        echo "figures: $kind: $n text boxes, no overlap, all on the page"
    else
        fail=1
    fi
    # the boxes are estimates: the text actually drawn must lie inside them
    r=$("$build/ffplot" ink "$kind" "$data"); st=$?
    echo "figures: $r"
    [ $st = 0 ] || fail=1
done
# the work-precision diagram, from a layout-only stand-in of the study
if "$build/ffplot" convergence "$out/data/convergence.h5" "$out/convergence" \
        --boxes "$out/convergence.boxes" && awk -f tests/boxes.awk "$out/convergence.boxes"; then
    echo "figures: convergence: $(grep -c '^T' "$out/convergence.boxes") text boxes, no overlap, all on the page"
else
    echo "figures: convergence: failed"; fail=1
fi
[ $fail = 0 ] && echo "figures: layout OK" || echo "figures: layout FAILED"
exit $fail
