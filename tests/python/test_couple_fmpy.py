"""The Python twin (examples/couple_fmpy.py, fmpy's FMU2Slave) and the Rust importer
(examples/oscillator.rs, the fmi crate) run the same explicit coupling of the seed's structure
to SloshingTank.fmu: their displacement histories agree to 1e-9 relative (issue 4, validation 2).
"""

import csv
import subprocess
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
FMU = ROOT / "target" / "fmu" / "SloshingTank.fmu"
# A coarse default tank over 50 communication steps of 1 ms.
OPTIONS = ["--fmu", str(FMU), "--param", "numerics.dx=4e-4", "--param", "numerics.threads=2", "--step", "1e-3", "--end-time", "0.05", "--x0", "1e-3"]


def displacements(folder):
    with open(folder / "coupled.csv") as file:
        rows = list(csv.DictReader(file))
    return np.array([float(r["t"]) for r in rows]), np.array([float(r["x"]) for r in rows])


def test_the_python_twin_gives_the_rust_importers_displacement_history(tmp_path):
    rust, python = tmp_path / "rust", tmp_path / "python"
    subprocess.run(["cargo", "run", "--quiet", "--release", "--example", "oscillator", "--", *OPTIONS, "--out", str(rust)], cwd=ROOT, check=True, capture_output=True)
    subprocess.run([sys.executable, str(ROOT / "examples" / "couple_fmpy.py"), *OPTIONS, "--out", str(python)], cwd=ROOT, check=True, capture_output=True)
    (t_rust, x_rust), (t_python, x_python) = displacements(rust), displacements(python)
    assert len(x_rust) == len(x_python) == 51
    np.testing.assert_allclose(t_python, t_rust, rtol=0, atol=1e-15)
    relative = np.max(np.abs(x_python - x_rust)) / np.max(np.abs(x_rust))
    assert relative <= 1e-9, f"max |x_python - x_rust| / max |x_rust| = {relative:e}"
