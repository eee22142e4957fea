"""Cross-checks of target/fmu/controller.fmu in FMPy (SPEC 3)."""
import math

import numpy as np
from fmpy import read_model_description, simulate_fmu

from conftest import JOINTS, release_binary, run_checked

CURVES = ["theta_ref", "stiffness", "damping"]


def tuned_parameters(controller_fmu):
    """The 72 optimised parameters with their FMI min/max."""
    md = read_model_description(controller_fmu)
    out = {}
    for v in md.modelVariables:
        if v.causality == "parameter" and (".phase[" in v.name or ".value[" in v.name):
            out[v.name] = (float(v.min), float(v.max))
    return out


def outputs():
    return [f"{j}.{c}" for j in JOINTS for c in CURVES + ["torque", "theta_ref_rate"]] + ["phase_l", "phase_r"]


def test_72_parameters_with_the_bounds_of_spec_3_4(controller_fmu):
    params = tuned_parameters(controller_fmu)
    assert len(params) == 72
    bounds = {"hip": (-0.38, 0.74), "knee": (-1.21, 0.10), "ankle": (-0.84, 0.39)}
    for name, (lo, hi) in params.items():
        joint, curve, rest = name.split(".", 2)
        if rest.startswith("phase"):
            assert lo == 0.0 and math.isclose(hi, 2 * math.pi), name
        elif curve == "theta_ref":
            assert (lo, hi) == bounds[joint], name
        elif curve == "stiffness":
            assert (lo, hi) == (0.0, 400.0), name
        else:
            assert (lo, hi) == (0.0, 40.0), name


def test_stiffness_and_damping_never_negative_for_random_parameters(controller_fmu):
    """Random parameter sets inside the bounds, set as start values: k, b ≥ 0 at every step."""
    params = tuned_parameters(controller_fmu)
    rng = np.random.default_rng(20261214)
    for trial in range(12):
        start = {name: float(rng.uniform(lo, hi)) for name, (lo, hi) in params.items()}
        if trial % 3 == 0:  # near-coincident phases and extreme values
            for name in start:
                if ".phase[" in name:
                    start[name] = float(rng.choice([0.0, 1e-9, 1.0, 1.0 + 1e-12, 2 * math.pi - 1e-9]))
                elif ".value[" in name:
                    start[name] = float(rng.choice([params[name][0], params[name][1]]))
        start["hip.stiffness0"] = 0.0  # start at a bound, where an overshooting filter would go below
        start["knee.damping0"] = 0.0
        r = simulate_fmu(controller_fmu, start_values=start, stop_time=3.0, output_interval=1e-3,
                         output=outputs())
        for j in JOINTS:
            assert np.min(r[f"{j}.stiffness"]) >= 0.0, (trial, j)
            assert np.min(r[f"{j}.damping"]) >= 0.0, (trial, j)
            assert np.all(np.isfinite(r[f"{j}.torque"]))


def test_torque_follows_the_impedance_law_for_constant_input_angles(controller_fmu):
    """τ = −[k(θ − θref) + b(θ̇ − θ̇ref)] (SPEC 3.1), inputs from an FMPy input signal."""
    angles = {"hip_l": 0.3, "knee_l": -0.6, "ankle_l": 0.1, "hip_r": -0.2, "knee_r": -0.1, "ankle_r": -0.3}
    velocities = {"hip_l": 0.5, "knee_l": -1.0, "ankle_l": 0.0, "hip_r": 0.2, "knee_r": 2.0, "ankle_r": -0.4}
    names = [f"{j}.angle" for j in JOINTS] + [f"{j}.velocity" for j in JOINTS]
    dtype = [("time", np.float64)] + [(n, np.float64) for n in names]
    values = [angles[j] for j in JOINTS] + [velocities[j] for j in JOINTS]
    signals = np.array([(0.0, *values), (5.0, *values)], dtype=dtype)
    r = simulate_fmu(controller_fmu, stop_time=4.0, output_interval=1e-3, input=signals, output=outputs())
    for j in JOINTS:
        expected = -(r[f"{j}.stiffness"] * (angles[j] - r[f"{j}.theta_ref"])
                     + r[f"{j}.damping"] * (velocities[j] - r[f"{j}.theta_ref_rate"]))
        np.testing.assert_allclose(r[f"{j}.torque"], expected, rtol=1e-12, atol=1e-9)
    # the two legs lock half a cycle apart (SPEC 3.3)
    difference = np.mod(r["phase_r"] - r["phase_l"], 2 * math.pi)
    assert abs(difference[-1] - math.pi) < 1e-3


def test_fmpy_trajectory_equals_native_controller(controller_fmu):
    names = outputs()
    r = simulate_fmu(controller_fmu, stop_time=2.0, output_interval=1e-3, output=names)
    out = run_checked([release_binary("controller-native"), "--step", "1e-3", "--stop", "2",
                       "--output", ",".join(names)]).stdout
    native = np.genfromtxt(out.splitlines(), delimiter=",", names=True)
    assert len(native) == len(r)
    for name in names:
        column = name.replace(".", "")
        np.testing.assert_allclose(r[name], native[column], rtol=1e-12, atol=1e-12, err_msg=name)
