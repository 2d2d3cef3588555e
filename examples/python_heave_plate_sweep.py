#!/usr/bin/env python3
"""A heave-plate sweep driven from Python: the study is built here as data, run by fowtsim.sweep (the
code of `fowtsim sweep`, designs in parallel threads), and its summary plotted with matplotlib.

    PYTHONPATH=build/python /usr/bin/python3 examples/python_heave_plate_sweep.py [OUT_DIR] [--threads N]

The designs: issue #9's design 3 semi carrying the floating DTU 10 MW at the site
(cases/heave_plate_study/site_screening.yaml), its heave-plate (offset-column base) diameter from 24 to
32 m; the system's 14,710 t is held, so each design's draft is solved and the ballast follows. The
linear stage gives the natural periods and the significant responses in the site's sea; the designs
whose heave period stays above 20 s go on to a coupled time-domain run. Writes OUT_DIR/summary.csv
(the CLI's table, with OUT_DIR/designs/ holding each design's stages: a second run reuses them) and
OUT_DIR/heave_plate_sweep.png (OUT_DIR: default results/python_heave_plate_sweep).

FOWTSIM_EXAMPLE_SHORT=1 (ctest's Python.example.python_heave_plate_sweep): 28, 30 and 32 m, the
linear stage only: a few seconds.
"""
import json
import os
import pathlib
import sys
import tempfile

import numpy as np

import fowtsim

ROOT = pathlib.Path(__file__).resolve().parents[1]
BASE = ROOT / "cases" / "heave_plate_study" / "site_screening.yaml"
SHORT = os.environ.get("FOWTSIM_EXAMPLE_SHORT") == "1"


def study(diameters, time_domain):
    """The study as Python data; JSON is YAML, so json.dump writes a study file fowtsim reads."""
    s = {
        "fowtsim_sweep": 1,
        "title": "heave-plate diameter of the design 3 semi at the site, from Python",
        "base": str(BASE),
        "parameters": [
            {"name": "plate_diameter_m", "set": "platform.semi.offset_columns.base.diameter",
             "values": list(diameters)},
            # the fairleads fixed to the structure, where design 3 has them (as grid_screening.yaml)
            {"name": "fairleads", "set": "platform.semi.fairleads", "values": [{"above_keel": 12.2}]},
        ],
        "stages": {"linear": {}},
    }
    if time_domain:
        s["stages"]["time_domain"] = {"t_end": 300, "start": 100,
                                      "channels": ["PtfmHeave", "PtfmPitch", "TwrBsMyt", "FAIRTEN2"],
                                      "when": ["period_heave_s >= 20"]}
    return s


def main(argv):
    if len(argv) > 1 and not argv[1].startswith("-"):
        return sweep_and_plot(pathlib.Path(argv[1]), argv)
    if SHORT:  # the test: a folder of its own, removed after
        with tempfile.TemporaryDirectory(prefix="fowtsim_heave_plate_") as d:
            return sweep_and_plot(pathlib.Path(d), argv)
    return sweep_and_plot(ROOT / "results" / "python_heave_plate_sweep", argv)


def sweep_and_plot(out, argv):
    threads = int(argv[argv.index("--threads") + 1]) if "--threads" in argv else 2
    diameters = [28, 30, 32] if SHORT else [24, 26, 28, 30, 32]  # 24 m: no operating equilibrium (a row saying so)
    out.mkdir(parents=True, exist_ok=True)
    path = out / "study.yaml"
    path.write_text(json.dumps(study(diameters, time_domain=not SHORT), indent=1))

    res = fowtsim.sweep(path, threads=threads, output=out, progress=print)
    print(res)
    lin = res.stage("linear")
    ok = lin["status"] == "ok"
    print(f"  {'plate D':>8} {'T heave':>8} {'T pitch':>8} {'sig heave':>10} {'sig pitch':>10} {'mean pitch':>10}")
    for k in np.flatnonzero(ok):
        print(f"  {lin['plate_diameter_m'][k]:6.0f} m {lin['period_heave_s'][k]:6.1f} s {lin['period_pitch_s'][k]:6.1f} s "
              f"{lin['sig_heave_m'][k]:8.3f} m {lin['sig_pitch_deg'][k]:6.3f} deg {lin['equilibrium_pitch_deg'][k]:6.2f} deg")
    for k in np.flatnonzero(~ok):
        print(f"  {lin['plate_diameter_m'][k]:6.0f} m {lin['status'][k][:100]}")
    # A larger plate adds heave added mass: the heave period grows with the diameter.
    if ok.sum() >= 2 and not np.all(np.diff(lin["period_heave_s"][ok]) > 0):
        print("unexpected: the heave period does not grow with the plate diameter", file=sys.stderr)
        return 1

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 2, figsize=(9, 3.5))
    d = lin["plate_diameter_m"][ok]
    ax[0].plot(d, lin["period_heave_s"][ok], "o-", label="heave")
    ax[0].plot(d, lin["period_pitch_s"][ok], "s-", label="pitch")
    ax[0].set_xlabel("heave-plate diameter [m]")
    ax[0].set_ylabel("natural period [s]")
    ax[0].legend()
    ax[1].plot(d, lin["sig_heave_m"][ok], "o-", label="heave [m] (linear)")
    ax[1].plot(d, lin["sig_pitch_deg"][ok], "s-", label="pitch [deg] (linear)")
    if "time_domain" in res.summary["stage"]:
        td = res.stage("time_domain")
        run = td["status"] == "ok"
        ax[1].plot(td["plate_diameter_m"][run], 2 * td["PtfmHeave_std_m"][run], "o--", label="heave, 2 std of the run")
    ax[1].set_xlabel("heave-plate diameter [m]")
    ax[1].set_ylabel("significant response")
    ax[1].legend(fontsize=8)
    fig.suptitle("design 3 semi + DTU 10 MW at the site")
    fig.tight_layout()
    png = out / "heave_plate_sweep.png"
    fig.savefig(png, dpi=100)
    print(f"-> {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
