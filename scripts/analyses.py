#!/usr/bin/python3
# SPDX-License-Identifier: GPL-2.0-only
"""The analyses of the campaigns' scenes: what each scene's output files say,
and the analytic references they are held against (from the materials of
potentials/).  Used by scripts/validation.py and scripts/trade.py; the
collisions' analysis is scripts/collision_analysis.py."""
import os
import re

import numpy as np

import ssph_materials

# the materials of the scenes (potentials/); the plate of Gray et al. (2001):
# thickness 0.02 m, free length 0.2 m, first mode k L = 1.875 (thin-plate theory)
_PLATE = ssph_materials.material("elastic.ssph", "gray_plate")
_E_PLATE, _NU_PLATE = ssph_materials.elastic(_PLATE)
PLATE_PERIOD = 2 * np.pi / np.sqrt(_E_PLATE * 0.02 ** 2 * (1.875 / 0.2) ** 4 /
                                   (12 * _PLATE["density"] * (1 - _NU_PLATE ** 2)))
_AL = ssph_materials.material("metal.ssph", "aluminium")
E_AL, _ = ssph_materials.elastic(_AL)
Y_AL, RHO_AL = _AL["yield_strength"], _AL["density"]
K_AL, MU_AL = _AL["bulk_modulus"], _AL["shear_modulus"]
C_P = np.sqrt((K_AL + 4 * MU_AL / 3) / RHO_AL)
C_BAR = np.sqrt(E_AL / RHO_AL)


def analyse_rings(d, name):
    e = np.loadtxt(os.path.join(d, name + ".e.dat"))
    t, et = e[:, 0], e[:, 5]
    drift = (et - et[0]) / et[0]
    s = dict(t_end=t[-1], vrel=e[-1, 6], restitution=e[-1, 6] / 0.118, clusters=(int(e[-1, 7]), int(e[-1, 8])),
             energy_drift_end=drift[-1], energy_drift_max=drift[np.argmax(np.abs(drift))],
             heat_fraction=e[-1, 3] / et[0], rho_range=(e[-1, 9], e[-1, 10]))
    s["separated"] = bool(s["vrel"] > 0.0)
    s["intact"] = s["clusters"] == (1, 1)
    s["blew_up"] = bool(np.max(np.abs(drift)) > 1.0)
    return s


def analyse_plate(d, name):
    a = np.loadtxt(os.path.join(d, name + ".tip.dat"))
    t, y, v, e = a[:, 0], a[:, 1], a[:, 2], a[:, 3]
    # extrema of the deflection = sign changes of the tip velocity; keep those
    # at least a quarter period apart (particle-scale noise)
    sgn = np.sign(v)
    idx = np.where(sgn[:-1] * sgn[1:] < 0)[0]
    tc = t[idx] - v[idx] * (t[idx + 1] - t[idx]) / (v[idx + 1] - v[idx])
    keep = []
    for x in tc:
        if not keep or x - keep[-1] > 0.25 * PLATE_PERIOD:
            keep.append(x)
    half = np.diff(keep)
    s = dict(extrema=list(map(float, keep)), amplitude=float(np.max(np.abs(y))),
             energy_drift_max=float(np.max(np.abs(e - e[0])) / e[0]))
    # a plate that breaks at the clamp flies off and never swings back
    s["broke"] = bool(np.min(y) > -0.25 * np.max(y))
    s["period"] = float(2 * np.mean(half)) if len(half) and not s["broke"] else float("nan")
    s["period_rel"] = s["period"] / PLATE_PERIOD - 1
    return s


def analyse_rod(d, name):
    a = np.loadtxt(os.path.join(d, name + ".ss.dat"))
    eps, sig, vm, fa = a[:, 0], a[:, 1], a[:, 2], -a[:, 3]
    ey = Y_AL / E_AL
    el = (eps > 0.1 * ey) & (eps < 0.6 * ey)
    s = {}
    for key, y in (("grip", fa), ("particles", sig)):
        s[f"E_{key}"] = float(np.polyfit(eps[el], y[el], 1)[0]) if el.sum() > 3 else float("nan")
    # the plateau by the grips' nominal strain: perfectly plastic flow may
    # localise anywhere along the rod, not necessarily in the gauge section
    pl = a[:, 4] > 2.0 * ey
    s["plateau_grip"] = float(np.mean(fa[pl])) if pl.sum() else float("nan")
    s["plateau_particles"] = float(np.mean(sig[pl])) if pl.sum() else float("nan")
    s["plateau_vm"] = float(np.mean(vm[pl])) if pl.sum() else float("nan")
    s["strain_end"] = float(eps[-1])
    return s


def collins_yield(k, p):
    """Y(p) of Collins, Melosh & Ivanov (2004) after Lundborg (1968), written from the paper
    (the tangent in tension, as the package's law): keys of a material block (ssph_materials.material)"""
    y0, mui, ym = k.get("cohesion", 0.0), k["friction_intact"], k["strength_limit"]
    mud, dmg = k["friction_damaged"], k.get("damage", 0.0)
    yi = y0 + mui * p / (1 + mui * p / (ym - y0)) if p >= 0 else max(0.0, y0 + mui * p)
    yd = min(mud * p, yi) if p > 0 else 0.0
    return (1 - dmg) * yi + dmg * yd


def analyse_triaxial(d, name, var):
    """the interior's pressure and sqrt(3 J2) after the confined shear, against Y(p) of the formula"""
    with open(os.path.join(d, "log.lammps")) as f:
        log = f.read()
    m = re.search(r"^triaxial: p (\S+) vonmises (\S+) yield (\S+) factor (\S+)", log, re.M)
    sp = re.search(r"^triaxial spread: p (\S+) (\S+) vonmises (\S+) (\S+)", log, re.M)
    p, vm, y, f = (float(x) for x in m.groups())
    plo, phi, vlo, vhi = (float(x) for x in sp.groups())
    k = ssph_materials.material(var["file"], var["material"])
    Y = collins_yield(k, p)
    return dict(p=p, vonmises=vm, yield_code=y, factor=f, yield_formula=Y, rel=vm / Y - 1,
                spread=max(phi - plo, vhi - vlo) / max(abs(p), abs(vm)), pc=var["pc"],
                Y_over_YM=Y / k["strength_limit"], material=var["material"])


def guettler_sigma(k, phi):
    """Sigma(phi) of eos geretshauser (Guettler et al. 2009) from the material's keys k"""
    u = (k["filling_max"] - k["filling_min"]) / (k["filling_max"] - phi) - 1.0
    return k["compressive_scale"] * u ** (k["compressive_delta"] * np.log(10.0))


def analyse_dust(d, var):
    """the dust block's compression.dat: its mean pressure against Sigma at the mean and at the
    geometric density, the mean density against M/V, and the unloading slope against K(rho0')/rho0'"""
    k = ssph_materials.material(var["file"], "silica_rbd")
    a = np.atleast_2d(np.loadtxt(os.path.join(d, "compression.dat")))
    t, rho, geo, p, rho0p, phase = a.T
    rs = k["solid_density"]
    load = (phase == 1) & (geo / rs > 1.01 * k["density"] / rs)
    err_mean = p[load] / guettler_sigma(k, rho[load] / rs) - 1.0
    err_geo = p[load] / guettler_sigma(k, geo[load] / rs) - 1.0
    last = np.flatnonzero(phase == 1)[-1]
    un = (phase == 2) & (p > 0.3 * p[last]) & (p < 0.7 * p[last])
    slope = float(np.polyfit(rho[un], p[un], 1)[0]) if un.sum() > 2 else float("nan")
    x = rho0p[un].mean() if un.any() else float("nan")
    K = k["bulk_modulus"] * (x / rs / k["bulk_filling"]) ** k["bulk_exponent"]
    return dict(load_steps=int(round(t[last] / var["dt"])), phi_geo=geo[last] / rs, phi_mean=rho[last] / rs, rho_over_geo=rho[last] / geo[last] - 1.0,
                max_rho_over_geo=float(np.max(np.abs(rho[phase == 1] / geo[phase == 1] - 1.0))),
                max_err_mean=float(np.max(np.abs(err_mean))), err_geo_end=float(err_geo[-1]),
                slope_rel=slope / (K / x) - 1.0)


def analyse_wave(d, name, kind):
    a = np.loadtxt(os.path.join(d, name + ".dat"))
    dx = 0.002
    m = (a[:, 0] > 60 * dx / C_P) & (a[:, 0] <= 120 * dx / C_P)
    c = float(np.polyfit(a[m, 0], a[m, 1], 1)[0])
    ref = C_P if kind == "p" else C_BAR
    return dict(speed=c, reference=float(ref), rel=c / ref - 1)


def analyse_body_pair(d, name, p0, vcol):
    """two bodies: energy budget, relative velocity, momentum drift (columns:
    time ke ... etot(5) ... px, L, vrel at vcol)"""
    e = np.loadtxt(os.path.join(d, name + ".e.dat"))
    et = e[:, 5]
    drift = (et - et[0]) / et[0]
    pcol = 7 if vcol == 6 else 6
    return dict(t_end=float(e[-1, 0]), steps_end=None, energy_drift_end=float(drift[-1]),
                energy_drift_max=float(drift[np.argmax(np.abs(drift))]), vrel=float(e[-1, vcol]),
                momentum_drift=float(np.max(np.abs(e[:, pcol])) / p0),
                angmom_drift=float(np.max(np.abs(e[:, pcol + 1] - e[0, pcol + 1]))))


def analyse_spin(d, name):
    a = np.loadtxt(os.path.join(d, name + ".dat"))
    return dict(dL=float(abs(a[-1, 1] - a[0, 1]) / abs(a[0, 1])), KE_change=float(a[-1, 2] / a[0, 2] - 1))


def analyse_porous(d):
    """the block's mean pressure against Sigma(mean density) while it is loaded,
    once the compaction front has crossed it (mean density above 1.05 rho0)"""
    a = np.loadtxt(os.path.join(d, "compression.dat"))
    rho, p, sig = a[:, 1], a[:, 3], a[:, 4]
    m = (a[:, 6] == 1) & (rho > 105.0)
    dev = (p[m] - sig[m]) / sig[m]
    return dict(rms_dev=float(np.sqrt(np.mean(dev ** 2))), rho_end=float(rho[m][-1]), points=int(m.sum()))


# ---- fracture weibull (src/physics/flaws.h, damage.h): the flaws of an atom from its ID and the
# material's seed, written again here, and the failure stress of a homogeneous bar with them
_M64 = (1 << 64) - 1


def _mix(z):
    """splitmix64's finaliser (Steele, Lea & Flood 2014), as flaws.h"""
    z = (z + 0x9E3779B97F4A7C15) & _M64
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & _M64
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & _M64
    return z ^ (z >> 31)


def flaw_exponential(seed, atom_id, j):
    """the j-th unit exponential of an atom (flaws.h's flaw_exponential)"""
    h = _mix(seed ^ _mix((atom_id & _M64) ^ _mix(j)))
    return -np.log1p(-float(h >> 11) * 2.0 ** -53)


def atom_flaws(seed, atom_id, kV, m, lambda_max):
    """the activation strains of an atom's flaws: Lambda_j <= lambda_max, at least one"""
    lam, eps = 0.0, []
    while True:
        lam += flaw_exponential(seed, atom_id, len(eps) + 1)
        if lam > lambda_max and eps:
            return np.array(eps)
        eps.append((lam / kV) ** (1.0 / m))


def bar_failure_stress(eps_flaws, E, edot, t_g, samples=20000):
    """the peak of E eps (1 - <D>) of a homogeneous bar at eps = edot t whose particles have
    these flaws, D^(1/3) = min over the caps of law B (damage.h): every particle at the same
    strain, no stress redistribution (doc/fracture.md). Returns (sigma_f, eps at the peak)."""
    top = max(e[-1] for e in eps_flaws) * 3.0
    t = np.linspace(0.0, top / edot, samples)
    D = np.zeros_like(t)
    for e in eps_flaws:
        tk, n = np.sort(e) / edot, len(e)
        Ysum = (np.maximum(0.0, t[None, :] - tk[:, None]) / t_g).sum(axis=0)
        K = np.searchsorted(tk, t, side="left")    # flaws active before t
        x = np.where(K > 0, np.minimum(Ysum, np.cbrt(np.maximum(K, 1) / n)), 0.0)
        for k in range(1, len(tk)):
            # after the k-th activation: capped at (k/n)^(1/3), then the growth since t_(k+1)
            Yk = Ysum - (np.maximum(0.0, tk[k] - tk) / t_g).sum()
            x = np.where(K > k, np.minimum(x, np.cbrt(k / n) + Yk), x)
        D += x ** 3
    D /= len(eps_flaws)
    s = E * edot * t * (1.0 - D)
    i = int(np.argmax(s))
    return float(s[i]), float(edot * t[i])


_BASALT = ssph_materials.material("rock.ssph", "basalt")


def analyse_rod_fracture(d, name, var):
    """examples/rod_fracture: the peak of the gauge section's mean axial stress (the failure
    stress) and its strain, the cracks at the end (lattice planes whose mean damage exceeds 0.9,
    runs of them counted once) and where they are along the rod, the released energy; and the
    homogeneous bar with the same particles' flaws (bar_failure_stress), whose flaws are drawn
    again here from the atom IDs and checked against the run's (nflaws)"""
    q = np.loadtxt(os.path.join(d, name + ".ss.dat"))
    i = int(np.argmax(q[:, 2]))
    out = dict(sigma_f=float(q[i, 2]), eps_f=float(q[i, 1]), D_rod=float(q[-1, 4]), fracture=float(q[-1, 5]))
    with open(os.path.join(d, name + ".final.dump")) as f:
        lines = f.read().splitlines()
    start = next(k for k, line in enumerate(lines) if line.startswith("ITEM: ATOMS")) + 1
    a = np.array([[float(v) for v in line.split()] for line in lines[start:]])
    ids, x, D, nflaws = a[:, 0].astype(int), a[:, 1], a[:, 4], a[:, 5]
    n = int(var["n"])
    dx = 0.004 / n
    planes = np.floor((x - x.min()) / dx + 0.5).astype(int)
    mean_D = np.array([D[planes == k].mean() for k in range(planes.max() + 1) if np.any(planes == k)])
    cracked = mean_D > 0.9
    starts = np.flatnonzero(cracked & ~np.r_[False, cracked[:-1]])
    out["cracks"] = int(len(starts))
    out["crack_at"] = [round(float(s) / len(mean_D), 3) for s in starts]
    # the homogeneous bar of the gauge section's particles (the middle 60 %)
    k, m, seed = _BASALT["weibull_k"], _BASALT["weibull_m"], int(_BASALT["flaw_seed"])
    E = 9 * _BASALT["bulk_modulus"] * _BASALT["shear_modulus"] / (3 * _BASALT["bulk_modulus"] + _BASALT["shear_modulus"])
    c_l = np.sqrt((_BASALT["bulk_modulus"] + 4 * _BASALT["shear_modulus"] / 3) / _BASALT["density"])
    lam = np.log(len(ids))
    flaws = {int(j): atom_flaws(seed, int(j), k * dx ** 3, m, lam) for j in ids}
    out["flaw_counts_differ"] = int(sum(len(flaws[int(j)]) != int(c) for j, c in zip(ids, nflaws)))
    xs = np.sort(x)
    lo, hi = xs[0] + 0.2 * (xs[-1] - xs[0]), xs[0] + 0.8 * (xs[-1] - xs[0])
    gauge = [flaws[int(j)] for j, xj in zip(ids, x) if lo <= xj <= hi]
    edot = 2 * var["vpull"] / 0.04
    out["edot"] = edot
    out["sigma_hom"], out["eps_hom"] = bar_failure_stress(gauge, E, edot, dx / (0.4 * c_l))
    out["ratio"] = out["sigma_f"] / out["sigma_hom"]
    return out
