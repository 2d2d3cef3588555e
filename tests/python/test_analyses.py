"""fowtsim.equilibrium, curve, aero_map, stability, sweep: the library code of `fowtsim linear`, `curve`,
`stability` and `sweep`, as Tables of numpy arrays. Each is checked against a closed form or a
published value, and against the CLI's CSV file to the digits it writes; bad input from Python
raises InputError naming what is wrong."""
import csv
import json
import math

import numpy as np
import pytest

import fowtsim
from conftest import SOURCE, run_cli

TWIN = SOURCE / "cases" / "twin_hull"
FIXED = SOURCE / "cases" / "nrel5mw_fixed"
RHO = 1025.0   # twin_hull/free_decay_heave.yaml
A_WP = 676.0   # 4 columns 13 x 13 m (twin_hull_platform.yaml)
MASS = 3.263559e7  # balanced against the modelled displacement: floats at zero heave


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(line for line in f if not line.startswith("#")))
    head, body = rows[0], rows[1:]
    return {h: [r[i] for r in body] for i, h in enumerate(head)}


def numbers(cells):
    return np.array([float(c) if c != "" else np.nan for c in cells])


# --- equilibrium -----------------------------------------------------------------------------------

def test_equilibrium_of_an_added_mass_is_the_wall_sided_sinkage():
    # The twin hull's columns are wall-sided from z = -8.3 to +10.7 m and its linear mooring has no
    # heave stiffness, so an added mass dm sinks it by dm / (rho A_wp) exactly (Archimedes).
    dm = 676000.0
    m = fowtsim.load(TWIN / "free_decay_heave.yaml", set={"platform.masses.0.mass": MASS + dm})
    eq = fowtsim.equilibrium(m)
    expected = -dm / (RHO * A_WP)  # -0.97561 m
    # static_equilibrium.hpp: converged when the residual is below 1 N: 1 N / (rho g A_wp) = 1.5e-7 m
    assert eq["pose"]["heave"] == pytest.approx(expected, abs=2e-7)
    assert eq["channels"]["PtfmHeave"] == pytest.approx(expected, abs=2e-7)
    assert eq["units"]["PtfmHeave"] == "m"
    for dof in ("surge", "sway", "roll", "pitch", "yaw"):  # symmetric: nothing else moves
        assert abs(eq["pose"][dof]) < 1e-6, dof
    assert eq["operating_point"] is None  # no rotor
    assert eq["q"][2] == eq["pose"]["heave"]


def test_equilibrium_errors():
    # twice the mass: the hull sinks past its columns' tops (10.7 m freeboard, 48 m needed): no restoring
    m = fowtsim.load(TWIN / "free_decay_heave.yaml", set={"platform.masses.0.mass": 2 * MASS})
    with pytest.raises(fowtsim.NumericalError, match="static equilibrium"):
        fowtsim.equilibrium(m)
    with pytest.raises(fowtsim.InputError, match=r"platform\.masses\[0\]\.mass: expected a number, got 'heavy'"):
        fowtsim.equilibrium(fowtsim.load(TWIN / "free_decay_heave.yaml", set={"platform.masses.0.mass": "heavy"}))
    with pytest.raises(fowtsim.InputError, match=r"cannot open|no such|not found"):
        fowtsim.equilibrium(TWIN / "missing.yaml")


def test_equilibrium_is_the_one_linear_linearises_about():
    m = fowtsim.load(SOURCE / "cases" / "oc4_5mw" / "rated_jonswap.yaml")
    eq, lin = fowtsim.equilibrium(m), fowtsim.linear(m)
    for dof, x in lin["equilibrium"].items():
        assert eq["pose"][dof] == x, dof
    assert eq["operating_point"]["rotor_speed_rads"] == lin["operating_point"]["rotor_speed_rads"]
    # the mean thrust pitches the semi downwind by 3-4.5 deg (as test_linear.py)
    assert 3.0 < eq["channels"]["PtfmPitch"] < 4.5


# --- curve, aero_map -------------------------------------------------------------------------------

# NREL 5 MW (Jonkman et al. 2009, NREL/TP-500-38060): rated 5 MW electrical at 12.1 rpm
# (Table 1-1); region 3 holds the generator at 1173.7 rpm with the rated torque 43,093.55 N m
# (section 7.1: constant power 5,296.61 kW mechanical, 94.4 % efficiency).
def test_curve_region_3_is_the_published_rated_point():
    c = fowtsim.curve(fowtsim.load(FIXED / "steady_8mps.yaml"), [16, 20, 24])
    assert isinstance(c, fowtsim.Table) and c.n_rows == 3
    np.testing.assert_array_equal(c["region3"], [1.0, 1.0, 1.0])
    # to the published figures' digits (5,296.61 kW: 6 significant; 43,093.55 N m: 7)
    np.testing.assert_allclose(c["GenPwr_kW"], 0.944 * 5296.61, rtol=1e-6)
    np.testing.assert_allclose(c["RotPwr_kW"], 5296.61, rtol=1e-6)
    np.testing.assert_allclose(c["GenTq_kNm"], 43.09355, rtol=1e-6)
    np.testing.assert_allclose(c["RotSpeed_rpm"], 1173.7 / 97.0, rtol=1e-6)
    assert np.all(np.diff(c["BldPitch_deg"]) > 0)  # more pitch for more wind
    assert np.all(c["RtAeroCp_-"] < 16 / 27)  # Betz


def test_curve_equals_the_cli(cli, tmp_path):
    case = FIXED / "steady_8mps.yaml"
    c = fowtsim.curve(case, np.arange(4.0, 25.0, 4.0))
    run_cli(cli, "curve", case, "-o", tmp_path, "--wind", "4:24:4")
    ref = read_csv(tmp_path / "steady_8mps_curve.csv")
    assert c.columns == list(ref)
    for k in ref:  # the CSV's 6 significant digits (ostream's default)
        np.testing.assert_allclose(c[k], numbers(ref[k]), rtol=5e-6, atol=1e-9, err_msg=k)


def test_aero_map_equals_the_cli(cli, tmp_path):
    case = FIXED / "steady_8mps.yaml"
    m = fowtsim.aero_map(case, rpm=10, tsr=[5, 7.5, 10], pitch_deg=[0, 4])
    run_cli(cli, "curve", case, "-o", tmp_path, "--map", "--rpm", "10", "--tsr", "5:10:2.5", "--pitch", "0:4:4")
    ref = read_csv(tmp_path / "steady_8mps_aeromap.csv")
    assert m.columns == list(ref) and m.n_rows == 6
    for k in ref:
        np.testing.assert_allclose(m[k], numbers(ref[k]), rtol=5e-6, atol=1e-9, err_msg=k)
    assert np.nanmax(m["Cp_-"]) < 16 / 27  # Betz
    # TSR = omega R / U: the wind of each point from the rotor speed (10 rpm) and the tip radius
    r_tip = m["tsr_-"] * m["wind_m/s"] / (10 * math.pi / 30)
    np.testing.assert_allclose(r_tip, 63.0, rtol=0.01)  # NREL 5 MW: 126 m rotor (Table 1-1), precone aside


def test_curve_bad_input():
    case = FIXED / "steady_8mps.yaml"
    with pytest.raises(fowtsim.InputError, match=r"curve: winds.*finite"):
        fowtsim.curve(case, [8, float("nan")])
    with pytest.raises(fowtsim.InputError, match=r"curve: winds.*> 0"):
        fowtsim.curve(case, [0, 8])
    with pytest.raises(fowtsim.InputError, match=r"curve: winds.*expected numbers, got str"):
        fowtsim.curve(case, ["8"])
    with pytest.raises(fowtsim.InputError, match=r"curve: winds.*expected a list of numbers"):
        fowtsim.curve(case, "3:25:1")
    with pytest.raises(fowtsim.InputError, match=r"rpm"):
        fowtsim.aero_map(case, rpm=-1)
    with pytest.raises(fowtsim.InputError, match=r"rotor"):  # a platform without a rotor
        fowtsim.curve(TWIN / "free_decay_heave.yaml", [8])


# --- stability ------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def stab_case():
    return TWIN / "damage" / "flood_column_head_seas.yaml"


@pytest.fixture(scope="module")
def stab(stab_case):
    return fowtsim.stability(stab_case)


def test_stability_intact_gm_and_the_wall_sided_formula(stab):
    s = stab["summary"]
    intact = s.rows(condition="intact")
    gm = dict(zip(intact["axis_deg"], intact["gm_m"]))
    # twin_hull_platform.yaml: GM_T = KB + BM_T - KG = 2.300 m, GM_L = 3.425 m (box formulas);
    # the GZ slope over the first degree is within 0.2 % of them (as tests/apps/flooding_cli_test.cpp)
    assert gm[0.0] == pytest.approx(2.300, abs=0.005)
    assert gm[90.0] == pytest.approx(3.425, abs=0.007)
    # Wall-sided formula (Biran, Ship Hydrostatics and Stability, 2003, eq. 6.9), exact while the
    # waterline stays on the columns' walls (the outer faces at y = +-32.5 m, the pontoon tops at
    # z = -8.3 m: |heel| < atan(8.3 / 32.5) = 14.3 deg about x), the displacement held:
    # GZ = sin(phi) (GM + BM tan^2(phi) / 2), with GM and BM from the boxes of twin_hull_platform.yaml.
    v = 2 * 104 * 13 * 9.7 + 4 * 13 * 13 * 8.3
    kb = (2 * 104 * 13 * 9.7 * 4.85 + 4 * 13 * 13 * 8.3 * 13.85) / v
    bm = 4 * (13 ** 4 / 12 + 169 * 26 ** 2) / v
    gm_t = kb + bm - (18 + 0.78744)  # KG: the case's cog 0.78744 m above the SWL, keel at -18 m
    gz = stab["gz"].rows(condition="intact", axis_deg=0.0)
    for phi_deg in (5.0, 10.0, 14.0):
        k = int(np.argmin(np.abs(gz["heel_deg"] - phi_deg)))
        phi = math.radians(gz["heel_deg"][k])
        expected = math.sin(phi) * (gm_t + 0.5 * bm * math.tan(phi) ** 2)
        # the heave/trim solve's residuals (analysis/stability.cpp: 1e-8 of the weight) bound GZ to 1e-8 m
        assert gz["gz_m"][k] == pytest.approx(expected, abs=1e-8), phi_deg
    assert set(stab["equilibrium"]) == {"intact", "damaged"}
    assert stab["equilibrium"]["intact"]["heel"] == pytest.approx(0.0, abs=1e-6)


def test_stability_equals_the_cli(stab, stab_case, cli, tmp_path):
    run_cli(cli, "stability", stab_case, "-o", tmp_path)
    for table, name in (("gz", "_stability_gz.csv"), ("summary", "_stability.csv")):
        ref = read_csv(tmp_path / (stab_case.stem + name))
        t = stab[table]
        assert t.columns == list(ref), table
        for k in ref:
            if k in ("condition", "criterion"):
                assert list(t[k]) == ref[k], k
            else:  # "%.6g"; an empty cell is NaN
                np.testing.assert_allclose(t[k], numbers(ref[k]), rtol=5e-6, atol=1e-9, equal_nan=True,
                                           err_msg=f"{table}.{k}")


def test_stability_bad_input():
    with pytest.raises(fowtsim.InputError, match="has no hull"):
        fowtsim.stability(FIXED / "steady_8mps.yaml")


# --- sweep ----------------------------------------------------------------------------------------

def write_study(path, designs_cd=(1.0, 3.0), t_end=4.0, extra=None):
    """A small study of the twin hull (cases/sweeps/twin_hull_columns.yaml's parameter), written as
    JSON (a YAML file too)."""
    study = {
        "fowtsim_sweep": 1,
        "title": "twin hull column drag, from Python",
        "base": str(TWIN / "free_decay_heave.yaml"),
        "parameters": [{"name": "column_cd",
                        "set": [f"platform.hull.members.{i}.cd" for i in (2, 3, 4, 5)],
                        "values": list(designs_cd)}],
        "stages": {"linear": {},
                   "time_domain": {"t_end": t_end, "start": 1.0, "channels": ["PtfmHeave", "PtfmRoll"]}},
    }
    study.update(extra or {})
    path.write_text(json.dumps(study, indent=1))
    return path


def test_sweep_summary_is_the_cli_table_and_the_closed_form_period(tmp_path, cli):
    study = write_study(tmp_path / "study.yaml")
    lines = []
    r = fowtsim.sweep(study, threads=2, output=tmp_path / "py", progress=lines.append)
    assert r.complete and r.computed == 4 and r.reused == 0 and r.failed == 0
    assert any("2 designs (linear + time domain)" in s for s in lines), lines
    s = r.summary
    assert s.n_rows == 4 and list(s["design"]) == [1, 1, 2, 2]
    assert list(s["stage"]) == ["linear", "time_domain"] * 2 and list(s["status"]) == ["ok"] * 4
    np.testing.assert_array_equal(s["column_cd"], [1.0, 1.0, 3.0, 3.0])
    # T3 = 2 pi sqrt((m + A33) / (rho g A_wp)), A33 = 2 x 104 x rho x 1.54 x 13 x 9.7 (pontoon heave
    # added mass, twin_hull/free_decay_heave.yaml): 20.74 s; the linear stage's undamped mode.
    a33 = 2 * 104 * RHO * 1.54 * 13 * 9.7
    t3 = 2 * math.pi * math.sqrt((MASS + a33) / (RHO * 9.80665 * A_WP))
    lin = r.stage("linear")
    np.testing.assert_allclose(lin["period_heave_s"], t3, rtol=5e-9)  # the 9 digits of the stage files
    assert np.all(np.isnan(lin["PtfmHeave_mean_m"]))  # a time-domain metric: empty on linear rows
    assert np.all(np.isfinite(r.stage("time_domain")["PtfmHeave_std_m"]))
    # the CLI on the same study into another folder writes the same table
    run_cli(cli, "sweep", study, "-o", tmp_path / "cli", "--threads", "1")
    ref = read_csv(tmp_path / "cli" / "summary.csv")
    assert s.columns == list(ref)
    for k in ref:
        if k in ("stage", "status"):
            assert list(s[k]) == ref[k], k
        else:  # "%.9g"
            np.testing.assert_allclose(s[k], numbers(ref[k]), rtol=1e-8, equal_nan=True, err_msg=k)
    # the same call again reuses every design's files (the study is resumable)
    again = fowtsim.sweep(study, threads=1, output=tmp_path / "py")
    assert again.computed == 0 and again.reused == 4
    df_columns = list(again.summary)
    assert df_columns == s.columns


def test_sweep_a_failing_design_is_a_row(tmp_path):
    # a negative drag coefficient: the design's case is refused; its rows say why, the study goes on
    r = fowtsim.sweep(write_study(tmp_path / "s.yaml", designs_cd=(2.0, -1.0)), threads=1, output=tmp_path / "o")
    assert r.complete and r.failed == 1
    st = list(r.summary["status"])
    assert st[:2] == ["ok", "ok"] and st[2].startswith("failed: ") and "cd" in st[2]
    assert st[3] == "skipped: the linear stage failed"


def test_sweep_bad_input(tmp_path):
    bad = write_study(tmp_path / "bad.yaml", extra={"stagez": {}})
    with pytest.raises(fowtsim.InputError, match=r"bad\.yaml.*stagez"):
        fowtsim.sweep(bad, output=tmp_path / "o")
    with pytest.raises(fowtsim.InputError, match="threads"):
        fowtsim.sweep(write_study(tmp_path / "s.yaml"), threads=0)
    with pytest.raises(fowtsim.InputError, match="cannot open the study file"):
        fowtsim.sweep(tmp_path / "missing.yaml")


def test_sweep_takes_the_folders_lock(tmp_path):
    # the lock of `fowtsim sweep` (apps/sweep_lock.hpp, docs/sweep.md "Locks"): a live process's
    # OUTPUT/sweep.lock (this one's PID, this host) refuses a second sweep on the folder, naming it
    import os
    import socket
    out = tmp_path / "o"
    out.mkdir()
    (out / "sweep.lock").write_text(f"pid {os.getpid()}\nhost {socket.gethostname()}\nshare all\n")
    with pytest.raises(fowtsim.InputError, match=r"being written by another sweep: lock .*sweep\.lock \(PID " + str(os.getpid())):
        fowtsim.sweep(write_study(tmp_path / "s.yaml"), threads=1, output=out)
    (out / "sweep.lock").unlink()
    r = fowtsim.sweep(write_study(tmp_path / "s.yaml"), threads=1, output=out)
    assert r.complete and not (out / "sweep.lock").exists()  # removed at the end

def test_table_to_pandas():
    t = fowtsim.Table({"a": np.arange(3.0), "b": np.array(["x", "y", "z"])})
    assert t.rows(b="y")["a"].tolist() == [1.0]
    try:
        import pandas  # noqa: F401
    except ImportError:
        with pytest.raises(ImportError, match="python3-pandas"):
            t.to_pandas()
    else:
        assert list(t.to_pandas().columns) == ["a", "b"]
