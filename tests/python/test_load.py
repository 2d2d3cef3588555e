"""fowtsim.load / loads / Model.set: the case reader and --set from Python, errors as exceptions."""
import math

import pytest

import fowtsim
from conftest import DEMO, SOURCE


def test_exceptions_are_python_exceptions():
    assert issubclass(fowtsim.Error, Exception)
    assert issubclass(fowtsim.InputError, fowtsim.Error)
    assert issubclass(fowtsim.NumericalError, fowtsim.Error)
    assert not issubclass(fowtsim.InputError, fowtsim.NumericalError)


def test_load_reads_the_case():
    m = fowtsim.load(DEMO)
    assert m.path == str(DEMO)
    assert "OC4" in m.title
    assert m.t_end == 600 and m.dt == 0.025
    assert len(m.content_hash) == 16
    assert m.overrides == []


def test_load_with_overrides_as_list_or_dict():
    a = fowtsim.load(DEMO, set=["simulation.t_end=60", "simulation.dt=0.05"])
    assert (a.t_end, a.dt) == (60, 0.05)
    b = fowtsim.load(DEMO, set={"simulation.t_end": 60, "simulation.dt": 0.05})
    assert (b.t_end, b.dt) == (60, 0.05)
    assert a.overrides == b.overrides == ["simulation.t_end=60", "simulation.dt=0.05"]


def test_set_accumulates_and_chains():
    m = fowtsim.load(DEMO)
    assert m.set("simulation.t_end", 42.5) is m
    m.set("simulation.dt", 0.0125).set("platform.hull.members.3.cd", 0.8)
    assert (m.t_end, m.dt) == (42.5, 0.0125)
    assert m.overrides == ["simulation.t_end=42.5", "simulation.dt=0.0125", "platform.hull.members.3.cd=0.8"]
    # a str is YAML text, as on the command line; bools and lists are written as YAML
    m.set("simulation.integrator", "{type: hht, alpha: -0.1}")
    m.set("simulation.initial.equilibrium", False)
    m.set("outputs.channels", ["Time", "PtfmPitch"])
    assert m.overrides[-1] == 'outputs.channels=["Time", "PtfmPitch"]'


def test_copy_is_independent():
    m = fowtsim.load(DEMO)
    c = m.copy().set("simulation.t_end", 10)
    assert m.t_end == 600 and c.t_end == 10


@pytest.mark.parametrize(
    "key, value, expected",
    [
        ("simulation.dtx", 0.1, ["simulation.dtx", "unknown key", "did you mean 'dt'"]),
        ("platform.hull.members.3.cdd", 1.0, ["platform.hull.members[3].cdd", "unknown key"]),
        ("simulation.dt", "abc", ["simulation.dt", "expected a number", "abc"]),
        ("simulation.dt", [1, 2], ["simulation.dt"]),
        ("simulation.dt", math.nan, ["simulation.dt", "finite"]),
        ("environment.waves.0.hs", math.inf, ["environment.waves[0].hs", "finite"]),
        # A value set (as by --set) is blamed on the setting, not on a line of oc4_platform.yaml.
        ("platform.hull.members.3.cd", float("nan"), ["platform.hull.members[3].cd", "--set platform.hull.members.3.cd=", "finite"]),
        ("simulation.dt", -0.1, ["simulation.dt"]),
    ],
)
def test_bad_values_raise_input_error_naming_the_key(key, value, expected):
    m = fowtsim.load(DEMO)
    with pytest.raises(fowtsim.InputError) as e:
        m.set(key, value)
    msg = str(e.value)
    for s in expected:
        assert s in msg, msg
    # the rejected value left the model as it was
    assert m.overrides == [] and m.dt == 0.025


def test_bad_overrides_at_load_and_bad_python_values():
    with pytest.raises(fowtsim.InputError, match="simulation.t_endd"):
        fowtsim.load(DEMO, set=["simulation.t_endd=3"])
    with pytest.raises(fowtsim.InputError, match="key.path=VALUE"):
        fowtsim.load(DEMO, set=["simulation.t_end"])
    with pytest.raises(fowtsim.InputError, match="not a key path"):
        fowtsim.load(DEMO).set("simulation.t_end=3", 4)
    with pytest.raises(fowtsim.InputError, match="simulation.dt: object cannot be written"):
        fowtsim.load(DEMO).set("simulation.dt", object())


def test_missing_file_and_bad_yaml():
    with pytest.raises(fowtsim.InputError, match="no_such_case.yaml"):
        fowtsim.load(SOURCE / "no_such_case.yaml")
    with pytest.raises(fowtsim.InputError) as e:
        fowtsim.loads("fowtsim: 1\nsimulation: {dt: 0.1, t_end: 1, nope: 3}\n", name="inline.yaml")
    assert "inline.yaml:2" in str(e.value) and "simulation.nope" in str(e.value)
    with pytest.raises(fowtsim.InputError, match="broken.yaml"):
        fowtsim.loads("fowtsim: 1\nsimulation: {dt: [\n", name="broken.yaml")


def test_loads_and_set_on_text():
    text = (DEMO.read_text()
            .replace("../oc4/", str(DEMO.parent.parent / "oc4") + "/")
            .replace("../../turbines/", str(SOURCE / "turbines") + "/"))
    m = fowtsim.loads(text, name="demo_text.yaml")
    assert m.path is None and m.t_end == 600
    m.set("simulation.t_end", 3)
    assert m.t_end == 3


def test_numpy_and_container_values():
    import numpy as np
    m = fowtsim.load(DEMO)
    m.set("simulation.t_end", np.float64(12.5)).set("simulation.seed", np.int64(3))
    m.set("simulation.integrator", {"type": "hht", "alpha": np.float64(-0.1)})
    m.set("linear.headings_deg", np.array([0.0, 90.0]))
    assert m.t_end == 12.5
    assert m.overrides[-2:] == ['simulation.integrator={"type": "hht", "alpha": -0.1}', "linear.headings_deg=[0.0, 90.0]"]
    with pytest.raises(fowtsim.InputError, match="simulation.integrator.alpha"):
        m.set("simulation.integrator", {"type": "hht", "alpha": np.nan})
