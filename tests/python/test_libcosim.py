"""libcosim (Open Simulation Platform, through libcosimpy) against the packaged FMU:
a fixed-step execution of the DefaultExperiment (3600 s at 0.05 s), its outputs against FMPy's
for the same inputs, and an execution configured by an OspSystemStructure.xml. libcosimpy's
calls return booleans; every one is asserted."""

import math
import shutil

import pytest
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave

from conftest import real_outputs

STEP_NS = 50_000_000  # 0.05 s
HS = 3.0  # a non-default input, to show it reaches the model


def cosim_run(fmu, md, seconds, hs=None):
    ex = CosimExecution.from_step_size(step_size=STEP_NS)
    idx = ex.add_local_slave(local_slave=CosimLocalSlave(fmu_path=str(fmu), instance_name="ship"))
    assert idx >= 0
    vr = {v.name.decode(): v.reference for v in ex.slave_variables(slave_index=idx)}
    assert set(vr) == {v.name for v in md.modelVariables}
    obs = CosimObserver.create_last_value()
    assert ex.add_observer(observer=obs)
    if hs is not None:
        assert ex.real_initial_value(slave_index=idx, variable_reference=vr["wave.Hs"], value=hs)
    assert ex.simulate_until(target_time=int(seconds * 1e9))
    outs = [v.valueReference for v in real_outputs(md)]
    return obs.last_real_values(slave_index=idx, variable_references=outs)


def fmpy_run(new_slave, var, md, seconds, hs):
    """The same run through FMPy, with libcosim's communication points: integer nanoseconds
    converted to seconds as double(ns) / 1e9, and each step size the difference of two such
    points (libcosim's duration conversion), so both importers pass the FMU the same numbers."""
    s = new_slave(name="fmpy")
    s.setReal([var["wave.Hs"].valueReference], [hs])
    s.init()
    outs = [v.valueReference for v in real_outputs(md)]
    n = round(seconds * 1e9 / STEP_NS)
    for i in range(n):
        t0 = float(i * STEP_NS) / 1e9
        t1 = float((i + 1) * STEP_NS) / 1e9
        s.doStep(currentCommunicationPoint=t0, communicationStepSize=t1 - t0)
    return s.getReal(outs)


def test_libcosim_fixed_step_3600_s_has_finite_outputs(fmu, md):
    values = cosim_run(fmu, md, 3600.0)
    assert len(values) == len(real_outputs(md))
    assert all(math.isfinite(x) for x in values), values
    # The default foil[1] gives a positive running mean thrust over the hour.
    names = [v.name for v in real_outputs(md)]
    assert values[names.index("foil[1].meanThrust")] > 0.0


def test_libcosim_outputs_equal_fmpy_for_the_same_inputs(fmu, md, var, new_slave):
    cosim = cosim_run(fmu, md, 120.0, hs=HS)
    fmpy = fmpy_run(new_slave, var, md, 120.0, HS)
    for v, a, b in zip(real_outputs(md), cosim, fmpy):
        # Same binary, same parameters, same communication points: the same numbers.
        assert a == b, v.name


OSP_SYSTEM_STRUCTURE = """<?xml version="1.0" encoding="utf-8"?>
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
  <StartTime>0.0</StartTime>
  <BaseStepSize>0.05</BaseStepSize>
  <Algorithm>fixedStep</Algorithm>
  <Simulators>
    <Simulator name="ship" source="FoilHull.fmu" stepSize="0.05">
      <InitialValues>
        <InitialValue variable="wave.Hs"><Real value="{hs}"/></InitialValue>
      </InitialValues>
    </Simulator>
  </Simulators>
  <Connections/>
</OspSystemStructure>
"""


def test_osp_system_structure_configuration_runs_and_matches_the_api_run(fmu, md, tmp_path):
    shutil.copy(fmu, tmp_path / "FoilHull.fmu")
    osp_md = fmu.parent / "FoilHull_OspModelDescription.xml"
    assert osp_md.is_file(), f"{osp_md} is written by packaging next to the FMU"
    shutil.copy(osp_md, tmp_path / osp_md.name)
    config = tmp_path / "OspSystemStructure.xml"
    config.write_text(OSP_SYSTEM_STRUCTURE.format(hs=HS))
    ex = CosimExecution.from_osp_config_file(osp_path=str(config))
    assert ex.num_slaves() == 1
    idx = ex.slave_index_from_instance_name(instance_name="ship")
    assert idx >= 0
    vr = {v.name.decode(): v.reference for v in ex.slave_variables(slave_index=idx)}
    obs = CosimObserver.create_last_value()
    assert ex.add_observer(observer=obs)
    assert ex.simulate_until(target_time=int(120e9))
    outs = [vr[v.name] for v in real_outputs(md)]
    configured = obs.last_real_values(slave_index=idx, variable_references=outs)
    assert all(math.isfinite(x) for x in configured)
    direct = cosim_run(fmu, md, 120.0, hs=HS)
    assert configured == direct


def test_libcosim_runs_the_vertical_wing_keel_and_a_commanded_foil(fmu, md):
    # foil[2] (the seed's vertical wing-keel) and foil[3] (a wing copy 15 m aft, pitchMode 3
    # with a constant command given as the input's initial value) in beam seas (90 deg, where
    # the keel's thrust is largest: ~2 kN alone; at 150 deg it is ~0.05 kN, too small for a
    # sign over 300 s with another foil on the ship).
    ex = CosimExecution.from_step_size(step_size=STEP_NS)
    idx = ex.add_local_slave(local_slave=CosimLocalSlave(fmu_path=str(fmu), instance_name="ship"))
    assert idx >= 0
    vr = {v.name.decode(): v.reference for v in ex.slave_variables(slave_index=idx)}
    obs = CosimObserver.create_last_value()
    assert ex.add_observer(observer=obs)
    for slot in (2, 3):
        assert ex.boolean_initial_value(slave_index=idx, variable_reference=vr[f"foil[{slot}].enabled"], value=True)
    assert ex.integer_initial_value(slave_index=idx, variable_reference=vr["foil[3].pitchMode"], value=3)
    assert ex.real_initial_value(slave_index=idx, variable_reference=vr["foil[3].x"], value=-15.0)
    assert ex.real_initial_value(slave_index=idx, variable_reference=vr["foil[3].pitchCommand"], value=-0.1)
    assert ex.real_initial_value(slave_index=idx, variable_reference=vr["wave.heading"], value=math.radians(90.0))
    assert ex.simulate_until(target_time=int(300e9))
    outs = real_outputs(md)
    values = obs.last_real_values(slave_index=idx, variable_references=[vr[v.name] for v in outs])
    assert all(math.isfinite(x) for x in values), values
    last = {v.name: x for v, x in zip(outs, values)}
    assert last["foil[2].meanThrust"] > 0.0
    assert last["foil[2].verticalForce"] == 0.0
    assert last["foil[3].pitchAngle"] == pytest.approx(-0.1, abs=1e-9)
