#!/usr/bin/env python3
"""Speed of pair ssph against smd/ulsph on the same scene, one rank.

Runs the variants alternately (ABAB...) so that machine noise hits all of
them alike, and reports the median particle-steps per second of each and
the ratio to smd/ulsph with *GRADIENT_CORRECTION.

    bench/ssph_vs_smd/run.py [--repeats 5] [--steps 300] [--lmp build/lmp-ssph]
"""
import argparse
import os
import statistics
import sys

here = os.path.dirname(os.path.abspath(__file__))
top = os.path.dirname(os.path.dirname(here))
sys.path.insert(0, os.path.join(top, "scripts"))
import lmp_runner  # noqa: E402

VARIANTS = [
    ("ssph rates (paper)", "in.ssph", {"corr": "rates"}),
    ("ssph consistent", "in.ssph", {"corr": "consistent"}),
    ("ssph angular", "in.ssph", {"corr": "angular"}),
    ("ssph off", "in.ssph", {"corr": "off"}),
    ("smd/ulsph GRADIENT_CORRECTION", "in.smd", {"corr": "GRADIENT_CORRECTION"}),
    ("smd/ulsph NO_GRADIENT_CORRECTION", "in.smd", {"corr": "NO_GRADIENT_CORRECTION"}),
]
BASE = "smd/ulsph GRADIENT_CORRECTION"


def run_once(lmp, script, variables, steps, scale):
    v = {"nsteps": steps}
    if scale:
        v.update(a=0.1134 * scale, R=1.0)
    v.update(variables)
    out = lmp_runner.run(script, v, cwd=here, lmp=lmp, log="none", screen=None, capture=True)
    if out.returncode != 0:
        sys.exit(f"{script} {variables} failed:\n{out.stdout[-2000:]}\n{out.stderr[-2000:]}")
    _, _, nstep, natoms = lmp_runner.loop_time(out.stdout)
    return lmp_runner.particle_steps_per_second(out.stdout), natoms


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--repeats", type=int, default=5)
    p.add_argument("--steps", type=int, default=300)
    p.add_argument("--scale", type=float, default=0.0, help="lattice constant factor (0 = the paper's)")
    p.add_argument("--lmp", default=lmp_runner.default_lmp())
    a = p.parse_args()
    rates = {name: [] for name, _, _ in VARIANTS}
    natoms = None
    for r in range(a.repeats):
        for name, script, var in VARIANTS:
            speed, natoms = run_once(a.lmp, script, var, a.steps, a.scale)
            rates[name].append(speed)
            print(f"  repeat {r + 1}/{a.repeats} {name:34s} {speed:10.4g} particle-steps/s", flush=True)
    base = statistics.median(rates[BASE])
    print(f"\n{natoms} particles, {a.steps} steps, 1 rank, {a.repeats} alternating repeats (medians)")
    print(f"{'variant':36s} {'particle-steps/s':>17s} {'vs ' + BASE:>34s}")
    for name, _, _ in VARIANTS:
        med = statistics.median(rates[name])
        print(f"{name:36s} {med:17.4g} {med / base:34.2f}")


if __name__ == "__main__":
    main()
