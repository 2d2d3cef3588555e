"""Model.to_dict / Model.from_dict: a case as Python data with the YAML file's keys, round trips that
give the same run bit for bit, and bad data raising InputError with the key path."""
import math

import numpy as np
import pytest

import fowtsim
from conftest import DEMO, SOURCE

OC4_PITCH = SOURCE / "cases" / "oc4" / "free_decay_pitch.yaml"


def same_run(a, b, t_end=2):
    ra, rb = fowtsim.run(a, t_end=t_end), fowtsim.run(b, t_end=t_end)
    assert ra.names == rb.names
    for k in ra.names:
        np.testing.assert_array_equal(ra[k], rb[k], err_msg=k)


def test_to_dict_has_the_files_keys_and_the_overrides():
    m = fowtsim.load(DEMO).set("environment.waves.0.hs", 4.0)
    d = m.to_dict()
    assert d["fowtsim"] == 1
    assert d["environment"]["waves"][0] == {"type": "jonswap", "hs": 4.0, "tp": 10.0, "direction_deg": 0,
                                            "cutoff_hz": [0.03, 0.35]}  # cases/oc4_5mw/rated_jonswap.yaml, Hs set
    assert d["platform"] == "../oc4/oc4_platform.yaml"  # a section in its own file stays its name
    assert isinstance(d["simulation"]["dt"], float) and isinstance(d["environment"]["water_depth"], int)


def test_from_dict_of_to_dict_is_the_same_model():
    m = fowtsim.load(DEMO).set("environment.waves.0.hs", 4.0)
    same_run(m, fowtsim.Model.from_dict(m.to_dict(), base_dir=m.folder))


def test_a_dict_edited_in_python_equals_the_same_set():
    # The platform section (oc4_platform.yaml, in the case's folder) is read into the tree by an
    # override reaching into it; the dict is then edited as a user would.
    base = fowtsim.load(OC4_PITCH).set("platform.hull.members.0.cd", 0.56)
    d = base.to_dict()
    assert isinstance(d["platform"], dict)
    d["platform"]["hull"]["members"][1]["cd"] = 0.8
    d["simulation"]["t_end"] = 3
    edited = fowtsim.Model.from_dict(d, base_dir=base.folder)
    ref = fowtsim.load(OC4_PITCH, set={"platform.hull.members.0.cd": 0.56, "platform.hull.members.1.cd": 0.8,
                                       "simulation.t_end": 3})
    same_run(edited, ref, t_end=3)
    assert edited.set("simulation.dt", 0.05).dt == 0.05  # set() works on a dict model too


def test_bad_data_raises_input_error_with_the_key_path():
    d = fowtsim.load(OC4_PITCH).to_dict()
    d["simulation"]["dtt"] = 0.1
    with pytest.raises(fowtsim.InputError, match=r"simulation\.dtt.*did you mean 'dt'"):
        fowtsim.Model.from_dict(d, base_dir=SOURCE / "cases" / "oc4")
    d = fowtsim.load(OC4_PITCH).to_dict()
    d["simulation"]["dt"] = math.nan
    with pytest.raises(fowtsim.InputError, match=r"simulation\.dt"):
        fowtsim.Model.from_dict(d, base_dir=SOURCE / "cases" / "oc4")
    with pytest.raises(fowtsim.InputError, match="expected a dict"):
        fowtsim.Model.from_dict([1, 2])
    with pytest.raises(fowtsim.InputError, match="cannot be written as a case value"):
        fowtsim.Model.from_dict({"fowtsim": 1, "title": object()})
    # An override into a section file outside the case's folder cannot be one tree.
    m = fowtsim.load(DEMO).set("platform.hull.members.0.cd", 0.6)
    with pytest.raises(fowtsim.InputError, match="outside the case's folder"):
        m.to_dict()
