"""Cross-checks of target/fmu/body.fmu in FMPy (SPEC 2 and 5.1-5.3).

Every scenario is set up with start values only, as a user of another tool would; the numbers
the checks use come from SPEC 2.4 (penetration at most 2 cm, no visible bounce, a foot at rest
stays at rest).
"""
import math

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.fmi2 import FMU2Slave
from fmpy import read_model_description, extract
from fmpy.util import read_csv

from conftest import JOINTS, release_binary, run_checked

QUARTER_PI = math.pi / 4
SWING = {}  # the model's defaults are the swing scenario (SPEC 5.1)
IMPACT = {"hip_l.angle0": QUARTER_PI, "hip_r.angle0": QUARTER_PI, "ground.height": 0.7}
SLIDE = {"hip_l.angle0": QUARTER_PI, "hip_r.angle0": QUARTER_PI, "ground.height": 0.57}
POINTS = ["heel_l", "toe_l", "heel_r", "toe_r"]


def simulate(fmu, start_values, stop_time, outputs, step=1e-3):
    return simulate_fmu(fmu, start_values=start_values, stop_time=stop_time,
                        output_interval=step, output=outputs)


@pytest.mark.parametrize("scenario,start_values,stop_time", [
    ("swing", SWING, 5.0), ("impact", IMPACT, 2.0), ("slide", SLIDE, 2.0)])
def test_fmpy_trajectory_equals_native_core(tmp_path, body_fmu, scenario, start_values, stop_time):
    """The packaged FMU run by FMPy gives the native core's trajectory (same steps) to 1e-12."""
    outputs = [f"{j}.angle" for j in JOINTS] + [f"{j}.velocity" for j in JOINTS] + \
              ["com.x", "com.y", "grf_l.y", "grf_r.x", "energy.kinetic"]
    result = simulate(body_fmu, start_values, stop_time, outputs)
    args = [release_binary("body-native"), "--step", "1e-3", "--stop", str(stop_time),
            "--output", ",".join(outputs)]
    for name, value in start_values.items():
        args += ["--set", f"{name}={value!r}"]
    native = np.genfromtxt(run_checked(args).stdout.splitlines(), delimiter=",", names=True)
    assert len(native) == len(result)
    np.testing.assert_allclose(native["time"], result["time"], rtol=0, atol=1e-12)
    for name in outputs:
        column = name.replace(".", "")  # genfromtxt drops the dots from the header names
        scale = max(1.0, float(np.max(np.abs(native[column]))))
        error = float(np.max(np.abs(native[column] - result[name])))
        assert error <= 1e-12 * scale, f"{scenario}: {name} differs by {error}"


def test_swing_settles_under_passive_damping(body_fmu):
    """SPEC 5.1: released from hips ±π/4, the legs swing and settle; energy only decreases."""
    outputs = [f"{j}.angle" for j in JOINTS] + [f"{j}.velocity" for j in JOINTS] + \
              ["energy.kinetic", "energy.potential"]
    r = simulate(body_fmu, SWING, 10.0, outputs)
    assert r["hip_l.angle"][0] == pytest.approx(-QUARTER_PI)
    assert r["hip_r.angle"][0] == pytest.approx(QUARTER_PI)
    first, last = r["time"] < 1.0, r["time"] > 9.0
    for joint in JOINTS:
        speed = np.abs(r[f"{joint}.velocity"])
        # hip damping b = 1.09 N·m·s/rad on ~1.7 kg·m² of leg decays slowly (~e^-0.3t): the
        # swing keeps under a quarter of its first-second speed after 9 s
        assert speed[last].max() < 0.25 * max(speed[first].max(), 1e-9) + 1e-3, joint
    energy = r["energy.kinetic"] + r["energy.potential"]
    assert np.all(np.diff(energy) <= 1e-9 * max(1.0, abs(energy[0]))), "energy increased"
    assert energy[-1] < energy[0] - 1.0  # passive damping dissipated at least a joule


def test_impact_feet_stop_at_ground_without_bounce(body_fmu):
    """SPEC 5.2: the feet strike the ground, sink at most 2 cm, and do not bounce."""
    outputs = [f"{p}.y" for p in POINTS] + ["grf_l.y", "grf_r.y"]
    r = simulate(body_fmu, IMPACT, 3.0, outputs)
    ground = IMPACT["ground.height"]
    depth = ground - np.min([r[f"{p}.y"] for p in POINTS], axis=0)
    assert depth.max() > 0.0, "the feet never reached the ground"
    assert depth.max() <= 0.02, f"penetration {depth.max():.4f} m"
    for foot in ("l", "r"):
        lowest = np.minimum(r[f"heel_{foot}.y"], r[f"toe_{foot}.y"])
        touchdown = np.argmax(lowest <= ground)
        assert lowest[touchdown] <= ground
        # after touchdown the foot never leaves the ground by more than 2 mm (no visible bounce)
        assert np.max(lowest[touchdown:] - ground) <= 0.002, foot
        assert np.all(r[f"grf_{foot}.y"] >= 0.0), "the ground pulled"
    # it comes to rest carrying weight
    assert r["grf_l.y"][-1] > 1.0 and r["grf_r.y"][-1] > 1.0


def test_slide_friction_dissipates_energy(body_fmu):
    """SPEC 5.3: the toes slide over the lower ground; friction takes energy out."""
    outputs = [f"{p}.{a}" for p in POINTS for a in "xy"] + ["grf_l.x", "grf_r.x",
               "energy.kinetic", "energy.potential"]
    r_slide = simulate(body_fmu, SLIDE, 3.0, outputs)
    no_contact = dict(SLIDE, **{"ground.height": -5.0})
    r_free = simulate(body_fmu, no_contact, 3.0, outputs)
    ground = SLIDE["ground.height"]
    touching = r_slide["toe_l.y"] <= ground
    assert touching.any(), "the toes never touched the ground"
    slid = np.ptp(r_slide["toe_l.x"][touching])
    assert slid > 0.01, f"the toe only moved {slid} m while touching"
    assert np.max(np.abs(r_slide["grf_l.x"])) > 1.0, "no friction force"
    e_slide = r_slide["energy.kinetic"] + r_slide["energy.potential"]
    e_free = r_free["energy.kinetic"] + r_free["energy.potential"]
    lost_slide = e_slide[0] - e_slide[-1]
    lost_free = e_free[0] - e_free[-1]
    assert lost_slide > lost_free + 1.0, (lost_slide, lost_free)


def test_foot_at_rest_on_the_ground_stays_at_rest(tmp_path, body_fmu):
    """SPEC 2.4: standing with the whole body weight on the feet, heel and toe do not creep.

    The paralysed body cannot stand by itself, so each 1 ms step feeds a posture-holding joint PD
    through the torque inputs (the FMU's own lockstep from Python)."""
    standing = {"trunk_fixed": False, "stops.enabled": False, "pelvis.y0": 0.9367725001961609,
                "hip_l.angle0": 0.06, "ankle_l.angle0": -0.06, "hip_r.angle0": -0.06,
                "ankle_r.angle0": 0.06, "ground.height": 0.0}
    md = read_model_description(body_fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    kind = {v.name: v.type for v in md.modelVariables}
    unzipdir = extract(body_fmu, unzipdir=str(tmp_path / "body"))
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir,
                    modelIdentifier=md.coSimulation.modelIdentifier, instanceName="standing")
    fmu.instantiate()
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    for name, value in standing.items():
        if kind[name] == "Boolean":
            fmu.setBoolean([vr[name]], [bool(value)])
        else:
            fmu.setReal([vr[name]], [value])
    fmu.exitInitializationMode()
    angle0 = {j: standing.get(f"{j}.angle0", 0.0) for j in JOINTS}
    angles = [vr[f"{j}.angle"] for j in JOINTS]
    velocities = [vr[f"{j}.velocity"] for j in JOINTS]
    torques = [vr[f"{j}.torque"] for j in JOINTS]
    points = [vr[f"{p}.x"] for p in POINTS]
    heights = [vr[f"{p}.y"] for p in POINTS]
    h, x_start, weight = 1e-3, None, []
    for step in range(2500):
        q = fmu.getReal(angles)
        qd = fmu.getReal(velocities)
        fmu.setReal(torques, [-400.0 * (a - angle0[j]) - 40.0 * w for j, a, w in zip(JOINTS, q, qd)])
        fmu.doStep(currentCommunicationPoint=step * h, communicationStepSize=h)
        if step == 499:  # let the initial settling of the contacts pass (0.5 s)
            x_start = np.array(fmu.getReal(points))
        weight.append(sum(fmu.getReal([vr["grf_l.y"], vr["grf_r.y"]])))
    x_end = np.array(fmu.getReal(points))
    depth = -np.min(fmu.getReal(heights))
    fmu.terminate()
    fmu.freeInstance()
    assert np.max(np.abs(x_end - x_start)) < 1e-3, f"feet crept {x_end - x_start} m over 2 s"
    assert depth <= 0.02, f"feet sank {depth} m"
    assert np.mean(weight[-500:]) == pytest.approx(75.0 * 9.81, rel=0.05)


def test_push_input_from_a_csv_moves_the_standing_body_forward(tmp_path, body_fmu):
    """`push.x` as an input signal in FMPy, from a CSV: the standing body (trunk free, feet on
    the ground, no torque) pushed forward by 100 N for 100 ms moves and accelerates forward
    against the same run unpushed, as any tool that feeds the FMU an input can apply it."""
    standing = {"trunk_fixed": False, "stops.enabled": True, "pelvis.y0": 0.9367725001961609,
                "hip_l.angle0": 0.06, "ankle_l.angle0": -0.06, "hip_r.angle0": -0.06,
                "ankle_r.angle0": 0.06, "ground.height": 0.0}
    # A step up at 0.1 s and down at 0.2 s (a repeated time: the value after it holds from it),
    # the torques held at zero.
    columns = ["time", "push.x", "push.y"] + [f"{j}.torque" for j in JOINTS]
    rows = [(0.0, 0), (0.1, 0), (0.1, 100), (0.2, 100), (0.2, 0), (0.4, 0)]
    csv = tmp_path / "push.csv"
    csv.write_text("\n".join([",".join(f'"{c}"' for c in columns)]
                             + [",".join([repr(t), str(f)] + ["0"] * (len(columns) - 2)) for t, f in rows]) + "\n")
    signals = read_csv(str(csv))
    outputs = ["pelvis.x", "com.x", "com.vx", "push.x"]
    pushed = simulate_fmu(body_fmu, start_values=standing, stop_time=0.4, output_interval=1e-3,
                          input=signals, output=outputs)
    still = simulate(body_fmu, standing, 0.4, outputs)
    t = pushed["time"]
    during, after = (t > 0.1005) & (t < 0.1995), t >= 0.2
    # (FMPy interpolates between the samples: 100 to rounding.)
    np.testing.assert_allclose(pushed["push.x"][during], 100.0, rtol=1e-12, err_msg="the FMU took the push")
    assert np.all(pushed["push.x"][t < 0.0995] == 0.0) and np.all(pushed["push.x"][t > 0.2005] == 0.0)
    # Identical before the push; then ahead and faster.
    before = t <= 0.1
    np.testing.assert_array_equal(pushed["pelvis.x"][before], still["pelvis.x"][before])
    ahead = pushed["pelvis.x"] - still["pelvis.x"]
    faster = pushed["com.vx"] - still["com.vx"]
    assert ahead[after].min() > 1e-3, f"the pelvis was pushed only {ahead[after].min()} m forward"
    assert np.all(np.diff(ahead[during]) > 0.0), "the pelvis gains on the unpushed run while pushed"
    # About the push's impulse over the body's mass, 0.133 m/s (the ground's friction on the
    # feet changes too: measured 0.135 m/s).
    gain = faster[np.argmax(t >= 0.2)]
    assert abs(gain - 100.0 * 0.1 / 75.0) < 0.03, f"com.vx gained {gain} m/s"


def test_a_subject_set_in_fmpy_swings_as_the_default_one_stretched_in_time(body_fmu, capfd):
    """`subject.height` and `subject.mass` as FMPy start values: a 2.0 m, 100 kg subject has
    Winter's proportions of that size (mass.total 100 kg), and its passive swing
    (trunk fixed, passive moments, stops and contact off) is the default subject's on a time
    axis stretched by sqrt(2.0 / 1.8), step for step when the steps are stretched too."""
    free = {"passive.enabled": False, "stops.enabled": False, "contact.stiffness": 0.0}
    outputs = [f"{j}.angle" for j in JOINTS] + ["mass.total"]

    def run(height, mass, seconds=2.0):
        stretch = math.sqrt(height / 1.8)
        step = 1e-3 * stretch
        values = dict(free, **{"subject.height": height, "subject.mass": mass, "solver.step": step})
        return simulate_fmu(body_fmu, start_values=values, stop_time=seconds * stretch,
                            step_size=step, output_interval=step, output=outputs)

    default, tall = run(1.8, 75.0), run(2.0, 100.0)
    assert tall["mass.total"][0] == pytest.approx(100.0, rel=1e-12)
    assert default["mass.total"][0] == 75.0
    n = min(len(default), len(tall))
    assert n > 1900
    for joint in JOINTS:
        error = np.max(np.abs(tall[f"{joint}.angle"][:n] - default[f"{joint}.angle"][:n]))
        assert error < 1e-6, f"{joint}: {error} rad"  # measured: 4e-14 rad
    np.testing.assert_allclose(tall["time"][:n], default["time"][:n] * math.sqrt(2.0 / 1.8), rtol=1e-9)
    # A subject outside the range the proportions hold for does not run; the FMU says why.
    capfd.readouterr()
    with pytest.raises(Exception, match="fmi2SetReal"):
        simulate_fmu(body_fmu, start_values={"subject.height": 2.5}, stop_time=0.01)
    logged = capfd.readouterr().out
    assert 'value 2.5 for "subject.height" is outside [1.4, 2.1]' in logged, logged
