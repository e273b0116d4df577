#!/usr/bin/python3
"""The campaign on a tiny scene: runs, analyses, reports."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

top = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


class Campaign(unittest.TestCase):
    def test_tiny_series(self):
        with tempfile.TemporaryDirectory() as d:
            r = subprocess.run([sys.executable, os.path.join(top, "scripts", "campaign.py"), "--series", "test",
                                "--res", "quick", "--np", "1", "--out", d, "--report", os.path.join(d, "r.md"),
                                "--lmp", os.environ["SSPH_LMP"]], capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
            self.assertIn("[1/1] test_b0", r.stdout)
            with open(os.path.join(d, "test_b0", "test_b0.json")) as f:
                s = json.load(f)
            # two 1 m spheres at quick resolution, 20 ms after contact: in contact,
            # energy partly dissipated, momentum conserved to round-off
            self.assertGreater(s["particles"], 2500)
            self.assertTrue(0.3 < s["Q_end"] < 1.0, s["Q_end"])
            self.assertLess(s["momentum_drift"], 1e-12)
            self.assertTrue(s["joined"])
            self.assertIn(s["outcome"], ("undecided (in contact, still moving)", "sticking", "at rest, not sticking"))
            with open(os.path.join(d, "r.md")) as f:
                rep = f.read()
            self.assertIn("| test_b0 | ", rep)
            self.assertTrue(os.path.exists(os.path.join(d, "results_quick", "test_b0.png")))
            # a second call reuses the finished run
            r2 = subprocess.run([sys.executable, os.path.join(top, "scripts", "campaign.py"), "--series", "test",
                                 "--res", "quick", "--np", "1", "--out", d, "--report", os.path.join(d, "r.md"),
                                 "--lmp", os.environ["SSPH_LMP"]], capture_output=True, text=True)
            self.assertIn("(cached)", r2.stdout)


if __name__ == "__main__":
    unittest.main()
