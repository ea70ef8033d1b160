"""The thrust-map sweep on Dask (tests/python/thrust_map.py, issue 12): 5 x 5 x 3 x 3 points of
Hs x Tp x speed x w on a LocalCluster of 2 workers, in short runs (25 s, statistics after a
5 s ramp, 50 wave components: a run costs about the FMU's 1.2 s initialisation), killed part
way through and resumed; and its refusals of bad input before anything runs. Its speed-up
over one worker is measured by bench_thrust_map.py, not here."""

import csv
import math
import os
import pathlib
import signal
import socket
import subprocess
import sys
import time

import pytest
from PIL import Image

import thrust_map
from thrust_map import SweepError, plan_sweep, run_sweep

SCRIPT = pathlib.Path(thrust_map.__file__)
GRID = {"hs": "1,2,3,4,5", "tp": "7,9,11,13,15", "speed": "4,5.45,7", "w": "0,0.5,1"}
SHORT = {"wave.rampTime": "5", "wave.components": "50"}
DURATION, STEP = 25.0, 0.1
KILL_AFTER_ROWS = 40  # of the 225 points
NAMES = ("wave.Hs", "wave.Tp", "ship.speed", "foil[1].w")


def grid_keys(grid):
    """The (Hs, Tp, speed, w) of every point of a grid given as text."""
    values = [[float(v) for v in grid[flag].split(",")] for flag in ("hs", "tp", "speed", "w")]
    return {(h, t, u, w) for h in values[0] for t in values[1] for u in values[2] for w in values[3]}


def cli(fmu, out, grid=GRID):
    """The command line of a short sweep of `grid` on 2 local workers."""
    args = [sys.executable, str(SCRIPT), "--fmu", str(fmu), "--out", str(out), "--workers", "2",
            "--duration", str(DURATION), "--step", str(STEP)]
    for flag, values in grid.items():
        args += [f"--{flag}", values]
    for name, value in SHORT.items():
        args += ["--set", f"{name}={value}"]
    return args


def short_sweep(fmu, grid=GRID):
    return plan_sweep(fmu, grid, {}, SHORT, DURATION, STEP)


def complete_rows(path):
    """The rows (dicts) of a CSV's complete lines, a line cut short at its end left out."""
    if not path.exists():
        return []
    text = path.read_text()
    return list(csv.DictReader(text[: text.rfind("\n") + 1].splitlines()))


def key_of(row, names=NAMES):
    return tuple(float(row[n]) for n in names)


def kill_group_when(process, condition, timeout):
    """SIGKILL the process's group (the CLI and its Dask workers) once `condition()` holds,
    while the process still runs; wait until none of the group is left."""
    deadline = time.monotonic() + timeout
    while not condition():
        assert process.poll() is None, "the sweep ended before it could be interrupted"
        assert time.monotonic() < deadline, "the sweep wrote too few rows in time"
        time.sleep(0.2)
    os.killpg(process.pid, signal.SIGKILL)
    process.wait()
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline:
        try:
            os.killpg(process.pid, 0)
        except ProcessLookupError:
            return
        time.sleep(0.1)
    pytest.fail("the killed sweep's workers are still running")


def single_point_grid(tp_speed_w):
    """The grid text of one Tp, speed and w."""
    return {flag: repr(v) for flag, v in zip(("tp", "speed", "w"), tp_speed_w)}


def test_an_interrupted_225_point_sweep_resumes_to_the_whole_map(fmu, tmp_path):
    out = tmp_path / "map"
    with (tmp_path / "cli.log").open("w") as log:
        process = subprocess.Popen(cli(fmu, out), stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        kill_group_when(process, lambda: len(complete_rows(out / "thrust_map.csv")) >= KILL_AFTER_ROWS, 150)
    assert "thrust map: " in (tmp_path / "cli.log").read_text(), "no progress shown while it ran"
    before = {key_of(r) for r in complete_rows(out / "thrust_map.csv")}
    bare_before = {key_of(r, NAMES[:3]) for r in complete_rows(out / "bare_ship.csv")}
    assert KILL_AFTER_ROWS <= len(before) < 225

    report = run_sweep(short_sweep(fmu), out, workers=2)

    # Only what the killed sweep had not written was computed.
    assert (report.resumed_points, report.computed_points) == (len(before), 225 - len(before))
    assert (report.resumed_bare, report.computed_bare) == (len(bare_before), 75 - len(bare_before))
    points = {key_of(r): r for r in complete_rows(out / "thrust_map.csv")}
    bare = {key_of(r, NAMES[:3]): r for r in complete_rows(out / "bare_ship.csv")}
    assert len(complete_rows(out / "thrust_map.csv")) == 225 and set(points) == grid_keys(GRID)
    assert len(bare) == 75 and set(bare) == {k[:3] for k in grid_keys(GRID)}
    check_results(points, bare)
    for path in report.figures:
        check_png(path)
    assert sorted(p.name for p in report.figures) == ["heave_reduction.png", "pitch_reduction.png", "thrust_share.png"]

    # A row written before the kill and one of the resume equal an uninterrupted sweep's: the
    # two points (two Hs, the rest alike) of the first pair that the kill split.
    hs_values = sorted({k[0] for k in grid_keys(GRID)})
    pair = min(
        tuple(sorted((k, (h,) + k[1:])))
        for k in before
        for h in hs_values
        if (h,) + k[1:] not in before
    )
    reference = tmp_path / "reference"
    grid = {"hs": f"{pair[0][0]!r},{pair[1][0]!r}", **single_point_grid(pair[0][1:])}
    run_sweep(short_sweep(fmu, grid), reference, workers=2)
    rows = {key_of(r): r for r in complete_rows(reference / "thrust_map.csv")}
    assert list(rows) == list(pair) and all(rows[k] == points[k] for k in pair)
    for row in complete_rows(reference / "bare_ship.csv"):
        assert row == bare[key_of(row, NAMES[:3])]


def check_results(points, bare):
    """Facts the map must agree with, known apart from the sweep's code."""
    for row in list(points.values()) + list(bare.values()):
        for name, text in row.items():
            if name != "fmu_warnings":
                assert math.isfinite(float(text)), (name, row)
    for (hs, tp, speed), row in bare.items():
        # No foil, no thrust; the bare ship is linear: the same sea (seed) at another Hs moves
        # it in proportion (this also shows that each Hs reached the FMU).
        assert float(row["thrust_mean_N"]) == 0.0
        unit = bare[(1.0, tp, speed)]
        for motion in ("heave_rms_m", "pitch_rms_deg"):
            assert float(row[motion]) == pytest.approx(hs * float(unit[motion]), rel=1e-9), (motion, row)
        # Calm-water resistance grows with speed, and the added resistance with Hs.
        if speed > 4.0:
            assert float(row["resistance_N"]) > float(bare[(hs, tp, 4.0)]["resistance_N"])
        if hs > 1.0:
            assert float(row["resistance_N"]) > float(bare[(1.0, tp, speed)]["resistance_N"])
    for (hs, tp, speed, w), row in points.items():
        bare_row = bare[(hs, tp, speed)]
        # The resistance is the bare hull's (the foils' effect on it is not in the FMU's
        # estimate); the share and the reductions are the CSV's own numbers' ratios.
        assert float(row["resistance_N"]) == float(bare_row["resistance_N"])
        assert float(row["thrust_share"]) == pytest.approx(
            float(row["thrust_mean_N"]) / float(row["resistance_N"]), rel=1e-12)
        for motion, reduction in (("heave_rms_m", "heave_reduction"), ("pitch_rms_deg", "pitch_reduction")):
            assert float(row[reduction]) == pytest.approx(
                1.0 - float(row[motion]) / float(bare_row[motion]), rel=1e-12, abs=1e-15)
        # Feathering (w = 1) turns the foil into the inflow: smaller angles of attack than the
        # fixed foil (w = 0) in the same sea at the same speed.
        if w == 1.0:
            fixed = points[(hs, tp, speed, 0.0)]
            assert float(row["foil1_aoa_mean_abs_deg"]) < float(fixed["foil1_aoa_mean_abs_deg"])
        # w = 0: no active pitch, so no actuation power.
        if w == 0.0:
            assert float(row["foil1_actuation_power_mean_W"]) == 0.0
    # The foils do make thrust somewhere in the map, and change the motions.
    assert max(float(r["thrust_share"]) for r in points.values()) > 0.05
    assert any(abs(float(r["heave_reduction"])) > 1e-3 for r in points.values())


def check_png(path):
    """A readable PNG of a usable size."""
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", path
    with Image.open(path) as image:
        image.verify()
    with Image.open(path) as image:
        assert image.format == "PNG" and image.width >= 600 and image.height >= 400, image.size


@pytest.mark.parametrize(
    "named, axes, fixed, times, message",
    [
        ({"hs": ""}, {}, {}, (25, 0.1), r"wave.Hs: empty axis"),
        ({"tp": "7,,9"}, {}, {}, (25, 0.1), r"wave.Tp: empty axis or empty value"),
        ({"tp": "nan"}, {}, {}, (25, 0.1), r"wave.Tp = 'nan': not a finite number"),
        ({"speed": "4,25"}, {}, {}, (25, 0.1), r"ship.speed = 25.0: above its max 20 m/s"),
        ({"w": "0,0.5,0.5"}, {}, {}, (25, 0.1), r"foil\[1\].w: repeated value"),
        ({"w": "-0.1"}, {}, {}, (25, 0.1), r"foil\[1\].w = -0.1: below its min 0"),
        ({}, {"foil[1].spam": "1,2"}, {}, (25, 0.1), r"foil\[1\].spam: not a variable of FoilHull"),
        ({}, {"foils.totalThrust": "1"}, {}, (25, 0.1), r"foils.totalThrust: a continuous output, not a parameter"),
        ({}, {"hull.GM": "1"}, {}, (25, 0.1), r"hull.GM: a fixed calculatedParameter"),
        ({}, {"wave.components": "10.5"}, {}, (25, 0.1), r"not a number of type Integer"),
        ({}, {"foil[1].enabled": "yes"}, {}, (25, 0.1), r"a Boolean is true, false, 1 or 0"),
        ({}, {}, {"wave.Hs": "2"}, (25, 0.1), r"wave.Hs: both an axis and a fixed setting"),
        ({}, {}, {"wave.rampTime": "30"}, (25, 0.1), r"wave.rampTime 30.0 s is not shorter than the duration"),
        ({"moon": "1"}, {}, {}, (25, 0.1), r"unknown named axes \['moon'\]"),
        ({}, {}, {}, (25, 0.3), r"not a whole number of steps"),
        ({}, {}, {}, (math.inf, 0.1), r"duration = inf: a positive finite time"),
        ({}, {}, {}, (25, 0.0), r"step = 0.0: a positive finite time"),
    ],
)
def test_bad_input_is_refused_by_name_before_anything_runs(fmu, named, axes, fixed, times, message):
    with pytest.raises(SweepError, match=message):
        plan_sweep(fmu, named, axes, fixed, *times)


def test_the_command_line_reports_bad_input_before_it_reaches_any_scheduler(fmu, tmp_path):
    args = cli(fmu, tmp_path / "map", {"hs": "1,2", "speed": "4,99"})
    args[args.index("--workers"):args.index("--workers") + 2] = ["--scheduler", "tcp://127.0.0.1:9"]
    result = subprocess.run(args, capture_output=True, text=True, timeout=60)
    assert result.returncode == 2, result.stderr
    assert "thrust_map: error: ship.speed = 99.0: above its max 20 m/s" in result.stderr
    assert not (tmp_path / "map").exists(), "nothing may be written for a refused sweep"


def test_an_unreachable_scheduler_is_a_clear_error(fmu, tmp_path):
    port = free_port()
    sweep = short_sweep(fmu, {"hs": "1", "tp": "9", "speed": "4", "w": "0"})
    with pytest.raises(SweepError, match=f"cannot reach the Dask scheduler at tcp://127.0.0.1:{port}"):
        run_sweep(sweep, tmp_path / "map", scheduler=f"tcp://127.0.0.1:{port}", scheduler_timeout="2s")


def free_port():
    """A TCP port of 127.0.0.1 that nothing listens on (free once the probe closes)."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def test_the_command_line_runs_on_a_scheduler_whose_worker_has_neither_module_nor_fmu(fmu, tmp_path):
    # A real cluster on this machine: `dask scheduler` and one `dask worker` started in
    # another directory, so that the worker imports thrust_map and finds the FMU only through
    # what the sweep sends it.
    address = f"tcp://127.0.0.1:{free_port()}"
    elsewhere = tmp_path / "worker"
    elsewhere.mkdir()
    dask = [sys.executable, "-m", "dask"]
    started = []
    try:
        for args in (["scheduler", "--host", "127.0.0.1", "--port", address.rsplit(":", 1)[1], "--no-dashboard"],
                     ["worker", address, "--nthreads", "1", "--nworkers", "1", "--no-dashboard",
                      "--local-directory", str(elsewhere)]):
            log = (tmp_path / f"{args[0]}.log").open("w")
            started.append(subprocess.Popen(dask + args, cwd=elsewhere, stdout=log, stderr=subprocess.STDOUT,
                                            start_new_session=True))
        args = cli(fmu, tmp_path / "map", {"hs": "3", "tp": "9", "speed": "5.45", "w": "0,1"})
        args[args.index("--workers"):args.index("--workers") + 2] = ["--scheduler", address]
        result = subprocess.run(args, capture_output=True, text=True, timeout=30)
    finally:
        for process in reversed(started):
            os.killpg(process.pid, signal.SIGTERM)
            process.wait(timeout=30)
    assert result.returncode == 0, result.stderr
    assert "thrust map: 2 points and 1 bare ships computed" in result.stdout
    rows = complete_rows(tmp_path / "map" / "thrust_map.csv")
    assert [key_of(r) for r in rows] == [(3.0, 9.0, 5.45, 0.0), (3.0, 9.0, 5.45, 1.0)]
    assert float(rows[0]["thrust_mean_N"]) != float(rows[1]["thrust_mean_N"])


def test_a_point_the_fmu_refuses_is_reported_with_the_fmus_reason(fmu, tmp_path):
    # Near its top speed the seed ship cannot be built (its pitch natural frequency has no
    # solution): both its bare run and the point fail, and say why.
    sweep = short_sweep(fmu, {"hs": "3", "tp": "9", "speed": "19.9", "w": "0.5"})
    with pytest.raises(SweepError, match=r"2 runs failed .*FoilHull refused .*cannot build the ship"):
        run_sweep(sweep, tmp_path / "map", workers=1)
    assert complete_rows(tmp_path / "map" / "thrust_map.csv") == []


def test_a_sea_without_waves_leaves_no_motion_to_reduce(fmu, tmp_path):
    # Hs = 0: the bare ship lies still, so the reductions are undefined (nan), not a division
    # by zero; the foil in calm water at speed only drags.
    run_sweep(short_sweep(fmu, {"hs": "0", "tp": "9", "speed": "5.45", "w": "0"}), tmp_path, workers=2)
    (bare,) = complete_rows(tmp_path / "bare_ship.csv")
    (point,) = complete_rows(tmp_path / "thrust_map.csv")
    assert float(bare["heave_rms_m"]) == 0.0 and float(bare["pitch_rms_deg"]) == 0.0
    assert point["heave_reduction"] == point["pitch_reduction"] == "nan"
    assert float(point["thrust_mean_N"]) < 0.0 and float(point["thrust_share"]) < 0.0


def test_a_sweep_with_other_settings_does_not_resume_in_the_same_directory(fmu, tmp_path):
    grid = {"hs": "1", "tp": "9", "speed": "4", "w": "0"}
    thrust_map.check_settings(tmp_path, short_sweep(fmu, grid))
    longer = plan_sweep(fmu, grid, {}, SHORT, 2 * DURATION, STEP)
    with pytest.raises(SweepError, match=r"holds a sweep with other settings \(duration\)"):
        run_sweep(longer, tmp_path, scheduler="tcp://127.0.0.1:9")


def test_a_row_cut_short_by_a_kill_is_dropped_on_resume(fmu, tmp_path):
    sweep = short_sweep(fmu, {"hs": "1,2", "tp": "9", "speed": "4", "w": "0"})
    header = ",".join(NAMES[:3] + thrust_map.BARE_COLUMNS)
    path = tmp_path / "bare_ship.csv"
    path.write_text(f"{header}\n1.0,9.0,4.0,0.5,2.0,0.0,1000.0,\n2.0,9.0,4.0,1.0,4.")
    table = thrust_map.ResultTable(path, sweep.variables, sweep.bare_axes(), thrust_map.BARE_COLUMNS)
    assert list(table.rows) == [(1.0, 9.0, 4.0)]
    assert path.read_text() == f"{header}\n1.0,9.0,4.0,0.5,2.0,0.0,1000.0,\n"
