#!/usr/bin/python3
"""Observed order of convergence of V and E at chosen points of a panel
(make orders, make orders-full): the panel mesh (h), its coarse twin
(c h, c = sweep.coarsen, both already in the panel HDF5) and a mesh finer
by c (h / c, mesh.h and mesh.h_edge divided by c: a new solve).

  orders.py solve [--levels K] [--roles R,...] FFSWEEP PARAMS.ini PANEL.h5
                  OUTDIR OUT.tsv [FFSWEEP_ARG]...
      picks the points of every curve of PANEL.h5 (below; --roles: only the
      points holding one of these roles), re-solves them on the mesh finer
      by c^K (K = 1 unless --levels; one ffsweep per curve, OUTDIR/CURVE.h5)
      and writes one row per point to OUT.tsv (temporary name, renamed)
  orders.py table [--noise X] OUT.tsv...
      the Markdown table of those rows on stdout (X: NOISE below)
  orders.py rule [--noise X] [--check PARAMS_DIR] OUT.tsv...
      from rows of one level (the mesh finer by c): each curve's order and
      each panel's error floor by the rule below, as the lines of
      params/PANEL.ini that hold them; --check: exit 1 unless
      PARAMS_DIR/PANEL.ini holds exactly these values
  orders.py bound [--noise X] OUT.tsv...
      the table, then exit 1 if the panel's estimate is below the change to
      the finer mesh at any point where that change is above the noise

Points of a curve (among those converged on both panel meshes): its two
ends, its optimum (largest E), the stiffest for the mesh (largest relative
change coarse -> panel mesh of V or of E) and the stiffest for the steady
driver (most factorisations on the panel mesh); one point may hold several
roles.  A curve whose scene does not use the swept key (origin 3: one state
written at both ends) has one point.

The fine solve: PARAMS.ini with its [sweep] values replaced by the curve's
chosen values (in the curve's order: the first from rest, each next one
continued from the previous one when that converged, as ffsweep does; a
continued point that does not converge is solved once more alone, from
rest, role "rest" in the table; a structural swept key, ff_sweep_cold,
starts every point from rest), sweep.coarsen = 0 (no
coarse twin: the panel's is reused) and the adaptive keys (refine,
optimum, ...) removed, and -s mesh.h=h/c -s mesh.h_edge=h_edge/c with h,
h_edge from the curve's stored scene.  The finer run's stored scene must
equal the panel's (every key but mesh.h, mesh.h_edge, the swept key and
path / given_keys): otherwise the three meshes would not solve the same
problem and the script stops, naming the keys.

Observed order, Q = V or E, Q_c, Q_0, Q_f on the coarse, panel and fine
mesh:  p = log(|Q_c - Q_0| / |Q_0 - Q_f|) / log(c); no order when the two
changes have opposite signs (non-monotone) or one is zero.  Listed beside
it: the panel's estimate Q_err (order sweep.order or the curve's order) and
the actual change to the finer mesh |Q_0 - Q_f|, which the estimate must
exceed if it bounds the panel mesh's error.

The rule (orders.py rule) that turns these rows into the panels'
estimates, err(Q) = max(|Q_h - Q_ch| / (c^p - 1), floor |Q_h|):
  p of a curve: the smallest order established at any of its points, in V
    or in E, rounded down to 0.1 and at most 2; p = 1 where no order is
    established at any of its points;
  floor of a panel: the largest relative change |Q_0 - Q_f| / |Q_0| (V or
    E) at the points where no order is established because the changes
    are non-monotone (or one is zero) and the finer mesh moved more than
    the coarser one, rounded up to one significant digit, and at least
    NOISE: the irregular part of the error that the three unstructured
    (not nested) meshes show where the regular part is small, and the
    steady driver's own spread;
  floor of a curve: the panel's, or where the changes of one of its points
    grow under refinement (monotone, |Q_0 - Q_f| > |Q_c - Q_0|: the mesh is
    not yet in the range where the error decreases) the larger
    |Q_0 - Q_f| c / (c - 1) / |Q_0|, rounded up to two digits: the change
    to the finer mesh plus its tail if the error decreases at order 1
    from there on.
Rows of a finer level (--levels 2: h / 2) test the estimate out of
sample: with the orders and floors chosen from h / c, orders.py bound must
find the estimate above |Q_0 - Q_{h/2}| at every point (make check).
A TSV line starting with # is a comment (provenance)."""
import configparser
import math
import os
import re
import subprocess
import sys

try:
    import h5py
    import numpy as np
except ImportError as e:  # the plain python3 may lack h5py
    sys.exit("orders.py: %s (run with /usr/bin/python3, python3-h5py)" % e)

ADAPTIVE = ("refine", "refine_min", "optimum", "optimum_tol", "max_added")
IGNORED = ("mesh.h", "mesh.h_edge", "path", "given_keys")
COLS = ["panel", "curve", "roles", "param", "value", "h", "h_edge", "coarsen",
        "fine_div", "order", "err_floor", "conv_panel", "conv_fine", "V_c", "V_0", "V_f", "V_err",
        "E_c", "E_0", "E_f", "E_err", "steps_fine", "wall_fine"]


# the columns before fine_div and err_floor (tables written until 2026-12-16)
COLS_V1 = [c for c in COLS if c not in ("fine_div", "err_floor")]


def die(msg):
    sys.exit("orders.py: " + msg)


def text(a):
    return a.decode() if isinstance(a, bytes) else str(a)


def curves_of(f, path):
    out = [k for k in f.keys() if k not in ("scene", "provenance")
           and isinstance(f[k], h5py.Group) and "value" in f[k]]
    if not out:
        die("%s: no curve group (value dataset)" % path)
    return out


def pick(g, path):
    """[(index, roles)] of curve group g, in curve order."""
    name = g.name.strip("/")
    need = ("value", "V", "E", "V_coarse", "E_coarse", "converged",
            "factorizations", "origin")
    for d in need:
        if d not in g:
            die("%s: /%s: no dataset %s" % (path, name, d))
    if int(g.attrs.get("complete", 0)) != 1:
        die("%s: /%s: curve not complete (a checkpoint?)" % (path, name))
    if not float(g.attrs["coarsen"]) > 1:
        die("%s: /%s: coarsen = %g: no coarse twin, no order on three meshes"
            % (path, name, float(g.attrs["coarsen"])))
    V, E = g["V"][()], g["E"][()]
    Vc, Ec = g["V_coarse"][()], g["E_coarse"][()]
    conv = g["converged"][()].astype(bool) & np.isfinite(Vc) & np.isfinite(Ec)
    org = g["origin"][()]
    ok = [i for i in range(len(V)) if conv[i]]
    if not ok:
        die("%s: /%s: no point converged on both meshes" % (path, name))
    if (org == 3).all():  # one state written at both ends
        return [(ok[0], ["constant"])]
    roles = {}

    def add(i, r):
        roles.setdefault(i, []).append(r)
    add(ok[0], "end")
    add(ok[-1], "end")
    add(max(ok, key=lambda i: E[i]), "optimum")

    def rel(a, b):
        return abs(a - b) / abs(a) if a != 0 else 0.0
    add(max(ok, key=lambda i: max(rel(V[i], Vc[i]), rel(E[i], Ec[i]))),
        "stiff-mesh")
    fact = g["factorizations"][()]
    add(max(ok, key=lambda i: fact[i]), "stiff-solver")
    return sorted(roles.items())


def derived_ini(params, values, out):
    """params with [sweep] values := values, coarsen = 0, no adaptive keys."""
    try:
        lines = open(params).read().split("\n")
    except OSError as e:
        die("%s: %s" % (params, e.strerror))
    res, section, done = [], None, False
    for ln in lines:
        m = re.match(r"\s*\[([^]]*)\]", ln)
        if m:
            section = m.group(1).strip()
        key = re.match(r"\s*([A-Za-z_][A-Za-z0-9_.]*)\s*=", ln)
        if section == "sweep" and key:
            k = key.group(1)
            if k in ("values", "logspace"):
                res.append("values = " + " ".join("%.17g" % v for v in values))
                done = True
                continue
            if k == "coarsen":
                continue
            if k in ADAPTIVE:
                continue
        res.append(ln)
        if section == "sweep" and m:
            res.append("coarsen = 0")
    if not done:
        die("%s: no sweep.values or sweep.logspace line" % params)
    tmp = "%s.tmp.%d" % (out, os.getpid())
    with open(tmp, "w") as f:
        f.write("# written by figures/orders.py from %s: chosen points, "
                "no coarse twin\n" % params)
        f.write("\n".join(res))
    os.replace(tmp, out)


def scene_attrs(g):
    return {k: g.attrs[k] for k in g.attrs}


def same(a, b):
    if isinstance(a, (bytes, str)) or isinstance(b, (bytes, str)):
        return text(a) == text(b)
    a, b = np.asarray(a), np.asarray(b)
    return a.shape == b.shape and bool(np.all(a == b))


def check_scene(panel, pg, fine, fg, param):
    """FF stops unless the fine run's curve scene is the panel's."""
    a, b = scene_attrs(pg["scene"]), scene_attrs(fg["scene"])
    diff = []
    for k in sorted(set(a) | set(b)):
        if k in IGNORED or k == param:
            continue
        if k not in a or k not in b:
            diff.append("%s (only in %s)" % (k, panel if k in a else fine))
        elif not same(a[k], b[k]):
            diff.append("%s: %s vs %s" % (k, text(a[k]), text(b[k])))
    if diff:
        new = any(k not in a for k in b if k not in IGNORED)
        die("%s /%s and %s: the scenes differ (%s); the finer solve would not "
            "be the same problem (%s)"
            % (panel, pg.name.strip("/"), fine, "; ".join(diff),
               "a key only in the finer run is newer than the panel: rebuild "
               "the panel with this build" if new else
               "rebuild the panel, or pass the panel's value with "
               "ORDERS_FLAGS='-s KEY=VALUE'"))


def fine_valid(out, cname, values):
    """out already holds the fine solve of exactly these values."""
    try:
        with h5py.File(out, "r") as f:
            x = f[cname]["value"][()]
            return (int(f[cname].attrs.get("complete", 0)) == 1 and
                    len(np.unique(x)) == len(values) and
                    all(np.min(np.abs(x - v)) <= 1e-12 * max(abs(v), 1e-300)
                        for v in values))
    except (OSError, KeyError):
        return False


def fine_point(out, cname, param, v):
    """((out, None, converged), index of value v) in the fine run out."""
    try:
        with h5py.File(out, "r") as ff:
            fx = ff[cname]["value"][()]
            j = int(np.argmin(np.abs(fx - v)))
            if abs(fx[j] - v) > 1e-12 * max(abs(v), 1e-300):
                die("%s: /%s: no point %s = %.17g" % (out, cname, param, v))
            return (out, None, bool(ff[cname]["converged"][j])), j
    except (OSError, KeyError) as e:
        die("%s: cannot read /%s (%s)" % (out, cname, e))


def solve(ffsweep, params, panel, outdir, out_tsv, flags, levels=1, roles_only=None):
    pname = os.path.splitext(os.path.basename(panel))[0]
    os.makedirs(outdir, exist_ok=True)
    rows = []
    try:
        pf = h5py.File(panel, "r")
    except OSError as e:
        die("%s: cannot open (%s)" % (panel, e))
    with pf:
        for cname in curves_of(pf, panel):
            g = pf[cname]
            pts = pick(g, panel)
            if roles_only:
                pts = [(i, r) for i, r in pts if set(r) & set(roles_only)]
                if not pts:
                    continue
            x = g["value"][()]
            values = [float(x[i]) for i, _ in pts]
            sc = g["scene"].attrs if "scene" in g else pf["scene"].attrs
            h, he = float(sc["mesh.h"]), float(sc["mesh.h_edge"])
            c = float(g.attrs["coarsen"])
            div = c ** levels
            param = text(g.attrs["param"])
            mesh = ["-s", "mesh.h=%.17g" % (h / div),
                    "-s", "mesh.h_edge=%.17g" % (he / div)] + flags
            ini = os.path.join(outdir, cname + ".ini")
            out = os.path.join(outdir, cname + ".h5")
            if not (fine_valid(out, cname, values) and
                    os.path.getmtime(out) >= max(os.path.getmtime(panel),
                                                 os.path.getmtime(params),
                                                 os.path.getmtime(ffsweep))):
                derived_ini(params, values, ini)
                cmd = [ffsweep, ini, "--curve", cname, "-o", out] + mesh
                for k in range(len(values)):  # stale retries of an older run
                    for ext in (".h5", ".ini", ".xdmf"):
                        try:
                            os.remove(os.path.join(outdir, "%s.rest%d%s" % (cname, k, ext)))
                        except FileNotFoundError:
                            pass
                print("orders.py: " + " ".join(cmd), file=sys.stderr, flush=True)
                rc = subprocess.call(cmd)
                if rc != 0:
                    die("%s: exit %d (curve %s of %s)" % (cmd[0], rc, cname, panel))
            for (i, roles), v in zip(pts, values):
                fg_file, j = fine_point(out, cname, param, v)
                k = values.index(v)
                # ffsweep continued point k from point k - 1 when that one
                # converged (else started it from rest, as it did point 0)
                continued = k > 0 and fine_point(out, cname, param, values[k - 1])[0][2]
                if not fg_file[2] and continued:
                    # unconverged when continued: once more from rest, alone
                    rout = os.path.join(outdir, "%s.rest%d.h5" % (cname, k))
                    if not (fine_valid(rout, cname, [v]) and
                            os.path.getmtime(rout) >= os.path.getmtime(out)):
                        rini = os.path.join(outdir, "%s.rest%d.ini" % (cname, k))
                        derived_ini(params, [v], rini)
                        cmd = [ffsweep, rini, "--curve", cname, "-o", rout] + mesh
                        print("orders.py: unconverged, from rest: " + " ".join(cmd),
                              file=sys.stderr, flush=True)
                        rc = subprocess.call(cmd)
                        if rc != 0:
                            die("%s: exit %d (curve %s of %s)" % (cmd[0], rc, cname, panel))
                    rfile, rj = fine_point(rout, cname, param, v)
                    if rfile[2]:
                        fg_file, j = rfile, rj
                        roles = roles + ["rest"]
                src = fg_file[0]
                with h5py.File(src, "r") as ff:
                    fg = ff[cname]
                    check_scene(panel, g, src, fg, param)
                    rows.append([
                        pname, cname, ",".join(roles), param, "%.17g" % v,
                        "%.17g" % h, "%.17g" % he, "%.17g" % c, "%.17g" % div,
                        "%.17g" % float(g.attrs["order"]),
                        "%.17g" % float(g.attrs.get("err_floor", 0.0)),
                        str(int(g["converged"][i])), str(int(fg["converged"][j])),
                        "%.17g" % g["V_coarse"][i], "%.17g" % g["V"][i],
                        "%.17g" % fg["V"][j], "%.17g" % g["V_err"][i],
                        "%.17g" % g["E_coarse"][i], "%.17g" % g["E"][i],
                        "%.17g" % fg["E"][j], "%.17g" % g["E_err"][i],
                        str(int(fg["steps"][j])), "%.3f" % fg["wall"][j]])
    tmp = "%s.tmp.%d" % (out_tsv, os.getpid())
    with open(tmp, "w") as f:
        f.write("\t".join(COLS) + "\n")
        for r in rows:
            f.write("\t".join(r) + "\n")
    os.replace(tmp, out_tsv)


# Relative changes below NOISE are not mesh convergence: the same point
# solved from rest and by continuation differs in V by 6.5e-5 (panel mesh)
# and 8.6e-5 (finer mesh) on ci_fig2a a1 at zeta = 100, by 3.4e-5 on the
# figure mesh (fig2a a1, zeta = 100, h 0.08), steady tolerances 1e-6
# (measured 2026-12-16); orders.py table --noise X changes it.
NOISE = 1e-4


def order(qc, q0, qf, c, noise):
    """(p or None, why): the observed order from three meshes."""
    d1, d2 = qc - q0, q0 - qf
    a = abs(q0) if q0 != 0 else 1.0
    if max(abs(d1), abs(d2)) <= noise * a:
        return None, "at noise"
    if d1 == 0 or d2 == 0:
        return None, "zero change"
    if (d1 > 0) != (d2 > 0):
        return None, "non-monotone"
    p = math.log(abs(d1) / abs(d2)) / math.log(c)
    return p, "" if p > 0 else "growing"


def read_rows(files):
    """The rows of orders.py solve tables (comment lines skipped; a table
    of the older columns gets fine_div = coarsen, err_floor = 0)."""
    rows = []
    for path in files:
        try:
            lines = [ln for ln in open(path).read().rstrip("\n").split("\n")
                     if not ln.startswith("#")]
        except OSError as e:
            die("%s: %s" % (path, e.strerror))
        if not lines:
            die("%s: empty" % path)
        head = lines[0].split("\t")
        if head not in (COLS, COLS_V1):
            die("%s: not an orders.py solve table (header)" % path)
        for n, ln in enumerate(lines[1:], 2):
            r = ln.split("\t")
            if len(r) != len(head):
                die("%s:%d: %d fields, expected %d" % (path, n, len(r), len(head)))
            d = dict(zip(head, r))
            d.setdefault("fine_div", d["coarsen"])
            d.setdefault("err_floor", "0")
            rows.append(d)
    if not rows:
        die("no rows in %s" % " ".join(files))
    return rows


def one_level(r):
    """The row's fine mesh is finer by c (three meshes in ratio c)."""
    c, div = float(r["coarsen"]), float(r["fine_div"])
    return abs(div - c) <= 1e-12 * c


def assess(r, q, noise):
    """(p, why, df, a, bound) for quantity q of row r."""
    c = float(r["coarsen"])
    qc, q0, qf = (float(r[q + s]) for s in ("_c", "_0", "_f"))
    err = float(r[q + "_err"])
    fine_ok = r["conv_fine"] == "1" and r["conv_panel"] == "1"
    if not fine_ok:
        p, why = None, "unconverged"
    elif one_level(r):
        p, why = order(qc, q0, qf, c, noise)
    else:
        p, why = None, "h / %.4g" % float(r["fine_div"])
    a = abs(q0) if q0 != 0 else 1.0
    df = abs(q0 - qf)
    bound = ("-" if not fine_ok else "yes" if err >= df else
             "(noise)" if df <= noise * a else "**no**")
    return p, why, df, a, bound


def table(files, noise=NOISE):
    rows = read_rows(files)
    print("Observed order of V and E on three meshes: coarse (c h), panel (h), "
          "fine (h / c, or h / c^K where the fine column says so), c = sqrt(2) "
          "(figures/orders.py).  p = log(|Q_c - Q_0| / "
          "|Q_0 - Q_f|) / log c, no order where the changes are non-monotone, "
          "growing (p <= 0) or both below %g |Q_0| (at noise: cold start vs "
          "continuation); Q_err: the panel's estimate (order q, floor f); dQ_f = "
          "|Q_0 - Q_f|: the actual change to the finer mesh; bound: Q_err >= "
          "dQ_f ((noise): it is not, but dQ_f is at noise).  Q_err and dQ_f in %% of |Q_0|; V_f, E_f in parentheses: the "
          "finer solve did not converge." % noise)
    print()
    print("| panel | curve | point | value | h / h_edge | fine | q | f | V_c | V_0 | V_f | "
          "p(V) | V_err % | dV_f % | bound | E_c | E_0 | E_f | p(E) | E_err % | "
          "dE_f % | bound |")
    print("|" + "---|" * 22)
    stats = {"V": [], "E": []}
    for r in rows:
        cells = [r["panel"], r["curve"], r["roles"], "%s = %.4g" % (
            r["param"].split(".")[-1], float(r["value"])),
            "%.4g / %.4g" % (float(r["h"]), float(r["h_edge"])),
            "h / %.4g" % float(r["fine_div"]),
            "%g" % float(r["order"]), "%g" % float(r["err_floor"])]
        for q in ("V", "E"):
            p, why, df, a, bound = assess(r, q, noise)
            fine_ok = why != "unconverged"
            stats[q].append((p, why, bound))
            err = float(r[q + "_err"])
            cells += ["%.5g" % float(r[q + "_c"]), "%.5g" % float(r[q + "_0"]),
                      ("%.5g" % float(r[q + "_f"])) if fine_ok else
                      "(%.5g)" % float(r[q + "_f"]),
                      ("%.2f" % p if not why else "**%.2f growing**" % p)
                      if p is not None else
                      ("-" if why.startswith("h /") else "**%s**" % why),
                      "%.3g" % (100 * err / a), "%.3g" % (100 * df / a), bound]
        print("| " + " | ".join(cells) + " |")
    print()
    for q in ("V", "E"):
        s = stats[q]
        ps = sorted(p for p, w, _ in s if p is not None and not w)
        count = {k: sum(1 for _, w, _ in s if w == k) for k in
                 ("growing", "at noise", "non-monotone", "zero change", "unconverged")}
        nb = sum(1 for _, _, b in s if b == "yes")
        nn = sum(1 for _, _, b in s if b == "**no**")
        nb_noise = sum(1 for _, _, b in s if b == "(noise)")
        med = ps[len(ps) // 2] if ps else float("nan")
        print("- %s: %d points; order established (monotone, p > 0) at %d "
              "(p from %.2f to %.2f, median %.2f); no order: changes growing "
              "(p <= 0) %d, non-monotone %d, both changes at noise %d, zero "
              "change %d, unconverged %d; the panel's estimate bounds the "
              "change to the finer mesh at %d, not at %d (and not at %d where that "
              "change is at noise)"
              % (q, len(s), len(ps), ps[0] if ps else float("nan"),
                 ps[-1] if ps else float("nan"), med, count["growing"],
                 count["non-monotone"], count["at noise"], count["zero change"],
                 count["unconverged"], nb, nn, nb_noise))
    return stats


def round_up(x, digits):
    """x rounded up to `digits` significant digits."""
    if x <= 0:
        return 0.0
    e = math.floor(math.log10(x)) - (digits - 1)
    return math.ceil(x / 10 ** e - 1e-9) * 10.0 ** e


def rule(files, noise=NOISE):
    """{panel: (floor, {curve: (p, curve floor, basis)})} from one-level rows."""
    rows = read_rows(files)
    for r in rows:
        if not one_level(r):
            die("%s /%s: a row of a mesh finer by %s: the rule reads rows of "
                "the mesh finer by c only" % (r["panel"], r["curve"], r["fine_div"]))
    # (row, quantity, p, why, |Q_0 - Q_f|, |Q_0|, |Q_c - Q_0|), once
    seen = []
    for r in rows:
        for q in ("V", "E"):
            p, why, df, a, _ = assess(r, q, noise)
            seen.append((r, q, p, why, df, a,
                         abs(float(r[q + "_c"]) - float(r[q + "_0"]))))
    floor, tail = {}, {}
    for r, q, p, why, df, a, d1 in seen:
        key = (r["panel"], r["curve"])
        f = floor.setdefault(r["panel"], noise)
        t = tail.setdefault(key, 0.0)
        c = float(r["coarsen"])
        if why in ("non-monotone", "zero change") and d1 < df:
            floor[r["panel"]] = max(f, round_up(df / a, 1))      # irregular
        elif why == "growing":                                   # not yet converging
            tail[key] = max(t, round_up(df / a * c / (c - 1), 2))
    orders = {}
    for r, q, p, why, df, a, d1 in seen:  # orders above the irregular level
        cur = orders.setdefault(r["panel"], {}).setdefault(r["curve"], [])
        if p is not None and not why and max(d1, df) > floor[r["panel"]] * a:
            cur.append((p, "%s at %s %s = %.4g" % (q, r["roles"], r["param"],
                                                      float(r["value"]))))
    res = {}
    for panel, curves in orders.items():
        cs = {}
        for name, ps in curves.items():
            if ps:
                p, basis = min(ps)
                p_c = min(2.0, math.floor(10 * p + 1e-9) / 10)
                basis = "smallest observed order %.2f (%s)" % (p, basis)
            else:
                p_c, basis = 1.0, "no order established above the floor"
            t = tail[(panel, name)]
            if t > floor[panel]:
                basis += "; changes growing under refinement: floor %g" % t
            cs[name] = (p_c, max(t, floor[panel]), basis)
        res[panel] = (floor[panel], cs)
    return res


def covered(files, res, noise=NOISE):
    """Rows where max(|Q_h - Q_ch| / (c^p - 1), floor |Q_h|) with the rule's
    p and floor is below |Q_0 - Q_f| (and that change above noise)."""
    out = []
    for r in read_rows(files):
        _, cs = res[r["panel"]]
        p, floor = cs[r["curve"]][0], cs[r["curve"]][1]
        c = float(r["coarsen"])
        if not (r["conv_fine"] == "1" and r["conv_panel"] == "1"):
            continue
        for q in ("V", "E"):
            qc, q0, qf = (float(r[q + s]) for s in ("_c", "_0", "_f"))
            a = abs(q0) if q0 != 0 else 1.0
            est = max(abs(q0 - qc) / (c ** p - 1), floor * a)
            if est < abs(q0 - qf) and abs(q0 - qf) > noise * a:
                out.append("%s /%s %s %s = %.4g: %s estimate %.3g%%, change %.3g%%"
                           % (r["panel"], r["curve"], r["roles"], r["param"],
                              float(r["value"]), q, 100 * est / a,
                              100 * abs(q0 - qf) / a))
    return out


def ini_values(path):
    """(sweep.order, sweep.err_floor, {curve: (order, err_floor or None)})
    of a panel's params."""
    cp = configparser.ConfigParser(interpolation=None, strict=False,
                                   inline_comment_prefixes=None)
    try:
        with open(path) as f:
            cp.read_file(f)
    except (OSError, configparser.Error) as e:
        die("%s: %s" % (path, e))
    sw = cp["sweep"] if cp.has_section("sweep") else {}
    order0 = float(sw.get("order", 1.0))
    floor = float(sw.get("err_floor", 0.0))
    curves = {}
    for sec in cp.sections():
        if sec.startswith("curve "):
            name = sec[len("curve "):].strip()
            fl = cp[sec].get("err_floor")
            curves[name] = (float(cp[sec].get("order", order0)),
                            None if fl is None else float(fl))
    return order0, floor, curves


def rule_main(files, noise, check_dir):
    res = rule(files, noise)
    miss = covered(files, res, noise)
    print("orders.py: rule: with these values the estimate is below the change "
          "to the finer mesh at %d value(s)%s" % (len(miss), "".join(
              "\n  " + m for m in miss)))
    bad = 0
    for panel in sorted(res):
        floor, cs = res[panel]
        print("params/%s.ini: [sweep] err_floor = %g" % (panel, floor))
        for name in sorted(cs):
            p, fc, basis = cs[name]
            print("params/%s.ini: [curve %s] order = %g%s   # %s"
                  % (panel, name, p, "" if fc == floor else
                     ", err_floor = %g" % fc, basis))
        if check_dir is None:
            continue
        path = os.path.join(check_dir, panel + ".ini")
        _, f_ini, c_ini = ini_values(path)
        if abs(f_ini - floor) > 1e-12 * max(floor, 1e-300):
            print("orders.py: %s: sweep.err_floor = %g, the rule gives %g"
                  % (path, f_ini, floor), file=sys.stderr)
            bad += 1
        for name, (p, fc, _) in sorted(cs.items()):
            if name not in c_ini:
                print("orders.py: %s: no [curve %s]" % (path, name), file=sys.stderr)
                bad += 1
                continue
            po, fo = c_ini[name]
            fo = f_ini if fo is None else fo
            if abs(po - p) > 1e-12 or abs(fo - fc) > 1e-12 * max(fc, 1e-300):
                print("orders.py: %s: [curve %s] order = %g, err_floor = %g; the "
                      "rule gives %g, %g" % (path, name, po, fo, p, fc),
                      file=sys.stderr)
                bad += 1
    if check_dir is not None:
        if bad:
            sys.exit("orders.py: rule: %d value(s) of params/ differ from the "
                     "rule applied to %s" % (bad, " ".join(files)))
        print("orders.py: rule: every order and floor of params/ follows from "
              "%s" % " ".join(files))


def main(argv):
    args = argv[1:]
    if not args:
        sys.exit(__doc__.split("\n\n")[1])
    cmd, args = args[0], args[1:]
    noise, levels, roles, check_dir = NOISE, 1, None, None
    while args and args[0].startswith("--"):
        if len(args) < 2:
            die("%s: missing value" % args[0])
        opt, val, args = args[0], args[1], args[2:]
        try:
            if opt == "--noise" and cmd in ("table", "rule", "bound"):
                noise = float(val)
            elif opt == "--levels" and cmd == "solve":
                levels = int(val)
                if levels < 1:
                    raise ValueError
            elif opt == "--roles" and cmd == "solve":
                roles = val.split(",")
            elif opt == "--check" and cmd == "rule":
                check_dir = val
            else:
                die("%s: unknown option %s" % (cmd, opt))
        except ValueError:
            die("%s %s: not a valid value" % (opt, val))
    if cmd == "solve" and len(args) >= 5:
        solve(args[0], args[1], args[2], args[3], args[4], args[5:], levels, roles)
    elif cmd == "table" and args:
        table(args, noise)
    elif cmd == "rule" and args:
        rule_main(args, noise, check_dir)
    elif cmd == "bound" and args:
        stats = table(args, noise)
        nn = sum(1 for q in stats for _, _, b in stats[q] if b == "**no**")
        if nn:
            sys.exit("orders.py: bound: at %d of %d values the panel's estimate "
                     "is below the change to the finer mesh" %
                     (nn, sum(len(v) for v in stats.values())))
        print("orders.py: bound: the panels' estimates bound the change to the "
              "finer mesh at every point (or that change is at noise)")
    else:
        sys.exit(__doc__.split("\n\n")[1])


if __name__ == "__main__":
    main(sys.argv)
