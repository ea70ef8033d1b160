"""FoilHull and FoilController in the Open Simulation Platform (libcosim through libcosimpy),
as the packaged OspSystemStructure.xml connects them: foil[1..2]'s inflow angle, heave
velocity, angle of attack and pitch and the ship's roll, roll rate and pitch into the
controller, its pitch commands back into foil[1..2].pitchCommand (pitchMode 3), every 0.05 s.

- the shipped system (Naito & Isshiki's intermittent stall-avoiding law on the core seed's
  bow wing in sea condition 5) runs an hour, finite, and keeps the wing's angle of attack
  within its 12 deg limit far more of the time than the same wing held fixed;
- a port and a starboard half-wing pitched antisymmetrically by the PD roll law reduce the
  roll in beam seas against the same pair without roll control, with the angle of attack
  held below its limit;
- the controlled active rule (w = 0.5) reproduces FoilHull's built-in pitchMode 1: the
  motions and the wing's pitch within 1 %, its mean thrust within 8 % (the commanded wing
  follows a command sampled every 0.05 s, a sample late, through a 0.1 s actuator; the
  model's own loop, model/tests/commanded_active_rule.rs, closes the thrust gap to under 1 %
  as the sample shrinks to 1 ms).
Each figure is printed (pytest -s); libcosimpy's booleans are asserted."""

import math
import shutil
import xml.etree.ElementTree as ET

import numpy as np
import pytest
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimObserver import CosimObserver

NS = "http://opensimulationplatform.com/MSMI/OSPSystemStructure"
STEP_S = 0.05
START_S = 100.0  # statistics after the start-up ramp and its transient
LIMIT_DEG = 12.0
FAST_ACTUATOR = {"actuatorTimeConstant": 0.1, "pitchRateLimit": 3.0}

ET.register_namespace("", NS)


def system_dir(fmu, controller_fmu, tmp_path):
    shipped = fmu.parent / "OspSystemStructure.xml"
    assert shipped.is_file(), f"{shipped} is written by packaging next to the FMUs"
    for f in (fmu, controller_fmu, shipped):
        shutil.copy(f, tmp_path / f.name)
    return tmp_path / "OspSystemStructure.xml"


def configure(config, ship=None, controller=None, name="variant"):
    """A copy of the system with these initial values set (added or replaced) per simulator."""
    tree = ET.parse(config)
    for sim in tree.getroot().iter(f"{{{NS}}}Simulator"):
        values = {"ship": ship, "controller": controller}[sim.get("name")] or {}
        block = sim.find(f"{{{NS}}}InitialValues")
        for variable, value in values.items():
            for old in [iv for iv in block if iv.get("variable") == variable]:
                block.remove(old)
            iv = ET.SubElement(block, f"{{{NS}}}InitialValue", variable=variable)
            kind = "Boolean" if isinstance(value, bool) else "Integer" if isinstance(value, int) else "Real"
            text = str(value).lower() if isinstance(value, bool) else repr(value)
            ET.SubElement(iv, f"{{{NS}}}{kind}", value=text)
    out = config.parent / f"{name}.xml"
    tree.write(out, xml_declaration=True, encoding="utf-8")
    return out


def run(config, seconds, ship_names, controller_names=()):
    """Steps the system; the named outputs at every step after START_S, as arrays."""
    ex = CosimExecution.from_osp_config_file(osp_path=str(config))
    assert ex.num_slaves() == 2
    idx = {n: ex.slave_index_from_instance_name(instance_name=n) for n in ("ship", "controller")}
    assert min(idx.values()) >= 0
    vr = {n: {v.name.decode(): v.reference for v in ex.slave_variables(slave_index=i)} for n, i in idx.items()}
    obs = CosimObserver.create_last_value()
    assert ex.add_observer(observer=obs)
    ship_refs = [vr["ship"][n] for n in ship_names]
    ctl_refs = [vr["controller"][n] for n in controller_names]
    rows = []
    for k in range(round(seconds / STEP_S)):
        assert ex.step()
        if (k + 1) * STEP_S > START_S:
            row = obs.last_real_values(slave_index=idx["ship"], variable_references=ship_refs)
            if ctl_refs:
                row += obs.last_real_values(slave_index=idx["controller"], variable_references=ctl_refs)
            rows.append(row)
    data = np.array(rows)
    assert np.isfinite(data).all()
    return {n: data[:, i] for i, n in enumerate(list(ship_names) + list(controller_names))}


def above_limit(aoa_rad):
    """Share of the time |angle of attack| exceeds the limit, and its largest value (deg)."""
    deg = np.degrees(np.abs(aoa_rad))
    return float((deg > LIMIT_DEG).mean()), float(deg.max())


def foil(slot, **values):
    return {f"foil[{slot}].{k}": v for k, v in values.items()}


def test_shipped_system_runs_an_hour_and_keeps_the_angle_of_attack_within_its_limit(fmu, controller_fmu, tmp_path):
    config = system_dir(fmu, controller_fmu, tmp_path)
    names = ["foil[1].angleOfAttack", "foil[1].pitchAngle", "foil[1].meanThrust"]
    controlled = run(config, 3600.0, names, ["wing[1].pitchCommand"])
    # The same wing held fixed (pitchMode 0) in the same sea, over the first 300 s.
    fixed = run(configure(config, ship={"foil[1].pitchMode": 0}, name="fixed"), 300.0, names)
    share, largest = above_limit(controlled["foil[1].angleOfAttack"])
    share_fixed, largest_fixed = above_limit(fixed["foil[1].angleOfAttack"])
    thrust = controlled["foil[1].meanThrust"][-1]
    thrust_fixed = fixed["foil[1].meanThrust"][-1]
    print(
        f"\nintermittent law, 1 h of SC5: |alpha| > {LIMIT_DEG:.0f} deg {100 * share:.2f} % of the time "
        f"(largest {largest:.1f} deg), mean thrust {thrust / 1e3:.2f} kN; held fixed (300 s): "
        f"{100 * share_fixed:.1f} % (largest {largest_fixed:.1f} deg), {thrust_fixed / 1e3:.2f} kN"
    )
    # The law pitches the wing back to the limit whenever the predicted angle exceeds it:
    # what is left is the loop's delay and the wing's unsteady lag, a small share.
    assert share < 0.1 * share_fixed, (share, share_fixed)
    # It pitches only beyond the limit: the command is zero most of the time.
    assert np.mean(controlled["wing[1].pitchCommand"] == 0.0) > 0.5


def roll_pair(slot, y):
    """A half-span horizontal bow wing at y (foil[1]'s planform, 3 m span), commanded."""
    return foil(slot, enabled=True, arrangement=0, x=15.0, y=y, z=-3.6, span=3.0, sweep=math.radians(9.4),
                pivot=0.25, pitchMode=3, **FAST_ACTUATOR)


def test_antisymmetric_bow_wings_reduce_roll_in_beam_seas(fmu, controller_fmu, tmp_path):
    config = system_dir(fmu, controller_fmu, tmp_path)
    ship = {"wave.heading": math.pi / 2, **roll_pair(1, 2.5), **roll_pair(2, -2.5)}
    active = {"law": 0, "w": 0.5, "limitAngleOfAttack": True}
    names = ["ship.roll", "foil[1].angleOfAttack", "foil[2].angleOfAttack", "foil[1].meanThrust"]
    roll_law = {"roll.enabled": True, "roll.kp": 1.0, "roll.kd": 2.0}
    plain = run(configure(config, ship, active, "pair"), 400.0, names)
    rolled = run(configure(config, ship, {**active, **roll_law}, "roll"), 400.0, names, ["rollCommand"])
    unlimited = run(configure(config, ship, {**active, **roll_law, "limitAngleOfAttack": False}, "unlimited"),
                    400.0, names)
    rms = lambda x: float(np.sqrt(np.mean(x**2)))
    before, after = np.degrees(rms(plain["ship.roll"])), np.degrees(rms(rolled["ship.roll"]))
    reduction = 1.0 - after / before
    share, largest = above_limit(np.concatenate([rolled[f"foil[{k}].angleOfAttack"] for k in (1, 2)]))
    share_unlimited, _ = above_limit(np.concatenate([unlimited[f"foil[{k}].angleOfAttack"] for k in (1, 2)]))
    unlimited_after = np.degrees(rms(unlimited["ship.roll"]))
    print(
        f"\nbeam seas (SC5, 90 deg), antisymmetric pair: rms roll {before:.2f} deg without roll control, "
        f"{after:.2f} deg with kp 1, kd 2 s: {100 * reduction:.1f} % less; |alpha| > {LIMIT_DEG:.0f} deg "
        f"{100 * share:.2f} % of the time (largest {largest:.1f} deg) against {100 * share_unlimited:.1f} % "
        f"without the limit (rms roll {unlimited_after:.2f} deg); mean thrust of the port wing "
        f"{plain['foil[1].meanThrust'][-1] / 1e3:.2f} -> {rolled['foil[1].meanThrust'][-1] / 1e3:.2f} kN"
    )
    assert reduction > 0.1, reduction
    # The limit keeps the roll law's wings out of stall.
    assert share < 0.1 * share_unlimited, (share, share_unlimited)
    # The roll command did act on the wings.
    assert np.abs(rolled["rollCommand"]).max() > 0.05


def test_controlled_active_rule_reproduces_the_built_in_active_mode(fmu, controller_fmu, tmp_path):
    config = system_dir(fmu, controller_fmu, tmp_path)
    names = ["ship.heave", "ship.pitch", "foil[1].pitchAngle", "foil[1].meanThrust"]
    built_in = run(configure(config, ship={"foil[1].pitchMode": 1}, name="builtin"), 400.0, names)
    controlled = run(configure(config, controller={"law": 0, "w": 0.5}, name="controlled"), 400.0, names)
    rms = lambda x: float(np.sqrt(np.mean((x - x.mean()) ** 2)))
    pairs = [(n, rms(built_in[n]), rms(controlled[n])) for n in names[:3]]
    t_a, t_b = built_in["foil[1].meanThrust"][-1], controlled["foil[1].meanThrust"][-1]
    lines = [f"rms {n} {a:.4g} vs {b:.4g} ({100 * (b / a - 1):+.2f} %)" for n, a, b in pairs]
    lines.append(f"mean thrust {t_a / 1e3:.3f} vs {t_b / 1e3:.3f} kN ({100 * (t_b / t_a - 1):+.1f} %)")
    print("\nbuilt-in pitchMode 1 vs the controlled rule in OSP: " + "; ".join(lines))
    for n, a, b in pairs:
        assert b == pytest.approx(a, rel=0.01), n
    assert t_b == pytest.approx(t_a, rel=0.08)
