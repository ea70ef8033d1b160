"""FMPy against the packaged FMU: validation, co-simulation, and call-by-call FMU2Slave tests
of the pitfalls in shared/reference/fmi-notes.md reachable from Python. FMPy raises
FMICallException for any status above Warning, so `pytest.raises(FMICallException)` asserts
Discard, Error or Fatal."""

import math
import shutil
import subprocess
import sys

import numpy as np
import pytest
from fmpy import read_model_description, simulate_fmu
from fmpy.fmi1 import FMICallException
from fmpy.validation import validate_fmu

from conftest import all_finite, real_outputs, require_fmu, run_steps

H = 0.05


@pytest.mark.parametrize("which", ["FoilHull", "FoilController"])
def test_fmpy_validate_finds_no_problems(fmu, controller_fmu, which):
    path = fmu if which == "FoilHull" else controller_fmu
    assert validate_fmu(str(path)) == []
    # The command line tool's exit code is the number of problems.
    cli = subprocess.run([sys.executable, "-m", "fmpy", "validate", str(path)], capture_output=True, text=True)
    assert cli.returncode == 0, cli.stdout + cli.stderr


def test_simulate_fmu_cosimulation_600_s_has_finite_outputs(fmu, md):
    outputs = [v.name for v in real_outputs(md)]
    result = simulate_fmu(
        str(fmu), fmi_type="CoSimulation", stop_time=600.0, step_size=H, output_interval=H, output=outputs
    )
    assert len(result) == pytest.approx(600.0 / H + 1, abs=1)
    assert result["time"][-1] == pytest.approx(600.0)
    for name in outputs:
        assert np.isfinite(result[name]).all(), name
    # The default sea is irregular, Hs 5 m: the ship moves and the sea is there.
    assert np.std(result["ship.heave"]) > 0.0
    assert np.std(result["wave.elevation"]) > 0.0
    # The default foil[1] (the seed's wing, active pitch w = 0.5) propels the ship in this
    # sea: positive mean thrust after the start-up ramp and as the FMU's running mean; the
    # disabled slots stay at 0 and the total is foil[1]'s thrust.
    after_ramp = result["time"] >= 100.0
    assert np.mean(result["foil[1].thrust"][after_ramp]) > 0.0
    assert result["foil[1].meanThrust"][-1] > 0.0
    assert np.array_equal(result["foils.totalThrust"], result["foil[1].thrust"])
    for i in (2, 3, 4):
        assert not np.any(result[f"foil[{i}].thrust"]), i


def test_wrong_guid_is_refused(new_slave):
    with pytest.raises(Exception, match="Failed to instantiate"):
        new_slave(guid="{00000000-0000-0000-0000-000000000000}")


def test_unknown_value_reference_is_an_error_with_a_log(new_slave, md):
    s = new_slave()
    s.init()
    unknown = max(v.valueReference for v in md.modelVariables) + 12345
    for call in (
        lambda: s.getReal([unknown]),
        lambda: s.setReal([unknown], [0.0]),
        lambda: s.getInteger([unknown]),
        lambda: s.getBoolean([unknown]),
        lambda: s.getString([unknown]),
    ):
        before = len(s.messages)
        with pytest.raises(FMICallException):
            call()
        assert len(s.messages) > before, "an unknown value reference must be logged"


def test_nvr_zero_with_null_arrays_is_ok(new_slave):
    s = new_slave()
    s.init()
    c = s.fmu.component
    for f in (s.fmi2GetReal, s.fmi2GetInteger, s.fmi2GetBoolean, s.fmi2GetString,
              s.fmi2SetReal, s.fmi2SetInteger, s.fmi2SetBoolean, s.fmi2SetString):
        assert f(c, None, 0, None) == 0


def test_fixed_parameters_after_initialisation_are_errors(new_slave, md):
    s = new_slave()
    s.init()
    fixed = [v for v in md.modelVariables if v.causality == "parameter" and v.variability == "fixed"]
    assert fixed, "the FMU has fixed parameters"
    setter = {"Real": (s.setReal, float), "Integer": (s.setInteger, int),
              "Boolean": (s.setBoolean, lambda x: x in ("true", "1", True)), "String": (s.setString, str)}
    for v in fixed:
        set_value, parse = setter[v.type]
        with pytest.raises(FMICallException):
            set_value([v.valueReference], [parse(v.start)])
    # Calculated parameters and outputs can never be set.
    for v in md.modelVariables:
        if v.causality in ("calculatedParameter", "output") and v.type == "Real":
            with pytest.raises(FMICallException):
                s.setReal([v.valueReference], [0.0])


def test_tunable_parameters_and_inputs_can_be_set_after_initialisation(new_slave, md):
    s = new_slave()
    s.init()
    for v in md.modelVariables:
        if v.type == "Real" and (v.causality == "input" or v.variability == "tunable"):
            s.setReal([v.valueReference], [float(v.start)])
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=H)


def heave_under_force(new_slave, var, force_n, t_force=10.0, t_end=120.0):
    """Calm water, the bare ship (foil[1] detached: the foil is nonlinear); the external heave
    force is set in StepComplete at t_force."""
    s = new_slave()
    s.setInteger([var["wave.kind"].valueReference], [0])
    s.setBoolean([var["foil[1].enabled"].valueReference], [False])
    s.init()
    vr_heave = var["ship.heave"].valueReference
    n_before = round(t_force / H)
    before = run_steps(s, [vr_heave], 0.0, H, n_before)
    s.setReal([var["ship.externalForce.heave"].valueReference], [force_n])
    after = run_steps(s, [vr_heave], n_before * H, H, round((t_end - t_force) / H))
    return [r[0] for r in before], [r[0] for r in after]


def test_an_input_takes_effect_at_the_next_step(new_slave, var):
    calm_before, calm_after = heave_under_force(new_slave, var, 0.0)
    one_before, one_after = heave_under_force(new_slave, var, 1.0e6)
    two_before, two_after = heave_under_force(new_slave, var, 2.0e6)
    # Nothing happens before the force is set; calm water stays calm.
    assert one_before == calm_before == two_before
    assert max(abs(x) for x in calm_after) < 1e-9
    # An upward force lifts the ship (z up), from the very next step on.
    assert one_after[0] > 0.0
    assert one_after[-1] > 0.0
    # The calm-water ship is linear: twice the force, twice the heave (superposition).
    for a, b in zip(one_after, two_after):
        assert b == pytest.approx(2.0 * a, rel=1e-9, abs=1e-15)


def test_stop_time_undefined_is_ignored(new_slave):
    s = new_slave()
    # stopTimeDefined = false with a stopTime of 1 s that must be ignored.
    assert s.fmi2SetupExperiment(s.fmu.component, 0, 0.0, 0.0, 0, 1.0) == 0
    s.enterInitializationMode()
    s.exitInitializationMode()
    run_steps(s, [], 0.0, 0.5, 4)  # to 2 s, past the ignored stop time

    defined = new_slave()
    defined.init(stop_time=1.0)
    run_steps(defined, [], 0.0, 0.5, 2)
    with pytest.raises(FMICallException):
        defined.doStep(currentCommunicationPoint=1.0, communicationStepSize=0.5)


@pytest.mark.parametrize("h", [0.0, -H, -1.0])
def test_non_positive_step_is_an_error(new_slave, h):
    s = new_slave()
    s.init()
    with pytest.raises(FMICallException):
        s.doStep(currentCommunicationPoint=0.0, communicationStepSize=h)


def test_wrong_communication_point_is_an_error(new_slave):
    s = new_slave()
    s.init()
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=H)
    with pytest.raises(FMICallException):
        s.doStep(currentCommunicationPoint=1.0, communicationStepSize=H)


def test_communication_points_from_nanoseconds_are_accepted(new_slave):
    # libcosim converts integer nanoseconds to seconds at every step: t = k * 50e6 * 1e-9
    # differs from the FMU's own sum of 0.05 s steps by a few ulps.
    s = new_slave()
    s.init()
    step_ns = 50_000_000
    for k in range(400):
        s.doStep(currentCommunicationPoint=k * step_ns * 1e-9, communicationStepSize=step_ns * 1e-9)


def bad_values(v):
    """NaN, infinities, and values just outside [min, max] (negative where min >= 0)."""
    values = [("NaN", math.nan), ("+Inf", math.inf), ("-Inf", -math.inf)] if v.type == "Real" else []
    if v.min is not None:
        lo = float(v.min)
        values.append(("below min", lo - 1e-6 * max(1.0, abs(lo)) if v.type == "Real" else lo - 1))
        if lo >= 0.0 and v.type == "Real":
            values.append(("negative", -1.0))
    if v.max is not None:
        hi = float(v.max)
        values.append(("above max", hi + 1e-6 * max(1.0, abs(hi)) if v.type == "Real" else hi + 1))
    return values


def bad_value_cases():
    # validate=False: schema problems are test_fmpy_validate_finds_no_problems's to report,
    # not a collection error hiding every other test.
    md = read_model_description(str(require_fmu()), validate=False)
    cases = []
    for v in md.modelVariables:
        if v.causality in ("parameter", "input") and v.type in ("Real", "Integer"):
            for label, value in bad_values(v):
                if v.type == "Integer" and not (-2**31 <= value < 2**31):
                    continue
                cases.append(pytest.param(v.name, value, id=f"{v.name}={label}"))
    return cases


@pytest.mark.parametrize("name,value", bad_value_cases())
def test_bad_parameter_and_input_values_are_rejected_with_a_log(new_slave, var, name, value):
    v = var[name]
    s = new_slave()
    set_value = (lambda x: s.setReal([v.valueReference], [x])) if v.type == "Real" else (
        lambda x: s.setInteger([v.valueReference], [int(x)]))
    rejected = False
    if v.causality == "parameter":
        s.setupExperiment(startTime=0.0)
        try:
            set_value(value)
            s.enterInitializationMode()
            s.exitInitializationMode()
        except FMICallException:
            rejected = True
    else:
        s.init()
        try:
            set_value(value)
            s.doStep(currentCommunicationPoint=0.0, communicationStepSize=H)
        except FMICallException:
            rejected = True
    assert rejected, f"{name} = {value} was accepted"
    assert s.logged(name), f"no log message names {name}: {s.messages}"


def trajectory(slave, vrs, t0, n):
    return run_steps(slave, vrs, t0, H, n)


def test_fmu_state_get_set_and_serialise_reproduce_trajectories_bit_for_bit(new_slave, md):
    vrs = [v.valueReference for v in real_outputs(md)]
    a = new_slave(name="a")
    a.init()
    trajectory(a, vrs, 0.0, 400)  # 20 s
    state = a.getFMUstate()
    first = trajectory(a, vrs, 20.0, 400)
    a.setFMUstate(state)
    again = trajectory(a, vrs, 20.0, 400)
    assert again == first

    a.setFMUstate(state)
    blob = a.serializeFMUstate(state)
    a.freeFMUstate(state)
    b = new_slave(name="b")
    b.init()
    restored = b.deSerializeFMUstate(blob)
    b.setFMUstate(restored)
    b.freeFMUstate(restored)
    assert trajectory(b, vrs, 20.0, 400) == first

    # Corrupt or truncated bytes are an error.
    for bad in (blob[: len(blob) // 2], b"\xff" + blob[1:], blob[:-1],
                blob[: len(blob) // 2] + bytes([blob[len(blob) // 2] ^ 0x5A]) + blob[len(blob) // 2 + 1:]):
        with pytest.raises(FMICallException):
            b.deSerializeFMUstate(bad)


def test_reset_and_reinitialisation_reproduce_a_fresh_instance(new_slave, md):
    vrs = [v.valueReference for v in real_outputs(md)]
    fresh = new_slave(name="fresh")
    fresh.init()
    reference = trajectory(fresh, vrs, 0.0, 600)
    used = new_slave(name="used")
    used.init()
    trajectory(used, vrs, 0.0, 300)
    used.reset()
    used.init()
    assert trajectory(used, vrs, 0.0, 600) == reference


def test_step_sizes_from_1e_6_to_10_s_agree_with_a_fine_reference(new_slave, md, var):
    outs = real_outputs(md)
    vrs = [v.valueReference for v in outs]
    h_ref = 0.001
    t_end = 30.0
    # An explicit solver.step, so that the communication step only moves the sub-steps (the
    # automatic step is checked against the fine reference in the Rust tests).
    solver_step = var["solver.step"].valueReference

    def fixed_step_slave(name):
        s = new_slave(name=name)
        s.fmu.setReal([solver_step], [0.01])
        return s

    ref = fixed_step_slave("reference")
    ref.init()
    ref_rows = run_steps(ref, vrs, 0.0, h_ref, round(t_end / h_ref))
    # Per-output scale: the largest value of the reference (floor for outputs that stay ~0).
    scale = [max(1e-9, max(abs(r[j]) for r in ref_rows)) for j in range(len(vrs))]
    # A foil's roll moment is sum y F_z over its strips: in head seas the symmetric wing's
    # terms cancel to round-off of the vertical force (|x| ~ 1e-15 N m), so its scale is the
    # foil's vertical force times 1 m (the size of a moment that force could make).
    names = [v.name for v in outs]
    for j, name in enumerate(names):
        if name.startswith("foil[") and name.endswith(".rollMoment"):
            force = names.index(name.replace(".rollMoment", ".verticalForce"))
            scale[j] = max(scale[j], scale[force] * 1.0)
    # Likewise the foils' roll and yaw moments on the ship at G: sums of y F_z and -y T over
    # the symmetric wing's strips, round-off of the heave force and the thrust.
    for moment, force in [("foils.momentOnShip.roll", "foils.forceOnShip.heave"),
                          ("foils.momentOnShip.yaw", "foils.forceOnShip.surge")]:
        j = names.index(moment)
        scale[j] = max(scale[j], scale[names.index(force)] * 1.0)
    # (h, simulated time): the smallest steps run a short window, compared at its end.
    for h, t in [(1e-6, 0.01), (1e-5, 0.1), (1e-4, 1.0), (0.006, t_end), (0.05, t_end),
                 (0.3, t_end), (1.5, t_end), (10.0, t_end)]:
        s = fixed_step_slave(f"h{h}")
        s.init()
        last = run_steps(s, vrs, 0.0, h, round(t / h))[-1]
        expected = ref_rows[round(t / h_ref) - 1]
        for j, v in enumerate(outs):
            # Sub-steps of at most solver.step (RK4): the communication step only changes
            # where the equal sub-steps fall; 1e-6 of the signal's largest value is far
            # above the RK4 truncation error at 0.01 s and far below any modelling effect.
            assert abs(last[j] - expected[j]) <= 1e-6 * scale[j], (h, v.name, last[j], expected[j])
        s.free()


def test_a_spring_foil_without_stiffness_fails_initialisation_naming_the_variable(new_slave, var):
    # The table admits springStiffness = 0 (the other modes ignore it); pitchMode 2 needs > 0.
    s = new_slave()
    s.setInteger([var["foil[1].pitchMode"].valueReference], [2])
    s.setReal([var["foil[1].springStiffness"].valueReference], [0.0])
    with pytest.raises(FMICallException):
        s.init()
    assert s.logged("foil[1].springStiffness"), s.messages


def test_the_vertical_wing_keel_in_beam_seas_through_simulate_fmu(fmu):
    # foil[2]'s defaults are the seed's vertical wing-keel; alone on the ship, beam seas.
    names = ["ship.roll", "foil[2].thrust", "foil[2].sideForce", "foil[2].rollMoment",
             "foil[2].verticalForce", "foil[2].meanThrust", "foil[2].pitchAngle", "foils.totalThrust"]
    start = {"foil[1].enabled": False, "foil[2].enabled": True, "wave.heading": math.radians(90.0)}
    result = simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=300.0, step_size=H,
                          output_interval=H, output=names, start_values=start)
    for name in names:
        assert np.isfinite(result[name]).all(), name
    after_ramp = result["time"] >= 100.0
    assert np.mean(result["foil[2].thrust"][after_ramp]) > 0.0
    assert result["foil[2].meanThrust"][-1] > 0.0
    assert np.std(result["foil[2].sideForce"][after_ramp]) > 0.0
    assert np.std(result["foil[2].rollMoment"][after_ramp]) > 0.0
    assert not np.any(result["foil[2].verticalForce"])
    assert np.array_equal(result["foils.totalThrust"], result["foil[2].thrust"])


def test_a_commanded_foil_follows_its_pitch_command_input(new_slave, var):
    # Calm water, foil[1] in pitchMode 3 (tau 0.2 s, rate limit 0.5 rad/s): a step to 0.05 rad
    # (below r tau = 0.1 rad: no rate limiting) is theta = 0.05 (1 - exp(-t/tau)).
    # With solver.step = 0.01 s, RK4 is within 1e-7 rad of the exponential; with the automatic
    # step (solver.stepUsed) the angles are RK4's own discrete solution of the lag,
    # 0.05 (1 - R(h/tau)^n) with R(x) = 1 - x + x^2/2 - x^3/6 + x^4/24, to round-off.
    for solver_step in (0.01, 0.0):
        s = new_slave(name=f"step{solver_step}")
        s.setInteger([var["wave.kind"].valueReference], [0])
        s.setInteger([var["foil[1].pitchMode"].valueReference], [3])
        s.setReal([var["solver.step"].valueReference], [solver_step])
        s.init()
        h_used = s.getReal([var["solver.stepUsed"].valueReference])[0]
        substeps = math.ceil(H / h_used * (1.0 - 1e-12))
        x = H / substeps / 0.2
        r = 1.0 - x + x ** 2 / 2.0 - x ** 3 / 6.0 + x ** 4 / 24.0
        s.setReal([var["foil[1].pitchCommand"].valueReference], [0.05])
        rows = run_steps(s, [var["foil[1].pitchAngle"].valueReference], 0.0, H, 40)
        for i, (theta,) in enumerate(rows):
            t = (i + 1) * H
            if solver_step > 0.0:
                assert theta == pytest.approx(0.05 * (1.0 - math.exp(-t / 0.2)), abs=1e-7), t
            else:
                assert theta == pytest.approx(0.05 * (1.0 - r ** (substeps * (i + 1))),
                                              abs=1e-14), (t, h_used)
    # Outside [-0.5, 0.5] rad (or NaN) the command is refused with a log naming it.
    for bad in (0.6, math.nan):
        with pytest.raises(FMICallException):
            s.setReal([var["foil[1].pitchCommand"].valueReference], [bad])
        assert s.logged("foil[1].pitchCommand")


def test_every_arrangement_and_pitch_mode_runs_together(new_slave, var, md):
    # All four slots: the default wing (active), the vertical wing-keel (active), a spring wing
    # aft and a commanded wing forward, in the default sea.
    s = new_slave()
    for slot in (2, 3, 4):
        s.setBoolean([var[f"foil[{slot}].enabled"].valueReference], [True])
    s.setInteger([var["foil[3].pitchMode"].valueReference], [2])
    s.setReal([var["foil[3].x"].valueReference], [-15.0])
    s.setInteger([var["foil[4].pitchMode"].valueReference], [3])
    s.setReal([var["foil[4].x"].valueReference], [5.0])
    s.init()
    s.setReal([var["foil[4].pitchCommand"].valueReference], [0.1])
    vrs = [v.valueReference for v in real_outputs(md)]
    rows = run_steps(s, vrs, 0.0, H, 1200)
    assert all_finite(rows)
    names = [v.name for v in real_outputs(md)]
    last = dict(zip(names, rows[-1]))
    assert last["foils.totalThrust"] == pytest.approx(sum(last[f"foil[{i}].thrust"] for i in range(1, 5)),
                                                      rel=1e-12, abs=1e-9)
    assert last["foil[4].pitchAngle"] == pytest.approx(0.1, abs=1e-9)
    spring = [r[names.index("foil[3].pitchAngle")] for r in rows[400:]]
    assert np.std(spring) > 0.0


def test_the_forced_rig_gives_garrick_thrust_through_simulate_fmu(fmu):
    """ship.motion = 1: forced heave H cos(w t) of the linear theory's foil (rectangular, 2D,
    inviscid, no stall or free surface, fixed pitch) at 10.6 kn and k = 0.5: the mean thrust is
    Garrick's 4 pi k^2 (H/c)^2 |C(k)|^2 (1/2 rho U^2 c s) with the Jones C(k) (as the Rust
    tests fmi_foils and ship_forced_motion)."""
    rho, u, b, span, amplitude, k = 1025.0, 10.6 * 1852.0 / 3600.0, 0.5, 6.0, 0.05, 0.5
    omega = k * u / b
    start = {"ship.motion": 1, "ship.forced.frequency": omega,
             "ship.forced.heaveAmplitude": amplitude, "wave.kind": 0,
             "foil[1].chordRoot": 1.0, "foil[1].chordTip": 1.0, "foil[1].sweep": 0.0,
             "foil[1].pitchMode": 0, "foil[1].finiteSpan": False, "foil[1].viscousDrag": False,
             "foil[1].stall": False, "foil[1].freeSurface": False}
    period = 2.0 * math.pi / omega
    h = period / 64.0
    cycles = 10
    settle = math.ceil(60.0 / period) * period
    result = simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=settle + cycles * period,
                          step_size=h, output_interval=h,
                          output=["foils.forceOnShip.surge", "ship.heave"], start_values=start)
    window = result["time"] > settle + 1e-9
    mean = np.mean(result["foils.forceOnShip.surge"][window])
    c = 1.0 - sum(a * 1j * k / (1j * k + bi) for a, bi in [(0.165, 0.0455), (0.335, 0.3)])
    garrick = 4.0 * math.pi * k * k * amplitude ** 2 * abs(c) ** 2 * 0.5 * rho * u * u * span
    assert abs(mean - garrick) < 1e-2 * garrick, (mean, garrick)
    heave = result["ship.heave"]
    assert np.allclose(heave, amplitude * np.cos(omega * result["time"]), atol=1e-12)


def test_the_force_element_replays_a_free_run_within_one_percent(fmu):
    """Issue 8's force element: FoilHull in ship.motion = 2, driven through FMPy input signals
    by the motions (displacement, velocity, acceleration of the four dofs) that a free FoilHull
    run output, reproduces that run's foil loads on the ship within 1 % (rms of the difference
    over the rms of the load, for each of the six components; the mean thrust within 1 %).
    The free run is the seed ship with its wing and its wing-keel in sea condition 5,
    short-crested, from 30 deg off the bow, so that every dof and load is alive. The replay
    holds each sample's acceleration over the step (explicit, one step), so the difference is
    the coupling's own error, second order in the step."""
    h, stop = 0.01, 300.0
    sea = {"wave.kind": 3, "wave.heading": math.radians(150.0), "foil[2].enabled": True}
    dofs = ["sway", "heave", "roll", "pitch"]
    motion = [f"ship.{d}" for d in dofs] + [f"ship.{d}Velocity" for d in dofs] \
        + [f"ship.{d}Acceleration" for d in dofs]
    loads = [f"foils.forceOnShip.{c}" for c in ("surge", "sway", "heave")] \
        + [f"foils.momentOnShip.{c}" for c in ("roll", "pitch", "yaw")]
    free = simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=stop, step_size=h,
                        output_interval=h, start_values=sea, output=motion + loads)
    inputs = np.zeros(len(free), dtype=[("time", np.float64)]
                      + [(f"ship.input.{n[len('ship.'):]}", np.float64) for n in motion])
    inputs["time"] = free["time"]
    for n in motion:
        inputs[f"ship.input.{n[len('ship.'):]}"] = free[n]
    replay = simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=stop, step_size=h,
                          output_interval=h, start_values={**sea, "ship.motion": 2}, input=inputs,
                          output=loads)
    assert np.array_equal(free["time"], replay["time"])
    after_ramp = free["time"] >= 60.0
    for n in loads:
        a, b = free[n][after_ramp], replay[n][after_ramp]
        rms = math.sqrt(np.mean(a * a))
        assert rms > 0.0, n
        error = math.sqrt(np.mean((a - b) ** 2)) / rms
        print(f"{n}: rms {rms:.4g}, relative rms difference {error:.2e}")
        assert error < 1e-2, (n, error)
    surge = "foils.forceOnShip.surge"
    mean_free, mean_replay = np.mean(free[surge][after_ramp]), np.mean(replay[surge][after_ramp])
    print(f"mean thrust: free {mean_free:.6g} N, replay {mean_replay:.6g} N")
    assert abs(mean_replay - mean_free) < 1e-2 * abs(mean_free)


def test_the_wigley_tank_comparison_through_the_fmu_reproduces_the_readmes_errors(fmu):
    """Issue 9: the Wigley III preset through simulate_fmu in Journee's tank (fresh water, heave
    and pitch only, regular head waves of 1 cm) at every measured point of Fn 0, 0.2, 0.3, 0.4
    (model/tests/data/wigley3_journee1992.csv). The time-domain amplitudes (least squares at
    the encounter frequency over the last 20 s of 60 s) give the README's RMS errors against
    the tank, computed there in the frequency domain (example wigley_tank), within 0.005.
    One instance runs every point, reset between them, as a parameter sweep does: the
    close-fit hydrodynamics are built once per speed and reused for the other waves."""
    from conftest import ROOT
    from fmpy import extract, instantiate_fmu
    rows = [line.split(",") for line in (ROOT / "model/tests/data/wigley3_journee1992.csv").read_text().splitlines()
            if line and not line.startswith("#") and not line.startswith("fn")]
    readme = {0.0: (0.046, 0.116), 0.2: (0.076, 0.177), 0.3: (0.190, 0.337), 0.4: (0.261, 0.453)}
    g, length, h = 9.81, 3.0, 0.01
    description = read_model_description(str(fmu))
    unzipped = extract(str(fmu))
    instance = instantiate_fmu(unzipped, description, "CoSimulation")
    for froude, (heave_rms, pitch_rms) in readme.items():
        errors = []
        for r in (r for r in rows if float(r[0]) == froude):
            lam = float(r[1]) * length
            k = 2.0 * math.pi / lam
            omega = math.sqrt(g * k)
            speed = froude * math.sqrt(g * length)
            omega_e = omega + k * speed
            start = {"hull.preset": "wigley3", "water.density": 1000.0, "ship.restraint": 1,
                     "ship.speed": speed, "foil[1].enabled": False, "wave.kind": 1,
                     "wave.amplitude": 0.01, "wave.period": 2.0 * math.pi / omega, "wave.rampTime": 5.0}
            result = simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=60.0, step_size=h,
                                  output_interval=h, output=["ship.heave", "ship.pitch"], start_values=start,
                                  fmu_instance=instance, model_description=description)
            instance.reset()
            window = result["time"] > 40.0
            t = result["time"][window]
            basis = np.column_stack([np.ones_like(t), np.cos(omega_e * t), np.sin(omega_e * t)])
            amplitude = {}
            for name in ("ship.heave", "ship.pitch"):
                c, *_ = np.linalg.lstsq(basis, result[name][window], rcond=None)
                amplitude[name] = math.hypot(c[1], c[2])
            heave = amplitude["ship.heave"] / 0.01
            pitch = amplitude["ship.pitch"] * length / (2.0 * math.pi * 0.01)
            errors.append((heave - float(r[3]), pitch - float(r[5])))
        e = np.array(errors)
        rms = np.sqrt(np.mean(e ** 2, axis=0))
        print(f"Fn {froude}: {len(errors)} points, RMS error heave {rms[0]:.3f} (README {heave_rms}), "
              f"pitch {rms[1]:.3f} (README {pitch_rms})")
        assert abs(rms[0] - heave_rms) < 0.005 and abs(rms[1] - pitch_rms) < 0.005, (froude, rms)
    instance.freeInstance()
    shutil.rmtree(unzipped, ignore_errors=True)


def test_free_running_through_simulate_fmu_settles_at_the_resistance_curves_speed(fmu):
    # The bare default ship in calm water, ship.speedMode = 1, the propulsion thrust of its
    # calm-water resistance at 9 kn (a prescribed-speed build's ship.calmWaterResistance):
    # from 10.6 kn it settles at 9 kn within 0.5 % (issue 11), and the works balance the
    # kinetic energy within 1 %.
    calm = {"wave.kind": 0, "foil[1].enabled": False}
    target = 9.0 * 1852.0 / 3600.0
    prescribed = simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=1.0, step_size=1.0,
                              output=["ship.calmWaterResistance"],
                              start_values={**calm, "ship.speed": target})
    thrust = prescribed["ship.calmWaterResistance"][-1]
    names = ["ship.surgeVelocity", "ship.propulsionWork", "ship.resistanceWork",
             "foils.thrustWork", "ship.externalWork", "ship.distance"]
    free = simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=1200.0, step_size=1.0,
                        output_interval=1.0, output=names,
                        start_values={**calm, "ship.speedMode": 1, "ship.propulsionThrust": thrust})
    u = free["ship.surgeVelocity"]
    assert u[-1] == pytest.approx(target, rel=0.005)
    md = read_model_description(str(fmu))
    u0 = next(float(v.start) for v in md.modelVariables if v.name == "ship.speed")
    assert u[0] == u0
    # hull.mass and hull.surgeAddedMass from the FMU's calculated parameters.
    inertia = simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=1.0, step_size=1.0,
                           output=["hull.mass", "hull.surgeAddedMass"], start_values=calm)
    m = inertia["hull.mass"][-1] + inertia["hull.surgeAddedMass"][-1]
    supplied = free["ship.propulsionWork"][-1] + free["foils.thrustWork"][-1] + free["ship.externalWork"][-1]
    kinetic = 0.5 * m * (u[-1] ** 2 - u0 ** 2)
    assert abs(supplied - free["ship.resistanceWork"][-1] - kinetic) < 0.01 * supplied
    # The distance is the integral of the speed (trapezoid over 1 s steps of a smooth curve).
    trapezoid = float(np.sum(0.5 * (u[1:] + u[:-1]) * np.diff(free["time"])))
    assert free["ship.distance"][-1] == pytest.approx(trapezoid, rel=1e-4)
