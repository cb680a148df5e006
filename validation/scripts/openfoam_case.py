"""What the OpenFOAM peer scripts share (eulerian/bench/openfoam_dfg2d2.py,
sph/bench/openfoam_dambreak.py): writing a dictionary with its FoamFile header, and running an
OpenFOAM command in a case with the environment of Debian's `openfoam` package."""
import os
import subprocess
import sys

HEADER = "FoamFile {{ version 2.0; format ascii; class {cls}; object {obj}; }}\n"
BASHRC = "/usr/share/openfoam/etc/bashrc"


def write(path, cls, obj, body):
    with open(path, "w") as f:
        f.write(HEADER.format(cls=cls, obj=obj) + body)


def require(who):
    if not os.path.exists(BASHRC):
        sys.exit(f"{who}: OpenFOAM not found ({BASHRC}; apt-get install openfoam)")


def foam(who, case, *cmd, ranks=1):
    """Runs an OpenFOAM command in the case (log in log.<cmd>); exits naming the log on failure."""
    line = " ".join(cmd)
    if ranks > 1:
        line = f"mpirun --allow-run-as-root --oversubscribe -np {ranks} {line} -parallel"
    log = os.path.join(case, "log." + cmd[0])
    shell = f". {BASHRC} >/dev/null 2>&1; cd '{case}' && {line}"
    with open(log, "w") as f:
        if subprocess.call(["bash", "-c", shell], stdout=f, stderr=subprocess.STDOUT) != 0:
            sys.exit(f"{who}: '{line}' failed, see {log}")
