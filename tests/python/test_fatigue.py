"""fowtsim.rainflow and fowtsim.damage_equivalent_load on numpy arrays: ASTM E1049-85's worked example,
the CLI's DELs of the same record, and errors."""
import numpy as np
import pytest

import fowtsim
from conftest import run_cli


def test_astm_e1049_worked_example():
    # ASTM E1049-85 (2017) Fig. 6 / Table 4: ranges 3, 4, 6, 8, 9 with 0.5, 1.5, 0.5, 1.0, 0.5 cycles.
    r, mean, n = fowtsim.rainflow([-2, 1, -3, 5, -1, 3, -4, 4, -2])
    table = {}
    for s, k in zip(r, n):
        table[s] = table.get(s, 0.0) + k
    assert table == {3.0: 0.5, 4.0: 1.5, 6.0: 0.5, 8.0: 1.0, 9.0: 0.5}
    assert mean[list(n).index(1.0)] == 1.0  # the closed cycle -1/3


def test_del_equals_the_cli_on_the_same_record(cli, tmp_path):
    rng = np.random.default_rng(3)
    t = np.arange(0, 600.0001, 0.05)
    x = np.cumsum(rng.normal(size=t.size))
    p = tmp_path / "walk.out"
    with open(p, "w") as f:
        f.write("walk\n\nTime\tX\n(s)\t(kN)\n")
        for a, b in zip(t, x):
            f.write(f"{a!r}\t{b!r}\n")
    run_cli(cli, "fatigue", p, "--m", "4", "-o", tmp_path / "d.csv")
    rows = [l for l in open(tmp_path / "d.csv") if not l.startswith("#")]
    cli_del = float(rows[1].split(",")[-1])
    assert fowtsim.damage_equivalent_load(x, 4, duration=600.0) == pytest.approx(cli_del, rel=1e-9)
    # Constant amplitude: 10 cycles of range 2 over n_eq = 10 -> DEL = 2 for any m.
    sine = np.cos(np.linspace(0, 20 * np.pi, 2001))
    assert fowtsim.damage_equivalent_load(sine, 10, n_eq=10) == pytest.approx(2.0, rel=1e-12)


def test_errors():
    with pytest.raises(fowtsim.InputError, match="not finite at index 1"):
        fowtsim.rainflow([0.0, np.nan, 1.0])
    with pytest.raises(fowtsim.InputError, match="1-D"):
        fowtsim.rainflow(np.zeros((2, 2)))
    with pytest.raises(fowtsim.InputError, match="give n_eq"):
        fowtsim.damage_equivalent_load([0, 1, 0], 3)
    with pytest.raises(fowtsim.InputError, match="Wöhler exponent"):
        fowtsim.damage_equivalent_load([0, 1, 0], 0, n_eq=1)
