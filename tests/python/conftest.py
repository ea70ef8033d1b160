"""Shared fixtures of the Python cross-tool tests: the packaged FMU (FOILHULL_FMU, set by
tests/run, or <target>/fmu/FoilHull.fmu) and the controller next to it, FoilHull's model
description read by FMPy, and FMU2Slave
instances with a logger that records every message. A missing FMU is a failure, never a skip."""

import ctypes
import math
import os
import pathlib

import pytest
from fmpy import calloc, extract, free, read_model_description
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2CallbackAllocateMemoryTYPE,
    fmi2CallbackFreeMemoryTYPE,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
)
from fmpy.logging import addLoggerProxy

ROOT = pathlib.Path(__file__).resolve().parents[2]


def fmu_path() -> pathlib.Path:
    explicit = os.environ.get("FOILHULL_FMU")
    if explicit:
        return pathlib.Path(explicit)
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR") or ROOT / "target")
    if not target.is_absolute():
        target = ROOT / target
    return target / "fmu" / "FoilHull.fmu"


def require_fmu() -> pathlib.Path:
    path = fmu_path()
    if not path.is_file():
        pytest.fail(f"{path} does not exist: run `cargo run --release -p packaging` first")
    return path


def require_controller_fmu() -> pathlib.Path:
    """FoilController.fmu, which packaging writes next to FoilHull.fmu."""
    path = pathlib.Path(os.environ.get("FOILCONTROLLER_FMU") or fmu_path().parent / "FoilController.fmu")
    if not path.is_file():
        pytest.fail(f"{path} does not exist: run `cargo run --release -p packaging` first")
    return path


@pytest.fixture(scope="session")
def fmu() -> pathlib.Path:
    return require_fmu()


@pytest.fixture(scope="session")
def controller_fmu() -> pathlib.Path:
    return require_controller_fmu()


@pytest.fixture(scope="session")
def md(fmu):
    return read_model_description(str(fmu))


@pytest.fixture(scope="session")
def unzipdir(fmu, tmp_path_factory):
    return extract(str(fmu), unzipdir=str(tmp_path_factory.mktemp("foilhull")))


@pytest.fixture(scope="session")
def var(md):
    """Variables by name."""
    return {v.name: v for v in md.modelVariables}


# FMPy's addLoggerProxy keeps the last logger it wrapped in a process-wide pointer (its C
# logging library): a Slave's callbacks must outlive the Slave, or a later FMU that logs (an
# error of simulate_fmu, say) calls a freed Python callback and the interpreter segfaults.
_CALLBACKS_KEPT_ALIVE = []


class Slave:
    """An FMU2Slave with a recording logger; `messages` holds (status, category, text)."""

    def __init__(self, md, unzipdir, name="ship", guid=None):
        self.messages = []

        def log(env, instance, status, category, message):
            self.messages.append(
                (status, (category or b"").decode("utf-8", "replace"), (message or b"").decode("utf-8", "replace"))
            )

        self._log = log
        self.callbacks = fmi2CallbackFunctions()
        self.callbacks.logger = fmi2CallbackLoggerTYPE(log)
        self.callbacks.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        self.callbacks.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(ctypes.byref(self.callbacks))
        _CALLBACKS_KEPT_ALIVE.append((self.callbacks, log))
        self.fmu = FMU2Slave(
            guid=guid or md.guid,
            unzipDirectory=unzipdir,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.fmu.instantiate(callbacks=self.callbacks, loggingOn=True)
        self.freed = False

    def __getattr__(self, name):
        return getattr(self.fmu, name)

    def init(self, stop_time=None, start_time=0.0):
        self.fmu.setupExperiment(startTime=start_time, stopTime=stop_time)
        self.fmu.enterInitializationMode()
        self.fmu.exitInitializationMode()

    def logged(self, text):
        return any(text in m for (_, _, m) in self.messages)

    def free(self):
        if not self.freed:
            self.freed = True
            self.fmu.freeInstance()


@pytest.fixture
def new_slave(md, unzipdir):
    """Factory of recording slaves, all freed at the end of the test."""
    made = []

    def make(**kwargs):
        s = Slave(md, unzipdir, **kwargs)
        made.append(s)
        return s

    yield make
    for s in made:
        s.free()


def real_outputs(md):
    return [v for v in md.modelVariables if v.causality == "output" and v.type == "Real"]


def run_steps(slave, vrs, t0, h, n):
    """n steps of h from t0 (communication points t0 + i h); returns rows of vrs after each."""
    rows = []
    for i in range(n):
        slave.doStep(currentCommunicationPoint=t0 + i * h, communicationStepSize=h)
        rows.append(slave.getReal(vrs))
    return rows


def all_finite(rows):
    return all(math.isfinite(x) for row in rows for x in row)
