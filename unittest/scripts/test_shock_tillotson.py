#!/usr/bin/python3
# SPDX-License-Identifier: GPL-2.0-only
"""The planar impact of examples/shock_tillotson at three speeds against the Hugoniot and the
release isentrope of Tillotson's EOS (Benz & Asphaug 1999 basalt) that shock.py computes from the
EOS alone: behind the target's shock the pressure, the SPH density, the specific internal energy
and the shock speed of the Rankine-Hugoniot conditions at the measured particle speed, each to 1 %;
the target's free face after the shock has left it at u_p + the Riemann integral of the release
isentrope, to 1 %.

What the bounds rest on: the jump conditions hold for any dissipation inside a steady front, and
the state behind it is the EOS's at the energy jump e = u_p^2/2 only if the viscosity's heat
reaches the atoms' e (without it e is the isentrope's).  Measured (up = 500, 1000, 2000 m/s; 240
layers, dx = 1 mm): p 0.9981, 1.0052, 1.0011; rho 0.9996, 1.0010, 1.0001; e 1.0072, 1.0030, 1.0020;
U_s 1.0046, 1.0019, 0.9978 (the front's track over the middle half of the target, 16 to 20 frames);
the free face 1.0002, 0.9998, 1.0001 (8 to 11 frames, once the release has run 40 layers back).  Planted: the heat kept from e (the ledger's alone) -- at 2000 m/s e falls
to 0.66 of u_p^2/2, p and U_s to 0.93 of the Hugoniot's, the free face to 0.95.
"""
import concurrent.futures
import os
import sys
import tempfile
import unittest

top = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(top, "scripts"))
import lmp_runner  # noqa: E402

EXAMPLE = os.path.join(top, "examples", "shock_tillotson")
SPEEDS = (500.0, 1000.0, 2000.0)
# the P-alpha basalt (distension 2, rho0 1350 kg/m^3; its shock about 2 u_p)
POROUS = {"mat": "basalt_porous", "rho0": 1350.0}


def shock(up, top_dir, porous=False):
    """(the analysis of the example at particle speed up, or None; what the run and shock.py printed)"""
    var = dict(up=up, **(dict(POROUS, Us=2.0 * up) if porous else {}))
    name = f"{'porous' if porous else 'up'}{up:g}"
    script = os.path.join(EXAMPLE, "shock.py")
    # (shock.py with the target's distension)
    return lmp_runner.example_analysis(os.path.join(EXAMPLE, "in.shock_tillotson"), var, os.path.join(top_dir, name),
                                       script, "shock.dump", analysis_args=["--alpha0", "2"] if porous else [])


class ShockTillotson(unittest.TestCase):
    def test_hugoniot_and_release(self):
        with tempfile.TemporaryDirectory() as top_dir:
            with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
                res = list(pool.map(lambda up: shock(up, top_dir), SPEEDS))
        for up, (r, text) in zip(SPEEDS, res):
            print(f"up = {up:g} m/s:\n{text}" + (f"frames {r['frames']}, release frames {r['release_frames']}" if r else ""))
            self.assertIsNotNone(r, text)
            with self.subTest(up=up):
                self.assertLess(abs(r["up"] / up - 1.0), 0.001)    # (the interface at half the flyer's speed)
                # (the frames of the front in the target's middle half; of the release)
                self.assertGreaterEqual(r["frames"], 12)
                self.assertGreaterEqual(r["release_frames"], 6)
                for k in ("p", "rho", "e", "Us", "u_fs"):
                    self.assertLess(abs(r[k + "_ratio"] - 1.0), 0.01, k)


    def test_porous_hugoniot(self):
        """The P-alpha basalt (basalt_porous: alpha_0 = 2, crush curve from 1 to 213 MPa) hit at the
        same speeds: behind the shock it is fully compacted, on the Hugoniot of the matrix's EOS from
        rest at 1350 kg/m^3 (p, rho, e, U_s to 1 %; measured within 0.14 %, the elastic precursor's
        1 MPa ahead of it 1e-4 .. 1.5e-3 of p); its release at the free face within 2 % (measured
        0.9842, 1.0005, 0.9999: at 500 m/s the 10 layers read sit in the release fan of the thin
        compacted face, a reading below the face's own speed).  Planted: the crush curve bound left
        out of the step (the pores close only elastically) -- at 1000 m/s U_s and p 1.47 and rho
        0.76 of the Hugoniot's, and the run loses atoms at its end."""
        with tempfile.TemporaryDirectory() as top_dir:
            with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
                res = list(pool.map(lambda up: shock(up, top_dir, porous=True), SPEEDS))
        for up, (r, text) in zip(SPEEDS, res):
            print(f"porous, up = {up:g} m/s:\n{text}")
            self.assertIsNotNone(r, text)
            with self.subTest(up=up):
                self.assertLess(abs(r["up"] / up - 1.0), 0.001)
                self.assertGreaterEqual(r["frames"], 12)
                self.assertGreaterEqual(r["release_frames"], 6)
                for k in ("p", "rho", "e", "Us"):
                    self.assertLess(abs(r[k + "_ratio"] - 1.0), 0.01, k)
                self.assertLess(abs(r["u_fs_ratio"] - 1.0), 0.02)


if __name__ == "__main__":
    unittest.main()
