#!/usr/bin/env python3
"""Step by step from Python: a PI pitch controller written here holds the land-based NREL 5 MW at its
rated speed through a wind step, in place of the case's own pitch loop (co-simulation, controller
research; docs/python.md "Step by step").

    PYTHONPATH=build/python /usr/bin/python3 examples/python_pitch_loop.py [T_END] [--plot OUT.png]

The case (cases/nrel5mw_fixed/step_12_14mps_unsteady.yaml) steps the wind from 12 to 14 m/s at 20 s.
Between steps the script reads the generator speed, computes the baseline's gain-scheduled PI
(Jonkman et al. 2009, NREL/TP-500-38060, section 7.2: KP 0.01882681 s, KI 0.008068634, theta_K
6.302336 deg, set point 1173.7 rpm) and holds it as the blade pitch demand with Simulation.set_pitch;
the case's torque law stays in charge. FOWTSIM_EXAMPLE_SHORT=1 (ctest): 30 s.
"""
import math
import os
import pathlib
import sys

import numpy as np

import fowtsim

ROOT = pathlib.Path(__file__).resolve().parents[1]
CASE = ROOT / "cases" / "nrel5mw_fixed" / "step_12_14mps_unsteady.yaml"
KP, KI, THETA_K = 0.01882681, 0.008068634, math.radians(6.302336)  # Jonkman et al. 2009, section 7.2
RATED_GEN_RADS = 1173.7 * math.pi / 30.0
RATED_ROTOR_RPM = 12.1  # table 1-1


class PitchPI:
    """The baseline's PI on the generator speed error, gain-scheduled GK = 1 / (1 + theta / theta_K),
    the integral clamped to the pitch range and started so that the first output is `pitch0`."""

    def __init__(self, pitch0, dt):
        self.pitch, self.dt, self.integral = pitch0, dt, None

    def __call__(self, gen_speed_rpm):
        gk = 1.0 / (1.0 + self.pitch / THETA_K)
        if self.integral is None:
            self.integral = self.pitch / (gk * KI)
        err = gen_speed_rpm * math.pi / 30.0 - RATED_GEN_RADS
        self.integral = min(max(self.integral + err * self.dt, 0.0), math.radians(90.0) / (gk * KI))
        self.pitch = min(max(gk * (KP * err + KI * self.integral), 0.0), math.radians(90.0))
        return self.pitch


def main(argv):
    short = os.environ.get("FOWTSIM_EXAMPLE_SHORT") == "1"
    t_end = float(argv[1]) if len(argv) > 1 and not argv[1].startswith("-") else (30.0 if short else 100.0)
    plot = argv[argv.index("--plot") + 1] if "--plot" in argv else None
    model = fowtsim.load(CASE, set={"simulation.t_end": t_end})
    sim = fowtsim.Simulation(model)
    sim.step()
    pi = PitchPI(math.radians(sim.value("BldPitch1")), model.dt)
    rows = []
    while True:
        theta = pi(sim.value("GenSpeed"))
        sim.set_pitch(theta)  # one collective demand; three values for individual pitch
        rows.append((sim.time, sim.value("RotSpeed"), math.degrees(theta)))
        if not sim.step():
            break
    res = sim.finish()  # the run's rows as a Result, the case's channels
    t, rpm, pitch = np.array(rows).T
    print(f"{model.title}\n  {len(rows)} steps of {model.dt} s from Python; {len(res)} rows recorded")
    for a, b in ((0, 20), (20, 40), (max(40.0, t_end - 30), t_end)):
        k = (t >= a) & (t <= b)
        if k.any():
            print(f"  {a:5.0f}-{b:5.0f} s: rotor {rpm[k].mean():7.3f} rpm (max {rpm[k].max():.3f}), pitch {pitch[k].mean():6.2f} deg")
    peak = rpm.max() / RATED_ROTOR_RPM - 1.0
    print(f"  peak rotor speed {100 * peak:+.1f} % of rated after the step")
    if peak > 0.10:  # held fixed the pitch lets the rotor run away (> 27 rpm within 100 s)
        print("unexpected: the Python PI did not hold the rotor speed", file=sys.stderr)
        return 1
    if plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(2, 1, sharex=True, figsize=(8, 5))
        ax[0].plot(t, rpm)
        ax[0].axhline(RATED_ROTOR_RPM, color="k", lw=0.5)
        ax[0].set_ylabel("RotSpeed [rpm]")
        ax[1].plot(t, pitch)
        ax[1].set_ylabel("pitch demand [deg]")
        ax[1].set_xlabel("time [s]")
        fig.savefig(plot, dpi=100)
        print(f"  -> {plot}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
