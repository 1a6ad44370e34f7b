"""The generated parts of the reproduction report (make paper): every
number and table the text shows, read from the HDF5 results and from the
claims programs' output, written as LaTeX files that paper/reproduction.tex
inputs.  Nothing here is typed by hand but the layout.

    /usr/bin/python3 paper/gen.py BUILD PANELS OUT

BUILD   the build directory (panels BUILD/NAME.h5, programs BUILD/ffplot,
        BUILD/claims_KIND)
PANELS  full: each figure from its full panel BUILD/NAME.h5 where it
        exists, else from the cheap CI panel BUILD/ci_NAME.h5 (the report
        says which); ci: the CI panels only
OUT     directory of the generated files (figures under OUT/fig/)

Every file is written under a temporary name and renamed."""
import glob
import os
import re
import subprocess
import sys
import time

import h5py
import numpy as np

FIGS = ["fig2a", "fig2b", "fig2c", "fig3a", "fig3b", "eos"]
# extra panels a claims program reads after the figure's own
CLAIM_EXTRA = {"fig2c": ["fig2c_ncc"]}
# panels that measure choices the paper leaves open (no CI version)
OPEN_PANELS = ["fig2c_band", "readings_ncc_band", "readings_stickslip"]
PARAM = {"fig2a": r"$\zeta$", "fig2b": r"$v^*$", "fig2c": r"$\eta_p/\eta_i$",
         "fig3a": r"$\lambda$", "fig3b": r"$\beta$", "eos": r"$\zeta$",
         "fig2c_band": "band width", "readings_ncc_band": "band width",
         "readings_stickslip": "corner"}


def write(path, text):
    tmp = "%s.tmp.%d" % (path, os.getpid())
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def tex(s):
    """Plain text (the claims files, our words) as LaTeX."""
    s = s.replace("\\", r"\textbackslash{}")
    for a, b in (("&", r"\&"), ("%", r"\%"), ("#", r"\#"), ("_", r"\_"), ("{", r"\{"),
                 ("}", r"\}"), ("~", r"$\sim$"), ("^", r"\^{}")):
        s = s.replace(a, b)
    for a, b in (("<=", r"$\le$"), (">=", r"$\ge$"), ("->", r"$\to$"), ("+-", r"$\pm$")):
        s = s.replace(a, b)
    return s


def num(x, sig=3):
    """A number as a physicist writes it: 0.58, 1.8 x 10^-3 (math mode)."""
    x = float(x)
    if not np.isfinite(x):
        return "--"
    if x == 0:
        return "$0$"
    e = int(np.floor(np.log10(abs(x))))
    if -2 <= e < 4:
        d = max(sig - 1 - e, 0)
        s = "%.*f" % (d, x)
        if "." in s:
            s = s.rstrip("0").rstrip(".")
        return "$%s$" % s
    m = "%.*f" % (sig - 1, x / 10.0 ** e)
    if abs(float(m)) >= 10:
        e += 1
        m = "%.*f" % (sig - 1, x / 10.0 ** e)
    if "." in m:
        m = m.rstrip("0").rstrip(".")
    return "$10^{%d}$" % e if m == "1" else "$%s\\times10^{%d}$" % (m, e)


def choose(build, name, panels):
    """The panel file a figure is drawn from, and which kind it is."""
    full, ci = "%s/%s.h5" % (build, name), "%s/ci_%s.h5" % (build, name)
    if panels != "ci" and os.path.exists(full):
        return full, "full"
    if os.path.exists(ci):
        return ci, "CI"
    return None, None


def curves(f):
    return [(k, f[k]) for k in f if k not in ("scene", "provenance")
            and isinstance(f[k], h5py.Group)]


def provenance(f):
    """Commit and date of a panel: those of its curves (merge.sh keeps
    each curve's provenance), as a set."""
    commits, dates = set(), set()
    for _, g in curves(f):
        p = g.get("provenance")
        if p is not None:
            commits.add(str(p.attrs.get("git_commit", "?")))
            dates.add(str(p.attrs.get("date", "?"))[:10])
    p = f.get("provenance")
    if p is not None:
        commits.add(str(p.attrs.get("git_commit", "?")))
        dates.add(str(p.attrs.get("date", "?"))[:10])
    return sorted(commits), sorted(dates)


def label(g, name):
    lab = g.attrs.get("label", name)
    lab = lab.decode() if isinstance(lab, bytes) else str(lab)
    for a, b in (("reference: ", ""), ("nu = ", r"$\nu=$"), ("alpha = ", r"$\alpha=$"),
                 ("zeta_i = ", r"$\zeta_i=$"), ("zeta = ", r"$\zeta=$")):
        lab = lab.replace(a, b)
    return lab.replace("_", r"\_")


def panel_stats(path):
    """Per curve: points, converged, solver seconds (fine + coarse mesh),
    largest relative error estimates of E and V, the located maximum of E."""
    rows = []
    with h5py.File(path, "r") as f:
        for name, g in curves(f):
            E, V = g["E"][()], g["V"][()]
            Ee, Ve = g["E_err"][()], g["V_err"][()]
            conv = g["converged"][()] != 0
            wall = g["wall"][()] + (g["wall_coarse"][()] if "wall_coarse" in g else 0)
            with np.errstate(divide="ignore", invalid="ignore"):
                rE = np.nanmax(np.where(conv, Ee / np.abs(E), np.nan)) if conv.any() else np.nan
                rV = np.nanmax(np.where(conv, Ve / np.abs(V), np.nan)) if conv.any() else np.nan
            opt = None
            if "optimum_E" in g and g["optimum_E"].attrs.get("converged", 0):
                a = g["optimum_E"].attrs
                opt = (a["value"], a["E"], a["E_err"])
            rows.append(dict(name=name, label=label(g, name), n=len(E), conv=int(conv.sum()),
                             wall=float(np.sum(wall)), rE=rE, rV=rV, opt=opt,
                             Emax=float(np.max(np.where(conv, E, -np.inf))) if conv.any() else np.nan,
                             Vext=float(V[np.argmax(np.where(conv, np.abs(V), -1))])
                             if conv.any() else np.nan))
    return rows


def stats_table(path, kind):
    rows = panel_stats(path)
    opt = any(r["opt"] for r in rows)  # the column only where a maximum was located
    out = [r"\begin{tabular}{lrrrrr%s}" % ("l" if opt else ""), r"\toprule",
           r"curve & points & converged & solver s & max $\delta E/E$ & max $\delta V/V$%s \\"
           % (r" & located max of $E$" if opt else ""), r"\midrule"]
    for r in rows:
        o = ("%s at %s $=$ %s" % (num(r["opt"][1], 4), PARAM.get(kind, "x"), num(r["opt"][0], 4))
             if r["opt"] else "")
        out.append(r"%s & %d & %d & %s & %s & %s%s \\" % (
            r["label"], r["n"], r["conv"], num(r["wall"], 3), num(r["rE"], 2), num(r["rV"], 2),
            " & " + o if opt else ""))
    out += [r"\bottomrule", r"\end{tabular}"]
    return "\n".join(out), rows


def run_claims(build, kind, paths):
    """The claims program's verdicts: (id, measured, tolerance, verdict)."""
    prog = "%s/claims_%s" % (build, kind)
    r = subprocess.run([prog, "paper/claims_%s.tsv" % kind] + paths, capture_output=True,
                       text=True)
    got = []
    for line in r.stdout.splitlines():
        m = re.match(r"^(\S+)\s+(\S+)\s+(\S+)\s+(PASS|DISAGREES|FAIL.*)$", line)
        if m and m.group(1) != "claim":
            got.append(m.groups())
    return got, r.returncode, r.stderr.strip().splitlines()[:3]


def claims_text(kind):
    """id -> (where, claim, quantity, tolerance) from paper/claims_KIND.tsv."""
    d = {}
    for line in open("paper/claims_%s.tsv" % kind):
        if line.startswith("#") or not line.strip():
            continue
        f = line.rstrip("\n").split("\t")
        d[f[0]] = f[1:5]
    return d


def disagreements(rows):
    """Every DISAGREES verdict of the report, with the claim and numbers."""
    if not rows:
        return r"\emph{No claim is contradicted by the panels used.}"
    out = [r"\begin{itemize}"]
    for kind, cid, meas, tol in rows:
        where, claim, quantity = claims_text(kind)[cid][:3]
        out.append(r"\item \texttt{%s} (%s, %s): %s \emph{Measured} (%s): %s, "
                   r"tolerance %s." % (tex(cid), FIGNAME[kind], tex(where), tex(claim),
                                       tex(quantity), num(meas, 4), num(tol, 3)))
    out.append(r"\end{itemize}")
    return "\n".join(out)


def claims_table(kind, got):
    txt = claims_text(kind)
    out = [r"\setlength{\tabcolsep}{4pt}\begin{longtable}{p{0.17\linewidth}p{0.44\linewidth}rrl}", r"\toprule",
           r"claim & the paper says (our words) & measured & tolerance & verdict \\",
           r"\midrule", r"\endhead"]
    for cid, meas, tol, verdict in got:
        where, claim = txt.get(cid, ["", ""])[:2]
        v = r"\textbf{%s}" % verdict if verdict != "PASS" else verdict
        out.append(r"{\footnotesize\texttt{%s}} & %s (%s) & %s & %s & %s \\" % (
            tex(cid), tex(claim), tex(where), num(meas, 4), num(tol, 3), v))
    out += [r"\bottomrule", r"\end{longtable}"]
    return "\n".join(out)


def render(build, kind, path, out):
    os.makedirs(out + "/fig", exist_ok=True)
    base = "%s/fig/%s" % (out, kind)
    subprocess.run(["%s/ffplot" % build, kind, path, base], check=True)
    return base + ".pdf"


def figure_section(build, kind, panels, out, summary, disagree):
    path, which = choose(build, kind, panels)
    if not path:
        return (r"\emph{No panel of this figure was built (neither %s nor %s exist): run "
                r"\texttt{make figures}.}" % (tex("%s/%s.h5" % (build, kind)),
                                              tex("%s/ci_%s.h5" % (build, kind))))
    pdf = render(build, kind, path, out)
    with h5py.File(path, "r") as f:
        commits, dates = provenance(f)
    table, rows = stats_table(path, kind)
    extra = []
    for e in CLAIM_EXTRA.get(kind, []):
        p, _ = choose(build, e, panels)
        if p:
            extra.append(p)
    got, rc, err = run_claims(build, kind, [path] + extra)
    npass = sum(1 for g in got if g[3] == "PASS")
    ndis = sum(1 for g in got if g[3] == "DISAGREES")
    nfail = len(got) - npass - ndis
    summary.append((kind, which, npass, ndis, nfail))
    disagree.extend((kind, g[0], g[1], g[2]) for g in got if g[3] == "DISAGREES")
    # at the size it was drawn for (7 or 3.4 in): its text stays >= 7 pt
    s = [r"\begin{figure}[!ht]\centering",
         r"\includegraphics{%s}" % os.path.relpath(pdf, out + "/.."),
         r"\caption{\label{fig:%s}Our panel for the paper's %s, from the %s panel "
         r"\texttt{%s} (solver commit%s %s, computed %s).  %s}" % (
             kind, FIGNAME[kind], which, tex(os.path.basename(path)),
             "s" if len(commits) > 1 else "", tex(", ".join(commits)), tex(", ".join(dates)),
             CAPTION[kind]),
         r"\end{figure}",
         r"\begin{center}\small %s\end{center}" % table,
         r"Claims tested on this panel (%s%s): %d PASS, %d DISAGREES%s." % (
             r"\texttt{claims\_%s}" % kind,
             " with " + ", ".join(r"\texttt{%s}" % tex(os.path.basename(p)) for p in extra)
             if extra else "", npass, ndis, ", %d FAIL" % nfail if nfail else ""),
         r"{\small", claims_table(kind, got), r"}"]
    if not got:  # the program could not judge this panel: say why
        s.append(r"\emph{The claims program gave no verdict (exit status %d): %s}" % (
            rc, tex(" ".join(err)) or "no message"))
    return "\n".join(s)


FIGNAME = {"fig2a": "Fig.~2(a)", "fig2b": "Fig.~2(b)", "fig2c": "Fig.~2(c)",
           "fig3a": "Fig.~3(a)", "fig3b": "Fig.~3(b)", "eos": "appendix figure (equation of state)"}
_MAPS = (r"Maps: density $\rho/\rho^*$ (white at $\rho^*$) with the velocity in the "
         r"cluster's frame $v_c = v - V e_y$ as arrows on a regular grid; ")
CAPTION = {
    "fig2a": r"Top: Lighthill efficiency $E$, bottom: migration velocity $V$ against the "
             r"friction $\zeta$; bars: the error estimate. " + _MAPS +
             r"the longest arrow is the maximum printed above.",
    "fig2b": r"Stick-slip friction against the slip velocity $v^*$; circles: the maxima "
             r"located by the adaptive sweep. " + _MAPS +
             r"right: tangent friction coefficient $\eta_t$ with the friction traction.",
    "fig2c": r"Patterned friction against the contrast $\eta_p/\eta_i$ of the peripheral "
             r"band. " + _MAPS + r"right: $\eta_t$ with the friction traction.",
    "fig3a": r"Edge force blending tension ($1-\lambda$) and traction ($\lambda$); "
             r"$\zeta V$ with the small-deformation estimate (dashed). " + _MAPS +
             r"right: $|f_{fr}|$ (the coefficient is uniform) with the friction traction.",
    "fig3b": r"Self-propulsion of the interior cells, strength $\beta$. " + _MAPS +
             r"right: the self-propulsion velocity $v_0$.",
    "eos": r"The equation of state's exponent: $E$ and $V$ against $\zeta$ for the two "
           r"exponents.",
}


def summary_table(summary):
    out = [r"\begin{tabular}{llrrr}", r"\toprule",
           r"figure & panel & PASS & DISAGREES & FAIL \\", r"\midrule"]
    tot = [0, 0, 0]
    for kind, which, p, d, fl in summary:
        out.append(r"%s & %s & %d & %d & %d \\" % (FIGNAME[kind], which, p, d, fl))
        tot = [tot[0] + p, tot[1] + d, tot[2] + fl]
    out += [r"\midrule", r"all & & %d & %d & %d \\" % tuple(tot), r"\bottomrule",
            r"\end{tabular}"]
    return "\n".join(out), tot


def open_choices(build, out):
    """Panels measuring the choices the paper leaves open, where built (the
    band-width panel also drawn)."""
    parts, fig = [], ""
    band = "%s/fig2c_band.h5" % build
    if os.path.exists(band):
        pdf = render(build, "fig2c_band", band, out)
        fig = (r"\begin{figure}[!ht]\centering\includegraphics{%s}\caption{Patterned "
               r"friction against the width of the peripheral band "
               r"(\texttt{fig2c\_band.h5}).}\end{figure}" % os.path.relpath(pdf, out + "/.."))
    for name in OPEN_PANELS:
        p = "%s/%s.h5" % (build, name)
        if not os.path.exists(p):
            parts.append(r"\item \texttt{%s}: not built on this machine "
                         r"(\texttt{make %s}).\par" % (tex(name), "figures" if name.startswith("fig")
                                                      else "readings"))
            continue
        rows = panel_stats(p)
        cells = "; ".join(r"%s: $E_{\max}=$%s, $V$ up to %s" % (r["label"], num(r["Emax"], 3),
                                                               num(r["Vext"], 2)) for r in rows)
        parts.append(r"\item \texttt{%s} (%s): %s.\par" % (tex(name), PARAM.get(name, ""), cells))
    return fig + "\\begin{itemize}\n" + "\n".join(parts) + "\n\\end{itemize}"


def md_tables(path, keep):
    """Each markdown table of path as a LaTeX longtable: its columns named
    in keep (all of them when it has fewer than three of those)."""
    lines = [l.rstrip("\n") for l in open(path)]
    out = []
    i = 0
    while i + 1 < len(lines):
        if not (lines[i].startswith("|") and re.match(r"^\|[-| :]+\|?$", lines[i + 1])):
            i += 1
            continue
        head = [c.strip() for c in lines[i].strip().strip("|").split("|")]
        idx = [head.index(k) for k in keep if k in head]
        if len(idx) < 3:
            idx = list(range(len(head)))
        i += 2
        body = []
        while i < len(lines) and lines[i].startswith("|"):
            body.append([x.strip() for x in lines[i].strip().strip("|").split("|")])
            i += 1
        # the first two columns (name, what) wrap; the numbers do not
        spec = "".join(("p{0.14\\linewidth}", "p{0.22\\linewidth}")[j] if j < 2 else "r"
                       for j in range(len(idx)))
        t = [r"\setlength{\tabcolsep}{3pt}\begin{longtable}{%s}" % spec, r"\toprule",
             " & ".join(tex(head[j]) for j in idx) + r" \\", r"\midrule", r"\endhead"]
        for c in body:
            cells = []
            for j in idx:
                v = c[j] if j < len(c) else ""
                cells.append(num(float(v), 3) if re.match(r"^-?[0-9.]+e[-+]?\d+$", v) else tex(v))
            t.append(" & ".join(cells) + r" \\")
        t += [r"\bottomrule", r"\end{longtable}"]
        out.append("\n".join(t))
    return "\n\n".join(out) if out else r"\emph{(no table in %s)}" % tex(path)


def stability(build):
    built = "%s/stability.md" % build
    src = built if os.path.exists(built) else "paper/stability.md"
    t = md_tables(src, ["case", "extreme", "exit", "converged", "steps", "N drift", "wall s", "V", "E"])
    return (r"From \texttt{%s}%s." % (tex(src), "" if src == built else
            r" (the committed table; \texttt{make stability} regenerates it as "
            r"\texttt{build/stability.md}, which the report then uses)") + "\n{\\small\n" + t + "\n}")


def convergence(build, outdir):
    p = "%s/figures/convergence.h5" % build
    if not os.path.exists(p):
        return (r"\emph{The work-precision study was not run for this build (\texttt{make "
                r"convergence} writes \texttt{build/figures/convergence.h5} and the diagram; "
                r"about ten minutes on two cores).}")
    os.makedirs(outdir + "/fig", exist_ok=True)
    subprocess.run(["%s/ffplot" % build, "convergence", p, outdir + "/fig/convergence"],
                   check=True)
    # a float: set inline at the foot of a page the diagram ran into the
    # page number (seen on the 2026-12-16 build)
    out = [r"\begin{figure}[htbp]\centering\includegraphics{%s}"
           r"\caption{Work-precision: error of $V$ and $E$ relative to the finest "
           r"level against the wall time of one cold steady state.}\end{figure}" %
           os.path.relpath(outdir + "/fig/convergence.pdf", outdir + "/.."),
           r"{\small\begin{longtable}{rrrrrr}", r"\toprule",
           r"$\zeta$ & level & nodes & wall s & $|V-V_{\rm fine}|/|V_{\rm fine}|$ & "
           r"$|E-E_{\rm fine}|/E_{\rm fine}$ \\", r"\midrule", r"\endhead"]
    with h5py.File(p, "r") as f:
        for g in sorted(f, key=lambda k: float(k.split("_", 1)[1])):
            d = f[g]
            for l in range(len(d["V"]) - 1):
                out.append(r"%s & %d & %d & %s & %s & %s \\" % (
                    num(float(g.split("_", 1)[1]), 2), l, int(d["nodes"][l]), num(d["wall"][l], 2),
                    num(d["err_V"][l], 2), num(d["err_E"][l], 2)))
    out += [r"\bottomrule", r"\end{longtable}}"]
    return "\n".join(out)


def cost(build, panels):
    """Solver seconds summed over the points of every panel the report
    uses, and of all panels present."""
    # a longtable: with the study panels present the table outgrows the
    # page foot (as a tabular it ran over the page number)
    out = [r"\begin{longtable}{lrr}", r"\toprule", r"panel & points & solver s \\",
           r"\midrule", r"\endhead"]
    total = 0.0
    names = sorted(set(os.path.basename(p)[:-3] for p in glob.glob("%s/*.h5" % build)))
    for n in names:
        p = "%s/%s.h5" % (build, n)
        try:
            rows = panel_stats(p)
        except (KeyError, OSError, TypeError, ValueError, AttributeError):
            continue  # not a sweep panel (a movie run, a checkpoint)
        w = sum(r["wall"] for r in rows)
        total += w
        out.append(r"\texttt{%s} & %d & %s \\" % (tex(n), sum(r["n"] for r in rows), num(w, 3)))
    out += [r"\midrule", r"all & & %s \\" % num(total, 3), r"\bottomrule", r"\end{longtable}"]
    return "\n".join(out), total


def stills():
    parts = []
    for p in sorted(glob.glob("movies/stills/movie*.png")):
        m = os.path.basename(p)[:-4]
        c = subprocess.run(["git", "log", "-1", "--format=%h %cs", "--", p], capture_output=True,
                           text=True).stdout.strip() or "uncommitted"
        parts.append(r"\begin{figure}[!ht]\centering\includegraphics[width=0.85\linewidth]{%s}"
                     r"\caption{%s still (\texttt{%s}, committed %s).}\end{figure}" %
                     (os.path.abspath(p), MOVIES.get(m, m), tex(p), tex(c)))
    return "\n".join(parts) if parts else r"\emph{No movie stills (make movies movie-stills).}"


MOVIES = {"movie1": "Movie 1: from rest to the steady state (uniform friction)",
          "movie2": "Movie 2: steady states across $\\zeta$",
          "movie3": "Movie 3: stick-slip, across $v^*$",
          "movie4": "Movie 4: patterned friction, across the contrast",
          "movie5": "Movie 5: tension--traction blend, across $\\lambda$",
          "movie6": "Movie 6: self-propulsion, across $\\beta$"}


def main():
    build, panels, out = sys.argv[1], sys.argv[2], sys.argv[3]
    os.makedirs(out, exist_ok=True)
    t0 = time.time()
    summary, disagree = [], []
    for kind in FIGS:
        write("%s/fig_%s.tex" % (out, kind),
              figure_section(build, kind, panels, out, summary, disagree))
    write("%s/disagrees.tex" % out, disagreements(disagree))
    st, tot = summary_table(summary)
    write("%s/summary.tex" % out, st)
    write("%s/open.tex" % out, open_choices(build, out))
    write("%s/stability.tex" % out, stability(build))
    write("%s/convergence.tex" % out, convergence(build, out))
    ct, total = cost(build, panels)
    write("%s/cost.tex" % out, ct)
    write("%s/stills.tex" % out, stills())
    commit = subprocess.run(["git", "describe", "--always", "--dirty", "--long"],
                            capture_output=True, text=True).stdout.strip() or "unknown"
    used = ", ".join("%s %s" % (k, w or "none") for k, w, *_ in summary)
    meta = [r"\newcommand{\RepCommit}{%s}" % tex(commit),
            r"\newcommand{\RepDate}{%s}" % time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
            r"\newcommand{\RepPanels}{%s}" % ("CI panels only (PANELS=ci)" if panels == "ci"
                                               else "full panels where built, else CI"),
            r"\newcommand{\RepPanelsUsed}{%s}" % tex(used),
            r"\newcommand{\RepPass}{%d}" % tot[0], r"\newcommand{\RepDisagrees}{%d}" % tot[1],
            r"\newcommand{\RepFail}{%d}" % tot[2],
            r"\newcommand{\RepSolverHours}{%s}" % num(total / 3600, 2),
            r"\newcommand{\RepGenSeconds}{%s}" % num(time.time() - t0, 2)]
    write("%s/meta.tex" % out, "\n".join(meta) + "\n")


if __name__ == "__main__":
    main()
