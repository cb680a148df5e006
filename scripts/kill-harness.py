#!/usr/bin/python3
"""Killed runs (issue 25): SIGKILL every solver at random moments, restart, and check nothing is lost.

For each case below (one solver on a short scene, with many small checkpoints), the harness

1. runs the case once uninterrupted (the reference), one rank, OMP_NUM_THREADS=1;
2. starts a fresh run and kills it with SIGKILL at a random moment, restarts it with
   `parallax run --restart DIR`, kills that, and so on until the run ends by itself ("a chain"); a
   new chain starts while kills remain. Each kill is one of two kinds, drawn at random (seeded):
   - `random`: at a moment uniform in [0, T) after the process started, T the reference run's wall
     time (process start to exit, start-up included);
   - `write`: after a random wait, the harness polls for a new `checkpoint.h5.tmp` (one created by
     this process) and kills as soon as it appears, after a random 0-1 ms more;
   - `monitor`: as soon as the process (re)writes monitor.csv (a restart rewrites it from the rows
     up to its checkpoint), after a random 0-3 ms more.
   The kinds are drawn with probabilities 0.45 random, 0.35 write, 0.2 monitor.
   Whether a kill landed during a checkpoint write is measured afterwards, never assumed: a
   `checkpoint.h5.tmp` is left that this process created or rewrote (its inode, mtime or size differs
   from the one left before it started), i.e. the process died between creating the temporary file
   and renaming it over checkpoint.h5. Kills that leave a field file (fields/NNNNNN.h5) that the
   index does not list landed during a field write, counted too;
3. checks, after every kill:
   - checkpoint.h5, when present, opens with h5py and every dataset in it reads, and its run/time
     is not earlier than the checkpoint the killed process started from (no progress is lost);
   - monitor.csv holds the reference's header and every reference row up to the checkpoint's
     time, byte for byte (those rows were flushed before the checkpoint; a restart reads them);
   - fields.xdmf (when present) is well-formed XML whose output times are a prefix of the
     reference's, holding at least every output up to the checkpoint's time (written before it), each listed output's XML equals the reference's, and every DataItem names an HDF5
     file and dataset that h5py opens and reads with the stated dimensions, holding the same
     bytes as the reference run's dataset at that output; fields/index.json (what a restart reads)
     parses and lists the same outputs or one more (a kill between its rename and the XDMF's);
   - then the run continues: with a checkpoint, `--restart DIR` must start and either be killed
     later by the harness or end by itself with exit 0. Without one (the kill came before the first
     checkpoint was complete), `--restart DIR` must refuse cleanly (exit 1 or 2, a message naming
     checkpoint.h5, no crash), and the correct recovery is a fresh start into the same directory
     (the same command as the first start), which the harness then runs;
4. when a chain's run ends by itself: exit 0, summary.json `status: ok`, and summary.json equal to the
   reference's bitwise (every number compared as the JSON text's double, NaN and null included),
   except the wall-clock entries: top-level `wall_seconds` and `peak_memory_mb`, and every metric
   (and error) whose name ends in `_per_second` or `_seconds` (throughput and the SPH timers:
   `cell_steps_per_second`, `mode_steps_per_second`, `particle_steps_per_second`,
   `label_steps_per_second`, `neighbour_search_seconds`, `interaction_seconds`,
   `integration_seconds`, ...). monitor.csv must equal the reference's byte for byte, and the
   fields as in 3 with every output present.

A kill is survived when its own checks passed, the process started after it did not fail, and the
chain it belongs to ended with a summary equal to the reference's. Prints per case: kills tried
(SIGKILLs delivered to a live process), survived, landed during a checkpoint write, before the first
checkpoint, during a field write, mismatches (summary, monitor or field bytes differing from the
reference) and other failures. Exit status 1 on any failure.

Run with /usr/bin/python3 (numpy, h5py): scripts/kill-harness.py [--kills 30] [--seed 1] [--quick]
[--cases exact,sph] [-v]. The scratch directory (--work) keeps the run directories and the logs of
the processes of every case that failed, and a copy of a run directory as a failing kill left it.
"""

import argparse
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

import h5py
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# name, scene, solver, level, extra --set overrides, and the overrides --quick adds (half the run).
# Checkpoint intervals give 50-100 checkpoints a run.
CASES = [
    ("exact", "validation/cases/taylor-green-2d.yaml", "exact", 1,
     ["output.checkpoint_interval=0.005"], ["time.end=0.5"]),
    ("eulerian", "validation/cases/taylor-green-2d.yaml", "eulerian", 1,
     ["output.checkpoint_interval=0.01"], ["time.end=0.5"]),
    ("sph", "validation/cases/taylor-green-2d.yaml", "sph", 1,
     ["output.checkpoint_interval=0.01"], ["time.end=0.5"]),
    ("spectral", "validation/cases/taylor-green-2d.yaml", "spectral", 0,
     ["solvers.spectral.levels=[{cells: [64, 64]}]", "output.checkpoint_interval=0.01"],
     ["time.end=0.5"]),
    ("lagrangian-q2", "validation/cases/gerstner-deep-period.yaml", "lagrangian", 1,
     ["output.checkpoint_interval=0.01"], ["time.periods=0.5"]),
    ("lagrangian-spectral", "validation/cases/gerstner-deep-compare.yaml", "lagrangian", 0,
     ["output.checkpoint_interval=0.02"], ["time.periods=0.5"]),
]

# Wall-clock entries, the only ones not compared.
EXCLUDED_TOP = {"wall_seconds", "peak_memory_mb"}


def wall_clock_metric(name):
    return name.endswith("_per_second") or name.endswith("_seconds")


def child_env():
    env = dict(os.environ)
    env["OMP_NUM_THREADS"] = "1"
    env["OMP_WAIT_POLICY"] = "passive"
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
    env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
    return env


def tmp_stat(path):
    try:
        s = os.stat(path)
        return (s.st_ino, s.st_mtime_ns, s.st_size)
    except FileNotFoundError:
        return None


class Process:
    """One `parallax run`, its output kept in files beside the run directory."""

    def __init__(self, args, log_stem):
        self.args = args
        self.log_stem = log_stem
        self.out = open(log_stem + ".out", "wb")
        self.err = open(log_stem + ".err", "wb")
        self.start = time.monotonic()
        self.p = subprocess.Popen(args, stdout=self.out, stderr=self.err, env=child_env(),
                                  cwd=ROOT)

    def wait(self, timeout):
        try:
            rc = self.p.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.p.kill()
            self.p.wait()
            rc = None  # hung
        self.out.close()
        self.err.close()
        return rc

    def stderr_tail(self, n=600):
        with open(self.log_stem + ".err", "rb") as f:
            text = f.read().decode(errors="replace")
        with open(self.log_stem + ".out", "rb") as f:
            text = f.read().decode(errors="replace")[-n:] + text
        return text[-n:].strip()


def kill_at(proc, rng, kind, t_ref, tmp_path, stale, monitor_path, monitor_stale, limit):
    """Sends SIGKILL as `kind` says; returns the seconds after start it was sent, or None when the
    process ended first (or outlived `limit` seconds: the caller's wait reports the hang)."""
    p = proc.p

    def hung():
        return time.monotonic() - proc.start > limit
    if kind == "monitor":  # as soon as this process (re)writes monitor.csv, then 0-3 ms more
        extra = rng.uniform(0.0, 3e-3)
        polls = 0
        while tmp_stat(monitor_path) in (None, monitor_stale):
            polls += 1
            if polls % 256 == 0 and (p.poll() is not None or hung()):
                return None
        t_seen = time.monotonic()
        while time.monotonic() - t_seen < extra:
            pass
    elif kind == "random":
        deadline = proc.start + rng.uniform(0.0, t_ref)
        while True:
            now = time.monotonic()
            if p.poll() is not None:
                return None
            if now >= deadline:
                break
            time.sleep(min(0.002, deadline - now))
    else:  # "write": wait, then poll for a new checkpoint.h5.tmp
        deadline = proc.start + rng.uniform(0.0, 0.8 * t_ref)
        extra = rng.uniform(0.0, 1e-3)
        while time.monotonic() < deadline:
            if p.poll() is not None:
                return None
            time.sleep(0.002)
        polls = 0
        while True:
            s = tmp_stat(tmp_path)
            if s is not None and s != stale:
                break
            polls += 1
            if polls % 256 == 0 and (p.poll() is not None or hung()):
                return None
        t_seen = time.monotonic()
        while time.monotonic() - t_seen < extra:
            pass
    try:
        os.kill(p.pid, signal.SIGKILL)
    except ProcessLookupError:
        return None
    return time.monotonic() - proc.start


# ---------------------------------------------------------------------------------------------
# Field checks


def xdmf_steps(path):
    """The temporal collection's children of a fields.xdmf (raises on malformed XML)."""
    tree = ET.parse(path)
    root = tree.getroot()
    if root.tag != "Xdmf":
        raise ValueError("root element is <%s>, not <Xdmf>" % root.tag)
    domain = root.find("Domain")
    if domain is None:
        raise ValueError("no <Domain>")
    series = domain.find("Grid")
    if series is None or series.get("CollectionType") != "Temporal":
        raise ValueError("no temporal <Grid> collection")
    return list(series.findall("Grid"))


def step_time(step):
    t = step.find("Time")
    if t is None:
        raise ValueError("an output without <Time>")
    return t.get("Value")


def read_dataitems(step, run_dir, cache):
    """Every DataItem of one output: {(file, dataset): array}, opened and read with h5py."""
    out = {}
    for item in step.iter("DataItem"):
        ref = (item.text or "").strip()
        if ":/" not in ref:
            raise ValueError("DataItem '%s' names no file:/dataset" % ref)
        fname, dset = ref.split(":/", 1)
        dims = tuple(int(d) for d in item.get("Dimensions", "").split())
        path = os.path.join(run_dir, fname)
        if path not in cache:
            cache[path] = h5py.File(path, "r")
        d = cache[path][dset]
        if tuple(d.shape) != dims:
            raise ValueError("%s:/%s has shape %s, the XDMF says %s" % (fname, dset, d.shape, dims))
        out[(fname, dset)] = np.asarray(d[()])
    return out


def element_text(e):
    """An element's XML without the whitespace that follows it (which depends on its neighbour)."""
    tail, e.tail = e.tail, None
    text = ET.tostring(e)
    e.tail = tail
    return text


class Reference:
    def __init__(self, run_dir):
        self.dir = run_dir
        with open(os.path.join(run_dir, "summary.json")) as f:
            self.summary_text = f.read()
        self.summary = json.loads(self.summary_text)
        with open(os.path.join(run_dir, "monitor.csv"), "rb") as f:
            self.monitor = f.read()
        self.steps = xdmf_steps(os.path.join(run_dir, "fields.xdmf"))
        self.times = [step_time(s) for s in self.steps]
        self.xml = [element_text(s) for s in self.steps]
        cache = {}
        try:
            self.data = [read_dataitems(s, run_dir, cache) for s in self.steps]
        finally:
            for f in cache.values():
                f.close()


def check_fields(run_dir, ref, complete):
    """Problems with the fields of a run directory against the reference (a list of strings);
    `complete`: every output must be there (a finished run). Returns (problems, mismatches,
    listed outputs, stray field files)."""
    problems, mismatches = [], []
    xdmf = os.path.join(run_dir, "fields.xdmf")
    fields_dir = os.path.join(run_dir, "fields")
    listed = 0
    referenced = set()
    if os.path.exists(xdmf):
        cache = {}
        try:
            steps = xdmf_steps(xdmf)
            listed = len(steps)
            times = [step_time(s) for s in steps]
            if times != ref.times[:len(times)]:
                problems.append("fields.xdmf times %s are not a prefix of the reference's" % times)
            for i, s in enumerate(steps[:len(ref.steps)]):
                if element_text(s) != ref.xml[i]:
                    problems.append("fields.xdmf output %d differs from the reference's XML" % i)
                    continue
                data = read_dataitems(s, run_dir, cache)
                referenced.update(os.path.normpath(os.path.join(run_dir, k[0])) for k in data)
                for key, a in data.items():
                    b = ref.data[i][key]
                    if a.dtype != b.dtype or a.shape != b.shape or a.tobytes() != b.tobytes():
                        mismatches.append("field %s:/%s (t = %s) differs from the reference" %
                                          (key[0], key[1], times[i]))
        except Exception as e:  # malformed XML, unreadable HDF5, missing dataset
            problems.append("fields: %s: %s" % (type(e).__name__, e))
        finally:
            for f in cache.values():
                f.close()
    elif complete:
        problems.append("no fields.xdmf")
    if complete and listed != len(ref.steps):
        problems.append("fields.xdmf lists %d outputs, the reference %d" % (listed, len(ref.steps)))
    index = os.path.join(fields_dir, "index.json")
    if os.path.exists(index):
        try:
            with open(index) as f:
                entries = json.load(f)["entries"]
            if not listed <= len(entries) <= listed + 1:
                problems.append("fields/index.json lists %d outputs, fields.xdmf %d" %
                                (len(entries), listed))
        except Exception as e:
            problems.append("fields/index.json: %s: %s" % (type(e).__name__, e))
    stray = 0
    if os.path.isdir(fields_dir):
        for name in os.listdir(fields_dir):
            if name.endswith(".h5") and os.path.normpath(os.path.join(fields_dir,
                                                                      name)) not in referenced:
                stray += 1
    return problems, mismatches, listed, stray


def check_monitor(path, ref, t_checkpoint):
    """monitor.csv after a kill: the header and every row up to the checkpoint's time, as the
    reference's (text)."""
    want = ref.monitor.decode().split("\n")
    header, rows = want[0], [r for r in want[1:] if r]
    due = [r for r in rows if float(r.split(",")[0]) <= t_checkpoint]
    try:
        with open(path, "rb") as f:
            have = f.read().decode(errors="replace").split("\n")
    except FileNotFoundError:
        return ["monitor.csv is gone (the checkpoint at t = %r needs %d rows)" %
                (t_checkpoint, len(due))]
    if have[0] != header:
        return ["monitor.csv: the header differs from the reference's"]
    got = have[1:1 + len(due)]
    if got != due:
        lost = next((i for i, (a, b) in enumerate(zip(got, due)) if a != b), len(got))
        return ["monitor.csv holds %d of the %d rows up to the checkpoint at t = %r (%d bytes)" %
                (lost, len(due), t_checkpoint, sum(len(x) + 1 for x in have) - 1)]
    return []


def check_checkpoint(run_dir):
    """(time, step) of checkpoint.h5 after reading every dataset, None when absent; raises when
    unreadable."""
    path = os.path.join(run_dir, "checkpoint.h5")
    if not os.path.exists(path):
        return None
    with h5py.File(path, "r") as f:
        def read(name, obj):
            if isinstance(obj, h5py.Dataset):
                obj[()]
        f.visititems(read)
        return float(f["run/time"][()]), int(f["run/step"][()])


def compare_summary(summary, ref):
    """The entries of summary.json that differ from the reference's (excluded: wall-clock ones)."""
    diffs = []

    def same(a, b):  # bitwise for numbers, recursively
        if isinstance(a, float) or isinstance(b, float):
            return (isinstance(a, float) and isinstance(b, float) and
                    np.float64(a).tobytes() == np.float64(b).tobytes())
        if isinstance(a, dict) and isinstance(b, dict):
            return a.keys() == b.keys() and all(same(a[k], b[k]) for k in a)
        if isinstance(a, list) and isinstance(b, list):
            return len(a) == len(b) and all(same(x, y) for x, y in zip(a, b))
        return type(a) is type(b) and a == b

    for key in sorted(set(summary) | set(ref)):
        if key in EXCLUDED_TOP:
            continue
        a, b = summary.get(key, "<absent>"), ref.get(key, "<absent>")
        if key in ("metrics", "errors") and isinstance(a, dict) and isinstance(b, dict):
            for m in sorted(set(a) | set(b)):
                if wall_clock_metric(m):
                    continue
                x, y = a.get(m, "<absent>"), b.get(m, "<absent>")
                if not same(x, y):
                    diffs.append("%s.%s: %r, reference %r" % (key, m, x, y))
        elif not same(a, b):
            diffs.append("%s: %r, reference %r" % (key, a, b))
    return diffs


# ---------------------------------------------------------------------------------------------


class CaseResult:
    def __init__(self, name):
        self.name = name
        self.tried = self.survived = self.in_write = self.before_first = self.in_field_write = 0
        self.mismatches = 0
        self.failures = []  # every problem, one line each
        self.chains = 0
        self.seconds = 0.0


def run_case(case, exe, work, kills, rng, verbose, quick):
    name, scene, solver, level, sets, quick_sets = case
    if quick:
        sets = sets + quick_sets
    res = CaseResult(name)
    t0 = time.monotonic()
    case_dir = os.path.join(work, name)
    os.makedirs(case_dir)
    fresh_args = [exe, "run", os.path.join(ROOT, scene), "--solver", solver, "--level",
                  str(level), "-q"]
    for s in sets:
        fresh_args += ["--set", s]

    def fresh(run_dir):
        return fresh_args + ["--out", run_dir]

    # The reference.
    ref_dir = os.path.join(case_dir, "reference")
    p = Process(fresh(ref_dir), ref_dir + ".log")
    rc = p.wait(timeout=600)
    t_ref = time.monotonic() - p.start
    if rc != 0:
        res.failures.append("reference run: exit %s: %s" % (rc, p.stderr_tail()))
        return res
    ref = Reference(ref_dir)
    if ref.summary.get("status") != "ok":
        res.failures.append("reference run: status %s" % ref.summary.get("status"))
        return res
    problems, mismatches, _, _ = check_fields(ref_dir, ref, True)
    if problems or mismatches:
        res.failures += ["reference: " + s for s in problems + mismatches]
        return res
    timeout = max(120.0, 30.0 * t_ref)

    attempts = 0
    while res.tried < kills and attempts < 4 * kills + 10:
        res.chains += 1
        run_dir = os.path.join(case_dir, "chain%02d" % res.chains)
        tmp_path = os.path.join(run_dir, "checkpoint.h5.tmp")
        chain_kills = []  # per kill: its own checks passed and the process after it did not fail
        chain_ok = True
        args = fresh(run_dir)
        start_ckpt = None  # the checkpoint the process starts from (time), None: a fresh start
        number = 0
        while True:
            number += 1
            stale = tmp_stat(tmp_path)
            monitor_path = os.path.join(run_dir, "monitor.csv")
            monitor_stale = tmp_stat(monitor_path)
            proc = Process(args, os.path.join(case_dir, "chain%02d-%02d" % (res.chains, number)))
            killed_at = None
            kind = None
            if res.tried < kills:
                attempts += 1
                r = rng.random()
                kind = "write" if r < 0.35 else "monitor" if r < 0.55 else "random"
                killed_at = kill_at(proc, rng, kind, t_ref, tmp_path, stale, monitor_path,
                                    monitor_stale, timeout)
            rc = proc.wait(timeout)
            if chain_kills and rc not in (0, -signal.SIGKILL):
                # The process after the previous kill failed: that kill was not survived.
                chain_kills[-1] = False
            if killed_at is not None and rc == -signal.SIGKILL:
                res.tried += 1
                ok = True
                in_write = tmp_stat(tmp_path) not in (None, stale)
                res.in_write += in_write
                try:
                    ck = check_checkpoint(run_dir)
                except Exception as e:
                    ck = "unreadable"
                    ok = False
                    res.failures.append("%s kill %d: checkpoint.h5 unreadable: %s" %
                                        (run_dir, res.tried, e))
                if ck is None and start_ckpt is not None:
                    ok = False
                    res.failures.append("%s kill %d: checkpoint.h5 vanished" % (run_dir, res.tried))
                if isinstance(ck, tuple) and start_ckpt is not None and ck[0] < start_ckpt:
                    ok = False
                    res.failures.append("%s kill %d: checkpoint went back from t = %r to %r" %
                                        (run_dir, res.tried, start_ckpt, ck[0]))
                problems, mism, listed, stray = check_fields(run_dir, ref, False)
                res.in_field_write += stray > 0
                if isinstance(ck, tuple):
                    # Every output at or before the checkpoint's time was committed (index and
                    # XDMF) before that checkpoint was written: none of them may be missing.
                    due = sum(1 for t in ref.times if float(t) <= ck[0])
                    if listed < due:
                        problems.append("fields.xdmf lists %d outputs, but %d were written by the "
                                        "checkpoint's time %r" % (listed, due, ck[0]))
                    # Likewise monitor.csv's rows: flushed before the checkpoint, the restart reads
                    # them back.
                    problems += check_monitor(monitor_path, ref, ck[0])
                if problems or mism:
                    ok = False
                    res.mismatches += len(mism) > 0
                    # The directory as the kill left it, for a look afterwards.
                    shutil.copytree(run_dir, "%s-kill%02d" % (run_dir, res.tried))
                    res.failures += ["%s kill %d: %s" % (run_dir, res.tried, s)
                                     for s in problems + mism[:3]]
                if verbose:
                    print("  %s kill %d (%s) at %.3f s: checkpoint %s%s, %d outputs listed%s" %
                          (name, res.tried, kind, killed_at, ck,
                           ", during a checkpoint write" if in_write else "", listed,
                           ", a field file unlisted" if stray else ""), flush=True)
                chain_kills.append(ok)
                if ck is None:
                    # Killed before the first checkpoint: --restart must refuse cleanly, then a
                    # fresh start into the same directory is the recovery.
                    res.before_first += 1
                    probe = Process([exe, "run", "--restart", run_dir, "-q"],
                                    os.path.join(case_dir, "chain%02d-%02d-norestart" %
                                                 (res.chains, number)))
                    prc = probe.wait(timeout)
                    msg = probe.stderr_tail()
                    if prc not in (1, 2) or "checkpoint.h5" not in msg:
                        chain_kills[-1] = False
                        res.failures.append("%s: --restart without a checkpoint: exit %s: %s" %
                                            (run_dir, prc, msg))
                    args = fresh(run_dir)
                    start_ckpt = None
                elif ck == "unreadable":
                    chain_ok = False
                    break
                else:
                    args = [exe, "run", "--restart", run_dir, "-q"]
                    start_ckpt = ck[0]
                continue
            # The run ended by itself (or a kill came too late).
            if rc != 0:
                chain_ok = False
                res.failures.append("%s: run %d ended with exit %s: %s" %
                                    (run_dir, number, rc, proc.stderr_tail()))
                break
            try:
                with open(os.path.join(run_dir, "summary.json")) as f:
                    summary = json.load(f)
            except Exception as e:
                chain_ok = False
                res.failures.append("%s: summary.json: %s" % (run_dir, e))
                break
            diffs = compare_summary(summary, ref.summary)
            with open(os.path.join(run_dir, "monitor.csv"), "rb") as f:
                monitor = f.read()
            if monitor != ref.monitor:
                diffs.append("monitor.csv differs from the reference's (%d bytes, reference %d)" %
                             (len(monitor), len(ref.monitor)))
            problems, mism, _, _ = check_fields(run_dir, ref, True)
            diffs += mism
            if diffs:
                res.mismatches += 1
            if diffs or problems:
                chain_ok = False
                res.failures += ["%s: final: %s" % (run_dir, s) for s in diffs + problems]
            break
        res.survived += sum(1 for ok in chain_kills if ok and chain_ok)
    if res.tried < kills:
        res.failures.append("only %d of %d kills landed on a live process" % (res.tried, kills))
    res.seconds = time.monotonic() - t0
    return res


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--parallax", default=os.path.join(ROOT, "build", "app", "parallax"))
    ap.add_argument("--kills", type=int, default=30, help="kills per case (default 30)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--work", default="/tmp/parallax-kill-harness",
                    help="scratch directory (emptied first)")
    ap.add_argument("--cases", default=",".join(c[0] for c in CASES),
                    help="comma-separated case names: " + ", ".join(c[0] for c in CASES))
    ap.add_argument("--quick", action="store_true",
                    help="half-length runs (CI: tests/CMakeLists.txt, faults.kill_restart)")
    ap.add_argument("--keep", action="store_true", help="keep the run directories of passing cases")
    ap.add_argument("-v", "--verbose", action="store_true", help="one line per kill")
    a = ap.parse_args()
    wanted = a.cases.split(",")
    unknown = [w for w in wanted if w not in [c[0] for c in CASES]]
    if unknown:
        ap.error("unknown case(s): %s" % ", ".join(unknown))
    if os.path.exists(a.work):
        shutil.rmtree(a.work)
    os.makedirs(a.work)
    # A private copy: another build may replace the binary while the harness runs.
    exe = os.path.join(a.work, "parallax")
    shutil.copy2(a.parallax, exe)
    rng = random.Random(a.seed)
    results = []
    print("kill harness: %d kills per case, seed %d%s, %s" %
          (a.kills, a.seed, ", quick" if a.quick else "", a.parallax), flush=True)
    for case in CASES:
        if case[0] not in wanted:
            continue
        r = run_case(case, exe, a.work, a.kills, random.Random(rng.random()), a.verbose,
                     a.quick)
        results.append(r)
        print("%-20s tried %3d  survived %3d  during checkpoint write %3d  before first checkpoint "
              "%2d  during field write %2d  mismatches %d  failures %d  (%d chains, %.0f s)" %
              (r.name, r.tried, r.survived, r.in_write, r.before_first, r.in_field_write,
               r.mismatches, len(r.failures), r.chains, r.seconds), flush=True)
        for f in r.failures[:20]:
            print("    FAIL " + f, flush=True)
        if not r.failures and not a.keep:
            shutil.rmtree(os.path.join(a.work, r.name))
    failed = [r for r in results if r.failures or r.survived != r.tried]
    print("kill harness: %s" % ("FAILED: " + ", ".join(r.name for r in failed) if failed else "ok"))
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
