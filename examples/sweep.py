"""A parameter study of SloshingTank.fmu on a Dask cluster: every combination of the FMU
parameters, excitation frequencies and amplitudes given (a grid), or the cases of a CSV file (a
list), each one FMU simulation with fmpy on a Dask worker, gathered into one table and a figure.

    .venv/bin/python examples/sweep.py --frequency 6:12:7 --param fill.height=4e-3,5.65e-3
        [--amplitude 0.5,1] [--cases FILE.csv] [--fmu target/fmu/SloshingTank.fmu]
        [--end-time 0.5] [--step 1e-3] [--response sloshing_force.x]
        [--scheduler ADDRESS | --workers N] [--out out/sweep]

Each run surges the tank along x, tank.acceleration.x = A sin(2 pi f t), set at every
communication point, and fits the response (`--response`, an FMU output) over the run's second
half by least squares to a sin(2 pi f t) + b cos(2 pi f t) + c: amplitude hypot(a, b), phase
atan2(b, a) relative to the input [degrees]. With `--cases`, each row of the CSV is one run:
columns `frequency`, `amplitude` and any FMU parameters.

Without --scheduler a LocalCluster on this machine runs one worker per core (`--workers`), one
thread each; with --scheduler ADDRESS (e.g. tcp://10.0.0.5:8786) the runs go to that existing
cluster: the FMU's bytes are sent to the workers, which need fmpy and numpy, not this checkout.
Each run sets numerics.threads = 1 unless a parameter says otherwise: the cluster parallelises
over runs, and the FMU's results do not depend on its thread count.

Writes OUT/sweep.csv (one row per run: its parameters, frequency, amplitude, the response's
amplitude and phase, a SHA-256 of the response series, the run's wall time) and OUT/sweep.png
(response amplitude against frequency, a curve per parameter set and amplitude).
"""

import argparse
import csv
import hashlib
import itertools
import math
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

RESULT_COLUMNS = ["response_amplitude", "response_phase_deg", "response_sha256", "wall_time_s"]


def fmu_file(fmu_bytes):
    """The FMU on this worker's disk, written once per content."""
    path = Path(tempfile.gettempdir()) / f"sweep-{hashlib.sha256(fmu_bytes).hexdigest()[:16]}.fmu"
    if not path.is_file():
        partial = path.with_suffix(f".{os.getpid()}.part")
        partial.write_bytes(fmu_bytes)
        partial.replace(path)
    return path


# The FMU's inputs, in the order of their value references: the surge drives the first, the
# others (the rest of the acceleration and the rotation, formulation eq. 82) stay 0.
INPUTS = [
    f"tank.{quantity}.{axis}"
    for quantity in ["acceleration", "angle", "angular_velocity", "angular_acceleration"]
    for axis in "xyz"
]


def surge_table(frequency, amplitude, end_time, step):
    """tank.acceleration.x = A sin(2 pi f t) at every communication point, every other input 0."""
    names = ["time"] + INPUTS
    steps = round(end_time / step)
    times = [k * step for k in range(steps + 1)]
    rows = [(t, amplitude * math.sin(2.0 * math.pi * frequency * t)) + (0.0,) * (len(INPUTS) - 1) for t in times]
    return np.array(rows, dtype=[(n, np.float64) for n in names])


def fit_harmonic(t, y, frequency):
    """Amplitude and phase [degrees] of the component at `frequency`, least squares over the
    samples given, a constant included."""
    omega = 2.0 * math.pi * frequency
    basis = np.column_stack([np.sin(omega * t), np.cos(omega * t), np.ones_like(t)])
    (a, b, _), *_ = np.linalg.lstsq(basis, y, rcond=None)
    return math.hypot(a, b), math.degrees(math.atan2(b, a))


def run_case(fmu_bytes, case, end_time, step, response):
    """One FMU simulation: `case` holds frequency, amplitude and FMU parameters by name."""
    from fmpy import simulate_fmu

    case = dict(case)
    frequency, amplitude = case.pop("frequency"), case.pop("amplitude")
    start_values = {"numerics.threads": 1, **case}
    started = time.perf_counter()
    result = simulate_fmu(
        str(fmu_file(fmu_bytes)),
        stop_time=end_time,
        output_interval=step,
        start_values=start_values,
        input=surge_table(frequency, amplitude, end_time, step),
        output=[response],
    )
    wall_time = time.perf_counter() - started
    t, y = result["time"], result[response]
    second_half = t >= 0.5 * end_time
    response_amplitude, phase = fit_harmonic(t[second_half], y[second_half], frequency)
    return {
        **case,
        "frequency": frequency,
        "amplitude": amplitude,
        "response_amplitude": response_amplitude,
        "response_phase_deg": phase,
        "response_sha256": hashlib.sha256(np.ascontiguousarray(y).tobytes()).hexdigest(),
        "wall_time_s": wall_time,
    }


def run_serially(fmu_bytes, cases, end_time, step, response):
    return [run_case(fmu_bytes, case, end_time, step, response) for case in cases]


def run_on_cluster(client, fmu_bytes, cases, end_time, step, response, show_progress=True):
    """The cases as Dask tasks, one FMU run each; results in the cases' order."""
    import cloudpickle
    from dask.distributed import progress

    # run_case travels by value, so workers need only fmpy and numpy, not this file
    module = sys.modules[run_case.__module__]
    if module.__name__ != "__main__":
        cloudpickle.register_pickle_by_value(module)
    [fmu] = client.scatter([fmu_bytes], broadcast=True)
    futures = [client.submit(run_case, fmu, case, end_time, step, response, pure=False) for case in cases]
    if show_progress:
        progress(futures)
    return client.gather(futures)


def parse_values(text):
    """V1,V2,... or START:END:COUNT (evenly spaced, both ends included)."""
    if ":" in text:
        start, end, count = text.split(":")
        return list(np.linspace(float(start), float(end), int(count)))
    return [float(v) for v in text.split(",")]


def grid(parameters, frequencies, amplitudes):
    """Every combination: parameters (name -> values) vary slowest, the frequency fastest."""
    names = list(parameters)
    cases = []
    for values in itertools.product(*(parameters[n] for n in names)):
        for amplitude in amplitudes:
            for frequency in frequencies:
                cases.append({**dict(zip(names, values)), "frequency": frequency, "amplitude": amplitude})
    return cases


def read_cases(path):
    with open(path) as f:
        return [{name: float(value) for name, value in row.items()} for row in csv.DictReader(f)]


def write_table(path, rows):
    columns = list(dict.fromkeys(name for row in rows for name in row if name not in RESULT_COLUMNS)) + RESULT_COLUMNS
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=columns)
        writer.writeheader()
        writer.writerows(rows)


def plot(path, rows, response):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    curves = {}
    for row in rows:
        key = tuple((k, v) for k, v in row.items() if k not in RESULT_COLUMNS and k != "frequency")
        curves.setdefault(key, []).append((row["frequency"], row["response_amplitude"]))
    figure, axes = plt.subplots(figsize=(7, 4.5))
    for key, points in curves.items():
        points.sort()
        label = ", ".join(f"{k} = {v:g}" for k, v in key)
        axes.plot([p[0] for p in points], [p[1] for p in points], marker="o", label=label)
    axes.set_xlabel("excitation frequency [Hz]")
    axes.set_ylabel(f"{response} amplitude")
    axes.grid(True, alpha=0.3)
    axes.legend(fontsize="small")
    figure.tight_layout()
    figure.savefig(path, dpi=120)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--fmu", default="target/fmu/SloshingTank.fmu")
    parser.add_argument("--param", action="append", default=[], metavar="NAME=V1,V2,...",
                        help="an FMU parameter's values (or START:END:COUNT), repeatable")
    parser.add_argument("--frequency", type=parse_values, help="excitation frequencies [Hz]")
    parser.add_argument("--amplitude", type=parse_values, default=[1.0], help="tank acceleration amplitudes [m/s2]")
    parser.add_argument("--cases", help="a CSV of runs instead of the grid: frequency, amplitude, FMU parameters")
    parser.add_argument("--end-time", type=float, default=0.5)
    parser.add_argument("--step", type=float, default=1e-3, help="communication step [s]")
    parser.add_argument("--response", default="sloshing_force.x", help="the FMU output to fit")
    parser.add_argument("--scheduler", help="address of an existing Dask scheduler")
    parser.add_argument("--workers", type=int, default=os.cpu_count(), help="LocalCluster workers")
    parser.add_argument("--out", default="out/sweep")
    args = parser.parse_args()
    if args.cases:
        cases = read_cases(args.cases)
    elif args.frequency:
        parameters = {}
        for text in args.param:
            name, _, values = text.partition("=")
            parameters[name] = parse_values(values)
        cases = grid(parameters, args.frequency, args.amplitude)
    else:
        parser.error("give --frequency (a grid) or --cases FILE")

    from dask.distributed import Client, LocalCluster

    fmu_bytes = Path(args.fmu).read_bytes()
    if args.scheduler:
        client = Client(args.scheduler)
    else:
        client = Client(LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True))
    print(f"{len(cases)} runs on {client.dashboard_link or args.scheduler}")
    started = time.perf_counter()
    with client:
        rows = run_on_cluster(client, fmu_bytes, cases, args.end_time, args.step, args.response)
    print(f"\n{len(rows)} runs in {time.perf_counter() - started:.1f} s wall time "
          f"({sum(r['wall_time_s'] for r in rows):.1f} s of runs)")
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    write_table(out / "sweep.csv", rows)
    plot(out / "sweep.png", rows, args.response)
    print(f"wrote {out / 'sweep.csv'} and {out / 'sweep.png'}")


if __name__ == "__main__":
    main()
