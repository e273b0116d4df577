#!/usr/bin/python3
# SPDX-License-Identifier: GPL-2.0-only
"""The one way the project's scripts run LAMMPS with the plugin.

Used by scripts/campaign.py, scripts/validation.py, scripts/trade.py,
scripts/quickstart.sh and the benchmarks in bench/: the command line
(lmp-ssph wrapper, -in, -var list, -log, -screen), mpirun with its flags (and
--allow-run-as-root when run as root, as in CI), the environment (one OpenMP
thread unless asked), the parsing of what LAMMPS prints ("Loop time of ...",
thermo blocks), and the run record of a campaign's run (execute): one cache
rule for every campaign -- a finished run is reused only while its variables,
ranks, threads, scene (the input, what it includes and the materials of
potentials/) and plugin build are the same; otherwise it runs again and says why.

As a command:
    scripts/lmp_runner.py [--np N] [--threads T] [--log FILE] [--screen] SCRIPT [NAME=VALUE ...]
runs SCRIPT with the variables NAME=VALUE (-var NAME VALUE) in the current folder.
"""
import argparse
import functools
import glob
import hashlib
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import threading
import time

TOP = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def default_lmp():
    """the lmp wrapper that loads the plugin (SSPH_LMP overrides it)"""
    return os.environ.get("SSPH_LMP", os.path.join(TOP, "build", "lmp-ssph"))


def lammps_source():
    """the LAMMPS source tree the set-up unpacked (its examples hold SMD's data)"""
    if os.environ.get("LAMMPS_SOURCE_DIR"):
        return os.environ["LAMMPS_SOURCE_DIR"]
    env = os.path.join(os.path.expanduser("~"), ".cache", "ssph", "lammps.env")
    if os.path.exists(env):
        for line in open(env):
            if line.startswith("LAMMPS_SOURCE_DIR="):
                return line.split("=", 1)[1].strip()
    return ""


def washers_data():
    """MACHDYN's rubber_rings_3d data file in that LAMMPS source tree"""
    return os.path.join(lammps_source(), "examples", "PACKAGES", "machdyn", "rubber_rings_3d",
                        "washer_hex_adjusted.data")


def mpirun(np_, launcher=None):
    """the prefix that starts np_ ranks: launcher as given (a scheduler's, e.g. "srun" or
    "srun -n 16"; it names the ranks itself), else mpirun (none for one rank)"""
    if launcher:
        return shlex.split(launcher)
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


def command(script, variables=None, np_=1, lmp=None, log="log.lammps", screen="none", extra=(), launcher=None):
    args = mpirun(np_, launcher) + [lmp or default_lmp(), "-in", script, "-log", log]
    if screen is not None:
        args += ["-screen", screen]
    return args + var_args(variables) + list(extra)


def environment(threads=1):
    return dict(os.environ, OMP_NUM_THREADS=str(threads))


def run(script, variables=None, cwd=".", np_=1, lmp=None, log="log.lammps", screen="none", threads=1,
        capture=False, stdout=None, extra=(), timeout=None, launcher=None):
    """Runs LAMMPS; returns the CompletedProcess (stdout captured as text if capture).
    With timeout (seconds) a run still going then is killed: subprocess.TimeoutExpired.
    launcher: what starts the ranks instead of mpirun (see mpirun())."""
    args = command(script, variables, np_, lmp, log, screen, extra, launcher)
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


def dump_frames(path):
    """the frames of a text dump (dump custom): a list of (step, time or None, columns, rows as a
    numpy array); time where the dump has it (dump_modify time yes)"""
    import numpy as np
    lines = open(path).read().splitlines()
    out, k, step, t, n = [], 0, None, None, 0
    while k < len(lines):
        if lines[k].startswith("ITEM: TIMESTEP"):
            step = int(lines[k + 1])
        elif lines[k].startswith("ITEM: TIME"):    # (before the step's line)
            t = float(lines[k + 1])
        elif lines[k].startswith("ITEM: NUMBER"):
            n = int(lines[k + 1])
        elif lines[k].startswith("ITEM: ATOMS"):
            cols = lines[k].split()[2:]
            out.append((step, t, cols, np.array([[float(v) for v in ln.split()] for ln in lines[k + 1:k + 1 + n]])))
            k, t = k + n, None
        k += 1
    return out


# ---------------------------------------------------------------- the run record

RECORD = "run.json"
PROGRESS_EVERY = float(os.environ.get("SSPH_PROGRESS_EVERY", "60"))    # seconds between progress lines


def _sha1_files(paths):
    h = hashlib.sha1()
    for p in paths:
        h.update(os.path.basename(p).encode())
        with open(p, "rb") as f:
            h.update(f.read())
    return h.hexdigest()[:12]


def _wrapper(lmp):
    with open(lmp, "rb") as f:
        return f.read(65536).decode("utf-8", "replace")


@functools.lru_cache(maxsize=None)
def plugin_digest(lmp=None):
    """the build a run used: the plugin its lmp wrapper loads (LAMMPS_PLUGIN_PATH in the
    wrapper), or the lmp file itself"""
    lmp = os.path.abspath(lmp or default_lmp())
    m = re.search(r'LAMMPS_PLUGIN_PATH="([^"$:]+)', _wrapper(lmp))
    so = os.path.join(m.group(1), "ssphplugin.so") if m else None
    return _sha1_files([so if so and os.path.exists(so) else lmp])


@functools.lru_cache(maxsize=None)
def lammps_digest(lmp=None):
    """the LAMMPS an lmp wrapper runs: its path, size and time (the binary is large to read)"""
    exe = re.search(r'^exec "([^"]+)"', _wrapper(os.path.abspath(lmp or default_lmp())), re.M)
    if not exe or not os.path.exists(exe.group(1)):
        return ""
    st = os.stat(exe.group(1))
    return hashlib.sha1(f"{exe.group(1)} {st.st_size} {st.st_mtime_ns}".encode()).hexdigest()[:12]


def scene_digest(script):
    """the scene of a run: its input, the files it includes (by a literal name) and the
    materials of potentials/"""
    files = [script]
    with open(script, errors="replace") as f:
        for line in f:
            w = line.split()
            if len(w) >= 2 and w[0] == "include" and "$" not in w[1]:
                inc = os.path.join(os.path.dirname(script), w[1])
                if os.path.exists(inc):
                    files.append(inc)
    return _sha1_files(files + sorted(glob.glob(os.path.join(TOP, "potentials", "*.ssph"))))


def example_analysis(script, variables, folder, analysis, dump, result="analysis.json", analysis_args=()):
    """Runs an example's input in folder (made here), then its analysis script on the dump it
    wrote with --json (and analysis_args): (the analysis's results, or None; what the run or the
    analysis printed)"""
    os.mkdir(folder)
    r = run(script, variables, cwd=folder, capture=True)
    if r.returncode != 0:
        return None, r.stdout + r.stderr
    a = subprocess.run([sys.executable, analysis, dump, "--json", result, *analysis_args], cwd=folder,
                       capture_output=True, text=True)
    if a.returncode != 0:
        return None, a.stdout + a.stderr
    with open(os.path.join(folder, result)) as f:
        return json.load(f), a.stdout


def run_key(script, variables, np_=1, threads=1, lmp=None, not_in_key=()):
    """what a finished run's record must match to be reused (not_in_key: variables that do not
    change what the run computes, e.g. how often it writes restart files)"""
    script = os.path.abspath(script)
    var = {str(k): str(v) for k, v in (variables or {}).items() if k not in not_in_key}
    return dict(script=os.path.relpath(script, TOP), var=var, np=np_, threads=threads, scene=scene_digest(script),
                plugin=plugin_digest(lmp), lammps=lammps_digest(lmp))


def why_rerun(old, key):
    """why a run whose record is `old` runs again for `key` (None: it is reused)"""
    if not old:
        return "no record of it"
    if old.get("status") != "ok":
        return "its last run " + ("did not finish" if old.get("status") == "running" else "failed")
    k = old.get("key", {})
    why = []
    a, b = k.get("var", {}), key["var"]
    for n in sorted(set(a) | set(b)):
        if a.get(n) != b.get(n):
            why.append(f"{n} {a.get(n, '(unset)')} -> {b.get(n, '(unset)')}")
    for n, what in (("np", "ranks"), ("threads", "threads")):
        if k.get(n) != key[n]:
            why.append(f"{what} {k.get(n)} -> {key[n]}")
    if k.get("script") != key["script"]:
        why.append(f"input {k.get('script')} -> {key['script']}")
    elif k.get("scene") != key["scene"]:
        why.append("the scene changed (its input or the materials)")
    if k.get("plugin") != key["plugin"]:
        why.append("another plugin build")
    if k.get("lammps") != key["lammps"]:
        why.append("another LAMMPS build")
    return "; ".join(why) or None


def read_record(folder):
    """the run record of a folder (None: none, or one cut short)"""
    f = os.path.join(folder, RECORD)
    try:
        with open(f) as fh:
            return json.load(fh)
    except (OSError, ValueError):
        return None


def _write_record(folder, rec):
    tmp = os.path.join(folder, RECORD + ".tmp")
    with open(tmp, "w") as f:
        json.dump(rec, f, indent=1)
    os.replace(tmp, os.path.join(folder, RECORD))    # (a kill leaves the old record or the new)


def last_thermo(path, columns):
    """the named columns of the last thermo row of a log, as text (None before the first row)"""
    try:
        with open(path, errors="replace") as f:
            lines = f.readlines()[-400:]
    except OSError:
        return None
    head = None
    for k in range(len(lines) - 1, -1, -1):
        w = lines[k].split()
        if w and w[0] == "Step":
            head = (k, w)
            break
    if not head:
        return None
    k, cols = head
    row = None
    for line in lines[k + 1:]:
        w = line.split()
        if len(w) == len(cols):
            try:
                [float(x) for x in w]
            except ValueError:
                continue
            row = w
    if not row:
        return None
    return ", ".join(f"{c} {row[cols.index(c)]}" for c in columns if c in cols)


def error_of(folder, log, screen):
    """the first ERROR line LAMMPS wrote (log, then screen)"""
    for f in (log, screen):
        p = os.path.join(folder, f) if f else None
        if p and os.path.exists(p):
            with open(p, errors="replace") as fh:
                m = re.search(r"^ERROR.*", fh.read(), re.M)
            if m:
                return m.group(0)
    return None


def execute(name, script, variables, folder, np_=1, threads=1, lmp=None, log="log.lammps", screen="screen.out",
            timeout=None, resume=(), progress=("Step", "Time"), not_in_key=(), say=print, launcher=None):
    """Runs `script` in `folder` unless the folder's record shows a finished run of the same key.
    Returns the record: key, status ("ok" or "failed"), message, wall, cached (bool: the stored
    record of an earlier run), why (the reason it ran again), loop costs.  A failure is a result, not an exception.
    resume: restart files to continue an interrupted run of the same key from, newest first
    (the input reads the variable `resume`); one LAMMPS cannot read is set aside and the next
    tried.  progress: thermo columns printed every PROGRESS_EVERY s while it runs (from the log:
    the input flushes it with thermo_modify flush yes)."""
    key = run_key(script, variables, np_, threads, lmp, not_in_key)
    old = read_record(folder)
    why = why_rerun(old, key)
    if why is None:
        return dict(old, cached=True, why=None)
    # an interrupted or failed run of the same key with restart files continues from them
    files = [f for f in resume if os.path.exists(f)]
    interrupted = old is not None and old.get("status") in ("running", "failed") and old.get("key") == key and files
    if not interrupted:
        files = []
        if os.path.isdir(folder):
            shutil.rmtree(folder)
    os.makedirs(folder, exist_ok=True)
    rec = dict(key=key, name=name, status="running", cached=False, why=why)
    _write_record(folder, rec)
    t0 = time.time()
    extra = ["-pk", "omp", str(threads)] if threads > 1 else []
    done = threading.Event()
    current = [log]    # the log of the attempt running

    def report_progress():
        while not done.wait(PROGRESS_EVERY):
            row = last_thermo(os.path.join(folder, current[0]), progress)
            if row:
                say(f"      {name}: {row} ({time.time() - t0:.0f} s)", flush=True)
    if progress:
        threading.Thread(target=report_progress, daemon=True).start()
    status, message, this_log = "failed", None, log
    try:
        for k, start in enumerate(files or [None]):
            var = dict(variables or {})
            this_log = log
            if start:
                var["resume"] = os.path.basename(start)
                stem, ext = os.path.splitext(log)
                # (each resumption keeps its log: name.resume.log, name.resume2.log, ...)
                n = 1
                while os.path.exists(os.path.join(folder, f"{stem}.resume{n if n > 1 else ''}{ext}")):
                    n += 1
                this_log = f"{stem}.resume{n if n > 1 else ''}{ext}"
                current[0] = this_log
                say(f"        {name}: resuming from {os.path.basename(start)}", flush=True)
            with open(os.path.join(folder, screen), "w") as out:
                try:
                    p = run(script, var, cwd=folder, np_=np_, lmp=lmp, log=this_log, threads=threads, stdout=out,
                            extra=extra, timeout=timeout, launcher=launcher)
                    code = p.returncode
                except subprocess.TimeoutExpired:
                    status, message = "failed", f"no answer within {timeout} s (stopped)"
                    break
            message = error_of(folder, this_log, screen)
            if code == 0 and not message:
                status = "ok"
                break
            message = message or f"exit {code}"
            if start and k + 1 < len(files):
                with open(os.path.join(folder, this_log), errors="replace") as f:
                    readable = "read_restart CPU" in f.read()
                if not readable:
                    os.replace(start, start + ".unreadable")
                    say(f"        {name}: {os.path.basename(start)} cannot be read (renamed *.unreadable)",
                        flush=True)
                    continue
            break
    finally:
        done.set()
    rec.update(status=status, message=message, wall=time.time() - t0, resumed=bool(files), log=this_log)
    if os.path.exists(os.path.join(folder, this_log)):
        with open(os.path.join(folder, this_log), errors="replace") as f:
            add_costs(rec, f.read())
    if "cpu_seconds" not in rec:    # (a run stopped early: its cost to the stop)
        rec["cpu_seconds"] = rec["wall"] * np_ * threads
    _write_record(folder, rec)
    return rec


def add_costs(rec, text):
    """the loop time, steps, atoms, CPU seconds and particle-steps per second of a log into rec"""
    lt = loop_totals(text) if text else None
    if lt:
        secs, procs, steps, atoms = lt
        # (LAMMPS counts ranks x threads as its "procs")
        rec.update(loop_seconds=secs, steps=steps, atoms=atoms, cpu_seconds=secs * procs,
                   pss=steps * atoms / secs if secs > 0 else float("nan"))
    return rec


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
