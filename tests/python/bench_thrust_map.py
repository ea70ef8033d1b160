"""Benchmark (not a test): wall time of the tests' thrust-map sweep (test_thrust_map.py: 5 x 5 x 3
x 3 points of Hs x Tp x speed x w in 25 s runs at 0.1 s, and their 75 bare ships, 300 FMU
runs) on a LocalCluster of 1 worker and of 2 workers (one thread each), the speed-up of 2 over
1, and a check that both wrote the same CSVs. A run costs about its initialisation: 1.2 s on a
worker's first run at a speed (strip theory and radiation fit), 0.2-0.4 s on a reset instance
at the same speed (the sea and the added resistance), against 0.03 s of stepping; the runs are
independent, so the speed-up is bounded by the cores free for the workers.

    tests/.venv/bin/python tests/python/bench_thrust_map.py [path/to/FoilHull.fmu]
"""

import io
import os
import pathlib
import sys
import tempfile

from test_thrust_map import GRID, short_sweep
from thrust_map import BARE_CSV, POINTS_CSV, run_sweep


def main():
    root = pathlib.Path(__file__).resolve().parents[2]
    fmu = sys.argv[1] if len(sys.argv) > 1 else root / "target" / "fmu" / "FoilHull.fmu"
    sweep = short_sweep(fmu, GRID)
    runs = len(sweep.points()) + len({tuple(p[n] for n in sweep.bare_axes()) for p in sweep.points()})
    print(f"thrust map on a LocalCluster: {len(sweep.points())} points + bare ships = {runs} FMU runs "
          f"of {sweep.duration:g} s at {sweep.step:g} s, on {os.cpu_count()} cores")
    print("workers  wall (s)  runs/s  load average before, after (other work shares the cores)")
    walls, tables = {}, {}
    with tempfile.TemporaryDirectory() as tmp:
        for workers in (1, 2):
            load_before = os.getloadavg()[0]
            out = pathlib.Path(tmp) / f"workers-{workers}"
            report = run_sweep(sweep, out, workers=workers, progress=io.StringIO())
            walls[workers] = report.wall_time
            tables[workers] = [(out / name).read_text() for name in (POINTS_CSV, BARE_CSV)]
            print(f"{workers:7d} {report.wall_time:9.1f} {runs / report.wall_time:7.2f}"
                  f"  {load_before:.2f}, {os.getloadavg()[0]:.2f}")
    print(f"speed-up of 2 workers over 1: {walls[1] / walls[2]:.2f}; "
          f"same CSVs: {'yes' if tables[1] == tables[2] else 'NO'}")


if __name__ == "__main__":
    main()
