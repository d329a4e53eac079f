"""The FMI Cross-Check material of cross-check/ (examples/cross_check.py): the folder passes fmpy's
cross-check validator with the built FMU beside its files, and the FMU simulated with fmpy under
SloshingTank_ref.opt and SloshingTank_in.csv reproduces SloshingTank_ref.csv.

Needs target/fmu/SloshingTank.fmu (see test_fmu.py).
"""

import shutil
import sys
from pathlib import Path

import numpy as np
from fmpy import read_model_description
from fmpy.cross_check import validate_result
from fmpy.cross_check.validate_vendor_repo import validate_test_fmu
from fmpy.util import read_csv, read_ref_opt_file

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples"))
import cross_check  # noqa: E402

FMU = ROOT / "target" / "fmu" / "SloshingTank.fmu"
REGENERATE = "regenerate with: .venv/bin/python examples/cross_check.py (README, FMI Cross-Check)"


def committed_folder():
    version = read_model_description(str(FMU)).generationTool.split()[-1]
    return cross_check.model_folder(ROOT / "cross-check", version)


def test_the_folder_passes_the_cross_check_validator(tmp_path):
    folder = committed_folder()
    copy = tmp_path / folder.relative_to(ROOT)
    shutil.copytree(folder, copy)
    shutil.copy(FMU, copy / "SloshingTank.fmu")
    assert validate_test_fmu(str(copy)) == []


def test_fmpy_reproduces_the_reference():
    folder = committed_folder()
    opts = read_ref_opt_file(str(folder / "SloshingTank_ref.opt"))
    assert opts == cross_check.settings(read_model_description(str(FMU))), REGENERATE
    inputs = read_csv(str(folder / "SloshingTank_in.csv"))
    reference = read_csv(str(folder / "SloshingTank_ref.csv"))
    outputs = list(reference.dtype.names[1:])
    result = cross_check.simulate(FMU, opts, inputs, outputs)
    # the rules' criterion: no sample outside the tube about the reference
    problem = validate_result(result, reference, opts["StartTime"], opts["StopTime"])
    assert problem is None, f"{problem}; {REGENERATE}"
    # and, the FMU being deterministic, the same doubles (to the CSV's round trip)
    np.testing.assert_array_equal(result["time"], reference["time"])
    for name in outputs:
        np.testing.assert_array_equal(result[name], reference[name], err_msg=f"{name}: {REGENERATE}")
