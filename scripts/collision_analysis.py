#!/usr/bin/python3
# SPDX-License-Identifier: GPL-2.0-only
"""Fragment analysis and outcome of one collision run of examples/collisions.

    scripts/collision_analysis.py <prefix> [--vimp 20] [--json out.json] [--picture cut.png]

Reads <prefix>.final.dump (per-atom state at the end, with the cluster id of
LAMMPS compute cluster/atom at the kernel support), <prefix>.q.dat (Q(t),
momentum, angular momentum) and <prefix>.meta (parameters) and prints a
summary (JSON with --json); --picture draws the density in the collision
plane (the particles of the lattice layer through z = 0, where the bodies'
centres move) with axes in metres and a colour bar in kg/m^3.

Outcome rules (doc/collisions.md):
  remnants   clusters with at least 1 % of the total mass; smaller ones are ejecta
  main piece of a body: the remnant holding most of that body's mass
  fragmentation      ejecta > 10 % of the mass, or a body keeps < 50 % of its
                     mass in its main piece
  joined (both main pieces are one cluster):
    undecided        the bodies' parts still close or separate at more than
                     5 % of the impact speed along the line of their centres
    sticking         the bodies interpenetrate: more than 5 % of the particles
                     lie on the other body's side of the plane through the
                     cluster's centre of mass normal to the line joining the
                     two bodies' centres of mass
    at rest, not sticking   otherwise (flattened bodies in contact, at rest)
  separate main pieces:
    at rest, not sticking   relative speed below 5 % of the impact speed
    bouncing                otherwise
"""
import argparse
import glob
import json
import os
import re
import sys

import numpy as np

import lmp_runner
import ssph_materials

SCRIPT = os.path.join(lmp_runner.TOP, "examples", "collisions", "in.collision")
# the variables of in.collision a case may set; restart_every only says how often
# the run keeps a restart file, not what it computes
CASE_KEYS = ("vimp", "b", "mat", "R1", "R2", "spin1", "spin2", "correction", "viscosity", "form", "vonmises", "hfac", "cfl",
             "sound_late", "t_late")

# the parts of the energy budget, the columns of <name>.q.dat from the tenth on (fractions of the
# impact energy; with Q they sum to 1 when the budget closes): stored elastic energy, the work of
# fix ssph/vonmises, viscous heat, compaction and tensile-yield work, the elastic energy a change of
# the moduli took out (sound_late), less what the stress-rate law stored beyond the stress power,
# and the elastic energy tensile damage released (fracture)
ENERGY_PARTS = ("bulk", "shear", "plastic", "heat", "compaction", "tensile", "softening", "stress_rate", "fracture")

REMNANT = 0.01
EJECTA_FRAG = 0.10
KEEP_FRAG = 0.50
MIX_STICK = 0.05
REST_SPEED = 0.05


def read_dump(path):
    with open(path) as f:
        lines = f.readlines()
    i = next(k for k, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    cols = lines[i].split()[2:]
    data = np.loadtxt(lines[i + 1:], ndmin=2)
    return {c: data[:, k] for k, c in enumerate(cols)}


def read_q(path):
    """The rows of a <name>.q.dat, in time order.  A resumed run appends the
    rows from its restart step on, some of which the interrupted run had
    already written: a row supersedes the earlier rows at the same or a later
    time (so does the repeated last row of the final picture step)."""
    rows = []
    with open(path) as f:
        for line in f:
            if line.strip() and not line.startswith("#"):
                r = [float(w) for w in line.split()]
                while rows and rows[-1][0] >= r[0]:
                    rows.pop()
                rows.append(r)
    return np.array(rows, ndmin=2)


def write_q(path):
    """Rewrites a <name>.q.dat as read_q reads it."""
    q = read_q(path)
    with open(path) as f:
        title = f.readline().rstrip("\n")
    np.savetxt(path, q, fmt="%.17g", header=title.lstrip("# "), comments="# ")


def body_stats(sel, m, x, v, rho):
    mm = m[sel]
    M = mm.sum()
    xc = (mm[:, None] * x[sel]).sum(0) / M
    vc = (mm[:, None] * v[sel]).sum(0) / M
    r = x[sel] - xc
    u = v[sel] - vc
    L = (mm[:, None] * np.cross(r, u)).sum(0)
    Ln = np.linalg.norm(L)
    if Ln > 0:
        n = L / Ln
        I = (mm * ((r * r).sum(1) - (r @ n) ** 2)).sum()
        omega = Ln / I if I > 0 else 0.0
    else:
        omega = 0.0
    return dict(mass=M, n=int(sel.sum()), x=xc, v=vc, omega=omega,
                rho_mean=float((mm * rho[sel]).sum() / M))


def defaults(script=SCRIPT):
    """the case in.collision runs without variables: vimp, b, mat, tend (its index defaults)"""
    with open(script) as f:
        text = f.read()
    d = {m.group(1): m.group(2) for m in re.finditer(r"^variable\s+(\w+)\s+index\s+(\S+)", text, re.M)}
    return dict(vimp=float(d["vimp"]), b=float(d["b"]), mat=d["mat"], tend=float(d["tend"]))


def resolutions(script=SCRIPT):
    """res name -> fcc lattice constant, as in.collision defines them"""
    with open(script) as f:
        text = f.read()
    return {m.group(1): float(m.group(2))
            for m in re.finditer(r'"\$\{res\} == (\w+)"\s+(?:then\s+)?"variable a equal ([0-9.eE+-]+)"', text)}


def variables(case, res, tend_scale=1.0):
    """the variables of in.collision for a case"""
    v = {"name": case["name"], "res": res, "tend": case["tend"] * tend_scale}
    v.update({k: case[k] for k in CASE_KEYS if k in case})
    return v


def finished(case, res, outdir, np_=1, lmp=None, tend_scale=1.0, threads=1):
    """the summary of a finished run of this case with these settings, without running it (None: none)"""
    d = os.path.join(outdir, case["name"])
    key = lmp_runner.run_key(SCRIPT, variables(case, res, tend_scale), np_, threads, lmp)
    f = os.path.join(d, case["name"] + ".json")
    if lmp_runner.why_rerun(lmp_runner.read_record(d), key) is None and os.path.exists(f):
        with open(f) as fh:
            return json.load(fh)
    return None


def run(case, res, outdir, np_=1, lmp=None, tend_scale=1.0, restart_every=0, threads=1, reanalyse=False,
        launcher=None):
    """One collision of examples/collisions/in.collision through the run record of
    scripts/lmp_runner.py, and its analysis (<name>.json beside it).  Returns (summary or
    None, the run's record); an interrupted run continues from its newest readable restart file."""
    name = case["name"]
    d = os.path.join(outdir, name)
    var = variables(case, res, tend_scale)
    restarts = sorted(glob.glob(os.path.join(d, name + ".restart.[12]")), key=os.path.getmtime, reverse=True)
    if not os.path.exists(os.path.join(d, name + ".ke0")):    # (what a resumed run reads its reference from)
        restarts = []
    rec = lmp_runner.execute(name, SCRIPT, dict(var, restart_every=restart_every), d, np_=np_, threads=threads,
                             lmp=lmp, log=name + ".log", screen=name + ".screen", resume=restarts,
                             progress=("Step", "Time", "v_Q"), not_in_key=("restart_every",), launcher=launcher)
    if rec["status"] != "ok":
        return None, rec
    summary = os.path.join(d, name + ".json")
    if rec["cached"] and os.path.exists(summary) and not reanalyse:
        with open(summary) as f:
            return json.load(f), rec
    keep = {}
    try:
        if rec["cached"] and os.path.exists(summary):    # the rules changed: the stored end state analysed again
            with open(summary) as f:
                keep = {k: v for k, v in json.load(f).items() if k in ("wall_seconds", "picture", "variant", "resumed")}
        else:
            write_q(os.path.join(d, name + ".q.dat"))    # one row per time
        s = analyse(os.path.join(d, name), case["vimp"])
    except (Exception, SystemExit) as e:    # (a failure is a result: the campaign goes on)
        return None, dict(rec, status="failed", message=f"analysis: {e}")
    s.update(wall_seconds=rec["wall"], steps=rec.get("steps"), **({"resumed": True} if rec.get("resumed") else {}))
    if "variant" in case:
        s["variant"] = case["variant"]
    pngs = sorted(glob.glob(os.path.join(d, name + ".*.png")), key=os.path.getmtime)
    s["picture"] = pngs[-1] if pngs else ""
    s.update(keep)
    with open(summary, "w") as f:
        json.dump(s, f, indent=1)
    for f in glob.glob(os.path.join(d, name + ".restart.*")):    # large; the run is complete
        os.remove(f)
    return s, rec


def read_run(prefix):
    """a run's end state (<prefix>.final.dump), parameters (.meta) and time series (.q.dat)"""
    d = read_dump(prefix + ".final.dump")
    with open(prefix + ".meta") as f:
        w = f.read().split()
    return d, dict(zip(w[0::2], w[1::2])), read_q(prefix + ".q.dat")


def analyse(prefix, vimp, run=None):
    d, meta, q = run or read_run(prefix)
    m, t = d["mass"], d["type"].astype(int)
    x = np.stack([d["x"], d["y"], d["z"]], 1)
    v = np.stack([d["vx"], d["vy"], d["vz"]], 1)
    rho = d["c_s[1]"]
    cl = d["c_cl"].astype(int)
    if not (np.isfinite(x).all() and np.isfinite(v).all() and np.isfinite(rho).all()):
        sys.exit(f"{prefix}: non-finite values in the final state")
    Mtot = m.sum()
    ids, inv = np.unique(cl, return_inverse=True)
    cmass = np.bincount(inv, weights=m)
    order = np.argsort(-cmass)
    remnants = [ids[k] for k in order if cmass[k] >= REMNANT * Mtot]
    ejecta = ~np.isin(cl, remnants)

    out = dict(prefix=prefix, particles=int(len(m)), mass=float(Mtot))
    rows = []
    for cid in remnants[:6]:
        sel = cl == cid
        s = body_stats(sel, m, x, v, rho)
        rows.append(dict(cluster=int(cid), mass_fraction=float(s["mass"] / Mtot), particles=s["n"],
                         rho_mean=s["rho_mean"], spin=float(s["omega"]),
                         speed=float(np.linalg.norm(s["v"])),
                         from_body1=float(m[sel & (t == 1)].sum() / s["mass"]),
                         x=s["x"].tolist(), v=s["v"].tolist()))
    out["remnants"] = rows
    # every piece, remnant or ejected, largest first (fractions of the total mass): the
    # cumulative mass distribution of doc/results.md and the largest two with their error bars
    out["piece_mass_fractions"] = [float(f"{c:.4g}") for c in cmass[order] / Mtot]
    out["n_remnants"] = len(remnants)
    out["ejecta_particles"] = int(ejecta.sum())
    out["ejecta_mass_fraction"] = float(m[ejecta].sum() / Mtot)
    out["rho_mean_remnants"] = float((m[~ejecta] * rho[~ejecta]).sum() / m[~ejecta].sum())

    # main piece of each body
    main, keep = {}, {}
    for b in (1, 2):
        selb = t == b
        Mb = m[selb].sum()
        best = max(remnants, key=lambda c: m[selb & (cl == c)].sum()) if remnants else None
        main[b] = best
        keep[b] = float(m[selb & (cl == best)].sum() / Mb) if best is not None else 0.0
    out["kept_in_main_piece"] = [keep[1], keep[2]]
    joined = main[1] == main[2]
    out["joined"] = bool(joined)
    s1 = body_stats((t == 1) & (cl == main[1]), m, x, v, rho)
    s2 = body_stats((t == 2) & (cl == main[2]), m, x, v, rho)
    dv = s2["v"] - s1["v"]
    dx = s2["x"] - s1["x"]
    out["relative_speed"] = float(np.linalg.norm(dv))
    # along the line of centres: what separates or closes (rotation of a
    # joined body moves its parts sideways, not apart)
    out["radial_relative_speed"] = float(dv @ dx / np.linalg.norm(dx))
    out["separating"] = bool(dv @ dx > 0)
    mix = 0.0
    if joined:
        sel = cl == main[1]
        n = dx / np.linalg.norm(dx)
        c = (m[sel][:, None] * x[sel]).sum(0) / m[sel].sum()
        s = (x - c) @ n
        wrong = sel & (((t == 1) & (s > 0)) | ((t == 2) & (s < 0)))
        mix = float(wrong.sum() / sel.sum())
    out["interpenetration"] = mix

    if out["ejecta_mass_fraction"] > EJECTA_FRAG or min(keep.values()) < KEEP_FRAG:
        label = "fragmentation"
    elif joined and abs(out["radial_relative_speed"]) >= REST_SPEED * vimp:
        label = "undecided (in contact, still moving)"
    elif joined:
        label = "sticking" if mix > MIX_STICK else "at rest, not sticking"
    else:
        label = "at rest, not sticking" if out["relative_speed"] < REST_SPEED * vimp else "bouncing"
    out["outcome"] = label

    # Q and conservation from the time series
    p0 = float(meta["p0"])
    out["meta"] = meta
    tq, Q = q[:, 0], q[:, 1]
    P = q[:, 2:5]
    L = q[:, 5:8]
    out["Q_end"] = float(Q[-1])
    out["t_end"] = float(tq[-1])
    after = tq >= 0.0
    dQ = np.diff(Q[after])
    out["Q_max_rise_after_contact"] = float(max(0.0, dQ.max())) if dQ.size else 0.0
    out["momentum_drift"] = float(np.abs(P - P[0]).max() / p0)
    Lscale = max(np.linalg.norm(L[0]), p0 * 1.0)
    out["angular_momentum_drift"] = float(np.linalg.norm(L[-1] - L[0]) / Lscale)
    if q.shape[1] >= 15:    # the energy partition at the end, fractions of the impact energy
        e = {"kinetic": float(Q[-1])}
        # (older runs lack the last columns: softening before sound_late, stress_rate before 2026-12-22,
        # fracture before 1.1.0's fracture weibull)
        e.update({n: float(q[-1, 9 + k]) for k, n in enumerate(ENERGY_PARTS) if 9 + k < q.shape[1]})
        e["budget_error"] = sum(e.values()) - 1.0
        out["energy"] = e
    return out


def picture(prefix, png, run=None):
    """The density of the end state in the collision plane z = 0: the particles
    within a quarter of the fcc lattice constant of it (one lattice layer),
    drawn as discs of the nearest-neighbour distance."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.collections import EllipseCollection
    d, meta, q = run or read_run(prefix)
    nn = float(meta["h"]) / float(meta["hfac"])
    cut = np.abs(d["z"]) < 0.25 * nn * np.sqrt(2.0)
    x, y, rho = d["x"][cut], d["y"][cut], d["c_s[1]"][cut]
    # the colours of in.collision's own picture: blue at 0.9 rho0 of the material, green at rho0,
    # red at the largest density (LAMMPS's amap min blue, rho0 green, max red)
    from matplotlib.colors import LinearSegmentedColormap
    rho0 = ssph_materials.material("ice.ssph", meta["mat"])["density"]
    lo, hi = 0.9 * rho0, max(float(d["c_s[1]"].max()), 1.1 * rho0)
    cmap = LinearSegmentedColormap.from_list("ssph", [(0.0, (0, 0, 1)), ((rho0 - lo) / (hi - lo), (0, 1, 0)),
                                                      (1.0, (1, 0, 0))])
    fig, ax = plt.subplots(figsize=(7.5, 5.2))
    discs = EllipseCollection(np.full(x.size, nn), np.full(x.size, nn), np.zeros(x.size), units="xy",
                              offsets=np.column_stack([x, y]), offset_transform=ax.transData,
                              cmap=cmap, edgecolors="none")
    discs.set_clim(lo, hi)
    discs.set_array(rho)
    ax.add_collection(discs)
    pad = nn
    ax.set_xlim(x.min() - pad, x.max() + pad)
    ax.set_ylim(y.min() - pad, y.max() + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m] (the approach)")
    ax.set_ylabel("y [m]")
    fig.colorbar(discs, ax=ax, label=r"density $\rho$ [kg/m$^3$]", shrink=0.85)
    ax.set_title(f"{meta['mat']}: {float(meta['vimp']):g} m/s, b = {float(meta['b']):g} m, correction "
                 f"{meta['correction']}; cut z = 0\nt = {q[-1, 0]:.3f} s after contact, "
                 f"Q = {q[-1, 1]:.3f}, {int(cut.sum())} of {d['z'].size} particles", fontsize=10)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)
    return int(cut.sum())


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("prefix")
    ap.add_argument("--vimp", type=float, default=20.0)
    ap.add_argument("--json")
    ap.add_argument("--picture", help="draw the density in the collision plane into this PNG")
    a = ap.parse_args()
    run = read_run(a.prefix)
    out = analyse(a.prefix, a.vimp, run)
    text = json.dumps(out, indent=1)
    if a.json:
        with open(a.json, "w") as f:
            f.write(text + "\n")
    print(f"{a.prefix}: {out['outcome']}, Q = {out['Q_end']:.4g}, {out['n_remnants']} remnants, "
          f"ejecta {out['ejecta_particles']} particles ({100 * out['ejecta_mass_fraction']:.2f} % of the mass), "
          f"remnant density {out['rho_mean_remnants']:.1f} kg/m^3")
    if a.picture:
        picture(a.prefix, a.picture, run)


if __name__ == "__main__":
    main()
