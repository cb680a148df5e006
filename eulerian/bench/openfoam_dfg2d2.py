#!/usr/bin/env python3
"""The OpenFOAM peer on DFG 2D-2 (Schäfer & Turek 1996, Re = 100): writes a body-fitted
multi-block case of the channel, runs pimpleFoam on it and reports the lift's swing (maximum,
minimum, midpoint, half the swing), the maximum drag and the Strouhal number over the periodic
state, to compare with `parallax run validation/cases/cylinder-dfg-2d2.yaml`. Not part of CI.

    python3 eulerian/bench/openfoam_dfg2d2.py --case /tmp/of/dfg [--cells 40] [--dt 0.00025] \
        [--end 8] [--ranks 2] [--from 6]
    python3 eulerian/bench/openfoam_dfg2d2.py --case /tmp/of/fine --cells 60 --end 7.5 \
        --from 6.5 --map-from /tmp/of/dfg
    python3 eulerian/bench/openfoam_dfg2d2.py --case /tmp/of/dfg --analyse-only [--from 6]

--map-from starts from the last fields of another case (mapFields; the exact inflow put back on
this mesh's inlet), so that a fine mesh need not develop the shedding from rest; the lift's peaks
then approach the limit cycle geometrically (about 0.55 per period here), so read the last peaks
or let the run go on until they settle.

Needs Debian's `openfoam` package (v1912 on Debian 12: `apt-get install openfoam`).

The mesh: an O-grid of four blocks between the cylinder (centre (0.2, 0.2), radius 0.05) and the
square [0.1, 0.3]^2, --cells cells along each side of the square and radially (graded 4:1 towards
the cylinder), and eight blocks filling the channel [0, 2.2] x [0, 0.41] with square cells of the
same size (0.2 / --cells) next to the square, graded 4:1 downstream. --cells 40 gives 26 120 cells.
The inflow is the parabola 4 U y (0.41 - y) / 0.41^2, U = 1.5, set at the inlet's face centres
(no coded boundary condition, so nothing is compiled); the outflow has p = 0 and a zero gradient
of u; both walls and the cylinder are no-slip; the flow starts from rest with the full inflow.
Backward Euler in time would be first order: the scheme is `backward` (second order), central
differences in space, PISO with two pressure corrections and one non-orthogonal correction.
Coefficients are per unit span with the mean inflow velocity 1 and the diameter 0.1."""
import argparse
import glob
import math
import os
import re
import shutil
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
sys.path.insert(0, os.path.join(ROOT, "validation", "scripts"))
from openfoam_case import foam as run_foam, require, write  # noqa: E402

WHO = "openfoam_dfg2d2"


def block_mesh(n):
    """blockMeshDict text: vertex 0-3 on the circle at -45, 45, 135, 225 degrees, 4-7 the square's
    corners in the same order, 8-19 the channel's grid points; the same 20 at z = 0.01 follow."""
    d = 0.05 / math.sqrt(2.0)
    pts = [(0.2 + d, 0.2 - d), (0.2 + d, 0.2 + d), (0.2 - d, 0.2 + d), (0.2 - d, 0.2 - d),
           (0.3, 0.1), (0.3, 0.3), (0.1, 0.3), (0.1, 0.1),
           (0, 0), (0.1, 0), (0.3, 0), (2.2, 0), (0, 0.1), (2.2, 0.1), (0, 0.3), (2.2, 0.3),
           (0, 0.41), (0.1, 0.41), (0.3, 0.41), (2.2, 0.41)]
    h = 0.2 / n
    n_left, n_below = round(0.1 / h), round(0.1 / h)
    n_above, n_right = round(0.11 / h), 5 * n
    verts = [f"    ({x:.12g} {y:.12g} {z})" for z in (0, 0.01) for (x, y) in pts]

    def hexa(v, n1, n2, g1=1):
        w = " ".join(str(i) for i in v + [i + 20 for i in v])
        return f"    hex ({w}) ({n1} {n2} 1) simpleGrading ({g1} 1 1)", v

    blocks = [hexa([0, 4, 5, 1], n, n, 4), hexa([1, 5, 6, 2], n, n, 4),
              hexa([2, 6, 7, 3], n, n, 4), hexa([3, 7, 4, 0], n, n, 4),
              hexa([8, 9, 7, 12], n_left, n_below), hexa([9, 10, 4, 7], n, n_below),
              hexa([10, 11, 13, 4], n_right, n_below, 4), hexa([12, 7, 6, 14], n_left, n),
              hexa([4, 13, 15, 5], n_right, n, 4), hexa([14, 6, 17, 16], n_left, n_above),
              hexa([6, 5, 18, 17], n, n_above), hexa([5, 15, 19, 18], n_right, n_above, 4)]
    arcs = []
    for z, o in ((0, 0), (0.01, 20)):
        for (a, b, x, y) in ((0, 1, 0.25, 0.2), (1, 2, 0.2, 0.25), (2, 3, 0.15, 0.2),
                             (3, 0, 0.2, 0.15)):
            arcs.append(f"    arc {a + o} {b + o} ({x} {y} {z})")

    def face(a, b):
        return f"            ({a} {b} {b + 20} {a + 20})"

    patches = {
        "inlet": ("patch", [face(8, 12), face(12, 14), face(14, 16)]),
        "outlet": ("patch", [face(11, 13), face(13, 15), face(15, 19)]),
        "walls": ("wall", [face(a, b) for a, b in ((8, 9), (9, 10), (10, 11), (16, 17), (17, 18),
                                                  (18, 19))]),
        "cylinder": ("wall", [face(0, 1), face(1, 2), face(2, 3), face(3, 0)]),
        "frontAndBack": ("empty", [f"            ({v[0]} {v[3]} {v[2]} {v[1]})" for _, v in blocks]
                         + [f"            ({v[0] + 20} {v[1] + 20} {v[2] + 20} {v[3] + 20})"
                            for _, v in blocks]),
    }
    text = "convertToMeters 1;\nvertices\n(\n" + "\n".join(verts) + "\n);\nblocks\n(\n"
    text += "\n".join(b for b, _ in blocks) + "\n);\nedges\n(\n" + "\n".join(arcs) + "\n);\n"
    text += "boundary\n(\n"
    for name, (kind, faces) in patches.items():
        text += f"    {name}\n    {{\n        type {kind};\n        faces\n        (\n"
        text += "\n".join(faces) + "\n        );\n    }\n"
    return text + ");\n"


def write_case(case, n, dt, end, ranks, start=0.0):
    for sub in ("system", "constant", "0"):
        os.makedirs(os.path.join(case, sub), exist_ok=True)
    s = lambda name: os.path.join(case, "system", name)
    write(s("blockMeshDict"), "dictionary", "blockMeshDict", block_mesh(n))
    write(s("controlDict"), "dictionary", "controlDict", f"""application pimpleFoam;
startFrom startTime; startTime {start:.10g}; stopAt endTime; endTime {end}; deltaT {dt};
writeControl runTime; writeInterval {end - start:.10g}; purgeWrite 1; writeFormat ascii;
writePrecision 8; timeFormat general; timePrecision 8; runTimeModifiable false;
functions
{{
    forceCoeffs1
    {{
        type forceCoeffs; libs ("libforces.so"); writeControl timeStep; writeInterval 1;
        patches (cylinder); rho rhoInf; rhoInf 1; liftDir (0 1 0); dragDir (1 0 0);
        CofR (0.2 0.2 0); pitchAxis (0 0 1); magUInf 1; lRef 0.1; Aref 0.001;
    }}
}}
""")
    write(s("fvSchemes"), "dictionary", "fvSchemes", """ddtSchemes { default backward; }
gradSchemes { default Gauss linear; }
divSchemes { default none; div(phi,U) Gauss linear; div((nuEff*dev2(T(grad(U))))) Gauss linear; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes { default corrected; }
""")
    write(s("fvSolution"), "dictionary", "fvSolution", """solvers
{
    p { solver GAMG; smoother GaussSeidel; tolerance 1e-8; relTol 0.01; }
    pFinal { $p; relTol 0; }
    "(U|UFinal)" { solver smoothSolver; smoother symGaussSeidel; tolerance 1e-9; relTol 0; }
}
PIMPLE { nOuterCorrectors 1; nCorrectors 2; nNonOrthogonalCorrectors 1; }
""")
    # Debian's OpenFOAM ships scotch as a stub: split along x into equal cell counts.
    write(s("decomposeParDict"), "dictionary", "decomposeParDict",
          f"numberOfSubdomains {ranks};\nmethod simple;\nsimpleCoeffs {{ n ({ranks} 1 1); "
          "delta 0.001; }\n")
    c = lambda name: os.path.join(case, "constant", name)
    write(c("transportProperties"), "dictionary", "transportProperties",
          "transportModel Newtonian;\nnu 0.001;\n")
    write(c("turbulenceProperties"), "dictionary", "turbulenceProperties",
          "simulationType laminar;\n")


def write_fields(case):
    """0/U with the parabola at the inlet face centres (from writeCellCentres) and 0/p."""
    run_foam(WHO, case, "postProcess", "-func", "writeCellCentres", "-time", "0")
    text = open(os.path.join(case, "0", "Cy")).read()
    inlet = text[text.index("inlet"):]
    m = re.search(r"value\s+nonuniform\s+List<scalar>\s*(\d+)\s*\(([^)]*)\)", inlet, re.S)
    ys = [float(v) for v in m.group(2).split()]
    for name in ("C", "Cx", "Cy", "Cz"):
        os.remove(os.path.join(case, "0", name))
    u = "\n".join(f"({4 * 1.5 * y * (0.41 - y) / 0.41 ** 2:.12g} 0 0)" for y in ys)
    write(os.path.join(case, "0", "U"), "volVectorField", "U",
          f"""dimensions [0 1 -1 0 0 0 0];
internalField uniform (0 0 0);
boundaryField
{{
    inlet {{ type fixedValue; value nonuniform List<vector> {len(ys)} (
{u}
); }}
    outlet {{ type zeroGradient; }}
    walls {{ type noSlip; }}
    cylinder {{ type noSlip; }}
    frontAndBack {{ type empty; }}
}}
""")
    write(os.path.join(case, "0", "p"), "volScalarField", "p", """dimensions [0 2 -2 0 0 0 0];
internalField uniform 0;
boundaryField
{
    inlet { type zeroGradient; }
    outlet { type fixedValue; value uniform 0; }
    walls { type zeroGradient; }
    cylinder { type zeroGradient; }
    frontAndBack { type empty; }
}
""")


def latest_time(case):
    times = [d for d in os.listdir(case) if re.fullmatch(r"[0-9.eE+-]+", d)]
    times = [d for d in times if float(d) > 0.0]
    if not times:
        sys.exit(f"{WHO}: {case} has no time directory after 0 to start from")
    return max(times, key=float)


def map_from(case, source, t0):
    """Starts the case at time t0 from the source case's fields there (mapFields, same patches),
    with the exact inflow parabola put back at this mesh's inlet faces."""
    shutil.copytree(os.path.join(case, "0"), os.path.join(case, t0), dirs_exist_ok=True)
    run_foam(WHO, case, "mapFields", source, "-consistent", "-sourceTime", t0)
    exact = open(os.path.join(case, "0", "U")).read()
    inlet = re.compile(r"    inlet \{.*?\); \}\n", re.S)
    mapped_path = os.path.join(case, t0, "U")
    mapped = open(mapped_path).read()
    block = re.search(r"\n    inlet\s*\{.*?\n    \}\n", mapped, re.S)
    if block is None:
        sys.exit(f"{WHO}: no inlet patch in {mapped_path}")
    fixed = inlet.search(exact).group(0)
    open(mapped_path, "w").write(mapped[:block.start()] + "\n" + fixed + mapped[block.end():])


def analyse(case, start):
    runs = sorted(glob.glob(os.path.join(case, "postProcessing", "forceCoeffs1", "*")),
                  key=lambda d: float(os.path.basename(d)))
    if not runs:
        sys.exit(f"{WHO}: no forceCoeffs output in {case}/postProcessing")
    path = os.path.join(runs[-1], "coefficient.dat")
    t, cd, cl = [], [], []
    for line in open(path):
        if line.startswith("#") or not line.strip():
            continue
        v = line.split()  # Time Cd Cs Cl ...
        if float(v[0]) >= start:
            t.append(float(v[0]))
            cd.append(float(v[1]))
            cl.append(float(v[3]))
    if len(t) < 3:
        sys.exit(f"openfoam_dfg2d2: no coefficients after t = {start} in {path}")
    hi, lo = max(cl), min(cl)
    mid = 0.5 * (hi + lo)
    up = [t[i - 1] + (t[i] - t[i - 1]) * (mid - cl[i - 1]) / (cl[i] - cl[i - 1])
          for i in range(1, len(t)) if cl[i - 1] < mid <= cl[i]]
    st = (len(up) - 1) / (up[-1] - up[0]) * 0.1 if len(up) > 2 else float("nan")
    # The time mean over whole periods only (between the first and last upward crossings).
    whole = [c for tc, c in zip(t, cl) if len(up) > 1 and up[0] <= tc <= up[-1]] or cl
    print(f"t in [{t[0]:.3f}, {t[-1]:.3f}]: Cl_max {hi:.4f}, Cl_min {lo:.4f}, midpoint {mid:+.4f}, "
          f"half swing {0.5 * (hi - lo):.4f}, time mean {sum(whole) / len(whole):+.4f}; "
          f"Cd_max {max(cd):.4f}; St {st:.4f} over {len(up) - 1} periods")


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--case", required=True, help="case directory (created)")
    p.add_argument("--cells", type=int, default=40, help="cells along each side of the O-grid")
    p.add_argument("--dt", type=float, default=0.00025)
    p.add_argument("--end", type=float, default=8.0)
    p.add_argument("--ranks", type=int, default=2)
    p.add_argument("--from", dest="start", type=float, default=6.0,
                   help="analyse the coefficients from this time on")
    p.add_argument("--map-from", metavar="CASE",
                   help="start from the last fields of this (coarser) case instead of rest")
    p.add_argument("--analyse-only", action="store_true")
    a = p.parse_args()
    case = os.path.abspath(a.case)
    if not a.analyse_only:
        require(WHO)
        source = os.path.abspath(a.map_from) if a.map_from else None
        t0 = latest_time(source) if source else "0"
        write_case(case, a.cells, a.dt, a.end, a.ranks, float(t0))
        run_foam(WHO, case, "blockMesh")
        write_fields(case)
        if source:
            map_from(case, source, t0)
        if a.ranks > 1:
            run_foam(WHO, case, "decomposePar", "-force")
        run_foam(WHO, case, "pimpleFoam", ranks=a.ranks)
        if a.ranks > 1:
            run_foam(WHO, case, "reconstructPar", "-latestTime")
    analyse(case, a.start)


if __name__ == "__main__":
    main()
