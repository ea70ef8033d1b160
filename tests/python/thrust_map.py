"""Thrust maps of FoilHull on Dask (issue 12): a sweep of Hs x Tp x speed x w, and of any other
FoilHull parameter by its FMU variable name, one FMU run per task (each from the state right
after instantiation: a new instance or, on the same worker thread, the last one after
fmi2Reset), on a `dask.distributed` LocalCluster or on a running scheduler.

    python tests/python/thrust_map.py --fmu target/fmu/FoilHull.fmu --out DIR \
        [--workers 2 | --scheduler tcp://host:8786] \
        --hs 1,2,3,4,5 --tp 7,9,11,13,15 --speed 4,5.45,7 --w 0,0.5,1 \
        [--axis foil[1].span=4,6,8 ...] [--set wave.components=50 ...] \
        --duration 600 --step 0.05 [--startup S]

The flags --hs, --tp, --speed, --w sweep wave.Hs [m], wave.Tp [s], ship.speed [m/s] and
foil[1].w [1]; one left out is the single value the FMU starts from. The scenario under them is
the FMU's default one, set explicitly: the irregular long-crested head sea (wave.kind 2) of the
Bretschneider spectrum (wave.spectrum 0), foil[1] enabled with the active pitch rule
(pitchMode 1); --set overrides it. Every name and value is checked against the FMU's
modelDescription.xml (a settable parameter or input, its type, min and max, finite) before
anything is submitted.

A point is one run of the ship with its foils; its bare ship (every foil disabled) in the same
sea, at the same speed and with the same other non-foil settings (same wave.seed: the same sea)
is one run of its own, made once and shared by every foil setting over it. Both run from 0 to
--duration in communication steps of --step; their statistics are over the samples from
--startup on (default: the point's wave.rampTime, the end of the wave excitation's ramp).

Written to DIR:
  thrust_map.csv  one row a point: the axes' values (columns named by FMU variable), then
      thrust_mean_N    mean of foils.totalThrust
      resistance_N     ship.calmWaterResistance + ship.meanAddedResistance (the bare hull's
                       frequency-domain mean added resistance, as the FMU defines it)
      thrust_share     thrust_mean_N / resistance_N: the FMU's definition of
                       foils.meanThrustShare (mean foil thrust over the mean total resistance,
                       0 when neither resistance is estimated), over the statistics window
      fmu_meanThrustShare  foils.meanThrustShare itself at the end (its mean since t = 0, the
                       start-up ramp included)
      heave_rms_m, pitch_rms_deg   rms about their mean over the window (the oscillation; the
                       foils' mean lift moves the mean position)
      heave_reduction, pitch_reduction   1 - rms / the bare ship's rms (> 0: the foils damp it;
                       nan where the bare ship does not move)
      foil1_aoa_mean_abs_deg, foil1_aoa_max_abs_deg   |foil[1].angleOfAttack|, mean and max
      foil1_actuation_power_mean_W   mean of foil[1].actuationPower
      fmu_warnings     the FMU's warnings of the run (e.g. a sea too steep), " | " between them
  bare_ship.csv   one row a bare run: the non-foil axes' values, heave_rms_m, pitch_rms_deg,
                  thrust_mean_N (0: no foil), resistance_N, fmu_warnings
  sweep.json      the sweep's settings: a resume must have the same ones
  thrust_share.png, heave_reduction.png, pitch_reduction.png   heat maps: a panel for each
                  speed and w, each an Hs x Tp map (one set of files for each combination of
                  the values of further axes)

Rows are appended and flushed as runs finish. A sweep started again on the same DIR (after it
was killed, say) reads both CSVs and runs only the points and bare runs not in them, matched
exactly on the axes' values; when every run is in, both files are rewritten sorted by those
values, so that a resumed sweep's files equal an uninterrupted one's (the FMU is
deterministic). Progress goes to stderr while it runs.
"""

import argparse
import contextlib
import csv
import ctypes
import dataclasses
import hashlib
import itertools
import json
import math
import os
import pathlib
import sys
import threading
import time

import numpy as np
from dask.distributed import Client, LocalCluster, as_completed, get_worker
from fmpy import calloc, extract, free, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.logging import addLoggerProxy

# The sweep's four named axes: command-line flag -> FMU variable.
NAMED_AXES = {"hs": "wave.Hs", "tp": "wave.Tp", "speed": "ship.speed", "w": "foil[1].w"}

# The default scenario, set explicitly so that the map does not move with the FMU's defaults.
BASE_SCENARIO = {"wave.kind": 2, "wave.spectrum": 0, "foil[1].enabled": True, "foil[1].pitchMode": 1}

POINTS_CSV = "thrust_map.csv"
BARE_CSV = "bare_ship.csv"
SETTINGS_JSON = "sweep.json"

POINT_COLUMNS = (
    "thrust_mean_N", "resistance_N", "thrust_share", "fmu_meanThrustShare",
    "heave_rms_m", "pitch_rms_deg", "heave_reduction", "pitch_reduction",
    "foil1_aoa_mean_abs_deg", "foil1_aoa_max_abs_deg", "foil1_actuation_power_mean_W",
    "fmu_warnings",
)
BARE_COLUMNS = ("heave_rms_m", "pitch_rms_deg", "thrust_mean_N", "resistance_N", "fmu_warnings")

# Sampled after every communication step, and read once at the end of a run.
SAMPLED = ("foils.totalThrust", "ship.heave", "ship.pitch", "foil[1].angleOfAttack", "foil[1].actuationPower")
AT_THE_END = ("ship.calmWaterResistance", "ship.meanAddedResistance", "foils.meanThrustShare")

SETTABLE_CAUSALITIES = ("parameter", "input")
SCHEDULER_TIMEOUT = "10s"  # default wait for a scheduler to answer
PROGRESS_EVERY = 3.0  # s between progress lines


class SweepError(Exception):
    """A sweep that cannot start or did not finish: bad input, a refused point, no scheduler."""


class PointRefused(Exception):
    """The FMU refused a run (an error status); the message has the FMU's own log."""


# --------------------------------------------------------------------------------------------
# The sweep: names and values checked against the model description


@dataclasses.dataclass(frozen=True)
class Sweep:
    """A checked sweep: axes (FMU name -> typed values, in grid order), fixed settings (FMU name
    -> typed value), the run's duration and step [s], the statistics' start [s] (None: each
    point's wave.rampTime), the FMU file and its variables by name."""

    fmu: pathlib.Path
    axes: dict
    fixed: dict
    duration: float
    step: float
    startup: float | None
    variables: dict = dataclasses.field(compare=False, repr=False)

    def points(self):
        """Every point of the grid, in grid order, as {axis name: value}."""
        names = list(self.axes)
        return [dict(zip(names, values)) for values in itertools.product(*self.axes.values())]

    def bare_axes(self):
        """The axes that the bare ship depends on: all but the foils' parameters."""
        return [name for name in self.axes if not is_foil_parameter(name)]

    def settings(self):
        """What sweep.json records: everything but the axes' values (a resume may add values)."""
        return {
            "fmu_sha256": file_sha256(self.fmu),
            "axes": list(self.axes),
            "fixed": {name: format_value(self.variables[name], v) for name, v in self.fixed.items()},
            "duration": self.duration,
            "step": self.step,
            "startup": self.startup,
        }


def is_foil_parameter(name):
    """A foil's own parameter (foil[i].*): the bare ship does not depend on it."""
    return name.startswith("foil[")


def fmu_variables(fmu):
    """The FMU's variables by name, from its modelDescription.xml (FMPy)."""
    if not pathlib.Path(fmu).is_file():
        raise SweepError(f"{fmu}: no such FMU")
    return {v.name: v for v in read_model_description(str(fmu)).modelVariables}


def settable_variable(variables, name):
    """The variable `name` if the sweep may set it (a parameter or an input), else SweepError."""
    var = variables.get(name)
    if var is None:
        raise SweepError(f"{name}: not a variable of FoilHull (see its modelDescription.xml)")
    if var.causality not in SETTABLE_CAUSALITIES or var.variability == "constant":
        raise SweepError(f"{name}: a {var.variability} {var.causality}, not a parameter or input to set")
    return var


def parse_value(var, text):
    """`text` as a value of `var`'s type, within its min and max; SweepError otherwise."""
    text = text.strip()
    if var.type == "String":
        return text
    if var.type == "Boolean":
        if text.lower() not in ("true", "false", "1", "0"):
            raise SweepError(f"{var.name} = {text!r}: a Boolean is true, false, 1 or 0")
        return text.lower() in ("true", "1")
    try:
        value = int(text) if var.type == "Integer" else float(text)
    except ValueError:
        raise SweepError(f"{var.name} = {text!r}: not a number of type {var.type}") from None
    if not math.isfinite(value):
        raise SweepError(f"{var.name} = {text!r}: not a finite number")
    check_range(var, value)
    return value


def check_range(var, value):
    """SweepError when `value` is below the variable's min or above its max."""
    unit = f" {var.unit}" if var.unit else ""
    if var.min is not None and value < float(var.min):
        raise SweepError(f"{var.name} = {value}: below its min {var.min}{unit}")
    if var.max is not None and value > float(var.max):
        raise SweepError(f"{var.name} = {value}: above its max {var.max}{unit}")


def format_value(var, value):
    """The CSV text of a value: exact (repr of a Real), and read back equal by parse_value."""
    if var.type == "Real":
        return repr(float(value))
    if var.type == "Boolean":
        return "true" if value else "false"
    return str(value)


def parse_axis(variables, name, text):
    """An axis: its variable's values from "v1,v2,..."; none empty, no repeats."""
    var = settable_variable(variables, name)
    items = [item for item in text.split(",")]
    if not text.strip() or any(not item.strip() for item in items):
        raise SweepError(f"{name}: empty axis or empty value in {text!r}")
    values = [parse_value(var, item) for item in items]
    if len(set(values)) != len(values):
        raise SweepError(f"{name}: repeated value in {text!r}")
    return tuple(values)


def plan_sweep(fmu, named=None, axes=None, fixed=None, duration=None, step=None, startup=None):
    """A checked Sweep. named: {"hs"|"tp"|"speed"|"w": "v1,v2,..."}; axes: {FMU name:
    "v1,..."}; fixed: {FMU name: "value"}; every value as text. Raises SweepError on an unknown
    name, a value of the wrong type, out of range or not finite, an empty or repeated axis, a
    name given twice, or a duration, step or start-up time that do not make a run."""
    fmu = pathlib.Path(fmu)
    variables = fmu_variables(fmu)
    named, axes, fixed = dict(named or {}), dict(axes or {}), dict(fixed or {})
    unknown_flags = set(named) - set(NAMED_AXES)
    if unknown_flags:
        raise SweepError(f"unknown named axes {sorted(unknown_flags)}: they are {list(NAMED_AXES)}")
    sweep_axes = {}
    for flag, name in NAMED_AXES.items():
        text = named.get(flag)
        if text is None:
            text = variables[name].start
        sweep_axes[name] = parse_axis(variables, name, text)
    for name, text in axes.items():
        if name in sweep_axes:
            raise SweepError(f"{name}: given twice as an axis")
        sweep_axes[name] = parse_axis(variables, name, text)
    fixed_values = {}
    for name, text in fixed.items():
        if name in sweep_axes:
            raise SweepError(f"{name}: both an axis and a fixed setting")
        fixed_values[name] = parse_value(settable_variable(variables, name), text)
    duration, step = run_length(duration, step, startup)
    sweep = Sweep(fmu, sweep_axes, fixed_values, duration, step, startup, variables)
    for point in sweep.points():
        statistics_start(sweep, point_settings(sweep, point))
    return sweep


def run_length(duration, step, startup):
    """(duration, step) checked: finite, positive, a whole number of steps, startup < duration."""
    for label, value in (("duration", duration), ("step", step)):
        if value is None or not math.isfinite(value) or value <= 0:
            raise SweepError(f"{label} = {value}: a positive finite time in s is needed")
    if abs(round(duration / step) * step - duration) > 1e-9 * duration:
        raise SweepError(f"duration {duration} s is not a whole number of steps of {step} s")
    if startup is not None and not (math.isfinite(startup) and 0 <= startup < duration):
        raise SweepError(f"startup = {startup}: must be in [0, duration) = [0, {duration}) s")
    return float(duration), float(step)


def hull_order(point):
    """A point's values of the axes that change the ship's hydrodynamics (neither the sea,
    wave.*, nor a foil's, foil[i].*), for ordering the runs."""
    return tuple(v for name, v in point.items() if not name.startswith("wave.") and not is_foil_parameter(name))


def point_settings(sweep, point):
    """The FMU settings of a point: the base scenario, the fixed ones, the point's values."""
    return {**BASE_SCENARIO, **sweep.fixed, **point}


def bare_settings(sweep, point):
    """The FMU settings of a point's bare ship: its non-foil settings, every foil disabled."""
    settings = {name: v for name, v in point_settings(sweep, point).items() if not is_foil_parameter(name)}
    for name, var in sweep.variables.items():
        if is_foil_parameter(name) and name.endswith("].enabled") and var.causality == "parameter":
            settings[name] = False
    return settings


def statistics_start(sweep, settings):
    """The time [s] from which a run's samples count: --startup, or the run's wave.rampTime."""
    if sweep.startup is not None:
        return sweep.startup
    ramp = settings.get("wave.rampTime", float(sweep.variables["wave.rampTime"].start))
    if ramp >= sweep.duration:
        raise SweepError(f"wave.rampTime {ramp} s is not shorter than the duration {sweep.duration} s")
    return ramp


def file_sha256(path):
    """The SHA-256 of a file, hex."""
    return hashlib.sha256(pathlib.Path(path).read_bytes()).hexdigest()


# --------------------------------------------------------------------------------------------
# On the workers: the FMU extracted once per worker, one instance per run

_EXTRACTED = {}  # FMU SHA-256 -> (unzipped directory, model description), per worker process
_EXTRACTING = threading.Lock()


def extracted_fmu(fmu_bytes, digest):
    """The FMU of these bytes, extracted on the first run of this worker process into the
    worker's local directory: (unzipped directory, model description)."""
    with _EXTRACTING:
        if digest not in _EXTRACTED:
            directory = pathlib.Path(get_worker().local_directory) / f"foilhull-fmu-{digest[:16]}"
            fmu_file = directory.with_suffix(".fmu")
            fmu_file.write_bytes(fmu_bytes)
            extract(str(fmu_file), unzipdir=str(directory))
            _EXTRACTED[digest] = (str(directory), read_model_description(str(directory)))
        return _EXTRACTED[digest]


_LOG = threading.local()
_CALLBACKS = []  # the process's one set of FMI callbacks, kept alive with its logger


def fmi_callbacks():
    """FMI callbacks whose logger keeps the messages of the calling thread's current run in
    _LOG.messages (FMPy's logger proxy holds the last callbacks process-wide: made once)."""
    if not _CALLBACKS:
        def log(env, instance, status, category, message):
            _LOG.messages.append((status, (message or b"").decode("utf-8", "replace")))

        callbacks = fmi2CallbackFunctions()
        callbacks.logger = fmi2CallbackLoggerTYPE(log)
        callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(ctypes.byref(callbacks))
        _CALLBACKS.append((callbacks, log))
    return _CALLBACKS[0][0]


def set_values(slave, md_variables, settings):
    """Set each setting through the setter of its variable's type."""
    setters = {"Real": slave.setReal, "Integer": slave.setInteger, "Boolean": slave.setBoolean,
               "String": slave.setString}
    for name, value in settings.items():
        var = md_variables[name]
        setters[var.type]([var.valueReference], [value])


_INSTANCES = threading.local()  # per worker thread: FMU SHA-256 -> its FoilHull instance


def fresh_instance(unzipdir, md, digest):
    """A FoilHull instance in the state right after instantiation: the thread's previous one
    after fmi2Reset (FMI 2.0: back to the state after fmi2Instantiate, start values), or a new
    one. Reset keeps what the instance built last, so a run on the same hull at the same speed
    skips its strip theory and radiation fit (1.2 of 1.3 s); its results equal a new
    instance's bit for bit (test_thrust_map.py checks a resumed sweep against an uninterrupted
    one, whose runs land on other instances)."""
    cache = getattr(_INSTANCES, "by_digest", None)
    if cache is None:
        cache = _INSTANCES.by_digest = {}
    slave = cache.pop(digest, None)
    if slave is not None:
        slave.reset()
        return slave
    slave = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                      modelIdentifier=md.coSimulation.modelIdentifier, instanceName="foilhull")
    try:
        slave.instantiate(callbacks=fmi_callbacks())
    except Exception as error:  # FMPy's for a NULL instance
        raise PointRefused(f"FoilHull did not instantiate: {fmu_errors() or error}") from None
    return slave


def run_fmu(fmu_bytes, digest, settings, duration, step, startup):
    """One run from an instance's initial state (`fresh_instance`): set, initialise, step from
    0 to duration; returns (samples of SAMPLED from `startup` on as an array, AT_THE_END
    values, warnings). An instance that refused a call is freed, never reused."""
    unzipdir, md = extracted_fmu(fmu_bytes, digest)
    variables = {v.name: v for v in md.modelVariables}
    sampled = [variables[name].valueReference for name in SAMPLED]
    at_the_end = [variables[name].valueReference for name in AT_THE_END]
    _LOG.messages = []
    slave = fresh_instance(unzipdir, md, digest)
    try:
        slave.setupExperiment(startTime=0.0, stopTime=duration)
        slave.enterInitializationMode()
        set_values(slave, variables, settings)
        slave.exitInitializationMode()
        samples = []
        for k in range(round(duration / step)):
            slave.doStep(currentCommunicationPoint=k * step, communicationStepSize=step)
            if (k + 1) * step >= startup:
                samples.append(slave.getReal(sampled))
        end = dict(zip(AT_THE_END, slave.getReal(at_the_end)))
        slave.terminate()
    except FMICallException as error:
        slave.freeInstance()
        raise PointRefused(f"FoilHull refused {describe(settings)}: {fmu_errors() or error}") from None
    except BaseException:
        slave.freeInstance()
        raise
    _INSTANCES.by_digest[digest] = slave
    warnings = " | ".join(m.replace("\n", " ") for (status, m) in _LOG.messages if status == 1)
    return np.array(samples), end, warnings


def fmu_errors():
    """The FMU's error messages (status Error or Fatal) of the current run, "; " between them."""
    return "; ".join(m for (status, m) in _LOG.messages if status >= 3)


def describe(settings):
    """name=value, ... of settings, for messages."""
    return ", ".join(f"{name}={value}" for name, value in settings.items())


def motion_statistics(samples):
    """rms heave [m] and pitch [deg] about their mean, from SAMPLED rows."""
    heave = samples[:, SAMPLED.index("ship.heave")]
    pitch = samples[:, SAMPLED.index("ship.pitch")]
    return {"heave_rms_m": float(np.std(heave)), "pitch_rms_deg": float(np.degrees(np.std(pitch)))}


def resistance(end):
    """The mean total resistance [N] of foils.meanThrustShare's definition."""
    return end["ship.calmWaterResistance"] + end["ship.meanAddedResistance"]


def reduction(rms, bare_rms):
    """1 - rms / bare_rms: the share of the bare ship's motion the foils take away; NaN where
    the bare ship does not move (Hs = 0, calm water: nothing to reduce)."""
    return 1.0 - rms / bare_rms if bare_rms != 0.0 else math.nan


def bare_ship_run(fmu_bytes, digest, settings, duration, step, startup):
    """A bare-ship run (task): its motions, its (zero) thrust, the resistance."""
    samples, end, warnings = run_fmu(fmu_bytes, digest, settings, duration, step, startup)
    thrust = samples[:, SAMPLED.index("foils.totalThrust")]
    return {**motion_statistics(samples), "thrust_mean_N": float(np.mean(thrust)),
            "resistance_N": resistance(end), "fmu_warnings": warnings}


def foil_point_run(fmu_bytes, digest, settings, duration, step, startup, bare):
    """A point's run (task): the foils' thrust, its share of the resistance, the motions and
    their reduction against `bare` (its bare ship's statistics)."""
    samples, end, warnings = run_fmu(fmu_bytes, digest, settings, duration, step, startup)
    motions = motion_statistics(samples)
    thrust = float(np.mean(samples[:, SAMPLED.index("foils.totalThrust")]))
    total_resistance = resistance(end)
    aoa = np.degrees(np.abs(samples[:, SAMPLED.index("foil[1].angleOfAttack")]))
    return {
        "thrust_mean_N": thrust,
        "resistance_N": total_resistance,
        "thrust_share": thrust / total_resistance if total_resistance != 0.0 else 0.0,
        "fmu_meanThrustShare": end["foils.meanThrustShare"],
        **motions,
        "heave_reduction": reduction(motions["heave_rms_m"], bare["heave_rms_m"]),
        "pitch_reduction": reduction(motions["pitch_rms_deg"], bare["pitch_rms_deg"]),
        "foil1_aoa_mean_abs_deg": float(np.mean(aoa)),
        "foil1_aoa_max_abs_deg": float(np.max(aoa)),
        "foil1_actuation_power_mean_W": float(np.mean(samples[:, SAMPLED.index("foil[1].actuationPower")])),
        "fmu_warnings": warnings,
    }


# --------------------------------------------------------------------------------------------
# The CSV files: appended as runs finish, read back to resume


class ResultTable:
    """One CSV of results keyed by the values of `key_names` (FMU variables): the rows already
    there, and rows appended and flushed one at a time."""

    def __init__(self, path, variables, key_names, columns):
        self.path = pathlib.Path(path)
        self.variables = variables
        self.key_names = list(key_names)
        self.header = self.key_names + list(columns)
        self.rows = self._read()
        self._file = None

    def key(self, point):
        """The key of a point's row: its values of the key names."""
        return tuple(point[name] for name in self.key_names)

    def _read(self):
        """The rows already in the file by key (a last line cut short by a kill is dropped)."""
        if not self.path.exists():
            return {}
        drop_unfinished_line(self.path)
        with self.path.open(newline="") as f:
            reader = csv.reader(f)
            header = next(reader, None)
            if header is None:
                return {}
            if header != self.header:
                raise SweepError(f"{self.path}: its columns {header} are not this sweep's {self.header}")
            rows = {}
            for line in reader:
                values = dict(zip(self.header, line))
                key = tuple(parse_value(self.variables[n], values[n]) for n in self.key_names)
                rows[key] = values
            return rows

    def append(self, point, result):
        """Write the row of a point (values of the key names) and its result, and flush."""
        if self._file is None:
            new = not self.path.exists() or self.path.stat().st_size == 0
            self._file = self.path.open("a", newline="")
            self._writer = csv.writer(self._file)
            if new:
                self._writer.writerow(self.header)
        row = [format_value(self.variables[n], point[n]) for n in self.key_names]
        row += [result[c] if isinstance(result[c], str) else repr(float(result[c])) for c in self.header[len(self.key_names):]]
        self._writer.writerow(row)
        self._file.flush()
        self.rows[self.key(point)] = dict(zip(self.header, row))

    def close(self):
        if self._file is not None:
            self._file.close()
            self._file = None

    def rewrite_sorted(self):
        """Rewrite the file with its rows sorted by key (replaced atomically)."""
        self.close()
        temporary = self.path.with_suffix(".csv.tmp")
        with temporary.open("w", newline="") as f:
            writer = csv.writer(f)
            writer.writerow(self.header)
            for key in sorted(self.rows):
                writer.writerow([self.rows[key][c] for c in self.header])
        os.replace(temporary, self.path)


def drop_unfinished_line(path):
    """Truncate a file after its last newline (a row cut short when the sweep was killed)."""
    data = path.read_bytes()
    if data and not data.endswith(b"\n"):
        with path.open("r+b") as f:
            f.truncate(data.rfind(b"\n") + 1)


def check_settings(out_dir, sweep):
    """Record the sweep's settings in sweep.json, or check that a sweep already in out_dir had
    the same ones (its rows would not be this sweep's otherwise)."""
    path = out_dir / SETTINGS_JSON
    settings = sweep.settings()
    if path.exists():
        before = json.loads(path.read_text())
        if before != settings:
            changed = sorted(k for k in settings if before.get(k) != settings[k])
            raise SweepError(f"{out_dir} holds a sweep with other settings ({', '.join(changed)}): "
                             f"use another --out, or the same settings to resume it")
    else:
        path.write_text(json.dumps(settings, indent=2) + "\n")


# --------------------------------------------------------------------------------------------
# The sweep on Dask


@dataclasses.dataclass
class SweepReport:
    """What a sweep did: the runs it computed (points, bare ships), those it found done, its
    wall time [s], and the figures it wrote."""

    computed_points: int
    computed_bare: int
    resumed_points: int
    resumed_bare: int
    wall_time: float
    figures: list


class Progress:
    """A line on `stream` every PROGRESS_EVERY seconds at most: runs done of the total, rate,
    ETA."""

    def __init__(self, total, stream):
        self.total, self.stream = total, stream
        self.done = {"point": 0, "bare": 0}
        self.start = self.last = time.monotonic()

    def finished(self, kind):
        self.done[kind] += 1
        now = time.monotonic()
        count = sum(self.done.values())
        if now - self.last >= PROGRESS_EVERY or count == self.total:
            self.last = now
            rate = count / max(now - self.start, 1e-9)
            eta = (self.total - count) / rate
            print(f"thrust map: {count}/{self.total} runs ({self.done['point']} points, "
                  f"{self.done['bare']} bare ships), {rate:.2f} runs/s, ETA {eta:.0f} s",
                  file=self.stream, flush=True)


def connect(stack, scheduler, workers, timeout):
    """A Client: of the scheduler at `scheduler` (waiting `timeout` for it and for a worker),
    else of a LocalCluster of `workers` processes with one thread each. SweepError when the
    scheduler cannot be reached or has no worker."""
    if scheduler:
        try:
            client = stack.enter_context(Client(scheduler, timeout=timeout))
        except (OSError, TimeoutError) as error:
            raise SweepError(f"cannot reach the Dask scheduler at {scheduler}: {error}") from None
        try:
            client.wait_for_workers(1, timeout=timeout)
        except TimeoutError:
            raise SweepError(f"the Dask scheduler at {scheduler} has no worker (waited {timeout})") from None
        return client
    cluster = stack.enter_context(LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                               dashboard_address=None))
    return stack.enter_context(Client(cluster))


def run_sweep(sweep, out_dir, workers=2, scheduler=None, progress=sys.stderr,
              scheduler_timeout=SCHEDULER_TIMEOUT):
    """Run the sweep's missing points and bare runs on Dask, appending them to out_dir's CSVs,
    then sort the CSVs and draw the heat maps. Returns a SweepReport; raises SweepError for a
    sweep that cannot start or a run the FMU refused (after the others finished)."""
    started = time.monotonic()
    if not scheduler and workers < 1:
        raise SweepError(f"workers = {workers}: at least 1 is needed")
    out_dir = pathlib.Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    check_settings(out_dir, sweep)
    points_table = ResultTable(out_dir / POINTS_CSV, sweep.variables, sweep.axes, POINT_COLUMNS)
    bare_table = ResultTable(out_dir / BARE_CSV, sweep.variables, sweep.bare_axes(), BARE_COLUMNS)
    points = [p for p in sweep.points() if points_table.key(p) not in points_table.rows]
    bare_points = {}
    for p in sweep.points():
        if bare_table.key(p) not in bare_table.rows:
            bare_points.setdefault(bare_table.key(p), p)
    resumed_points = len(sweep.points()) - len(points)
    resumed_bare = len({bare_table.key(p) for p in sweep.points()}) - len(bare_points)
    failures = []
    if points or bare_points:
        with contextlib.ExitStack() as stack:
            client = connect(stack, scheduler, workers, scheduler_timeout)
            failures = compute(client, sweep, points, bare_points, points_table, bare_table, progress,
                               remote=bool(scheduler))
    points_table.close()
    bare_table.close()
    if failures:
        raise SweepError(f"{len(failures)} runs failed (the others are in {out_dir}): " + "; ".join(failures[:5]))
    points_table.rewrite_sorted()
    bare_table.rewrite_sorted()
    figures = plot_thrust_maps(out_dir)
    return SweepReport(len(points), len(bare_points), resumed_points, resumed_bare,
                       time.monotonic() - started, figures)


def compute(client, sweep, points, bare_points, points_table, bare_table, progress, remote):
    """Submit the bare runs, then the points (each after its bare run, or with its bare row
    from the CSV), and write each result as it comes; returns the failures' messages. The
    FMU's bytes go once to each worker (scattered); the workers of a `remote` cluster get this
    module's file too (a LocalCluster's import it from the client's sys.path: uploading would
    also reload it in the client's process, where its scheduler runs)."""
    if remote:
        client.upload_file(__file__)
    fmu_bytes = sweep.fmu.read_bytes()
    run = (client.scatter(fmu_bytes, broadcast=True), hashlib.sha256(fmu_bytes).hexdigest())
    bare_of = {}
    kinds = {}
    # Runs on the same hull at the same speed follow each other, so that a worker's reset
    # instance finds that hull's hydrodynamics in its last build (`fresh_instance`).
    bare_points = dict(sorted(bare_points.items(), key=lambda item: hull_order(item[1])))
    points = sorted(points, key=hull_order)
    for i, (key, point) in enumerate(bare_points.items()):
        settings = bare_settings(sweep, point)
        future = client.submit(bare_ship_run, *run, settings, sweep.duration, sweep.step,
                               statistics_start(sweep, settings), key=f"bare-{i}", priority=1)
        bare_of[key] = future
        kinds[future] = ("bare", point)
    for i, point in enumerate(points):
        key = bare_table.key(point)
        bare = bare_of[key] if key in bare_of else bare_row_statistics(bare_table.rows[key])
        settings = point_settings(sweep, point)
        future = client.submit(foil_point_run, *run, settings, sweep.duration, sweep.step,
                               statistics_start(sweep, settings), bare, key=f"point-{i}")
        kinds[future] = ("point", point)
    counter = Progress(len(kinds), progress)
    failures = []
    for future in as_completed(kinds):
        kind, point = kinds[future]
        if future.status == "error":
            failures.append(f"{kind} {describe(point)}: {future.exception()}")
            continue
        (bare_table if kind == "bare" else points_table).append(point, future.result())
        counter.finished(kind)
    return failures


def bare_row_statistics(row):
    """A bare ship's statistics from its CSV row, as foil_point_run takes them."""
    return {"heave_rms_m": float(row["heave_rms_m"]), "pitch_rms_deg": float(row["pitch_rms_deg"])}


# --------------------------------------------------------------------------------------------
# The heat maps

MAPS = (
    ("thrust_share", "Mean thrust share of the foils, T / (R_calm + R_added)"),
    ("heave_reduction", "Heave reduction against the bare ship, 1 - rms / rms_bare"),
    ("pitch_reduction", "Pitch reduction against the bare ship, 1 - rms / rms_bare"),
)
KNOT = 1852.0 / 3600.0  # m/s


def plot_thrust_maps(out_dir):
    """Draw MAPS from out_dir's thrust_map.csv: a figure (PNG) per quantity, with a panel for
    each ship.speed (rows) and foil[1].w (columns), each an Hs x Tp map in percent, one colour
    scale about zero for all the panels. Further axes: a figure per combination of their values.
    Returns the files written."""
    import matplotlib

    matplotlib.use("Agg")
    out_dir = pathlib.Path(out_dir)
    settings = json.loads((out_dir / SETTINGS_JSON).read_text())
    with (out_dir / POINTS_CSV).open(newline="") as f:
        rows = list(csv.DictReader(f))
    further = [name for name in settings["axes"] if name not in NAMED_AXES.values()]
    combinations = sorted({tuple(row[n] for n in further) for row in rows}, key=lambda c: [float_or_text(v) for v in c])
    written = []
    for index, combination in enumerate(combinations):
        subset = [row for row in rows if tuple(row[n] for n in further) == combination]
        suffix = f"-{index + 1}" if further else ""
        caption = ", ".join(f"{n} = {v}" for n, v in zip(further, combination))
        for column, title in MAPS:
            path = out_dir / f"{column}{suffix}.png"
            draw_map(subset, column, title, caption, settings, path)
            written.append(path)
    return written


def float_or_text(text):
    """A CSV value as a float to sort by, text if it is not a number (a String parameter)."""
    try:
        return (0, float(text), "")
    except ValueError:
        return (1, 0.0, text)


def distinct(rows, name):
    """The sorted distinct values (floats) of a column."""
    return sorted({float(row[name]) for row in rows})


def draw_map(rows, column, title, caption, settings, path):
    """One figure: panels speed x w of Hs x Tp cells coloured by `column` (percent)."""
    import matplotlib.pyplot as plt
    from matplotlib.colors import TwoSlopeNorm

    speeds, ws = distinct(rows, "ship.speed"), distinct(rows, "foil[1].w")
    hs, tp = distinct(rows, "wave.Hs"), distinct(rows, "wave.Tp")
    cells = {(float(r["ship.speed"]), float(r["foil[1].w"]), float(r["wave.Hs"]), float(r["wave.Tp"])):
             100.0 * float(r[column]) for r in rows}
    extent = max([abs(v) for v in cells.values() if math.isfinite(v)] + [1e-9])
    norm = TwoSlopeNorm(vcenter=0.0, vmin=-extent, vmax=extent)
    figure, axes = plt.subplots(len(speeds), len(ws), squeeze=False, sharex=True, sharey=True,
                                figsize=(2.6 * len(ws) + 1.6, 2.3 * len(speeds) + 1.2), layout="constrained")
    for i, speed in enumerate(speeds):
        for j, w in enumerate(ws):
            grid = np.array([[cells.get((speed, w, h, t), np.nan) for t in tp] for h in hs])
            image = draw_panel(axes[i][j], grid, hs, tp, norm, decimals=0 if extent >= 10 else 1)
            axes[i][j].set_title(f"U = {speed:g} m/s ({speed / KNOT:.1f} kn), w = {w:g}", fontsize=9)
            if i == len(speeds) - 1:
                axes[i][j].set_xlabel("Peak period Tp [s]")
            if j == 0:
                axes[i][j].set_ylabel("Significant height Hs [m]")
    figure.colorbar(image, ax=axes.ravel().tolist(), label=f"{column.replace('_', ' ')} [%]", shrink=0.9)
    statistics = (f"from t = {settings['startup']:g} s" if settings["startup"] is not None
                  else "after wave.rampTime")
    fixed = ", ".join(f"{name} = {value}" for name, value in settings["fixed"].items())
    figure.suptitle(f"FoilHull: {title}\n{sea_name(settings)}, {settings['duration']:g} s runs "
                    f"(statistics {statistics}){'; ' + fixed if fixed else ''}"
                    f"{'; ' + caption if caption else ''}", fontsize=10)
    figure.savefig(path, dpi=110)
    plt.close(figure)


def sea_name(settings):
    """The sea of a sweep in words, from its wave.kind and wave.spectrum."""
    fixed = settings["fixed"]
    kind = int(fixed.get("wave.kind", BASE_SCENARIO["wave.kind"]))
    spectrum = int(fixed.get("wave.spectrum", BASE_SCENARIO["wave.spectrum"]))
    if kind < 2:
        return ("calm water", "regular waves")[kind]
    crests = "long" if kind == 2 else "short"
    return f"irregular {crests}-crested sea ({('Bretschneider', 'JONSWAP')[spectrum]})"


def draw_panel(ax, grid, hs, tp, norm, decimals):
    """An Hs x Tp map of `grid` (percent) with each cell's value written in it."""
    image = ax.imshow(grid, origin="lower", cmap="RdBu", norm=norm, aspect="auto")
    ax.set_xticks(range(len(tp)), [f"{t:g}" for t in tp])
    ax.set_yticks(range(len(hs)), [f"{h:g}" for h in hs])
    for (r, c), value in np.ndenumerate(grid):
        if math.isfinite(value):
            red, green, blue, _ = image.cmap(norm(value))
            dark = 0.299 * red + 0.587 * green + 0.114 * blue < 0.5
            ax.text(c, r, cell_label(value, decimals), ha="center", va="center", fontsize=7,
                    color="white" if dark else "black")
    return image


def cell_label(value, decimals):
    """A cell's value as text, without a minus sign on one that rounds to zero."""
    text = f"{value:.{decimals}f}"
    return text[1:] if text.startswith("-") and float(text) == 0.0 else text


# --------------------------------------------------------------------------------------------
# Command line


def parse_assignments(items, flag):
    """{name: text} from NAME=TEXT items of a repeated flag; SystemExit-free: SweepError."""
    result = {}
    for item in items or []:
        name, sep, text = item.partition("=")
        if not sep or not name.strip():
            raise SweepError(f"{flag} {item!r}: expected NAME=VALUE")
        if name.strip() in result:
            raise SweepError(f"{flag} {name.strip()}: given twice")
        result[name.strip()] = text
    return result


def argument_parser():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--fmu", required=True, help="FoilHull.fmu")
    parser.add_argument("--out", required=True, help="directory of the CSVs and figures (resumed if there)")
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--scheduler", help="address of a running Dask scheduler, e.g. tcp://host:8786")
    where.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes (default 2)")
    parser.add_argument("--scheduler-timeout", default=SCHEDULER_TIMEOUT,
                        help=f"wait for the scheduler to answer (default {SCHEDULER_TIMEOUT})")
    for flag, name in NAMED_AXES.items():
        parser.add_argument(f"--{flag}", help=f"values of {name}, comma-separated")
    parser.add_argument("--axis", action="append", metavar="NAME=V1,V2", help="a further axis (repeatable)")
    parser.add_argument("--set", action="append", metavar="NAME=VALUE", help="a fixed setting (repeatable)")
    parser.add_argument("--duration", type=float, required=True, help="simulated time of a run [s]")
    parser.add_argument("--step", type=float, required=True, help="communication step [s]")
    parser.add_argument("--startup", type=float, help="start of the statistics [s] (default: wave.rampTime)")
    return parser


def main(argv=None):
    """The command line: plan, run, report; exit status 2 for a SweepError."""
    args = argument_parser().parse_args(argv)
    try:
        named = {flag: getattr(args, flag) for flag in NAMED_AXES if getattr(args, flag) is not None}
        sweep = plan_sweep(args.fmu, named, parse_assignments(args.axis, "--axis"),
                           parse_assignments(args.set, "--set"), args.duration, args.step, args.startup)
        report = run_sweep(sweep, args.out, workers=args.workers, scheduler=args.scheduler,
                           scheduler_timeout=args.scheduler_timeout)
    except SweepError as error:
        print(f"thrust_map: error: {error}", file=sys.stderr)
        return 2
    print(f"thrust map: {report.computed_points} points and {report.computed_bare} bare ships computed, "
          f"{report.resumed_points} and {report.resumed_bare} already done, in {report.wall_time:.1f} s; "
          f"figures: {', '.join(str(p) for p in report.figures)}")
    return 0


if __name__ == "__main__":
    # Run as a script: the tasks must pickle as thrust_map's functions, not __main__'s.
    import thrust_map

    sys.exit(thrust_map.main())
