"""Benchmark (not a test): wall time per step of the packaged FoilHull.fmu in libcosim (Open
Simulation Platform) at 0.05 s over 1 h simulated, for the default scenario and for the same
FMU with its physics off (calm water, no foil: the FMI boundary and the ship's rigid-body and
memory states), and their ratio (issue 10's goal: <= 1.5), to set against the C-API figures of
`cargo bench -p foilhull-tests --bench fmu_step`. libcosim reads every variable after every
step, so its figures include that.

    tests/.venv/bin/python tests/python/bench_libcosim.py [path/to/FoilHull.fmu]
"""

import os
import sys
import time

from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimSlave import CosimLocalSlave

STEP_NS = 50_000_000
SECONDS = 3600


def run(fmu, calm):
    ex = CosimExecution.from_step_size(step_size=STEP_NS)
    idx = ex.add_local_slave(local_slave=CosimLocalSlave(fmu_path=fmu, instance_name="ship"))
    assert idx >= 0
    vr = {v.name.decode(): v.reference for v in ex.slave_variables(slave_index=idx)}
    if calm:
        assert ex.integer_initial_value(slave_index=idx, variable_reference=vr["wave.kind"], value=0)
        assert ex.boolean_initial_value(slave_index=idx, variable_reference=vr["foil[1].enabled"],
                                        value=False)
    t0 = time.perf_counter()
    assert ex.simulate_until(target_time=int(1e9))  # initialisation and the first second
    t1 = time.perf_counter()
    assert ex.simulate_until(target_time=int(SECONDS * 1e9))
    t2 = time.perf_counter()
    steps = (SECONDS - 1) * 1e9 / STEP_NS
    return t1 - t0, (t2 - t1) / steps


def main():
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    fmu = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "target", "fmu", "FoilHull.fmu")
    print(f"FoilHull.fmu in libcosim, {SECONDS} s at {STEP_NS / 1e9} s:")
    print("configuration             first second (s)  us/step  x real time")
    rows = []
    for name, calm in (("default scenario", False), ("physics off (calm, no foil)", True)):
        first, per_step = run(fmu, calm)
        rows.append(per_step)
        print(f"{name:<25} {first:16.3f} {1e6 * per_step:8.2f} {STEP_NS / 1e9 / per_step:12.0f}")
    print(f"physics (sea, radiation, the wing): {1e6 * (rows[0] - rows[1]):.2f} us/step; "
          f"libcosim + FMI with the bare ship in calm water: {1e6 * rows[1]:.2f} us/step; "
          f"ratio default / physics off {rows[0] / rows[1]:.2f} (goal <= 1.5)")


if __name__ == "__main__":
    main()
