#!/usr/bin/python3
# SPDX-License-Identifier: GPL-2.0-only
"""The compaction front of in.compaction_front: U_s from the front's track, the jump conditions
across it (precursor state ahead, plateau behind), the plateau's axial stress against the momentum
flux, and its SPH density against the density of its layer spacing.

    front.py [front.dump] [--up 10] [--dx 0.02] [--ny 4] [--dt 2e-5] [--ramp 0.005] [--alpha 1]
             [--json FILE]

The axial stress that momentum conservation fixes behind a steady front is the whole one: the
state stress p - S_xx and, where the plateau still moves a little, the artificial viscosity's
share.  That share is computed here from the dump as the pair virial of Monaghan's term
(Monaghan 1983; alpha of the material file, beta 0, eta^2 = 0.01, the pair means of c and rho, as
pair_style ssph has them): P_visc,i = (rho_i / 2) sum_j m_j Pi_ij (x_j - x_i)_x dW_ij/dx_i.
"""
import argparse
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                                "scripts"))
import lmp_runner  # noqa: E402


def dw_dr(r, h):
    """Radial derivative of the cubic B-spline in 3D (Monaghan & Lattanzio 1985), support 2h."""
    q, s = r / h, 1.0 / (np.pi * h ** 4)
    return np.where(q < 1.0, s * (-3.0 * q + 2.25 * q * q), np.where(q < 2.0, -0.75 * s * (2.0 - q) ** 2, 0.0))


def viscous_stress(d, sel, h, m, period, alpha):
    """Axial stress of the artificial viscosity at the atoms sel of the frame d (columns x y z vx vy
    vz rho cs), with the periodic images in y and z."""
    x, v, rho, cs = d[:, 0:3], d[:, 3:6], d[:, 6], d[:, 7]
    out = np.zeros(len(sel))
    for n, i in enumerate(sel):
        near = np.where(np.abs(x[:, 0] - x[i, 0]) < 2.0 * h)[0]
        for oy in (-period, 0.0, period):
            for oz in (-period, 0.0, period):
                dd = x[near] + np.array([0.0, oy, oz]) - x[i]        # x_j - x_i
                r2 = np.sum(dd * dd, axis=1)
                ok = (r2 > 0.0) & (r2 < 4.0 * h * h)
                j, dd, r2 = near[ok], dd[ok], r2[ok]
                r = np.sqrt(r2)
                vdotx = np.sum((v[i] - v[j]) * -dd, axis=1)         # v_ij . x_ij
                mu = h * np.minimum(vdotx, 0.0) / (r2 + 0.01 * h * h)
                pi = -alpha * 0.5 * (cs[i] + cs[j]) * mu / (0.5 * (rho[i] + rho[j]))
                dwdx = dw_dr(r, h) * -dd[:, 0] / r                    # dW_ij/dx_i
                out[n] += np.sum(m * pi * dd[:, 0] * dwdx)
    return 0.5 * rho[sel] * out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("dump", nargs="?", default="front.dump")
    ap.add_argument("--up", type=float, default=10.0)
    ap.add_argument("--dx", type=float, default=0.02)
    ap.add_argument("--ny", type=int, default=4)
    ap.add_argument("--dt", type=float, default=2e-5)
    ap.add_argument("--ramp", type=float, default=0.005)
    ap.add_argument("--alpha", type=float, default=1.0, help="av_alpha of the material (0: viscosity off)")
    ap.add_argument("--window", type=int, nargs=2, default=(6, 0), metavar=("NEAR", "FAR"),
                    help="the plateau: layers NEAR..FAR behind the front (FAR 0: up to 5 layers from the piston)")
    ap.add_argument("--json", help="write the results to this file")
    a = ap.parse_args()
    h, rho0, per_layer = 1.3 * a.dx, 100.0, a.ny * a.ny
    m = rho0 * a.dx ** 3
    rows = []
    F = [(step, cols, d) for step, _, cols, d in lmp_runner.dump_frames(a.dump)]
    need = ["x", "vx", "c_s[1]", "c_s[2]", "c_s[3]"]
    if any(c not in F[0][1] for c in need):
        sys.exit(f"front.py: the dump needs the columns {need} (in.compaction_front's dump)")
    col = {c: k for k, c in enumerate(F[0][1])}
    has_cs = "c_s[7]" in col
    for step, _, d in F[len(F) // 2:]:        # the second half: the front is steady
        t = step * a.dt
        d = d[np.argsort(d[:, col["x"]])]
        x, vx = d[:, col["x"]], d[:, col["vx"]]
        k = np.where(vx > a.up / 2)[0].max()              # the front: where vx passes up/2
        xf = x[k]
        nl = len(d) // per_layer
        kf = k // per_layer
        near, far = a.window
        far = far or kf - 5
        sel = np.arange((kf - far) * per_layer, (kf - near) * per_layer)
        lay = d[:nl * per_layer, col["x"]].reshape(nl, per_layer)
        spacing = (lay[kf - near].mean() - lay[kf - far].mean()) / (far - near)
        ahead = (x > xf + 4 * h) & (x < xf + 0.3)
        p, sxx, rho = d[:, col["c_s[2]"]], d[:, col["c_s[3]"]], d[:, col["c_s[1]"]]
        visc = 0.0
        if has_cs and a.alpha > 0.0:
            cols = [col[c] for c in ("x", "y", "z", "vx", "vy", "vz", "c_s[1]", "c_s[7]")]
            visc = np.mean(viscous_stress(d[:, cols], sel, h, m, a.ny * a.dx, a.alpha))
        rows.append((t, xf, np.mean(p[sel] - sxx[sel]), np.mean(rho[sel]), m / (spacing * a.dx ** 2),
                     np.mean(vx[sel]), np.mean(p[ahead] - sxx[ahead]), np.mean(vx[ahead]), np.mean(rho[ahead]),
                     visc))
    r = np.array(rows)
    Us = np.polyfit(r[:, 0], r[:, 1], 1)[0]
    st1, rho_sph, rho_true, u1, st0, u0, rho_pre, visc = (r[:, i].mean() for i in range(2, 10))
    flux = st0 + rho_pre * (Us - u0) * (u1 - u0)
    spread = np.std(r[:, 2] + r[:, 9]) / flux / np.sqrt(len(r))
    res = dict(Us=Us, u0=u0, u1=u1, state_ahead=st0, rho_ahead=rho_pre, state=st1, viscous=visc, flux=flux,
               ratio=(st1 + visc) / flux, ratio_state=st1 / flux, spread=spread, rho_sph=rho_sph,
               rho_spacing=rho_true, frames=len(r), viscous_known=bool(has_cs or a.alpha == 0.0))
    print(f"front speed U_s = {Us:.3f} m/s; ahead: u0 = {u0:.4f} m/s, p - S_xx = {st0:.1f} Pa; "
          f"plateau: u1 = {u1:.4f} m/s")
    print(f"plateau axial stress: state p - S_xx = {st1:.1f} Pa + viscous {visc:.1f} Pa, momentum flux "
          f"{flux:.1f} Pa: ratio {res['ratio']:.4f} (state alone {res['ratio_state']:.4f}; the frames' spread "
          f"of the mean {spread:.4f})")
    if not res["viscous_known"]:
        print("  (no sound speed c_s[7] in the dump: the viscous share is not known and counted as 0)")
    print(f"plateau SPH density {rho_sph:.2f}, density of its layer spacing {rho_true:.2f}: "
          f"ratio {rho_sph / rho_true:.4f}")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(res, f, indent=1)


if __name__ == "__main__":
    main()
