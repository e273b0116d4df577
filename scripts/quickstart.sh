#!/usr/bin/env bash
# The README's first command: set up whatever is missing (Debian packages,
# LAMMPS, the plugin), then run the paper's head-on collision (20 m/s,
# Sigma0 = 600 Pa, T0 = 6000 Pa) at quick resolution on both cores, with
# LAMMPS's progress on screen.  Results: runs/quickstart/
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
bash "$here/scripts/setup.sh" all
out="$here/runs/quickstart"
mkdir -p "$out"
cd "$out"
echo "[quickstart] head-on collision, 20 m/s, quick resolution; thermo every 200 steps (Q = E_kin/E_kin(0))"
/usr/bin/python3 "$here/scripts/lmp_runner.py" --np "${SSPH_NP:-2}" --screen --log headon.log \
  "$here/examples/collisions/in.collision" name=headon res=quick vimp=20 b=0 mat=ice tend=0.662
/usr/bin/python3 "$here/scripts/collision_analysis.py" headon --vimp 20 --json headon.json
echo "[quickstart] picture: $out/$(ls headon.*.png | tail -n1)"
echo "[quickstart] Q(t) and conservation: $out/headon.q.dat; fragments and outcome: $out/headon.json"
