#!/usr/bin/python3
"""The validation campaign on its quick wave and rotation cases: runs, analyses, reports."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

top = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


class Validation(unittest.TestCase):
    def test_waves_and_spin(self):
        with tempfile.TemporaryDirectory() as d:
            cmd = [sys.executable, os.path.join(top, "scripts", "validation.py"), "--quick", "--only", "waves,spin",
                   "--out", d, "--report", os.path.join(d, "v.md"), "--lmp", os.environ["SSPH_LMP"]]
            r = subprocess.run(cmd, capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            self.assertIn("spin_smd_tlsph", r.stdout)
            with open(os.path.join(d, "v", "summary.json")) as f:
                s = json.load(f)
            # measured (doc/validation.md): P wave -1.6 .. -1.8 % for every mode (lattice
            # dispersion), bar wave -4.3 % with consistent; the spin keeps L to 2e-4 with
            # the correction and loses it without (|dL|/L = 1.24)
            for corr in ("off", "rates", "consistent"):
                self.assertLess(abs(s[f"wave_p_{corr}"]["rel"]), 0.03)
            self.assertLess(abs(s["wave_bar_consistent"]["rel"]), 0.06)
            self.assertLess(s["spin_rates"]["dL"], 1e-3)
            self.assertGreater(s["spin_off"]["dL"], 0.1)
            with open(os.path.join(d, "v.md")) as f:
                rep = f.read()
            self.assertIn("## Wave speeds", rep)
            self.assertIn("| bar | consistent |", rep)
            r2 = subprocess.run(cmd, capture_output=True, text=True)
            self.assertIn("(cached)", r2.stdout)


if __name__ == "__main__":
    unittest.main()
