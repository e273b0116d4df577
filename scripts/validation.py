#!/usr/bin/python3
# SPDX-License-Identifier: GPL-2.0-only
"""Run the validation scenes and write doc/validation.md.

    scripts/validation.py [--only rings,plate,rod,waves,spin,washers,spheres,triaxial,dust] [--quick] [--match REGEX]
                          [--out runs/validation] [--report doc/validation.md]

Each case is an example script of examples/ (ours) or of the LAMMPS tree /
bench (SMD) run on one core; a case whose output exists is not run again
(delete its folder to redo it).  Progress: one line per case.  --quick runs
coarser versions (for the test of this script) and writes its report beside
the runs, not into doc/.
The reference values: thin-plate theory for the oscillating plate of Gray,
Monaghan & Swift (2001), the wave speeds and E eps / Y of the materials in
potentials/, exact conservation for the rotating body.
"""
import argparse
import glob
import json
import os
import re
import shutil
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lmp_runner  # noqa: E402
import report_template  # noqa: E402
from analyses import (C_BAR, C_P, E_AL, PLATE_PERIOD, Y_AL, analyse_body_pair, analyse_plate,  # noqa: E402
                      analyse_dust, analyse_rings, analyse_rod, analyse_rod_fracture, analyse_spin,
                      analyse_triaxial, analyse_wave,
                      collins_yield)
import ssph_materials  # noqa: E402

here = os.path.dirname(os.path.abspath(__file__))
top = os.path.dirname(here)
EX = os.path.join(top, "examples")

AS_RINGS = "artificial_stress 0.3 4 {dx}"


def cases(quick):
    """name -> (group, script, variables, label)"""
    C = {}
    rdx = 0.15 if quick else 0.075
    nsteps = 4000 if quick else 8000
    rings = [("rates", "switched", 0, "the paper's scheme: rates, switched viscosity"),
             ("consistent", "switched", 0, "consistent, switched viscosity"),
             ("off", "standard", 0, "off, standard viscosity"),
             ("off", "switched", 0.3, "off, switched viscosity, artificial stress"),
             ("consistent", "standard", 0.3, "consistent, standard viscosity, artificial stress"),
             ("off", "standard", 0.3, "off, standard viscosity, artificial stress"),
             ("rates", "standard", 0.3, "rates, standard viscosity, artificial stress"),
             ("angular", "switched", 0, "angular, switched viscosity"),
             ("angular", "standard", 0.3, "angular, standard viscosity, artificial stress")]
    for corr, av, eps, label in rings:
        n = f"rings_{corr}_{av}" + ("_as" if eps else "")
        C[n] = ("rings", os.path.join(EX, "rubber_rings_2d", "in.rubber_rings_2d"),
                dict(corr=corr, av=av, aseps=eps, dx=rdx, nsteps=nsteps), label)
    for mat, alpha in (("rubber_a03", 0.3), ("rubber_a01", 0.1)):
        C[f"rings_off_standard_as_{mat}"] = ("rings", os.path.join(EX, "rubber_rings_2d", "in.rubber_rings_2d"),
                                             dict(corr="off", av="standard", aseps=0.3, dx=rdx, nsteps=nsteps,
                                                  mat=mat),
                                             f"off, standard viscosity alpha = {alpha}, artificial stress")
    C["rings_smd"] = ("rings", os.path.join(EX, "rubber_rings_2d", "in.rubber_rings_2d_smd"),
                      dict(dx=rdx, nsteps=2 * nsteps), "SMD smd/tlsph + smd/hertz contact")
    pdx = [0.004] if quick else [0.004, 0.002, 0.001]
    for dx in pdx:
        for vf in ((0.05,) if quick or dx == 0.001 else (0.05, 0.01)):
            n = f"plate_dx{dx}_vf{vf}"
            C[n] = ("plate", os.path.join(EX, "oscillating_plate", "in.oscillating_plate"),
                    dict(dx=dx, vf=vf, tend=0.3 if quick else 0.6, corr="consistent", av="standard", aseps=0.3),
                    f"H/dx = {round(0.02 / dx)}, V_f = {vf}")
    # (SMD's step is 0.1 of its Courant limit: H/dx = 20 would take an hour)
    for dx in ([0.004] if quick else [0.004, 0.002]):
        C[f"plate_smd_dx{dx}"] = ("plate", os.path.join(EX, "oscillating_plate", "in.oscillating_plate_smd"),
                                  dict(dx=dx, vf=0.05, tend=0.3 if quick else 0.6),
                                  f"SMD smd/tlsph, H/dx = {round(0.02 / dx)}, V_f = 0.05")
    if not quick:
        for eps in (0.15, 0.6):    # what the artificial stress does to the period
            C[f"plate_dx0.002_vf0.05_eps{eps}"] = (
                "plate", os.path.join(EX, "oscillating_plate", "in.oscillating_plate"),
                dict(dx=0.002, vf=0.05, tend=0.6, corr="consistent", av="standard", aseps=eps),
                f"H/dx = 10, V_f = 0.05, artificial stress eps = {eps}")
        C["plate_dx0.002_vf0.05_angular"] = ("plate", os.path.join(EX, "oscillating_plate", "in.oscillating_plate"),
                                             dict(dx=0.002, vf=0.05, tend=0.6, corr="angular", av="standard",
                                                  aseps=0.3), "H/dx = 10, V_f = 0.05, correction angular")
        C["plate_dx0.002_vf0.05_noas"] = ("plate", os.path.join(EX, "oscillating_plate", "in.oscillating_plate"),
                                          dict(dx=0.002, vf=0.05, tend=0.6, corr="consistent", av="standard", aseps=0),
                                          "H/dx = 10, V_f = 0.05, no artificial stress")
    for n_, corr in ([(4, "consistent")] if quick else [(4, "consistent"), (6, "consistent"), (8, "consistent"),
                                                        (6, "rates"), (6, "angular")]):
        n = f"rod_n{n_}_{corr}"
        C[n] = ("rod", os.path.join(EX, "rod_tension", "in.rod_tension"),
                dict(n=n_, len=10 * n_, corr=corr, av="standard", aseps=0.3),
                f"{n_} particles across, correction {corr}, artificial stress")
    for n_ in ([4] if quick else [4, 6]):
        C[f"rod_smd_n{n_}"] = ("rod", os.path.join(EX, "rod_tension", "in.rod_tension_smd"), dict(n=n_, len=10 * n_),
                               f"SMD smd/tlsph, {n_} particles across")
    if not quick:
        C["rod_n6_consistent_noas"] = ("rod", os.path.join(EX, "rod_tension", "in.rod_tension"),
                                       dict(n=6, len=60, corr="consistent", av="standard", aseps=0),
                                       "6 particles across, correction consistent, no artificial stress")
    for kind in ("p", "bar"):
        for corr in ("off", "rates", "consistent", "angular"):
            C[f"wave_{kind}_{corr}"] = ("waves", os.path.join(EX, "elastic_waves", "in.elastic_waves"),
                                        dict(kind=kind, corr=corr, n=4), f"{kind} wave, correction {corr}")
        C[f"wave_smd_{kind}"] = ("waves", os.path.join(EX, "elastic_waves", "in.elastic_waves_smd"),
                                 dict(kind=kind, n=4, corr="SMD smd/tlsph"), f"{kind} wave, SMD smd/tlsph")
    data = lmp_runner.washers_data()
    for corr, av, eps, label in (("rates", "switched", 0, "ssph: rates, switched viscosity (paper)"),
                                 ("consistent", "switched", 0, "ssph: consistent, switched viscosity"),
                                 ("off", "standard", 0.3, "ssph: off, standard viscosity, artificial stress"),
                                 ("consistent", "standard", 0.3,
                                  "ssph: consistent, standard viscosity, artificial stress"),
                                 ("angular", "switched", 0, "ssph: angular, switched viscosity"),
                                 ("angular", "standard", 0.3, "ssph: angular, standard viscosity, artificial stress")):
        n = f"washers_{corr}_{av}" + ("_as" if eps else "")
        C[n] = ("washers", os.path.join(EX, "rubber_rings_3d", "in.rubber_rings_3d"),
                dict(data=data, corr=corr, av=av, aseps=eps, tend=0.35 if quick else 0.7), label)
    C["washers_smd"] = ("washers", os.path.join(EX, "rubber_rings_3d", "in.rubber_rings_3d_smd"),
                        dict(data=data, tend=0.35 if quick else 0.7), "SMD smd/tlsph + smd/hertz (its example)")
    tsph = 0.01 if quick else 0.1
    for corr in ("rates", "consistent", "angular"):
        C[f"spheres_{corr}"] = ("spheres", os.path.join(EX, "plastic_spheres", "in.plastic_spheres"),
                                dict(corr=corr, tend=tsph), f"ssph: {corr}, switched viscosity")
    for corr in ("GRADIENT_CORRECTION", "NO_GRADIENT_CORRECTION"):
        C[f"spheres_smd_{corr.lower()}"] = ("spheres", os.path.join(EX, "plastic_spheres", "in.plastic_spheres_smd"),
                                            dict(corr=corr, tend=tsph), f"SMD smd/ulsph *{corr}")
    for corr in ("off", "rates", "consistent", "angular"):
        C[f"spin_{corr}"] = ("spin", os.path.join(EX, "rotating_body", "in.rotating_body"), dict(corr=corr),
                             f"ssph, correction {corr}")
    for model, label in (("ulsph_corr", "SMD smd/ulsph *GRADIENT_CORRECTION"),
                         ("ulsph_nocorr", "SMD smd/ulsph *NO_GRADIENT_CORRECTION"), ("tlsph", "SMD smd/tlsph")):
        C[f"spin_smd_{model}"] = ("spin", os.path.join(EX, "rotating_body", "in.rotating_body_smd"),
                                  dict(model=model), label)
    rock = os.path.join(EX, "triaxial", "rock.ssph")
    granular = os.path.join(top, "potentials", "granular.ssph")
    for file, mat, K, mu, rho0, pcs in ((rock, "rock", 1e9, 6e8, 1000.0, (0.0, 1e6, 6e6, 3e7)),
                                        (granular, "aluminium_bars", 7e5, 3.2308e5, 2650.0, (1e3, 1e4))):
        for pc in pcs:
            Yc = collins_yield(ssph_materials.material(file, mat), pc)
            C[f"triaxial_{mat}_{pc:g}"] = ("triaxial", os.path.join(EX, "triaxial", "in.triaxial"),
                                          dict(file=file, material=mat, pc=pc, K=K, mu=mu, rho0=rho0, Yc=Yc),
                                          f"{mat}, confined at {pc:g} Pa")
    dust = os.path.join(top, "potentials", "dust.ssph")
    for av, hfac, dt in (("standard", 1.3, 1e-3), ("switched", 1.3, 1e-3), ("switched", 1.3, 5e-4),
                         ("switched", 1.3, 2.5e-4), ("switched", 1.0, 1e-3), ("switched", 1.6, 1e-3),
                         ("standard", 1.6, 1e-3)):
        C[f"dust_{av}_h{hfac:g}_dt{dt:g}"] = ("dust", os.path.join(EX, "dust_compression", "in.dust_compression"),
                                              dict(file=dust, av=av, hfac=hfac, dt=dt),
                                              f"viscosity {av}, h = {hfac:g} dx, dt = {dt:g} s")
    # the basalt rod pulled apart (fracture weibull) at three strain rates and three resolutions
    for n in (4, 6, 8):
        # (faster, the step of 0.3 h/c_l takes the bar past its failure strain in a few steps)
        for vpull, strain in ((2.0, 0.002), (20.0, 0.003), (60.0, 0.004)):
            C[f"fracture_n{n}_v{vpull:g}"] = ("fracture", os.path.join(EX, "rod_fracture", "in.rod_fracture"),
                                              dict(n=n, vpull=vpull, strain=strain),
                                              f"{n} across, strain rate {2 * vpull / 0.04:g} /s")
    return C


def run_case(name, script, var, outdir, lmp):
    """the case through the run record of scripts/lmp_runner.py: (folder, record)"""
    d = os.path.join(outdir, name)
    # (MACHDYN prints to the screen: screen.out)
    return d, lmp_runner.execute(name, script, dict({"name": name}, **var), d, lmp=lmp, log="log.lammps",
                                 screen="screen.out")


def loop_stats(d):
    """steps, atoms and seconds of the run from its log"""
    secs, _, steps, atoms = lmp_runner.loop_time_of_log(os.path.join(d, "log.lammps"))
    return steps, atoms, secs


# ---------------------------------------------------------------- report

def plots(results, outdir, picdir, rel):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    made = {}

    def save(fig, ax, key, name, xlabel, ylabel, title):
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.set_title(title)
        ax.legend(fontsize=6)
        fig.tight_layout()
        fig.savefig(os.path.join(picdir, name), dpi=110)
        plt.close(fig)
        made[key] = rel + "/" + name
    # total energy (column 5 of every <name>.e.dat) against time, per group
    for group, title, xlabel, ylim in (("rings", "2D rubber rings: energy", "time", (0.5, 2.0)),
                                       ("washers", "rubber_rings_3d washers: energy", "time [ms]", (0.8, 1.5)),
                                       ("spheres", "plastic spheres: energy", "time [s]", (0.9, 1.1))):
        # (--match: the kept cases whose runs are no longer here stay out of the picture)
        members = [n for n in results if results[n]["group"] == group and
                   os.path.exists(os.path.join(outdir, n, n + ".e.dat"))]
        if not members:
            continue
        fig, ax = plt.subplots(figsize=(6.5, 4))
        for n in members:
            e = np.loadtxt(os.path.join(outdir, n, n + ".e.dat"))
            ax.plot(e[:, 0], e[:, 5] / e[0, 5], label=results[n]["label"])
        ax.set_ylim(*ylim)
        save(fig, ax, group, group + "_energy.png", xlabel, "total energy / initial (incl. heat, plastic work)",
             title)
    plates = [n for n in results if results[n]["group"] == "plate" and
              os.path.exists(os.path.join(outdir, n, n + ".tip.dat"))]
    if plates:
        fig, ax = plt.subplots(figsize=(6.5, 4))
        for n in plates:
            a = np.loadtxt(os.path.join(outdir, n, n + ".tip.dat"))
            amp = results[n]["amplitude"]
            ax.plot(a[:, 0], a[:, 1] / amp, label=results[n]["label"], lw=1)
        t = np.linspace(0, 0.6, 400)
        ax.plot(t, np.sin(2 * np.pi * t / PLATE_PERIOD), "k--", label=f"analytic period {PLATE_PERIOD:.4f} s")
        save(fig, ax, "plate", "plate_tip.png", "time [s]", "tip deflection / its maximum",
             "Oscillating plate (Gray et al. 2001)")
    tri = [n for n in results if results[n]["group"] == "triaxial"]
    if tri:
        fig, ax = plt.subplots(figsize=(6.5, 4))
        for mat, colour in (("rock", "C0"), ("aluminium_bars", "C1")):
            pts = [results[n] for n in tri if results[n]["material"] == mat]
            if not pts:
                continue
            k = ssph_materials.material(pts[0]["var"]["file"], mat)
            top_p = 1.1 * max(s["p"] for s in pts)
            p = np.logspace(np.log10(top_p) - 6, np.log10(top_p), 300)
            ax.plot(p / 1e6, [collins_yield(k, x) / 1e6 for x in p], "-", color=colour, lw=1,
                    label=f"{mat}: Y(p) of the formula")
            ax.plot([s["p"] / 1e6 for s in pts], [s["vonmises"] / 1e6 for s in pts], "o", color=colour,
                    label=f"{mat}: sqrt(3 J2) of the interior after the confined shear")
        ax.set_xscale("log")
        ax.set_yscale("log")
        save(fig, ax, "triaxial", "triaxial_yield.png", "pressure p [MPa]", "yield stress [MPa]",
             "Confined test of strength collins (Collins et al. 2004)")
    rods = [n for n in results if results[n]["group"] == "rod" and os.path.exists(os.path.join(outdir, n, n + ".ss.dat"))]
    if rods:
        fig, ax = plt.subplots(figsize=(6.5, 4))
        for n in rods:
            a = np.loadtxt(os.path.join(outdir, n, n + ".ss.dat"))
            ax.plot(100 * a[:, 4], -a[:, 3] / 1e6, lw=1, label=results[n]["label"])
        e = np.linspace(0, 1.2, 100)
        ax.plot(e, np.minimum(E_AL * e / 100, Y_AL) / 1e6, "k--", label="E eps, then Y")
        save(fig, ax, "rod", "rod_stress_strain.png", "nominal strain of the grips [%]",
             "grip force / initial area [MPa]", "Rod in tension, von Mises (radial return)")
    return made


def derived(r):
    """values of the findings that combine several cases (doc/templates/validation_findings.md)"""
    d = {}
    pct = report_template.FORMATS["pct"]
    plate = [n for n in r if n.startswith("plate_dx") and n.endswith("vf0.05")]
    if plate:
        d["plate_periods"] = ", ".join(f"{r[n]['label'].split(',')[0]}: {pct(r[n]['period_rel'])}" for n in plate)
        finest = [n for n in ("plate_dx0.001_vf0.05", "plate_dx0.002_vf0.05", "plate_dx0.004_vf0.05") if n in r][0]
        d["plate_within"] = "within" if abs(r[finest]["period_rel"]) < 0.05 else "outside"
    smd = [n for n in r if n.startswith("plate_smd")]
    d["plate_smd_periods"] = ", ".join(f"{r[n]['label'].split(', ')[1]}: {pct(r[n]['period_rel'])}" for n in smd) or None
    if "plate_dx0.002_vf0.05_noas" in r:
        d["plate_noas"] = "breaks" if r["plate_dx0.002_vf0.05_noas"]["broke"] else "swings"
    d["plate_eps"] = "; ".join(f"eps {r[n]['var']['aseps']}: " + ("breaks" if r[n]["broke"] else pct(r[n]["period_rel"]))
                               for n in r if n.startswith("plate_dx0.002_vf0.05_eps")) or None
    d["plate_small_amplitude"] = ", ".join(f"{r[n]['label'].split(',')[0]}: {pct(r[n]['period_rel'])}"
                                           for n in r if n.startswith("plate_dx") and n.endswith("vf0.01")) or None
    rods = [n for n in ("rod_n4_consistent", "rod_n6_consistent", "rod_n8_consistent") if n in r]
    slope = lambda n, k="E_grip", f="+.0f": f"{100 * (r[n][k] / E_AL - 1):{f}} %" if n in r else None  # noqa: E731
    d["Y_MPa"] = Y_AL / 1e6
    if rods:
        d["rod_plateaus"] = " / ".join(f"{r[n]['plateau_grip'] / 1e6:.0f}" for n in rods)
        d["rod_across"] = " / ".join(str(r[n]["var"]["n"]) for n in rods)
        d["rod_grip_slopes"] = " / ".join(slope(n) for n in rods)
        d["rod_particle_slopes"] = " / ".join(slope(n, "E_particles") for n in rods)
    d["rod_noas_slope"] = slope("rod_n6_consistent_noas")
    d["rod_rates_slope"] = slope("rod_n6_rates")
    d["rod_smd_slope"] = " / ".join(slope(n, f="+.1f") for n in ("rod_smd_n4", "rod_smd_n6") if n in r) or None
    ours_w = [n for n in r if n.startswith("washers_") and n != "washers_smd"]
    if ours_w:
        d["washers_best_drift"] = min((r[n]["energy_drift_max"] for n in ours_w), key=abs)
        d["washers_best_restitution"] = max(r[n]["restitution"] for n in ours_w)
    # speed and steps per scene: ours (the variant of the comparison) against SMD's
    pairs = [("rings_off_standard_as", "rings_smd"), ("plate_dx0.004_vf0.05", "plate_smd_dx0.004"),
             ("plate_dx0.002_vf0.05", "plate_smd_dx0.002"), ("rod_n4_consistent", "rod_smd_n4"),
             ("rod_n6_consistent", "rod_smd_n6"), ("wave_p_rates", "wave_smd_p"),
             ("wave_bar_consistent", "wave_smd_bar"), ("washers_consistent_standard_as", "washers_smd"),
             ("spin_rates", "spin_smd_tlsph")]
    pairs = [(a, b) for a, b in pairs if a in r and b in r]
    ratio_range = lambda v: report_template.FORMATS["range1"](v) if v else None  # noqa: E731
    d["speed_vs_tlsph"] = ratio_range([r[a]["pss"] / r[b]["pss"] for a, b in pairs])
    if "spheres_rates" in r:
        for key, n in (("speed_vs_ulsph_corr", "spheres_smd_gradient_correction"),
                       ("speed_vs_ulsph_nocorr", "spheres_smd_no_gradient_correction")):
            if n in r:
                d[key] = r["spheres_rates"]["pss"] / r[n]["pss"]
        pairs.append(("spheres_rates", "spheres_smd_gradient_correction"))
    d["smd_steps_ratio"] = ratio_range([r[b]["steps"] / r[a]["steps"] for a, b in pairs if b in r])
    return {k: v for k, v in d.items() if v is not None}


def fill(template, r, d):
    """the template's paragraphs filled with {case:key|format} (one case's value) and
    {name|format} (derived); those whose '<!-- if CASE ... -->' cases were not run are left out"""
    def lookup(ref):
        if ":" in ref:
            case, key = ref.split(":", 1)
            return report_template.nested(r.get(case), key)
        return d.get(ref)
    return report_template.paragraphs(template, lookup, have=lambda n: n in r)


def findings(r):
    """The summary at the top of the report: doc/templates/validation_findings.md filled from the results."""
    with open(os.path.join(top, "doc", "templates", "validation_findings.md")) as f:
        template = f.read()
    L = []
    for para in fill(template, r, derived(r)):
        L += [para, ""]
    return L


def body_pair_row(s, middle):
    """a row of the two-body tables (washers, spheres)"""
    return (f"| {s['label']} | {100 * s['energy_drift_end']:+.2f} % / {100 * s['energy_drift_max']:+.1f} % | "
            f"{middle} | {s['momentum_drift']:.1e} | {s['angmom_drift']:.1e} | {s['steps']} | "
            f"{s['pss']:.3g} | {s['secs']:.1f} |")


def picture_block(L, group, members, figs, rel, caption, ours, smd, table_title):
    """energy plot, ours beside SMD at the end, then every variant's last picture"""
    if group in figs:
        L += ["", f"![{group} energy]({figs[group]})"]
    L += ["", caption, "", "| ours | SMD |", "|---|---|",
          f"| ![ours]({rel}/{ours}.png) | ![SMD]({rel}/{smd}.png) |",
          "", f"| variant | {table_title} |", "|---|---|"]
    L += [f"| {s['label']} | ![{n}]({rel}/{n}.png) |" for n, s in members if s.get("picture")]
    L.append("")


FIGURES = {"rings": "rings_energy.png", "washers": "washers_energy.png", "spheres": "spheres_energy.png",
           "plate": "plate_tip.png", "rod": "rod_stress_strain.png", "triaxial": "triaxial_yield.png"}


def report(results, path, outdir, replot=True):
    picdir = report_template.data_folder(path)
    rel = os.path.relpath(picdir, os.path.dirname(os.path.abspath(path)))
    os.makedirs(picdir, exist_ok=True)
    if replot:
        figs = plots(results, outdir, picdir, rel)
    else:    # the plots of the last full run, kept in the report's data folder
        figs = {g: rel + "/" + f for g, f in FIGURES.items() if os.path.exists(os.path.join(picdir, f))}
    R = lambda g: [(n, s) for n, s in results.items() if s["group"] == g]  # noqa: E731
    L = ["# Validation: the standard solid-SPH tests, side by side with MACHDYN (SMD)", "",
         "Generated by `scripts/validation.py` (each scene an example of `examples/`, ours and SMD's, one core "
         "each; `scripts/validation.py --match REGEX` reruns a subset, deleting a case's folder under "
         "`runs/validation/` reruns it; `--report-only` rewrites this page from `data/validation/summary.json`). "
         "References: thin-plate theory and Gray, Monaghan & Swift (2001, CMAME 190, 6641) for the plate and the "
         "rings (after Swegle 1992 and Monaghan 2000, JCP 159, 290), the elastic wave speeds and E eps / Y of "
         "the materials in `potentials/` for the waves and the rod. Tolerances are stated "
         "per table. Reduced versions run in the test suite: `unittest/lammps/test_validation.cpp` "
         "(tensile lattice, rings, plate, rod, bar wave, energy bookkeeping), `unittest/mpi` (artificial "
         "stress on 2 ranks), `unittest/scripts/test_validation.py` (this script).", ""]
    L += findings(results)
    if R("rings"):
        L += ["## Colliding rubber rings (2D)", "",
              "Inner radius 3, outer 4, speeds +-0.059, rho = 1, K = 1, mu = 0.22, spacing "
              f"{results[R('rings')[0][0]]['var']['dx']}. Pass: the rings separate (relative velocity > 0) "
              "intact (one cluster each, cutoff 1.5 dx) and the total energy (kinetic + elastic + viscous heat "
              "- work of the artificial stress) stays within 2 %.", "",
              "| variant | separated | restitution | clusters (ring 1, 2) | energy drift end / max | "
              "heat / E0 | pass | particle-steps/s |", "|---|---|---|---|---|---|---|---|"]
        for n, s in R("rings"):
            ok = s["separated"] and s["intact"] and abs(s["energy_drift_max"]) < 0.02
            sep = "blew up" if s["blew_up"] else ("yes" if s["separated"] else "no")
            L.append(f"| {s['label']} | {sep} | {s['restitution']:.2f} | "
                     f"{s['clusters'][0]}, {s['clusters'][1]} | {100 * s['energy_drift_end']:+.2f} % / "
                     f"{100 * s['energy_drift_max']:+.1f} % | {s['heat_fraction']:.3f} | "
                     f"{'pass' if ok else 'FAIL'} | {s['pss']:.3g} |")
        picture_block(L, "rings", R("rings"), figs, rel,
                      "Side by side at the end (density, blue 0.95 .. red 1.05): ours (off, standard viscosity, "
                      "artificial stress) | SMD smd/tlsph", "rings_off_standard_as", "rings_smd", "last picture")
    if R("plate"):
        L += ["## Oscillating plate (Gray et al. 2001)", "",
              f"Analytic period (thin plate, small amplitude) {PLATE_PERIOD:.4f} s. Correction consistent, "
              "standard viscosity, artificial stress 0.3 (the plate's tension side is unstable otherwise). "
              "Tolerance: 5 % at the finest resolution.", "",
              "| run | period [s] | vs analytic | max tip deflection [m] | energy change (max) | particle-steps/s |",
              "|---|---|---|---|---|---|"]
        for n, s in R("plate"):
            per = ("broke at the clamp | - " if s["broke"] else
                   f"{s['period']:.4f} | {100 * s['period_rel']:+.1f} %")
            L.append(f"| {s['label']} | {per} | {s['amplitude']:.4f} | "
                     f"{100 * s['energy_drift_max']:.1f} % | {s['pss']:.3g} |")
        if "plate" in figs:
            L += ["", f"![plate tip]({figs['plate']})", ""]
    if R("rod"):
        L += ["## Rod in tension, elastic then plastic", "",
              f"Aluminium-like metal, E = {E_AL / 1e9:.0f} GPa, Y = {Y_AL / 1e6:.0f} MPa, rod 0.1 m long, "
              "pulled at both ends (strain rate 10 /s, quasi-static), fix ssph/vonmises form radial. "
              "Stress from the grip force over the area and as the mean of S_xx - p over the gauge "
              "section (middle fifth); strain from two marker planes of the gauge (the elastic slope) and "
              "from the grips (the plateau: nominal strain > 2 Y/E). Tolerance: 10 % on E, 3 % on the "
              "plateau.", "",
              "| run | E from grip force [GPa] | E from particle stress [GPa] | plateau, grip [MPa] | "
              "plateau, particles [MPa] | sqrt(3 J2) plateau [MPa] | gauge strain at end |",
              "|---|---|---|---|---|---|---|"]
        for n, s in R("rod"):
            L.append(f"| {s['label']} | {s['E_grip'] / 1e9:.1f} ({100 * (s['E_grip'] / E_AL - 1):+.0f} %) | "
                     f"{s['E_particles'] / 1e9:.1f} ({100 * (s['E_particles'] / E_AL - 1):+.0f} %) | "
                     f"{s['plateau_grip'] / 1e6:.0f} | {s['plateau_particles'] / 1e6:.0f} | "
                     f"{s['plateau_vm'] / 1e6:.0f} | {100 * s['strain_end']:.2f} % |")
        if "rod" in figs:
            L += ["", f"![rod]({figs['rod']})", ""]
    if R("waves"):
        L += ["## Wave speeds", "",
              f"P wave (periodic cross-section, uniaxial strain) c_L = {C_P:.1f} m/s; bar wave (free "
              f"lateral surfaces, 4 x 4 particles) c_0 = {C_BAR:.1f} m/s. Centroid of v_x^2 of the "
              "right-going half. Tolerance: 3 % (P), 5 % (bar).", "",
              "| wave | variant | speed [m/s] | reference [m/s] | difference |", "|---|---|---|---|---|"]
        for n, s in R("waves"):
            L.append(f"| {s['var']['kind']} | {s['var']['corr']} | {s['speed']:.1f} | {s['reference']:.1f} | "
                     f"{100 * s['rel']:+.2f} % |")
        L.append("")
    if R("washers"):
        L += ["## Side by side with SMD: MACHDYN's rubber_rings_3d washers", "",
              "The 960 particles of MACHDYN's example data file (read with atom_style smd by both), its "
              "material (E = 1 GPa, nu = 0.3, rho = 2000 kg/m^3, the second washer elastic-plastic with "
              "Y = 0.051 GPa; units GPa/mm/ms), +-100 mm/ms, to t = "
              f"{results[R('washers')[0][0]]['var']['tend']} ms. SMD: its own example (smd/tlsph, total "
              "Lagrangian, hourglass control, smd/hertz contact between the washers). Ours: pair ssph "
              "(updated Lagrangian; the washers interact through the SPH sums), h = 1.3 (V)^(1/3). "
              "Energy: kinetic + elastic + plastic work (+ heat - artificial work); SMD: kinetic + "
              "contact + internal.", "",
              "| variant | energy drift end / max | restitution | momentum drift (of one washer's) | "
              "ang. mom. change [kg mm^2/ms] | steps | particle-steps/s | wall [s] |",
              "|---|---|---|---|---|---|---|---|"]
        L += [body_pair_row(s, f"{s['restitution']:.2f}") for n, s in R("washers")]
        picture_block(L, "washers", R("washers"), figs, rel,
                      "Side by side at the end: ours (off, standard viscosity, artificial stress) | SMD. "
                      "Both squash the plastic washer (right) into a crescent; ours leaves "
                      "particle-scale density noise in the elastic washer, which SMD's keeps on its "
                      "lattice, and separates more slowly (our washers meet through their overlapping kernels, "
                      "support 3.5 mm).", "washers_off_standard_as", "washers_smd",
                      "last picture (density / 2000 kg/m^3, blue 0.9 .. red 1.1)")
    if R("spheres"):
        L += ["## Side by side with SMD: elastic-plastic spheres of the paper's size", "",
              "Two spheres of radius 1 m on the paper's lattice (fcc 0.1134 m, 23 028 particles), "
              "the paper's ice at phi = 1 without porosity (rho0 = 100, K = 6e5 Pa, mu = 3e5 Pa) with a "
              "von Mises yield stress of 1549 Pa, head-on at 2 x 10 m/s, kernel support 2.5 l0 for both, "
              f"to t = {results[R('spheres')[0][0]]['var']['tend']} s. Each code with its own adaptive "
              "step (ssph/adjust_dt 0.3, smd/adjust_dt 0.1) and viscosity (ours switched, SMD's Q1 = 1 "
              "on every approaching pair). One core; the other core was busy (ratios, not absolute "
              "speeds, carry over; bench/ssph_vs_smd has the clean ones).", "",
              "| variant | energy drift end / max | relative velocity [m/s] | momentum drift | "
              "ang. mom. change [kg m^2/s] | steps | particle-steps/s | wall [s] |",
              "|---|---|---|---|---|---|---|---|"]
        L += [body_pair_row(s, f"{s['vrel']:.2f}") for n, s in R("spheres")]
        picture_block(L, "spheres", R("spheres"), figs, rel,
                      "Side by side at the end: ours (rates) | SMD smd/ulsph *GRADIENT_CORRECTION",
                      "spheres_rates", "spheres_smd_gradient_correction",
                      "final picture (density, g/cm^3, blue 0.08 .. red 0.14)")
    if R("spin"):
        L += ["## Freely rotating body", "",
              "Elastic sphere of radius 0.5 m (the paper's ice at phi = 1), omega = 10 /s, one revolution.", "",
              "| variant | abs(dL_z) / L_z | KE change | steps | particle-steps/s |", "|---|---|---|---|---|"]
        for n, s in R("spin"):
            L.append(f"| {s['label']} | {s['dL']:.2e} | {100 * s['KE_change']:+.2f} % | {s['steps']} | "
                     f"{s['pss']:.3g} |")
        L.append("")
    if R("triaxial"):
        L += ["## A pressure-dependent strength in a confined (triaxial) test", "",
              "The strength of Collins, Melosh & Ivanov (2004, MAPS 39, 217) after Lundborg (1968) "
              "(`strength collins`, doc/pair_ssph.rst; `examples/triaxial`): a cube of 13^3 particles "
              "compressed isotropically to the confining pressure, then sheared at constant volume to twice "
              "its yield strain, the atoms moved, not integrated. Y(p) is the formula evaluated here from "
              "the material file (`scripts/analyses.py`), sqrt(3 J2) and p the means of the interior "
              "(2h from the free faces), radial return. Pass: |sqrt(3 J2)/Y(p) - 1| < 1e-9. The rock is a "
              "test material of round numbers (`examples/triaxial/rock.ssph`: Y0 = 1 MPa, mu_i = 1.5, "
              "Y_M = 10 MPa, mu_d = 0.6); the aluminium bars are the granular material of "
              "`potentials/granular.ssph` (Bui et al. 2008, damaged: Y = mu_d p).", "",
              "| material | confining p [Pa] | interior p [Pa] | sqrt(3 J2) [Pa] | Y(p) [Pa] | Y / Y_M | "
              "sqrt(3 J2)/Y(p) - 1 | spread over the interior | pass |", "|---|---|---|---|---|---|---|---|---|"]
        for n, s in R("triaxial"):
            L.append(f"| {s['material']} | {s['pc']:.3g} | {s['p']:.6g} | {s['vonmises']:.6g} | "
                     f"{s['yield_formula']:.6g} | {s['Y_over_YM']:.3f} | {s['rel']:.1e} | {s['spread']:.1e} | "
                     f"{'pass' if abs(s['rel']) < 1e-9 else 'FAIL'} |")
        L.append("")
        if "triaxial" in figs:
            L += [f"![triaxial]({figs['triaxial']})", ""]
    if R("dust"):
        L += ["## Porous silica dust: quasi-static compaction", "",
              "The porous dust of Geretshauser et al. (2010, A&A 513, A58) with the compressive strength "
              "of Guettler et al. (2009, ApJ 701, 130) (`eos geretshauser`, doc/pair_ssph.rst; "
              "`potentials/dust.ssph`; `examples/dust_compression`): a block of RBD dust (phi = 0.15, "
              "10 x 4 x 4 particles) between a fixed and a moving piston at 0.01 m/s, periodic laterally, "
              "compressed by 20 % of its length (phi_geo = M/(rho_s V) = 0.1875), then unloaded at 0.002 m/s. "
              "Sigma is evaluated here from the material file (`scripts/analyses.py`). Columns: the "
              "largest deviation of the block's mean pressure from Sigma(mean rho) while loading; the "
              "deviation from Sigma(phi_geo) at the end of the loading; the block's mean continuity "
              "density against M/V (largest while loading); the unloading slope dp/drho between 70 % and "
              "30 % of the maximum pressure against K(rho0')/rho0' of the mean rho0'.", "",
              "| variant | max abs(p/Sigma(rho) - 1) | p/Sigma(phi_geo) - 1 at the end | "
              "max abs(rho/rho_geo - 1) | unloading slope / (K/rho0') - 1 | loading steps |",
              "|---|---|---|---|---|---|"]
        for n, s in R("dust"):
            L.append(f"| {s['label']} | {100 * s['max_err_mean']:.2f} % | {100 * s['err_geo_end']:+.2f} % | "
                     f"{100 * s['max_rho_over_geo']:.2f} % | {100 * s['slope_rel']:+.2f} % | {s['load_steps']} |")
        L += ["", "Reading: with the viscosity on every approaching pair (`viscosity standard`, the "
              "example's choice) the block's mean pressure follows Sigma of its mean density within a "
              "percent, that density follows M/V within about a percent (the gaps at the pistons keep about "
              "their initial width), and the unloading runs along the elastic line of rho0'. The switched "
              "viscosity (the default) acts only where a pair approaches faster than the bulk sound speed, "
              "here the compaction speed sqrt(dSigma/drho) = 0.42-0.54 m/s, which no pair reaches in this "
              "slow scene: undamped, the block rings (its layers outrun the piston), its mean pressure "
              "leaves Sigma and its continuity density drifts above M/V -- less with more neighbours "
              "(h = 1.6 dx) and with smaller steps, while the layers stay planar and evenly spaced (a reading "
              "of the dumps); its unloading slopes are those of a ringing block. The paper's ice "
              "(examples/porous_compression: stiffer, faster waves) tracks M/V within 0.3 % with the "
              "switched viscosity (a reading of its committed log).", ""]
    if R("fracture"):
        L += ["## A basalt rod pulled apart: tensile fracture", "",
              "`examples/rod_fracture`: a basalt rod (`potentials/rock.ssph`, fracture weibull with the flaws "
              "m = 16, k = 1e61 m^-3 of Nakamura et al. 2007), 40 x 4 x 4 mm, pulled by its grips at a "
              "constant strain rate, at 4, 6 and 8 particles across. The failure stress is the peak of the "
              "gauge section's mean axial stress as the forces feel it; the homogeneous bar is the same "
              "gauge particles with their own flaws (drawn again from the atom IDs by scripts/analyses.py, "
              "the flaw counts checked against the run's) all at the bar's strain, without stress "
              "redistribution (doc/fracture.md): what the model gives where nothing localises. Cracks: "
              "lattice planes whose mean damage exceeds 0.9 at the end, a run of them counted once, at "
              "their position along the rod (0 .. 1).", "",
              "| case | strain rate [1/s] | failure stress [MPa] | its strain | homogeneous bar [MPa] | "
              "ratio | flaw counts differing | cracks | where | rod's mean D | released energy [J] |",
              "|---|---|---|---|---|---|---|---|---|---|---|"]
        for n, s in R("fracture"):
            L.append(f"| {s['label']} | {s['edot']:g} | {s['sigma_f'] / 1e6:.2f} | {s['eps_f']:.2e} | "
                     f"{s['sigma_hom'] / 1e6:.2f} | {s['ratio']:.3f} | {s['flaw_counts_differ']} | {s['cracks']} | "
                     f"{', '.join(f'{c:.2f}' for c in s['crack_at'])} | {s['D_rod']:.3f} | {s['fracture']:.3g} |")
        L += ["", "The rods at the end, coloured by damage (blue 0, white 0.5, red 1):", "",
              "| case | rod |", "|---|---|"]
        L += [f"| {s['label']} | ![{n}]({rel}/{n}.png) |" for n, s in R("fracture")]
        L.append("")
    with open(path, "w") as f:
        f.write("\n".join(L) + "\n")


# the run whose log and last picture each example keeps (full campaign only)
KEEP = {"rings_off_standard_as": ("rubber_rings_2d", "rubber_rings_2d"),
        "rings_smd": ("rubber_rings_2d", "rubber_rings_2d_smd"),
        "plate_dx0.002_vf0.05": ("oscillating_plate", "oscillating_plate"),
        "plate_smd_dx0.002": ("oscillating_plate", "oscillating_plate_smd"),
        "rod_smd_n6": ("rod_tension", "rod_tension_smd"),
        "wave_smd_bar": ("elastic_waves", "elastic_waves_smd"),
        "spin_smd_ulsph_corr": ("rotating_body", "rotating_body_smd"),
        "rod_n6_consistent": ("rod_tension", "rod_tension"),
        "wave_bar_consistent": ("elastic_waves", "elastic_waves"),
        "spin_rates": ("rotating_body", "rotating_body"),
        "washers_consistent_standard_as": ("rubber_rings_3d", "rubber_rings_3d"),
        "washers_smd": ("rubber_rings_3d", "rubber_rings_3d_smd"),
        "spheres_rates": ("plastic_spheres", "plastic_spheres"),
        "spheres_smd_gradient_correction": ("plastic_spheres", "plastic_spheres_smd")}


def keep_example_outputs(results, outdir):
    """the examples' logs and pictures, from this build's full runs"""
    for n, (folder, stem) in KEEP.items():
        if n not in results:
            continue
        dst = os.path.join(EX, folder)
        shutil.copyfile(os.path.join(outdir, n, "log.lammps"), os.path.join(dst, "log." + stem))
        if results[n]["picture"]:
            shutil.copyfile(results[n]["picture"], os.path.join(dst, stem + ".png"))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--only", default="rings,plate,rod,waves,spin,washers,spheres,triaxial,dust,fracture")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--match", help="run only the cases whose name matches this regular expression (the report "
                                    "keeps the other cases of the summary beside it)")
    ap.add_argument("--out", help="the runs' folder (default runs/validation[_quick]); the report goes beside it")
    ap.add_argument("--report", help="the report's path (default: beside --out, else doc/validation.md; "
                                     "--quick: beside the runs)")
    ap.add_argument("--lmp", default=lmp_runner.default_lmp())
    ap.add_argument("--report-only", action="store_true",
                    help="write the report from the summary.json beside it (no runs, plots kept)")
    a = ap.parse_args()
    outdir = os.path.abspath(a.out or os.path.join(top, "runs", "validation" + ("_quick" if a.quick else "")))
    rep = os.path.abspath(a.report or (os.path.join(outdir, "validation" + ("_quick" if a.quick else "") + ".md")
                                       if a.quick or a.out else os.path.join(top, "doc", "validation.md")))
    picdir = report_template.data_folder(rep)
    if a.report_only:
        with open(os.path.join(picdir, "summary.json")) as f:
            results = json.load(f)
        report(results, rep, None, replot=False)
        print("wrote", rep)
        return
    groups = a.only.split(",")
    known = sorted({c[0] for c in cases(a.quick).values()})
    if [g for g in groups if g not in known]:
        ap.error(f"--only {a.only}: unknown group (known: {', '.join(known)})")
    C = {n: c for n, c in cases(a.quick).items() if c[0] in groups and (not a.match or re.search(a.match, n))}
    if not C:
        ap.error(f"--match {a.match}: no case of {a.only} matches")
    results, failed = {}, {}
    for k, (n, (group, script, var, label)) in enumerate(C.items()):
        d, rec = run_case(n, script, var, outdir, a.lmp)
        how = "(cached) " if rec["cached"] else (f"(ran: {rec['why']}) " if rec["why"] != "no record of it" else "")
        if rec["status"] != "ok":
            failed[n] = rec["message"]
            print(f"[{k + 1}/{len(C)}] {n:34s} FAILED: {rec['message']} (see {d})", flush=True)
            continue
        if group == "rings":
            s = analyse_rings(d, n)
        elif group == "plate":
            s = analyse_plate(d, n)
        elif group == "rod":
            s = analyse_rod(d, n)
        elif group == "waves":
            s = analyse_wave(d, n, var["kind"])
        elif group == "washers":
            # p0: one washer's momentum, 0.00234108 kg x 100 mm/ms
            s = analyse_body_pair(d, n, 0.00234108 * 100.0, vcol=6)
            s["restitution"] = s["vrel"] / 200.0
        elif group == "spheres":
            # p0: one sphere's momentum, 11514 particles x 100 a^3/4 x 10 m/s
            s = analyse_body_pair(d, n, 11514 * 100.0 * 0.1134 ** 3 / 4.0 * 10.0, vcol=8)
            s["restitution"] = s["vrel"] / 20.0
        elif group == "triaxial":
            s = analyse_triaxial(d, n, var)
        elif group == "dust":
            s = analyse_dust(d, var)
        elif group == "fracture":
            s = analyse_rod_fracture(d, n, var)
        else:
            s = analyse_spin(d, n)
        steps, atoms, secs = loop_stats(d)
        s.update(group=group, label=label, var=var, steps=steps, secs=secs,
                 pss=steps * atoms / secs if secs else float("nan"))
        pngs = sorted(glob.glob(os.path.join(d, n + ".*.png")))
        final = os.path.join(d, n + ".final.png")
        s["picture"] = final if os.path.exists(final) else (pngs[-1] if pngs else "")
        results[n] = s
        print(f"[{k + 1}/{len(C)}] {n:34s} {how}{0.0 if rec['cached'] else rec['wall']:.0f} s", flush=True)
    os.makedirs(picdir, exist_ok=True)
    # --match: the summary's other cases stay as they were
    kept = os.path.join(picdir, "summary.json")
    if a.match and os.path.exists(kept):
        with open(kept) as f:
            old = json.load(f)
        results = dict({n: s for n, s in old.items() if n not in C}, **results)
        order = list(cases(a.quick))
        results = {n: results[n] for n in sorted(results, key=lambda n: order.index(n) if n in order else 10 ** 6)}
    for n, s in results.items():
        if s["picture"] and n in C and os.path.exists(s["picture"]):
            shutil.copyfile(s["picture"], os.path.join(picdir, n + ".png"))
    with open(kept, "w") as f:
        json.dump(results, f, indent=1)
    report(results, rep, outdir)
    # the examples keep the logs and pictures of this build's full campaign
    if not a.quick and not a.out and not a.match and a.lmp == lmp_runner.default_lmp():
        keep_example_outputs(results, outdir)
    print("wrote", rep)
    if failed:
        sys.exit(f"{len(failed)} case(s) failed: {', '.join(failed)}")


if __name__ == "__main__":
    main()
