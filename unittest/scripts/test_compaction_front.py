#!/usr/bin/python3
# SPDX-License-Identifier: GPL-2.0-only
"""The jump conditions of a steady compaction front (examples/compaction_front) in every
correction mode: the plateau's axial stress (state p - S_xx plus the viscous share) equals the
momentum flux rho (U_s - u_0)(u_1 - u_0) + sigma_0 to 1 %.

What the bounds rest on: momentum conservation makes the relation exact for a steady front
(the piston's force per area matches the flux to 0.1 %). Measured over the plateau from 6 layers
behind the front to 5 layers from the piston: 0.994 .. 0.996 (the state stress alone 0.987 ..
0.988, the rest the viscous share that front.py computes, 0.7 % of the flux). What remains (0.3
.. 0.6 %) is the SPH force sum's transmission of the stress on the compacted lattice, the frames'
spread of the mean 0.0006.  A force that transmits a stress the material does not have fails:
the deviatoric force stress of consistent scaled by 1.05 gives 0.967 (tried).  The plateau's SPH
density follows its layer spacing to 0.08 .. 0.10 % (bound 0.2 %), and the modes agree with each other
to 0.35 % (bound 0.5 %): in the plateau B is the identity to 0.2 %, so the correction must not
change what the front transmits.  correction whole is the exception the test records: its density
falls below the spacing's (0.9915, bound 0.995), its stress to 0.987 of the flux (bound 2 %).
"""
import concurrent.futures
import os
import sys
import tempfile
import unittest

top = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(top, "scripts"))
import lmp_runner  # noqa: E402

EXAMPLE = os.path.join(top, "examples", "compaction_front")
MODES = ("off", "rates", "consistent", "angular")
# correction whole's corrected continuity equation is not integrable: its density leaves the layer
# spacing (measured 0.9915, and the stress 0.987 of the flux; doc/schemes.md), recorded here
WHOLE = "whole"


def front(mode, top_dir):
    """(the analysis of the example run in correction mode, or None; what the run and front.py printed)"""
    return lmp_runner.example_analysis(os.path.join(EXAMPLE, "in.compaction_front"), {"corr": mode},
                                       os.path.join(top_dir, mode), os.path.join(EXAMPLE, "front.py"), "front.dump")


class CompactionFront(unittest.TestCase):
    def test_jump_conditions_in_every_mode(self):
        with tempfile.TemporaryDirectory() as top_dir:
            with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
                res = list(pool.map(lambda m: front(m, top_dir), MODES + (WHOLE,)))
        whole, whole_text = res.pop()
        print(f"correction {WHOLE}:\n{whole_text}")
        self.assertIsNotNone(whole, whole_text)
        self.assertLess(whole["rho_sph"] / whole["rho_spacing"], 0.995)
        self.assertLess(abs(whole["ratio"] - 1.0), 0.02)
        out = {}
        for mode, (r, text) in zip(MODES, res):
            print(f"correction {mode}:\n{text}")
            self.assertIsNotNone(r, f"correction {mode}: {text}")
            out[mode] = r
        for mode, r in out.items():
            with self.subTest(mode=mode):
                self.assertTrue(r["viscous_known"])
                self.assertGreater(r["frames"], 20)
                self.assertLess(r["spread"], 0.003)
                self.assertLess(abs(r["ratio"] - 1.0), 0.01)
                self.assertLess(abs(r["rho_sph"] / r["rho_spacing"] - 1.0), 0.002)
                self.assertLess(abs(r["ratio"] - out["off"]["ratio"]), 0.005)
                # the viscous share is real and small (measured 0.70 .. 0.78 % of the flux)
                self.assertGreater(r["viscous"] / r["flux"], 0.003)
                self.assertLess(r["viscous"] / r["flux"], 0.03)


if __name__ == "__main__":
    unittest.main()
