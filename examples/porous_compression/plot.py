#!/usr/bin/python3
"""p(rho) of the porous block against Sigma(rho): doc/porous_compression.png."""
import os
import sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, "..", "..", "scripts"))
import ssph_materials  # noqa: E402
d = np.loadtxt(os.path.join(here, "compression.dat"))
t, rho, rhogeo, p, sig, rho0p, phase = d.T
load, unload = phase == 1, phase == 2

ice = ssph_materials.material("ice.ssph", "ice")    # the material of in.porous_compression
K0, rho0, g = ice["bulk_modulus"], ice["density"], ice["bulk_exponent"]
Sigma0, a = ice["compressive_strength"], ice["compressive_exponent"]
r = np.linspace(100.0, rho.max() * 1.01, 400)
fig, ax = plt.subplots(figsize=(7, 4.8))
ax.plot(r, Sigma0 * (r / rho0) ** a, "k-", lw=1.5, label=r"$\Sigma(\rho) = \Sigma_0 (\rho/\rho_0)^6$")
ax.plot(rho[load], p[load], "o", ms=3, color="tab:red", label="loading: block mean $p$ vs mean $\\rho$")
ax.plot(rho[unload], p[unload], "s", ms=3, color="tab:blue", label="unloading")
x = rho0p[-1]
re = np.linspace(x - 0.05, rho.max() + 0.05, 50)
ax.plot(re, K0 * (x / rho0) ** g * (re / x - 1.0), "--", color="tab:blue",
        label=r"elastic line of the final $\rho_0'$ = %.1f kg/m$^3$" % x)
ax.plot(rhogeo[load], p[load], ".", ms=2, color="0.6", label=r"loading vs geometric density $M/V$")
ax.axhline(0.0, color="0.8", lw=0.8)
ax.set_xlabel(r"density $\rho$ [kg/m$^3$]")
ax.set_ylabel("pressure $p$ [Pa]")
ax.set_title("Quasi-static uniaxial compression of the paper's porous ice")
ax.legend(fontsize=8, loc="upper left")
fig.tight_layout()
out = os.path.join(here, "..", "..", "doc", "porous_compression.png")
fig.savefig(out, dpi=120)
print("wrote", os.path.normpath(out))
