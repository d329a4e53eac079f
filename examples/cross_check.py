"""FMI Cross-Check material for SloshingTank.fmu: the default experiment under a surge input,
as the FMI Cross-Check rules lay it out (github.com/modelica/fmi-cross-check: an exported FMU's
folder fmus/2.0/cs/<platform>/<tool>/<version>/<model>/ holds <model>_in.csv, <model>_ref.csv,
<model>_ref.opt and a README beside the FMU).

    .venv/bin/python examples/cross_check.py [--fmu target/fmu/SloshingTank.fmu] [--out cross-check]

Writes OUT/fmus/2.0/cs/linux64/slosh/<version>/SloshingTank/ with
- SloshingTank_ref.opt: StartTime, StopTime, StepSize of the model description's default
  experiment and RelTol;
- SloshingTank_in.csv: the inputs at every communication point, a surge of the tank along x,
  a(t) = A sin(2 pi f t) with A = 1 m/s^2 and f = 10 Hz (near the default tank's first mode);
- SloshingTank_ref.csv: time and every Real output, as fmpy simulates the FMU with those
  settings and inputs (the input held over each step, the values at full precision);
- README.md: what the files are and how they were made.

The FMU itself is not copied in (it is built, `target/release/slosh fmu`, and is platform
specific); tests/python/test_cross_check.py puts it beside the files, checks the folder with
fmpy's cross-check validator and simulates it against SloshingTank_ref.csv.
"""

import argparse
from pathlib import Path

from fmpy import read_model_description, simulate_fmu
from sweep import surge_table

MODEL = "SloshingTank"
PLATFORM = "linux64"
TOOL = "slosh"
REL_TOL = 1e-4
SURGE_AMPLITUDE = 1.0
SURGE_FREQUENCY = 10.0


def model_folder(root, version):
    return Path(root) / "fmus" / "2.0" / "cs" / PLATFORM / TOOL / version / MODEL


def settings(model_description):
    """StartTime, StopTime, StepSize of the default experiment, and RelTol."""
    experiment = model_description.defaultExperiment
    return {
        "StartTime": float(experiment.startTime),
        "StopTime": float(experiment.stopTime),
        "StepSize": float(experiment.stepSize),
        "RelTol": REL_TOL,
    }


def input_table(opts):
    """The surge at every communication point of the default experiment, which starts at 0."""
    assert opts["StartTime"] == 0.0, "the surge table starts at t = 0"
    return surge_table(SURGE_FREQUENCY, SURGE_AMPLITUDE, opts["StopTime"], opts["StepSize"])


def real_outputs(model_description):
    return [v.name for v in model_description.modelVariables if v.causality == "output" and v.type == "Real"]


def simulate(fmu, opts, inputs, outputs):
    """The FMU as the cross-check runs it: the default experiment, fixed communication steps."""
    return simulate_fmu(
        str(fmu),
        start_time=opts["StartTime"],
        stop_time=opts["StopTime"],
        output_interval=opts["StepSize"],
        relative_tolerance=opts["RelTol"],
        input=inputs,
        output=outputs,
    )


def write_table(path, table):
    """A cross-check CSV: a header of the variable names, time first, one row per point, each
    value in the shortest form that reads back to the same double."""
    with open(path, "w") as f:
        f.write(",".join(table.dtype.names) + "\n")
        for row in table:
            f.write(",".join(repr(float(value)) for value in row) + "\n")


def write_readme(path, opts, version):
    path.write_text(
        f"""# {MODEL}, slosh {version}, FMI 2.0 Co-Simulation, {PLATFORM}

The default tank (11.3 mm long, 5.65 mm of water, 5 mm wide, surface tension with a 90 degree
contact angle, dx = 0.2825 mm, 800 liquid particles) in the model description's default
experiment, {opts['StartTime']} to {opts['StopTime']} s in communication steps of
{opts['StepSize']} s, surged along x by tank.acceleration.x = {SURGE_AMPLITUDE} sin(2 pi {SURGE_FREQUENCY} t) m/s2
({MODEL}_in.csv, held over each step). {MODEL}_ref.csv holds every Real output at each
communication point as fmpy simulates the FMU with these settings. The FMU is deterministic: the
same settings repeat the reference to the last digit, for any thread count.

Made by `.venv/bin/python examples/cross_check.py` after
`cargo build --release && target/release/slosh fmu --out target/fmu/{MODEL}.fmu`.
"""
    )


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--fmu", default="target/fmu/SloshingTank.fmu")
    parser.add_argument("--out", default="cross-check")
    args = parser.parse_args()
    md = read_model_description(args.fmu)
    folder = model_folder(args.out, md.generationTool.split()[-1])
    folder.mkdir(parents=True, exist_ok=True)
    opts = settings(md)
    (folder / f"{MODEL}_ref.opt").write_text("".join(f"{name},{value!r}\n" for name, value in opts.items()))
    inputs = input_table(opts)
    write_table(folder / f"{MODEL}_in.csv", inputs)
    write_table(folder / f"{MODEL}_ref.csv", simulate(args.fmu, opts, inputs, real_outputs(md)))
    write_readme(folder / "README.md", opts, folder.parent.name)
    print(f"wrote {folder}")


if __name__ == "__main__":
    main()
