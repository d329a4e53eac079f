"""The surge front of a dam-break run, read off its VTK snapshots: for each snapshot, the largest x
of the liquid particles and of those within a band above the floor.

    target/release/slosh run --threads 2 --out out/dsph examples/scenes/dualsphysics_dambreak.toml
    .venv/bin/python examples/vtk_front.py out/dsph --times 0.3 0.5

The snapshots are those `slosh run` writes with output.vtk_interval > 0 (VTK XML PolyData, the
arrays uncompressed and base64-encoded with a UInt64 byte count in front, as vtkio writes them).
"""

import argparse
import base64
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

DTYPES = {"Float64": "<f8", "Int32": "<i4", "UInt64": "<u8"}


def decode(array):
    """One binary DataArray as a numpy array of NumberOfComponents columns."""
    raw = base64.b64decode(array.text.strip())
    size = int(np.frombuffer(raw[:8], "<u8")[0])
    data = np.frombuffer(raw[8 : 8 + size], DTYPES[array.get("type")])
    return data.reshape(-1, int(array.get("NumberOfComponents", "1")))


def liquid_positions(path):
    """The liquid particles' positions (x, y, z) of one snapshot."""
    piece = ET.parse(path).getroot().find("PolyData/Piece")
    points = decode(piece.find("Points/DataArray"))
    kind = next(decode(a) for a in piece.iter("DataArray") if a.get("Name") == "kind")[:, 0]
    return points[kind == 0]


def snapshots(run):
    """(time, file) of each snapshot in the run's particles.pvd."""
    collection = ET.parse(Path(run) / "particles.pvd").getroot()
    return [(float(d.get("timestep")), Path(run) / d.get("file")) for d in collection.iter("DataSet")]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run", help="the output folder of `slosh run`")
    parser.add_argument("--times", type=float, nargs="*", help="only the snapshots nearest these times")
    parser.add_argument("--band", type=float, default=0.05, help="height of the floor band [m]")
    args = parser.parse_args()
    shots = snapshots(args.run)
    if args.times:
        shots = [min(shots, key=lambda s: abs(s[0] - t)) for t in args.times]
    print("| t [s] | front, all liquid [m] | front, z < band [m] |")
    print("| --- | --- | --- |")
    for t, path in shots:
        x = liquid_positions(path)
        floor = x[x[:, 2] < args.band]
        print(f"| {t:.4f} | {x[:, 0].max():.5f} | {floor[:, 0].max():.5f} |")


if __name__ == "__main__":
    main()
