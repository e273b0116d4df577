#!/usr/bin/python3
"""The one way the project's scripts run LAMMPS with the plugin.

Used by scripts/campaign.py, scripts/validation.py, scripts/quickstart.sh and
the benchmarks in bench/: the command line (lmp-ssph wrapper, -in, -var
list, -log, -screen), mpirun with its flags (and --allow-run-as-root when
run as root, as in CI), the environment (one OpenMP thread unless asked),
and the parsing of what LAMMPS prints ("Loop time of ...", thermo blocks).

As a command:
    scripts/lmp_runner.py [--np N] [--threads T] [--log FILE] [--screen] SCRIPT [NAME=VALUE ...]
runs SCRIPT with the variables NAME=VALUE (-var NAME VALUE) in the current folder.
"""
import argparse
import os
import re
import subprocess
import sys

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def default_lmp():
    """the lmp wrapper that loads the plugin (SSPH_LMP overrides it)"""
    return os.environ.get("SSPH_LMP", os.path.join(TOP, "build", "lmp-ssph"))


def mpirun(np_):
    """the mpirun prefix for np_ ranks (none for one rank)"""
    if np_ <= 1:
        return []
    args = ["mpirun", "-np", str(np_), "--oversubscribe"]
    if os.geteuid() == 0:    # Open MPI refuses root unless told
        args.append("--allow-run-as-root")
    return args


def var_args(variables):
    """-var NAME VALUE for each item (values as given; floats via str)"""
    out = []
    for k, v in (variables or {}).items():
        out += ["-var", str(k), str(v)]
    return out


def command(script, variables=None, np_=1, lmp=None, log="log.lammps", screen="none", extra=()):
    args = mpirun(np_) + [lmp or default_lmp(), "-in", script, "-log", log]
    if screen is not None:
        args += ["-screen", screen]
    return args + var_args(variables) + list(extra)


def environment(threads=1):
    return dict(os.environ, OMP_NUM_THREADS=str(threads))


def run(script, variables=None, cwd=".", np_=1, lmp=None, log="log.lammps", screen="none", threads=1,
        capture=False, stdout=None, extra=(), timeout=None):
    """Runs LAMMPS; returns the CompletedProcess (stdout captured as text if capture).
    With timeout (seconds) a run still going then is killed: subprocess.TimeoutExpired."""
    args = command(script, variables, np_, lmp, log, screen, extra)
    kw = dict(cwd=cwd, env=environment(threads))
    if capture:
        kw.update(capture_output=True, text=True)
    elif stdout is not None:
        kw.update(stdout=stdout, stderr=subprocess.STDOUT)
    return subprocess.run(args, timeout=timeout, **kw)


_LOOP = re.compile(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms")


def loop_time(text):
    """(seconds, procs, steps, atoms) of the last "Loop time of" line, or None"""
    m = None
    for m in _LOOP.finditer(text):
        pass
    if not m:
        return None
    return float(m.group(1)), int(m.group(2)), int(m.group(3)), int(m.group(4))


def loop_totals(text):
    """(seconds, procs, steps, atoms) summed over every "Loop time of" line (atoms: the most), or None"""
    rows = [(float(m.group(1)), int(m.group(2)), int(m.group(3)), int(m.group(4))) for m in _LOOP.finditer(text)]
    if not rows:
        return None
    return sum(r[0] for r in rows), rows[-1][1], sum(r[2] for r in rows), max(r[3] for r in rows)


def loop_time_of_log(path):
    with open(path) as f:
        return loop_time(f.read())


def particle_steps_per_second(text):
    lt = loop_time(text)
    return lt[3] * lt[2] / lt[0] if lt and lt[0] > 0 else None


def thermo(text):
    """the thermo blocks of a log: a list of dicts column -> list of values"""
    blocks, cols, rows = [], None, None
    for line in text.splitlines():
        w = line.split()
        if w and w[0] == "Step":
            cols, rows = w, {c: [] for c in w}
            blocks.append(rows)
            continue
        if cols is None:
            continue
        if line.startswith("Loop time of") or len(w) != len(cols):
            cols = None
            continue
        try:
            vals = [float(x) for x in w]
        except ValueError:
            cols = None
            continue
        for c, v in zip(cols, vals):
            rows[c].append(v)
    return blocks


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--np", type=int, default=1)
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--log", default="log.lammps")
    p.add_argument("--screen", action="store_true", help="LAMMPS prints to the terminal")
    p.add_argument("--lmp", default=default_lmp())
    p.add_argument("script")
    p.add_argument("variables", nargs="*", metavar="NAME=VALUE")
    a = p.parse_args()
    variables = {}
    for nv in a.variables:
        if "=" not in nv:
            sys.exit(f"lmp_runner: expected NAME=VALUE, got {nv}")
        k, v = nv.split("=", 1)
        variables[k] = v
    r = run(a.script, variables, np_=a.np, lmp=a.lmp, log=a.log, screen=None if a.screen else "none",
            threads=a.threads)
    sys.exit(r.returncode)


if __name__ == "__main__":
    main()
