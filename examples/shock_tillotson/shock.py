#!/usr/bin/python3
# SPDX-License-Identifier: GPL-2.0-only
"""The planar shock of in.shock_tillotson against the Hugoniot and the release isentrope of
Tillotson's EOS (its compressed form; Tillotson 1962, Benz & Asphaug 1999 basalt), computed here
from the EOS alone.

    shock.py [shock.dump] [--dx 0.001] [--ny 3] [--n 240] [--alpha0 1] [--json FILE] [--png FILE]

The shocked state: over the frames while the front crosses the middle half of the column, the
front's track (where vx passes up/2) gives U_s, the plateau (from 15 layers behind the piston's
face to 15 layers behind the front) its particle speed u_p, SPH density, pressure and specific
internal energy.  The Hugoniot at that u_p: rho with p = p_EOS(rho, e_H), e_H = p (1/rho0 -
1/rho)/2 and u_p^2 = p (1/rho0 - 1/rho) (mass, momentum and energy across the front from rest at
rho0, e = 0), U_s = p/(rho0 u_p).  The release: the free end's speed once the shock has left it
(10 layers below the 2 of the free face, after the release has run 40 layers back), against u_p + the Riemann
integral of c/rho along the isentrope de = p drho/rho^2 from the Hugoniot state down to p = 0.
"""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                                "scripts"))
import lmp_runner  # noqa: E402

# basalt (Benz & Asphaug 1999): rho0, A, B, E0, E_iv, a, b (potentials/rock.ssph, basalt_tillotson_fluid)
RHO0, A, B, E0, EIV, TA, TB = 2700.0, 2.67e10, 2.67e10, 4.87e8, 4.72e6, 0.5, 1.5


def pressure(rho, e):
    """Tillotson's compressed form (and the cold expanded states e <= E_iv, the same form)"""
    eta = rho / RHO0
    mu = eta - 1.0
    w = e / (E0 * eta * eta) + 1.0
    return (TA + TB / w) * rho * e + A * mu + B * mu * mu


def sound_speed(rho, e):
    """c^2 = dp/drho|_e + p/rho^2 dp/de|_rho, by central differences"""
    hr, he = 1e-6 * rho, 1e-6 * max(e, 1.0)
    dr = (pressure(rho + hr, e) - pressure(rho - hr, e)) / (2 * hr)
    de = (pressure(rho, e + he) - pressure(rho, e - he)) / (2 * he)
    return np.sqrt(dr + pressure(rho, e) / rho ** 2 * de)


def hugoniot(up, alpha0=1.0):
    """the Hugoniot state of particle speed up from rest at rho_a = rho0/alpha0 (P-alpha matter of
    distension alpha0 behind a shock above its full-compaction pressure: the matrix's EOS there):
    rho, p, e, U_s.  Mass and energy fix p = up^2/(1/rho_a - 1/rho) and e = up^2/2; the EOS then
    fixes rho, by bisection of p_EOS(rho, e) - p (negative just above rho_a, positive at 2 rho0).
    (From the porous state the Hugoniot lies at the matrix's limiting compression, where a
    solution for p at a given rho contracts too slowly to find.)"""
    rho_a, e = RHO0 / alpha0, 0.5 * up * up

    def f(rho):
        return pressure(rho, e) - up * up / (1.0 / rho_a - 1.0 / rho)
    lo, hi = rho_a * (1 + 1e-12), 2.0 * RHO0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if f(mid) < 0.0:
            lo = mid
        else:
            hi = mid
    rho = 0.5 * (lo + hi)
    p = up * up / (1.0 / rho_a - 1.0 / rho)
    return rho, p, e, p / (rho_a * up)


def release(rho, e, steps=20000):
    """from (rho, e) along the isentrope de = p drho/rho^2 (RK4 in rho) down to p = 0: the Riemann
    integral of c/rho drho (the speed the release adds) and the density and e there"""
    def f(r, ee):
        return pressure(r, ee) / r ** 2
    # the density of p = 0 on the isentrope: march (steps of rho0/steps) until the pressure
    # changes sign, at most down to rho0/2
    hr = -RHO0 / steps
    r, ee, u = rho, e, 0.0
    reached = False
    while r + hr > 0.5 * RHO0:
        k1 = f(r, ee)
        k2 = f(r + hr / 2, ee + hr / 2 * k1)
        k3 = f(r + hr / 2, ee + hr / 2 * k2)
        k4 = f(r + hr, ee + hr * k3)
        c0, cm, c1 = sound_speed(r, ee) / r, sound_speed(r + hr / 2, ee + hr / 2 * k2) / (r + hr / 2), None
        ee_next = ee + hr / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        c1 = sound_speed(r + hr, ee_next) / (r + hr)
        p0, p1 = pressure(r, ee), pressure(r + hr, ee_next)
        frac = 1.0 if p1 > 0.0 else p0 / (p0 - p1)    # (the last step to p = 0 only)
        u += -hr * frac * (c0 + 4 * cm + c1) / 6
        if p1 <= 0.0:
            r, ee = r + frac * hr, ee + frac * (ee_next - ee)
            reached = True
            break
        r, ee = r + hr, ee_next
    if not reached:
        sys.exit(f"shock.py: the release isentrope from rho {rho:.6g} does not reach p = 0 above rho0/2")
    if ee > EIV:
        sys.exit(f"shock.py: the released state (e = {ee:.6g} J/kg) is beyond E_iv: not the compressed form")
    return u, r, ee


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dump", nargs="?", default="shock.dump")
    ap.add_argument("--dx", type=float, default=0.001)
    ap.add_argument("--ny", type=int, default=3)
    ap.add_argument("--n", type=int, default=240)
    ap.add_argument("--alpha0", type=float, default=1.0,
                    help="the target's distension (basalt_porous: 2; the Hugoniot of its compacted state)")
    ap.add_argument("--json", help="write the results to this file")
    ap.add_argument("--png", help="draw the profiles of a mid and of the last frame to this file")
    a = ap.parse_args()
    per_layer = a.ny * a.ny
    F = lmp_runner.dump_frames(a.dump)
    col = {c: k for k, c in enumerate(F[0][2])}
    need = ["id", "x", "vx", "c_s[1]", "c_s[2]", "c_s[3]"]
    if any(c not in col for c in need) or F[0][1] is None:
        sys.exit(f"shock.py: the dump needs the columns {need} and the time (in.shock_tillotson's dump)")
    length = a.n * a.dx
    rows, up_est = [], None
    track, free = [], []
    for step, t, _, d in F:
        d = d[np.argsort(d[:, col["id"]])]          # (ids in layer order: the column's atoms row by row)
        x, vx = d[:, col["x"]], d[:, col["vx"]]
        order = np.argsort(x)
        x, vx, d = x[order], vx[order], d[order]
        if up_est is None or vx.max() > up_est:
            up_est = max(up_est or 0.0, np.median(vx[: 10 * per_layer]))
        moving = np.where(vx > 0.5 * up_est)[0]
        if len(moving) == 0:
            continue
        k = moving.max()
        xf = x[k]
        if xf < 0.25 * length or xf > 0.75 * length:
            if xf >= length - 2 * a.dx:    # (the released matter: 10 layers below the 2 of the free face)
                free.append((t, np.mean(vx[-12 * per_layer:-2 * per_layer])))
            continue
        kf = k // per_layer
        sel = np.arange(15 * per_layer, (kf - 15) * per_layer)
        track.append((t, xf))
        rows.append((np.mean(vx[sel]), np.mean(d[sel, col["c_s[1]"]]), np.mean(d[sel, col["c_s[2]"]]),
                     np.mean(d[sel, col["c_s[3]"]])))
    track, rows = np.array(track), np.array(rows)
    Us = np.polyfit(track[:, 0], track[:, 1], 1)[0]
    up, rho, p, e = rows.mean(axis=0)
    rho_h, p_h, e_h, us_h = hugoniot(up, a.alpha0)
    # the free end: once the release has run back 40 layers (its head at about U_s): the frames' mean
    t_break = length / Us
    late = [v for t, v in free if t > t_break + 40 * a.dx / Us]
    u_fs = float(np.mean(late)) if late else float("nan")
    u_r, rho_r, e_r = release(rho_h, e_h)
    res = dict(up=up, Us=Us, rho=rho, p=p, e=e, Us_h=us_h, rho_h=rho_h, p_h=p_h, e_h=e_h, u_fs=u_fs,
               u_fs_h=up + u_r, rho_release=rho_r, e_release=e_r, frames=len(rows), release_frames=len(late))
    for k in ("Us", "rho", "p", "e"):
        res[k + "_ratio"] = res[k] / res[k + "_h"]
    res["u_fs_ratio"] = u_fs / res["u_fs_h"]
    print(f"plateau: u_p = {up:.2f} m/s; front U_s = {Us:.1f} m/s (Hugoniot {us_h:.1f}: {res['Us_ratio']:.4f})")
    print(f"  rho = {rho:.2f} kg/m^3 (Hugoniot {rho_h:.2f}: {res['rho_ratio']:.4f}), p = {p / 1e9:.4f} GPa "
          f"(Hugoniot {p_h / 1e9:.4f}: {res['p_ratio']:.4f}), e = {e:.5g} J/kg (Hugoniot u_p^2/2 = {e_h:.5g}: "
          f"{res['e_ratio']:.4f})")
    print(f"release: free end at {u_fs:.2f} m/s (u_p + the Riemann integral {up + u_r:.2f}: {res['u_fs_ratio']:.4f}; "
          f"released at p = 0 to rho {rho_r:.2f} kg/m^3, e {e_r:.5g} J/kg)")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(res, f, indent=1)
    if a.png:
        picture(F, col, res, length, a.png)


def picture(F, col, res, length, png):
    """p/p_H, rho/rho_H, e/e_H and vx/u_p along the target: the frame where the front is nearest the
    middle, and the last (the release from the free end)"""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, 2, figsize=(11, 4), sharey=True)
    mid = min(F, key=lambda f: abs(f[3][np.argmax(np.where(f[3][:, col["vx"]] > 0.5 * res["up"],
                                                             f[3][:, col["x"]], -1.0)), col["x"]] - 0.5 * length))
    for ax, (step, t, _, d) in zip(axes, (mid, F[-1])):
        d = d[np.argsort(d[:, col["x"]])]
        x = d[:, col["x"]] * 1e3
        ax.plot(x, d[:, col["c_s[2]"]] / res["p_h"], label="p / p_H")
        ax.plot(x, d[:, col["c_s[1]"]] / res["rho_h"], label="rho / rho_H")
        ax.plot(x, d[:, col["c_s[3]"]] / res["e_h"], label="e / e_H")
        ax.plot(x, d[:, col["vx"]] / res["up"], label="v_x / u_p")
        ax.axhline(1.0, color="grey", lw=0.5)
        ax.axhline(res["u_fs_h"] / res["up"], color="grey", lw=0.5, ls="--")
        ax.set_xlabel("x [mm]")
        ax.set_title(f"t = {t * 1e6:.1f} us")
    axes[0].set_ylabel("over the Hugoniot state of u_p = %.0f m/s" % res["up"])
    axes[0].legend(loc="lower left")
    axes[1].text(0.02, 0.95, "dashed: free face of the release isentrope", transform=axes[1].transAxes, va="top")
    fig.tight_layout()
    fig.savefig(png, dpi=90)


if __name__ == "__main__":
    main()
