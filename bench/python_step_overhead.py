#!/usr/bin/env python3
"""What fowtsim.Simulation.step costs on top of the step itself (issue #24: under 5 us).

The land-based NREL 5 MW at rated wind (cases/nrel5mw_fixed/steady_11p4mps.yaml, 60 s, dt 0.0125 s)
run three ways on one thread: fowtsim.run (the C++ loop), Simulation.step() from a Python loop, and
the same loop reading a channel and setting the pitch at every step (a controller in Python). The
overhead per step is the wall-time difference over the number of steps; best of --repeat runs.

usage: PYTHONPATH=build/python /usr/bin/python3 bench/python_step_overhead.py [--repeat 5]
"""
import argparse
import pathlib
import time

import fowtsim

CASE = pathlib.Path(__file__).resolve().parents[1] / "cases" / "nrel5mw_fixed" / "steady_11p4mps.yaml"


def best(f, repeat):
    t = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        f()
        t.append(time.perf_counter() - t0)
    return min(t)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--t-end", type=float, default=60.0)
    a = ap.parse_args()
    model = fowtsim.load(CASE, set={"simulation.t_end": a.t_end})
    steps = round(a.t_end / model.dt)

    def cpp():
        fowtsim.run(model, threads=1)

    def stepped():
        sim = fowtsim.Simulation(model, threads=1)
        while sim.step():
            pass
        sim.finish()

    def controlled():
        sim = fowtsim.Simulation(model, threads=1)
        while sim.step():
            sim.set_pitch(sim.value("BldPitch1") * 0.017453292519943295)
        sim.finish()

    # Build costs are the same in the three (the model built once per run); each is timed whole.
    t_cpp = best(cpp, a.repeat)
    t_step = best(stepped, a.repeat)
    t_ctrl = best(controlled, a.repeat)
    print(f"{CASE.name}, {a.t_end:g} s, {steps} steps, best of {a.repeat}:")
    print(f"  fowtsim.run                 {t_cpp:8.3f} s  {1e6 * t_cpp / steps:8.2f} us/step  {a.t_end / t_cpp:7.1f}x real time")
    print(f"  Simulation.step loop        {t_step:8.3f} s  overhead {1e6 * (t_step - t_cpp) / steps:6.2f} us/step")
    print(f"  + value() and set_pitch()   {t_ctrl:8.3f} s  overhead {1e6 * (t_ctrl - t_cpp) / steps:6.2f} us/step")


if __name__ == "__main__":
    main()
