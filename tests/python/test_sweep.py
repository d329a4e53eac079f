"""examples/sweep.py: four coarse cases on a LocalCluster of two workers give, bit for bit, what
the same cases give run one after the other in this process (the FMU is deterministic for any
thread count and any process), and the gathered table and figure are written.

Needs target/fmu/SloshingTank.fmu (see test_fmu.py).
"""

import csv
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "examples"))
import sweep  # noqa: E402

FMU = ROOT / "target" / "fmu" / "SloshingTank.fmu"
# The coarse default tank (162 liquid particles), two fill depths at two frequencies.
CASES = sweep.grid({"numerics.dx": [4e-4], "fill.height": [4e-3, 5.65e-3]}, [8.0, 11.0], [1.0])
END_TIME, STEP, RESPONSE = 0.02, 1e-3, "sloshing_force.x"


def without_wall_time(rows):
    return [{k: v for k, v in row.items() if k != "wall_time_s"} for row in rows]


def test_a_local_cluster_gives_the_serial_results(tmp_path):
    from dask.distributed import Client, LocalCluster

    fmu_bytes = FMU.read_bytes()
    serial = sweep.run_serially(fmu_bytes, CASES, END_TIME, STEP, RESPONSE)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True) as cluster, Client(cluster) as client:
        distributed = sweep.run_on_cluster(client, fmu_bytes, CASES, END_TIME, STEP, RESPONSE, show_progress=False)
    assert len(distributed) == len(CASES) == 4
    assert without_wall_time(distributed) == without_wall_time(serial)
    assert len({row["response_sha256"] for row in serial}) == 4, "four different runs"
    assert all(row["response_amplitude"] > 0.0 for row in serial)

    sweep.write_table(tmp_path / "sweep.csv", distributed)
    sweep.plot(tmp_path / "sweep.png", distributed, RESPONSE)
    with open(tmp_path / "sweep.csv") as f:
        table = list(csv.DictReader(f))
    assert [float(r["fill.height"]) for r in table] == [4e-3, 4e-3, 5.65e-3, 5.65e-3]
    assert [float(r["response_amplitude"]) for r in table] == [r["response_amplitude"] for r in distributed]
    assert (tmp_path / "sweep.png").stat().st_size > 0
