#!/usr/bin/env python3
"""The OpenFOAM peer on the 2D dam break (Koshizuka & Oka 1996, Martin & Moyce 1952): writes an
interFoam (two-phase VOF) case of the `dam-break-2d` scene, runs it and reads the surge front on the
floor, to compare with `parallax run validation/cases/dam-break-2d.yaml --solver sph`. Not part of
CI.

    python3 sph/bench/openfoam_dambreak.py --case /tmp/of/dam [--width 1] [--cells 50] \
        [--wall noSlip|slip] [--sigma 0] [--ranks 2]
    python3 sph/bench/openfoam_dambreak.py --case /tmp/of/dam --analyse-only

Needs Debian's `openfoam` package (v1912 on Debian 12: `apt-get install openfoam`).

The case: a water column of width L (--width) and height 2 L at the left wall of a tank 4 L wide
and 3 L high, open at the top (total pressure 0), square cells of side L / --cells; water (1000
kg/m^3, nu 1e-6 m^2/s) under air (1 kg/m^3, nu 1.48e-5 m^2/s), surface tension --sigma (N/m), the
walls no-slip or free-slip. The column is released at once from rest (no gate). Euler implicit in
time (interFoam's usual choice for this case), MULES with interface compression, Courant number
0.25. The front is where the volume fraction sampled on the floor's cell row first drops below 1/2
(linear between cell centres), as Z = x / L against T = t sqrt(2 g / L); the experiments give it
for L = 0.146 m (Koshizuka & Oka) and L = 2.25 in = 0.05715 m (Martin & Moyce), so --width picks
the scale (and with it the Reynolds and Weber numbers) while the geometry stays the same."""
import argparse
import glob
import math
import os
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
sys.path.insert(0, os.path.join(ROOT, "validation", "scripts"))
from openfoam_case import foam as run_foam, require, write  # noqa: E402

G = 9.81
WHO = "openfoam_dambreak"


def time_scale(width):
    """Seconds per unit of T = t sqrt(2 g / L)."""
    return 1.0 / math.sqrt(2.0 * G / width)


def write_case(case, a):
    for sub in ("system", "constant", "0"):
        os.makedirs(os.path.join(case, sub), exist_ok=True)
    L, n = a.width, a.cells
    nx, ny = 4 * n, 3 * n
    dx = L / n
    s = lambda name: os.path.join(case, "system", name)
    c = lambda name: os.path.join(case, "constant", name)
    verts = " ".join(f"({x} {y} {z})" for z in (0, dx) for (x, y) in
                     ((0, 0), (4 * L, 0), (4 * L, 3 * L), (0, 3 * L)))
    write(s("blockMeshDict"), "dictionary", "blockMeshDict", f"""convertToMeters 1;
vertices ({verts});
blocks (hex (0 1 2 3 4 5 6 7) ({nx} {ny} 1) simpleGrading (1 1 1));
edges ();
boundary
(
    leftWall {{ type wall; faces ((0 4 7 3)); }}
    rightWall {{ type wall; faces ((2 6 5 1)); }}
    lowerWall {{ type wall; faces ((1 5 4 0)); }}
    atmosphere {{ type patch; faces ((3 7 6 2)); }}
    frontAndBack {{ type empty; faces ((0 3 2 1) (4 5 6 7)); }}
);
""")
    tau = time_scale(L)
    end = a.end_T * tau
    out = a.every_T * tau
    write(s("controlDict"), "dictionary", "controlDict", f"""application interFoam;
startFrom startTime; startTime 0; stopAt endTime; endTime {end:.10g}; deltaT {1e-3 * tau:.6g};
writeControl adjustableRunTime; writeInterval {end:.10g}; purgeWrite 0; writeFormat ascii;
writePrecision 8; timeFormat general; timePrecision 10; runTimeModifiable false;
adjustTimeStep yes; maxCo {a.courant}; maxAlphaCo {a.courant}; maxDeltaT 1;
functions
{{
    floor
    {{
        type sets; libs ("libsampling.so");
        writeControl adjustableRunTime; writeInterval {out:.10g};
        interpolationScheme cell; setFormat raw; fields (alpha.water);
        sets (row {{ type uniform; axis x; nPoints {nx};
                     start ({0.5 * dx:.10g} {0.5 * dx:.10g} {0.5 * dx:.10g});
                     end ({4 * L - 0.5 * dx:.10g} {0.5 * dx:.10g} {0.5 * dx:.10g}); }});
    }}
}}
""")
    write(s("fvSchemes"), "dictionary", "fvSchemes", """ddtSchemes { default Euler; }
gradSchemes { default Gauss linear; }
divSchemes
{
    div(rhoPhi,U) Gauss linearUpwind grad(U);
    div(phi,alpha) Gauss vanLeer;
    div(phirb,alpha) Gauss linear;
    div(((rho*nuEff)*dev2(T(grad(U))))) Gauss linear;
}
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""")
    write(s("fvSolution"), "dictionary", "fvSolution", """solvers
{
    "alpha.water.*" { nAlphaCorr 2; nAlphaSubCycles 1; cAlpha 1; MULESCorr yes; nLimiterIter 3;
                      solver smoothSolver; smoother symGaussSeidel; tolerance 1e-8; relTol 0; }
    "pcorr.*" { solver PCG; preconditioner DIC; tolerance 1e-5; relTol 0; }
    p_rgh { solver PCG; preconditioner DIC; tolerance 1e-7; relTol 0.05; }
    p_rghFinal { $p_rgh; relTol 0; }
    U { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-7; relTol 0; }
}
PIMPLE { momentumPredictor no; nOuterCorrectors 1; nCorrectors 3; nNonOrthogonalCorrectors 0; }
relaxationFactors { equations { ".*" 1; } }
""")
    write(s("setFieldsDict"), "dictionary", "setFieldsDict", f"""defaultFieldValues
(volScalarFieldValue alpha.water 0);
regions
(
    boxToCell {{ box (-1 -1 -1) ({L:.10g} {2 * L:.10g} 1);
                 fieldValues (volScalarFieldValue alpha.water 1); }}
);
""")
    # Debian's OpenFOAM ships scotch as a stub: split along x into equal cell counts.
    write(s("decomposeParDict"), "dictionary", "decomposeParDict",
          f"numberOfSubdomains {a.ranks};\nmethod simple;\nsimpleCoeffs {{ n ({a.ranks} 1 1); "
          "delta 0.001; }\n")
    write(c("transportProperties"), "dictionary", "transportProperties", f"""phases (water air);
water {{ transportModel Newtonian; nu 1e-06; rho 1000; }}
air {{ transportModel Newtonian; nu 1.48e-05; rho 1; }}
sigma {a.sigma};
""")
    write(c("turbulenceProperties"), "dictionary", "turbulenceProperties",
          "simulationType laminar;\n")
    write(c("g"), "uniformDimensionedVectorField", "g",
          f"dimensions [0 1 -2 0 0 0 0];\nvalue (0 {-G} 0);\n")
    walls = "leftWall|rightWall|lowerWall"
    wall_u = "noSlip" if a.wall == "noSlip" else "slip"
    z = lambda name, cls, dims, internal, bc: write(
        os.path.join(case, "0", name), cls, name,
        f"dimensions {dims};\ninternalField uniform {internal};\nboundaryField\n{{\n{bc}"
        "    frontAndBack { type empty; }\n}\n")
    z("alpha.water", "volScalarField", "[0 0 0 0 0 0 0]", 0,
      f'    "({walls})" {{ type zeroGradient; }}\n'
      "    atmosphere { type inletOutlet; inletValue uniform 0; value uniform 0; }\n")
    z("U", "volVectorField", "[0 1 -1 0 0 0 0]", "(0 0 0)",
      f'    "({walls})" {{ type {wall_u}; }}\n'
      "    atmosphere { type pressureInletOutletVelocity; value uniform (0 0 0); }\n")
    z("p_rgh", "volScalarField", "[1 -1 -2 0 0 0 0]", 0,
      f'    "({walls})" {{ type fixedFluxPressure; value uniform 0; }}\n'
      "    atmosphere { type totalPressure; p0 uniform 0; }\n")



def read_reference(name):
    t, z = [], []
    for line in open(os.path.join(ROOT, "validation", "reference", f"dam_break_front_{name}.csv")):
        if line.startswith("#") or line.startswith("T"):
            continue
        a, b = line.split(",")
        t.append(float(a))
        z.append(float(b))
    return t, z


def interpolate(xs, ys, x):
    """ys at the first place where xs reaches x (linear), NaN if it never does."""
    for i in range(1, len(xs)):
        if xs[i] >= x:
            return ys[i - 1] + (ys[i] - ys[i - 1]) * (x - xs[i - 1]) / (xs[i] - xs[i - 1])
    return float("nan")


def front(path):
    """The first x along the floor row where alpha falls through 1/2, linear between centres."""
    pts = [tuple(map(float, l.split()[:2])) for l in open(path) if l.strip()]
    for (x0, a0), (x1, a1) in zip(pts, pts[1:]):
        if a0 >= 0.5 > a1:
            return x0 + (x1 - x0) * (a0 - 0.5) / (a0 - a1)
    return pts[-1][0]


def analyse(case, width):
    files = glob.glob(os.path.join(case, "postProcessing", "floor", "*", "row_alpha.water.xy"))
    if not files:
        sys.exit(f"{WHO}: no floor samples under {case}/postProcessing/floor")
    series = sorted((float(os.path.basename(os.path.dirname(f))), front(f)) for f in files)
    tau = time_scale(width)
    big_t = [0.0] + [t / tau for t, _ in series]
    z = [1.0] + [x / width for _, x in series]
    with open(os.path.join(case, "front.csv"), "w") as f:
        f.write("T,Z\n" + "".join(f"{a:.6f},{b:.6f}\n" for a, b in zip(big_t, z)))
    worst = 0.0
    for name in ("koshizuka_oka_1996", "martin_moyce_1952"):
        rt, rz = read_reference(name)
        rows = []
        for t, zr in zip(rt, rz):
            if t <= 0.0 or t > 2.5 + 1e-9 or t > big_t[-1]:
                continue
            zs = interpolate(big_t, z, t)
            worst = max(worst, abs(zs / zr - 1.0))
            # When the simulated front first reaches the measured Z: the delay read as a time.
            t_at = interpolate(z, big_t, zr)
            rows.append(f"T {t:.3f}: Z {zs:.3f} vs {zr:.3f} ({zs / zr - 1:+.3f}), reached at T "
                        f"{t_at:.3f} (dT {t - t_at:+.3f})")
        print(f"{name}:\n  " + "\n  ".join(rows))
    print(f"front_position_error_max {worst:.4f} (both sets, T <= 2.5); series in {case}/front.csv")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--case", required=True, help="case directory (created)")
    p.add_argument("--width", type=float, default=1.0, help="column width L in m")
    p.add_argument("--cells", type=int, default=50, help="cells across the column's width")
    p.add_argument("--wall", choices=("noSlip", "slip"), default="noSlip")
    p.add_argument("--sigma", type=float, default=0.0, help="surface tension in N/m")
    p.add_argument("--courant", type=float, default=0.25)
    p.add_argument("--end-T", type=float, default=2.6, help="end time in units of sqrt(L / 2 g)")
    p.add_argument("--every-T", type=float, default=0.02, help="front sampling interval, same unit")
    p.add_argument("--ranks", type=int, default=2)
    p.add_argument("--analyse-only", action="store_true")
    a = p.parse_args()
    case = os.path.abspath(a.case)
    if not a.analyse_only:
        require(WHO)
        write_case(case, a)
        run_foam(WHO, case, "blockMesh")
        run_foam(WHO, case, "setFields")
        if a.ranks > 1:
            run_foam(WHO, case, "decomposePar", "-force")
        run_foam(WHO, case, "interFoam", ranks=a.ranks)
    analyse(case, a.width)


if __name__ == "__main__":
    main()
