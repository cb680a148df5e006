#!/usr/bin/env python3
"""CTest lagrangian.linear_stability: Gerstner's wave's linear stability against the label solver.

validation/scripts/gerstner_stability.py linearises the label equations about the exact wave and
solves the eigenproblem in labels moving with it. Checked here:
  1. the linear limit is neutral (every eigenvalue on the imaginary axis);
  2. at kA = 0.3 the only growth is the prescribed bottom line's: a real pair whose size follows
     the bottom orbits' radius A e^(-k H), so one wavelength deeper it is e^(2 pi) smaller;
  3. at kA = 0.6 the wave is unstable, and both row choices give the same eigenvalue (a property
     of the equations, not of the rows);
  4. at kA = 0.9 the solver's measured growth (position error against the exact wave, in its own
     run, which then stops) is the leading eigenvalue of the same discretisation, for both row
     choices.
Usage: linear_stability.py PARALLAX_BINARY REPOSITORY_ROOT WORK_DIRECTORY
"""
import csv
import json
import math
import os
import subprocess
import sys

import numpy as np

parallax, root, work = sys.argv[1:4]
sys.path.insert(0, os.path.join(root, "validation", "scripts"))
import gerstner_stability as gs  # noqa: E402

failures = []


def check(ok, what):
    print(("ok      " if ok else "FAILED  ") + what, flush=True)
    if not ok:
        failures.append(what)


def leading(ka, na, nb, rows, depth=1.0):
    lam, omega = gs.growth(ka, na, nb, rows, depth=depth)
    return lam[0], omega


# 1. The linear limit is neutral.
for rows in ("legendre", "gauss"):
    lam, omega = leading(1e-4, 13, 12, rows)
    check(abs(lam.real) < 1e-6 * omega,
          f"kA = 1e-4, 13 x 12, {rows} rows: max Re(lambda) = {lam.real:.2e} 1/s, below 1e-6 omega")

# 2. At kA = 0.3 the bottom's pair, and nothing else.
shallow, omega = leading(0.3, 13, 12, "legendre", depth=1.0)
deep, _ = leading(0.3, 13, 24, "legendre", depth=2.0)
ratio = shallow.real / deep.real
check(abs(shallow.imag) < 1e-8 * omega and abs(ratio / math.exp(2 * math.pi) - 1) < 0.02,
      f"kA = 0.3: the largest growth is real, {shallow.real:.3e} 1/s at depth 1 and {deep.real:.3e} "
      f"at depth 2: ratio {ratio:.1f}, e^(2 pi) = {math.exp(2 * math.pi):.1f} within 2 %")

# 3. At kA = 0.6 an instability of the equations.
a, omega = leading(0.6, 17, 24, "legendre")
b, _ = leading(0.6, 17, 24, "gauss")
same = abs(a.real - b.real) < 1e-3 * abs(a) and abs(abs(a.imag) - abs(b.imag)) < 1e-3 * abs(a)
check(a.real > 1e-2 * omega and same,
      f"kA = 0.6, 17 x 24: Legendre rows {a.real:.4f} +- {abs(a.imag):.3f}i, Chebyshev rows "
      f"{b.real:.4f} +- {abs(b.imag):.3f}i 1/s: unstable (> 0.01 omega) and the same within 0.1 %")

# 4. At kA = 0.9 the solver grows at the analysis' rate.
scene = os.path.join(root, "validation", "cases", "gerstner-deep.yaml")
for rows, analysis in (("legendre", "legendre"), ("chebyshev", "gauss")):
    out = os.path.join(work, f"linear-stability-{rows}")
    run = subprocess.run(
        [parallax, "run", scene, "--solver", "lagrangian", "--level", "1", "-q", "--no-fields", "--force",
         "-o", out, "--set", "initial.gerstner.steepness=0.9", "--set",
         "solvers.lagrangian.grid_scale_limit=1", "--set", f"solvers.lagrangian.rows={rows}",
         "--set", "monitor.interval=0.002"],
        capture_output=True, text=True)
    with open(os.path.join(out, "summary.json")) as fh:
        status = json.load(fh).get("status")
    with open(os.path.join(out, "monitor.csv")) as fh:
        table = list(csv.DictReader(fh))
    t = np.array([float(r["t"]) for r in table])
    err = np.array([float(r["position_error"]) for r in table])
    # the exponential rise from 1e-3 A (past the time error) to 2e-2 A (before it turns nonlinear)
    i0, i1 = int(np.argmax(err > 1e-3)), int(np.argmax(err > 2e-2))
    if i1 - i0 < 10:
        check(False, f"kA = 0.9, {rows} rows: the position error does not rise through [1e-3, 2e-2] "
                     f"(status {status}, exit {run.returncode}: {run.stderr.strip()[-300:]})")
        continue
    measured = np.polyfit(t[i0:i1], np.log(err[i0:i1]), 1)[0]
    lam, omega = leading(0.9, 17, 16, analysis)
    check(status != "ok" and abs(measured / lam.real - 1) < 0.05,
          f"kA = 0.9, 17 x 16, {rows} rows: the solver's error grows at {measured:.2f} 1/s "
          f"(t = {t[i0]:.3f} to {t[i1]:.3f} s), the analysis' leading eigenvalue is "
          f"{lam.real:.2f} 1/s: within 5 %; the run stopped ({status})")

if failures:
    sys.exit(f"{len(failures)} check(s) failed")
