#!/usr/bin/python3
# SPDX-License-Identifier: GPL-2.0-only
"""Runs the examples and refreshes their committed logs and pictures.

    scripts/examples.py [--out runs/examples] [--only elastic_collision,...] [--smd] [--commit-outputs]

Each example runs with its defaults in a folder of its own, <out>/<example>/
(LAMMPS writes its outputs where it runs), through the one runner
(scripts/lmp_runner.py: a run is redone only when its input, materials or the
plugin change).  --commit-outputs copies each run's log and chosen pictures
into examples/<example>/ under names no example writes (log.<input>,
<input>[.<step>].png), and the porous block's p(rho) picture into doc/.
--smd runs the SMD counterparts (in.*_smd) too.
"""
import argparse
import glob
import os
import shutil
import subprocess
import sys

import lmp_runner

TOP = lmp_runner.TOP
EX = os.path.join(TOP, "examples")


# input -> (variables, pictures: committed name -> the run's file (glob; its last match))
EXAMPLES = {
    "elastic_collision/in.elastic_collision": ({}, {
        "elastic_collision.00000.png": "collision.00000.png",
        "elastic_collision.00100.png": "collision.00100.png",
        "elastic_collision.02000.png": "collision.02000.png"}),
    "porous_compression/in.porous_compression": ({}, {}),
    "dust_compression/in.dust_compression": ({}, {"dust_compression.png": "dust_compression.png"}),
    "ball_wall/in.ball_wall": ({}, {"ball_wall.png": "ball.final.png"}),
    "compaction_front/in.compaction_front": ({}, {}),
    "oscillating_plate/in.oscillating_plate": ({}, {"oscillating_plate.png": "plate.*.png"}),
    "oscillating_plate/in.oscillating_plate_smd": ({}, {"oscillating_plate_smd.png": "plate_smd.*.png"}),
    "rod_tension/in.rod_tension": ({}, {"rod_tension.png": "rod.*.png"}),
    "rod_fracture/in.rod_fracture": ({}, {"rod_fracture.png": "rod_fracture.final.png"}),
    "rod_tension/in.rod_tension_smd": ({}, {}),
    "elastic_waves/in.elastic_waves": ({}, {}),
    "elastic_waves/in.elastic_waves_smd": ({}, {}),
    "rotating_body/in.rotating_body": ({}, {}),
    "rotating_body/in.rotating_body_smd": ({}, {}),
    "plastic_spheres/in.plastic_spheres": ({}, {"plastic_spheres.png": "spheres.final.png"}),
    "plastic_spheres/in.plastic_spheres_smd": ({}, {"plastic_spheres_smd.png": "spheres_smd.final.png"}),
    "rubber_rings_2d/in.rubber_rings_2d": ({}, {"rubber_rings_2d.png": "rings.*.png"}),
    "rubber_rings_2d/in.rubber_rings_2d_smd": ({}, {"rubber_rings_2d_smd.png": "rings_smd.*.png"}),
    "rubber_rings_3d/in.rubber_rings_3d": ({"data": lmp_runner.washers_data}, {"rubber_rings_3d.png": "washers.final.png"}),
    "rubber_rings_3d/in.rubber_rings_3d_smd": ({"data": lmp_runner.washers_data},
                                               {"rubber_rings_3d_smd.png": "washers_smd.final.png"}),
}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", default=os.path.join(TOP, "runs", "examples"))
    ap.add_argument("--only", help="comma-separated example folders or inputs")
    ap.add_argument("--smd", action="store_true", help="the SMD counterparts too")
    ap.add_argument("--commit-outputs", action="store_true",
                    help="copy logs and pictures into examples/ (and data/examples/porous_compression.png)")
    a = ap.parse_args()
    only = set(a.only.split(",")) if a.only else None
    if only:
        unknown = only - {p.split("/")[0] for p in EXAMPLES} - {os.path.basename(p) for p in EXAMPLES}
        if unknown:
            ap.error("no example " + ", ".join(sorted(unknown)))
    failed = 0
    for path, (variables, pictures) in EXAMPLES.items():
        folder, script = path.split("/")
        if only and folder not in only and script not in only:
            continue
        if script.endswith("_smd") and not a.smd:
            continue
        var = {k: (v() if callable(v) else v) for k, v in variables.items()}
        run = os.path.join(a.out, folder + ("_smd" if script.endswith("_smd") else ""))
        rec = lmp_runner.execute(script, os.path.join(EX, path), var, run)
        state = "cached" if rec.get("cached") else f"{rec['wall']:.0f} s"
        print(f"{path}: {rec['status']} ({state}){'' if rec['status'] == 'ok' else ': ' + rec['message']}")
        if rec["status"] != "ok":
            failed += 1
            continue
        if folder in ("porous_compression", "dust_compression"):
            subprocess.run([sys.executable, os.path.join(EX, folder, "plot.py")], cwd=run, check=True)
        if not a.commit_outputs:
            continue
        shutil.copyfile(os.path.join(run, "log.lammps"), os.path.join(EX, folder, "log." + script[3:]))
        for name, pattern in pictures.items():
            found = sorted(glob.glob(os.path.join(run, pattern)))
            if not found:
                print(f"  {path}: no {pattern} in {run}")
                failed += 1
                continue
            shutil.copyfile(found[-1], os.path.join(EX, folder, name))
        if folder == "porous_compression":
            shutil.copyfile(os.path.join(run, "porous_compression.png"),
                            os.path.join(TOP, "data", "examples", "porous_compression.png"))
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
