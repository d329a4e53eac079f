"""The Python twin of examples/oscillator.rs: the seed's structure carrying SloshingTank.fmu,
coupled explicitly (sequential staggered) through fmpy's FMU2Slave.

    .venv/bin/python examples/couple_fmpy.py [--fmu target/fmu/SloshingTank.fmu]
        [--param numerics.dx=3e-4 ...] [--mass M] [--stiffness K] [--damping-ratio ZETA]
        [--step H] [--end-time T] [--x0 X0] [--out DIR]

Per communication step [t, t + h]: the tank gets the structure's acceleration at t, steps, and
its force at t + h drives the structure's Newmark step (average acceleration, the equation of
motion M a + C1 v + K x = F enforced at t + h). Writes DIR/coupled.csv (t, x, v, a, F).
"""

import argparse
import csv
import shutil
from pathlib import Path

from fmpy import extract, read_model_description
from fmpy.fmi2 import FMU2Slave

GAMMA, BETA = 0.5, 0.25


def newmark_step(x, v, a, h, force, mass, damping, stiffness):
    """Seed eqs. 37-38: predict with a(t), then solve the linear equation of motion for a(t + h)."""
    x_p = x + v * h + a * ((0.5 - BETA) * h * h)
    v_p = v + a * ((1.0 - GAMMA) * h)
    a_new = (force - damping * v_p - stiffness * x_p) / (mass + damping * GAMMA * h + stiffness * BETA * h * h)
    return x_p + a_new * (BETA * h * h), v_p + a_new * (GAMMA * h), a_new


def open_tank(fmu, parameters, stop_time):
    """FMU2Slave instantiated, parameters set by name, initialised at t = 0."""
    md = read_model_description(fmu)
    variables = {v.name: v for v in md.modelVariables}
    folder = extract(fmu)
    slave = FMU2Slave(guid=md.guid, unzipDirectory=folder, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="tank")
    slave.instantiate()
    slave.setupExperiment(startTime=0.0, stopTime=stop_time)
    for name, value in parameters.items():
        variable = variables[name]
        if variable.type == "Integer":
            slave.setInteger([variable.valueReference], [round(value)])
        else:
            slave.setReal([variable.valueReference], [value])
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    return slave, folder, variables["tank.acceleration.x"].valueReference, variables["force.x"].valueReference


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--fmu", default="target/fmu/SloshingTank.fmu")
    parser.add_argument("--param", action="append", default=[], help="FMU parameter NAME=VALUE")
    parser.add_argument("--mass", type=float, default=0.275)
    parser.add_argument("--stiffness", type=float, default=1100.0)
    parser.add_argument("--damping-ratio", type=float, default=0.003)
    parser.add_argument("--step", type=float, default=1e-3)
    parser.add_argument("--end-time", type=float, default=1.0)
    parser.add_argument("--x0", type=float, default=1e-3)
    parser.add_argument("--out", default="out/couple_fmpy")
    args = parser.parse_args()
    parameters = {name: float(value) for name, value in (p.split("=", 1) for p in args.param)}
    mass, stiffness, h = args.mass, args.stiffness, args.step
    damping = 2.0 * args.damping_ratio * (stiffness * mass) ** 0.5

    slave, folder, acceleration_in, force_out = open_tank(args.fmu, parameters, args.end_time)
    force = slave.getReal([force_out])[0]
    x, v = args.x0, 0.0
    a = (force - damping * v - stiffness * x) / mass
    rows = [(0.0, x, v, a, force)]
    for k in range(round(args.end_time / h)):
        slave.setReal([acceleration_in], [a])
        slave.doStep(currentCommunicationPoint=k * h, communicationStepSize=h)
        force = slave.getReal([force_out])[0]
        x, v, a = newmark_step(x, v, a, h, force, mass, damping, stiffness)
        rows.append(((k + 1) * h, x, v, a, force))
    slave.terminate()
    slave.freeInstance()
    shutil.rmtree(folder, ignore_errors=True)

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "coupled.csv", "w", newline="") as file:
        writer = csv.writer(file)
        writer.writerow(["t", "x", "v", "a", "F"])
        writer.writerows((repr(value) for value in row) for row in rows)
    print(f"{len(rows) - 1} steps of {h} s; x(end) = {x:.6e} m; wrote {out / 'coupled.csv'}")


if __name__ == "__main__":
    main()
