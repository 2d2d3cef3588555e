"""fowtsim.Simulation: a run step by step from Python. Stepping alone reproduces fowtsim.run; a
pitch controller written here in Python (the NREL 5 MW baseline's gain-scheduled PI, Jonkman et al.
2009, NREL/TP-500-38060, section 7.2) holds rated rotor speed through a wind step in place of the
case's own; overrides and errors."""
import math

import numpy as np
import pytest

import fowtsim
from conftest import SOURCE

FIXED = SOURCE / "cases" / "nrel5mw_fixed"
RATED_ROTOR_RPM = 12.1     # NREL 5 MW rated rotor speed (Jonkman et al. 2009, table 1-1)
RATED_GEN_RADS = 122.9096  # 1173.7 rpm, the baseline pitch controller's set point (section 7.2)
GEARBOX = 97.0
KP, KI, THETA_K = 0.01882681, 0.008068634, math.radians(6.302336)  # section 7.2, at zero pitch


def test_stepping_reproduces_run_bit_for_bit():
    model = fowtsim.load(FIXED / "steady_11p4mps.yaml", set={"simulation.t_end": 3})
    ref = fowtsim.run(model)
    sim = fowtsim.Simulation(model)
    n = 0
    while sim.step():
        n += 1
    assert sim.done and sim.time == pytest.approx(3.0)
    res = sim.finish()
    assert res.names == ref.names
    for name in ref.names:
        np.testing.assert_array_equal(res[name], ref[name], err_msg=name)
    assert res.summary["steps"] == ref.summary["steps"]


def test_advance_to_lands_on_the_step_grid_and_values_are_the_channels():
    model = fowtsim.load(FIXED / "steady_11p4mps.yaml", set={"simulation.t_end": 2})
    sim = fowtsim.Simulation(model)
    assert sim.advance_to(1.0)
    assert sim.time == pytest.approx(1.0, abs=1e-12)
    v = sim.values()
    assert list(v) == sim.names
    assert v["Time"] == pytest.approx(1.0)
    assert sim.value("RotSpeed") == v["RotSpeed"]
    assert v["RotSpeed"] == pytest.approx(RATED_ROTOR_RPM, rel=0.02)  # started at the steady operating point
    assert sim.v[-1] == pytest.approx(v["RotSpeed"] * math.pi / 30.0)  # the last velocity: rotor speed [rad/s]
    assert not sim.advance_to(5.0)  # past t_end: the run is over
    assert sim.done and sim.time == pytest.approx(2.0)


def run_step(pitch_law):
    """The 12 -> 14 m/s wind step (at 20 s) of the land-based 5 MW, pitch from `pitch_law` at every
    step (the case's baseline keeps the torque); the rotor speed series."""
    model = fowtsim.load(FIXED / "step_12_14mps_unsteady.yaml", set={"simulation.t_end": 100})
    sim = fowtsim.Simulation(model)
    sim.step()
    pitch0 = math.radians(sim.value("BldPitch1"))
    state = {"integral": None, "pitch": pitch0}
    speeds = []
    dt = model.dt
    while True:
        theta = pitch_law(sim, dt, pitch0, state)
        sim.set_pitch(theta)
        speeds.append((sim.time, sim.value("RotSpeed")))
        if not sim.step():
            break
    sim.finish()
    return np.array(speeds)


def python_pi(sim, dt, pitch0, s):
    """The baseline's PI on the generator speed error, gain-scheduled GK = 1/(1 + theta/theta_K),
    the integral clamped to the pitch range and started so the output is the initial pitch."""
    gk = 1.0 / (1.0 + s["pitch"] / THETA_K)
    if s["integral"] is None:
        s["integral"] = pitch0 / (gk * KI)
    err = sim.value("GenSpeed") * math.pi / 30.0 - RATED_GEN_RADS
    s["integral"] = min(max(s["integral"] + err * dt, 0.0), math.radians(90.0) / (gk * KI))
    s["pitch"] = min(max(gk * (KP * err + KI * s["integral"]), 0.0), math.radians(90.0))
    return s["pitch"]


def test_a_python_pi_pitch_loop_holds_rated_speed_through_a_wind_step():
    fixed = run_step(lambda sim, dt, p0, s: p0)
    pi = run_step(python_pi)
    late = pi[:, 0] > 70.0
    # Held at the initial pitch the rotor runs away after the step (the override is in charge) ...
    assert fixed[-1, 1] > 1.1 * RATED_ROTOR_RPM
    # ... the Python PI brings it back to rated: the mean of the last 30 s within 1 %, every sample within 3 %.
    assert np.mean(pi[late, 1]) == pytest.approx(RATED_ROTOR_RPM, rel=0.01)
    assert np.max(np.abs(pi[late, 1] / RATED_ROTOR_RPM - 1.0)) < 0.03


def test_overrides_and_their_errors():
    model = fowtsim.load(FIXED / "steady_11p4mps.yaml", set={"simulation.t_end": 1})
    sim = fowtsim.Simulation(model, record=False)
    sim.set_torque(0.0)  # generator off: the rotor speeds up
    sim.set_pitch([0.0, 0.0, 0.0])
    sim.advance_to(1.0)
    assert sim.value("GenTq") == 0.0
    assert sim.value("BldPitch1") == 0.0
    sim.set_torque(None)
    sim.set_pitch(None)
    with pytest.raises(fowtsim.InputError, match="one collective pitch or three"):
        sim.set_pitch([0.1, 0.2])
    with pytest.raises(fowtsim.InputError, match="not a finite number"):
        sim.set_pitch(float("nan"))
    with pytest.raises(fowtsim.InputError, match="no channel 'Nope'"):
        sim.value("Nope")
    with pytest.raises(fowtsim.InputError, match="n must be >= 1"):
        sim.step(0)
    res = sim.finish()
    assert res.names == [] and res.summary["t_reached_s"] == pytest.approx(1.0)
    hull_only = fowtsim.Simulation(fowtsim.load(SOURCE / "cases" / "oc4" / "free_decay_pitch.yaml"))
    with pytest.raises(fowtsim.InputError, match="has no rotor"):
        hull_only.set_torque(1.0)
