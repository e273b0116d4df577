#!/usr/bin/python3
# SPDX-License-Identifier: GPL-2.0-only
"""The energy error of bodies that meet and part, at several fixed steps.

    scripts/energy_order.py [--mode angular] [--scene elastic|porous|porous_benz|plastic|fluid|
                             tillotson|tillotson_plastic|elastic10|palpha]
                            [--viscosity off|standard|switched] [--tend T] [--tout S]
                            [--jitter M] [--out DIR] DT [DT ...]

runs scripts/energy_order.in once per step DT (two at a time, one rank each)
and prints, over the impact energy, the error of fix ssph's conserved total
every --tout seconds and the largest |error| over [0, t], each with its
ratio between successive steps (second order: 4 per halving).  The tables of
doc/schemes.md ("The energy over a step", "Free surfaces and the pressure")
come from it; the unittests EnergyOrder.* and WholeStress.* assert them."""
import argparse
import concurrent.futures
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lmp_runner  # noqa: E402

TOP = lmp_runner.TOP
SCENES = {    # material file, material, lattice constant, speed, yield
    "elastic": ("elastic.ssph", "ice_elastic", 0.15, 5.0, 0),
    "porous": ("ice.ssph", "ice", 0.2235, 10.0, 2),
    "porous_benz": ("ice.ssph", "ice", 0.2235, 10.0, 1),
    "plastic": ("ice.ssph", "ice_plastic", 0.2235, 10.0, 1),
    "fluid": ("elastic.ssph", "ice_fluid", 0.15, 5.0, 0),
    "tillotson": ("elastic.ssph", "ice_elastic_tillotson", 0.15, 10.0, 0),
    "tillotson_plastic": ("elastic.ssph", "ice_plastic_tillotson", 0.15, 10.0, 1),
    "elastic10": ("elastic.ssph", "ice_elastic", 0.15, 10.0, 0),
    "palpha": ("elastic.ssph", "ice_porous_palpha", 0.15, 10.0, 0),
}


def error_series(args, dt, out):
    """time -> relative energy error of one run"""
    f, mat, a, vx, y = SCENES[args.scene]
    var = dict(mode=args.mode, file=os.path.join(TOP, "potentials", f), mat=mat, dt=dt, tend=args.tend,
               tout=args.tout, a=a, vx=vx, **{"yield": y}, jitter=args.jitter, viscosity=args.viscosity,
               scenes=os.path.join(TOP, "unittest", "scenes"))
    log = os.path.join(out, f"{args.scene}.{args.mode}.{dt}.log")
    lmp_runner.run(os.path.join(TOP, "scripts", "energy_order.in"), var, cwd=out, log=log)
    blocks = lmp_runner.thermo(open(log).read())
    rows = [b for b in blocks if "v_rel" in b]
    if not rows:
        return {}
    b = rows[-1]
    return {round(t, 9): e for t, e in zip(b["Time"], b["v_rel"])}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dt", nargs="+")
    ap.add_argument("--mode", default="angular")
    ap.add_argument("--scene", default="elastic", choices=sorted(SCENES))
    ap.add_argument("--tend", type=float, default=0.8)
    ap.add_argument("--tout", type=float, default=0.02)
    ap.add_argument("--jitter", type=float, default=0.0)
    ap.add_argument("--viscosity", default="off", choices=["off", "standard", "switched"])
    ap.add_argument("--out", help="the runs' folder (default: a temporary one)")
    args = ap.parse_args()
    out = args.out or tempfile.mkdtemp(prefix="ssph_energy_order.")
    os.makedirs(out, exist_ok=True)
    with concurrent.futures.ThreadPoolExecutor(2) as ex:
        res = dict(zip(args.dt, ex.map(lambda d: error_series(args, d, out), args.dt)))
    ends = {d: max(r) if r else 0.0 for d, r in res.items()}
    print(f"{args.scene}, correction {args.mode}, viscosity {args.viscosity}, jitter {args.jitter:g} m; runs in {out}")
    for d in args.dt:
        if ends[d] < args.tend - 1e-9:
            print(f"  dt {d}: the run stopped at t = {ends[d]:g} s (its log says why)")
    times = sorted(set.intersection(*[set(r) for r in res.values()])) if all(res.values()) else []
    ratio = lambda v: " ".join(f"{v[k] / v[k + 1]:7.2f}" if v[k + 1] else "      -" for k in range(len(v) - 1))
    print("t (s)   " + " ".join(f"{d:>10s}" for d in args.dt) + "   per halving")
    for t in times[1:]:
        v = [res[d][t] for d in args.dt]
        print(f"{t:<7g} " + " ".join(f"{x:+10.3e}" for x in v) + "   " + ratio(v))
    print("largest |error| over [0, t]:")
    for t in times[1:]:
        v = [max(abs(res[d][s]) for s in times if s <= t) for d in args.dt]
        print(f"{t:<7g} " + " ".join(f"{x:10.3e}" for x in v) + "   " + ratio(v))


if __name__ == "__main__":
    main()
