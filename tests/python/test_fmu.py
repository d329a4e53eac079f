"""SloshingTank.fmu under fmpy: validation, simulation with an input table, step-by-step
coupling, agreement with `slosh run`, FMU state round trips, several instances, and no thread
left behind after unloading.

Needs target/fmu/SloshingTank.fmu and target/release/slosh:

    cargo build --release && cargo run --release -- fmu --out target/fmu/SloshingTank.fmu
    python3 -m venv .venv && .venv/bin/pip install fmpy pytest
    .venv/bin/pytest tests/python
"""

import time
import csv
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description, simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy.validation import validate_fmu

ROOT = Path(__file__).resolve().parents[2]
FMU = ROOT / "target" / "fmu" / "SloshingTank.fmu"
SLOSH = ROOT / "target" / "release" / "slosh"

# A coarse default tank: 162 fluid particles, a few hundred internal steps per test.
COARSE = {"numerics.dx": 4e-4}
STEP = 1e-3
# fmpy columns and the CLI's timeseries.csv columns of the same quantity.
COLUMNS = {
    "force.x": "force_x",
    "force.z": "force_z",
    "sloshing_force.x": "sloshing_force_x",
    "sloshing_force.z": "sloshing_force_z",
    "moment.y": "moment_y",
    "kinetic_energy": "kinetic_energy",
    "probe_left.elevation": "probe_0",
    "probe_right.elevation": "probe_1",
    "solver.dt": "dt",
    "energy.internal": "internal_energy",
    "work.pressure": "work_pressure",
    "work.artificial_viscosity": "work_artificial_viscosity",
    "work.laminar_viscosity": "work_laminar_viscosity",
    "work.surface_tension": "work_surface_tension",
    "work.density_diffusion": "work_density_diffusion",
    "work.side_walls": "work_side_walls",
    "work.wall_model": "work_wall_model",
    "force_instant.x": "force_instant_x",
    "sloshing_force_instant.x": "sloshing_force_instant_x",
    "moment_instant.y": "moment_instant_y",
}
OUTPUTS = list(COLUMNS)


@pytest.fixture(scope="module")
def fmu_path():
    if not FMU.is_file():
        pytest.fail(f"{FMU} is missing: cargo build --release && cargo run --release -- fmu --out {FMU}")
    return str(FMU)


@pytest.fixture(scope="module")
def unzipped(fmu_path, tmp_path_factory):
    folder = tmp_path_factory.mktemp("fmu")
    extract(fmu_path, str(folder))
    return str(folder), read_model_description(fmu_path)


def surge_table(accelerations):
    """Input rows at every communication point: fmpy interpolates them at each step start,
    which gives exactly the row there, held over the step. Every input of the model
    description has its column (fmpy warns of an input the table leaves out); all but
    tank.acceleration.x are 0."""
    inputs = [v.name for v in read_model_description(str(FMU)).modelVariables if v.causality == "input"]
    rows = [(k * STEP, *(a if n == "tank.acceleration.x" else 0.0 for n in inputs)) for k, a in enumerate(accelerations)]
    return np.array(rows, dtype=[(n, np.float64) for n in ["time", *inputs]])


def simulate(fmu_path, table, start_values=COARSE, **kwargs):
    stop = table["time"][-1]
    return simulate_fmu(fmu_path, stop_time=stop, output_interval=STEP, start_values=dict(start_values), input=table, output=OUTPUTS, **kwargs)


class Slave:
    """One FMU2Slave instance, initialised, stepped 1 ms at a time."""

    def __init__(self, unzipped, name, start_values=COARSE):
        folder, md = unzipped
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=folder, modelIdentifier=md.coSimulation.modelIdentifier, instanceName=name)
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.setReal([self.vr[k] for k in start_values], list(start_values.values()))
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()
        self.time = 0.0

    def step(self, a_x):
        self.fmu.setReal([self.vr["tank.acceleration.x"]], [a_x])
        self.fmu.doStep(currentCommunicationPoint=self.time, communicationStepSize=STEP)
        self.time += STEP
        return self.fmu.getReal([self.vr[n] for n in OUTPUTS])

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def threads():
    with open("/proc/self/status") as status:
        return next(int(line.split()[1]) for line in status if line.startswith("Threads:"))


def threads_settled(quiet=0.05, timeout=2.0):
    """The thread count once it has held for `quiet` s (or after `timeout` s): read at once
    after a run, it may still count a joined thread the kernel has not yet taken off."""
    deadline = time.monotonic() + timeout
    n, since = threads(), time.monotonic()
    while time.monotonic() - since < quiet and time.monotonic() < deadline:
        time.sleep(0.001)
        if (m := threads()) != n:
            n, since = m, time.monotonic()
    return n


def threads_settling_at(expected, timeout=2.0):
    """The thread count once it reaches `expected`, or after `timeout` s: a joined thread has
    finished, but the kernel takes it off the process's list a moment later."""
    deadline = time.monotonic() + timeout
    while (n := threads()) != expected and time.monotonic() < deadline:
        time.sleep(0.001)
    return n


def test_the_fmu_passes_fmpys_validation(fmu_path):
    assert validate_fmu(fmu_path) == []


def test_simulate_fmu_with_an_input_table_returns_every_output(fmu_path):
    result = simulate(fmu_path, surge_table([0.0, 1.0, 2.0, 2.0, 0.0, 0.0]))
    assert list(result.dtype.names) == ["time"] + OUTPUTS
    assert len(result) == 6
    assert np.all(np.isfinite(result[OUTPUTS[0]]))
    assert result["force.x"][-1] < 0.0, "accelerated in +x, the liquid pushes the tank back"


def test_a_nan_input_ends_the_simulation_at_the_last_good_state(fmu_path):
    # fmi2Discard with fmi2Terminated set: fmpy stops instead of retrying the step forever.
    result = simulate(fmu_path, surge_table([0.0, 1.0, np.nan, 0.0, 0.0]))
    assert result["time"][-1] == pytest.approx(2 * STEP)
    assert np.all(np.isfinite(result["force.x"]))


def test_step_by_step_coupling_with_a_spring_mounted_tank(unzipped):
    # A tank of mass M on a spring k, moved by the liquid's force: the master integrates the
    # tank and feeds its acceleration back, one communication step behind.
    mass, stiffness = 0.2, 50.0
    x, v = 1e-4, 0.0
    slave = Slave(unzipped, "coupled")
    force = 0.0
    for _ in range(8):
        a = (-stiffness * x + force) / mass
        outputs = slave.step(a)
        force = outputs[OUTPUTS.index("sloshing_force.x")]
        v += a * STEP
        x += v * STEP
    slave.close()
    assert np.isfinite(force) and force != 0.0


ACCELERATIONS = [0.0, 1.5, 3.0, 3.0, -2.0, -2.0, 0.5, 0.0, 0.0]


def slosh_run(table, interpolation, folder):
    """The CLI's time series of the coarse tank driven by `table` as a scene motion table."""
    rows = ",\n".join(f"  [{float(t)!r}, {float(a)!r}, 0.0, 0.0]" for t, a in zip(table["time"], table["tank.acceleration.x"]))
    scene = folder / "scene.toml"
    end = float(table["time"][-1])
    scene.write_text(f'[numerics]\ndx = 4e-4\n\n[motion]\nkind = "table"\ninterpolation = "{interpolation}"\nrows = [\n{rows},\n]\n\n[output]\nend_time = {end!r}\ninterval = {STEP!r}\n')
    subprocess.run([str(SLOSH), "run", str(scene), "--out", str(folder / "out")], check=True, capture_output=True)
    with open(folder / "out" / "timeseries.csv") as f:
        return list(csv.DictReader(f))


def assert_same_history(fmu, cli, rtol):
    assert all(len(fmu[name]) == len(cli) for name in COLUMNS)
    for name, column in COLUMNS.items():
        expected = np.array([float(row[column]) for row in cli])
        np.testing.assert_allclose(fmu[name], expected, rtol=rtol, atol=0.0, err_msg=name)


def test_the_same_forces_as_slosh_run_under_the_same_held_table(fmu_path, tmp_path):
    table = surge_table(ACCELERATIONS)
    assert_same_history(simulate(fmu_path, table), slosh_run(table, "hold", tmp_path), rtol=1e-12)


def test_input_derivatives_follow_a_linear_table(unzipped, tmp_path):
    # With derivatives the FMU ramps each input over the step as the CLI interpolates the
    # table; the two only round the slope differently. Stepped by hand: fmpy 0.3.32's
    # simulate_fmu(set_input_derivatives=True) sizes its derivative buffer for 9 inputs.
    table = surge_table(ACCELERATIONS)
    slave = Slave(unzipped, "ramped")
    rows = [slave.fmu.getReal([slave.vr[n] for n in OUTPUTS])]
    for a, b in zip(ACCELERATIONS, ACCELERATIONS[1:]):
        slave.fmu.setRealInputDerivatives([slave.vr["tank.acceleration.x"]], [1], [(b - a) / STEP])
        rows.append(slave.step(a))
    slave.close()
    fmu = {name: np.array([row[i] for row in rows]) for i, name in enumerate(OUTPUTS)}
    assert_same_history(fmu, slosh_run(table, "linear", tmp_path), rtol=1e-9)


def test_a_restored_state_repeats_the_outputs(unzipped):
    slave = Slave(unzipped, "stateful")
    slave.step(1.0)
    state = slave.fmu.getFMUstate()
    first = [slave.step(a) for a in (2.0, -1.0)]
    slave.fmu.setFMUstate(state)
    slave.time = STEP
    assert [slave.step(a) for a in (2.0, -1.0)] == first
    serialised = slave.fmu.serializeFMUstate(state)
    slave.fmu.freeFMUstate(state)
    restored = slave.fmu.deSerializeFMUstate(serialised)
    slave.fmu.setFMUstate(restored)
    slave.fmu.freeFMUstate(restored)
    slave.time = STEP
    assert [slave.step(a) for a in (2.0, -1.0)] == first
    slave.close()


def test_two_instances_side_by_side_match_their_single_runs(unzipped):
    shallow = dict(COARSE, **{"fill.height": 2.8e-3})
    motion = [1.0, 2.0, -1.0, 0.0]

    def alone(start_values):
        slave = Slave(unzipped, "alone", start_values)
        outputs = [slave.step(a) for a in motion]
        slave.close()
        return outputs

    expected = alone(COARSE), alone(shallow)
    a, b = Slave(unzipped, "a", COARSE), Slave(unzipped, "b", shallow)
    together = [], []
    for acceleration in motion:
        together[0].append(a.step(acceleration))
        together[1].append(b.step(acceleration))
    a.close()
    b.close()
    assert together == expected
    assert together[0] != together[1]


def test_loading_and_unloading_twenty_times_leaves_no_thread(fmu_path):
    table = surge_table([0.0, 1.0, 0.0])
    simulate(fmu_path, table)
    before = threads_settled()
    for _ in range(20):
        simulate(fmu_path, table)
    assert threads_settling_at(before) == before
