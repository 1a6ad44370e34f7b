# Check a box record of ffplot (figures/page.h): every box on the page, no
# two text boxes overlapping, no text box inside or across a frame unless
# both belong to the same group (a legend's entries in its box), and then
# wholly inside it, no two frames overlapping.  Prints each fault; exit status 1 if any.
# Boxes touching along an edge (overlap < TOL points) do not count.
BEGIN { TOL = 0.05; bad = 0; n = 0 }
$1 == "P" { W = $5; H = $6; next }
{
    n++; k[n] = $1; g[n] = $2; x0[n] = $3; y0[n] = $4; x1[n] = $5; y1[n] = $6
    t = ""; for (i = 7; i <= NF; i++) t = t (i > 7 ? " " : "") $i
    what[n] = t
}
function overlap(a, b) {
    return (x0[a] < x1[b] - TOL && x0[b] < x1[a] - TOL && y0[a] < y1[b] - TOL && y0[b] < y1[a] - TOL)
}
END {
    if (W == "") { print FILENAME ": no page line"; exit 1 }
    for (a = 1; a <= n; a++) {
        if (x0[a] < -TOL || y0[a] < -TOL || x1[a] > W + TOL || y1[a] > H + TOL) {
            printf "%s: off the page: %s %s [%g %g %g %g]\n", FILENAME, k[a], what[a], x0[a], y0[a], x1[a], y1[a]
            bad = 1
        }
        if (k[a] == "T" && g[a] != 0) { # inside its group's frame
            inside = 0
            for (b = 1; b <= n; b++)
                if (k[b] == "F" && g[b] == g[a] && x0[a] >= x0[b] - TOL && x1[a] <= x1[b] + TOL &&
                    y0[a] >= y0[b] - TOL && y1[a] <= y1[b] + TOL) inside = 1
            if (!inside) {
                printf "%s: outside its frame: %s [%g %g %g %g]\n", FILENAME, what[a], x0[a], y0[a], x1[a], y1[a]
                bad = 1
            }
        }
        for (b = a + 1; b <= n; b++) {
            if (!overlap(a, b)) continue
            if (k[a] != k[b] && g[a] == g[b] && g[a] != 0) continue
            printf "%s: overlap: %s '%s' [%g %g %g %g] and %s '%s' [%g %g %g %g]\n", FILENAME,
                k[a], what[a], x0[a], y0[a], x1[a], y1[a], k[b], what[b], x0[b], y0[b], x1[b], y1[b]
            bad = 1
        }
    }
    exit bad
}
