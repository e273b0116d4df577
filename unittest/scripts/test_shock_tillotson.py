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


def shock(up, top_dir):
    """(the analysis of the example at particle speed up, or None; what the run and shock.py printed)"""
    return lmp_runner.example_analysis(os.path.join(EXAMPLE, "in.shock_tillotson"), {"up": up},
                                       os.path.join(top_dir, f"up{up:g}"), os.path.join(EXAMPLE, "shock.py"),
                                       "shock.dump")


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


if __name__ == "__main__":
    unittest.main()
