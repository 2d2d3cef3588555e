"""fowtsim from Python: load a case, change it, run it, get numpy arrays back (docs/python.md).

    import fowtsim
    model = fowtsim.load("cases/oc4_5mw/rated_jonswap.yaml")
    model.set("simulation.t_end", 60)
    res = fowtsim.run(model)
    res.channels["PtfmPitch"]            # numpy float64 array, one value per output row
    res.units["PtfmPitch"], res.summary["wall_s"]

The C++ core does the work (fowtsim._core, pybind11): the same reader, models and integrators as
the `fowtsim` command line, so a run gives the numbers the CLI writes, without writing files.
Errors are fowtsim.InputError (bad case or value: file, line, key path) and fowtsim.NumericalError
(the integration failed), both fowtsim.Error, an Exception.
"""

import math
import numbers
import json

from . import _core
from ._core import Error, InputError, NumericalError

__version__ = _core.__version__
for _e in (Error, InputError, NumericalError):
    _e.__module__ = "fowtsim"  # shown as fowtsim.InputError in tracebacks
del _e
__all__ = ["Error", "InputError", "NumericalError", "Model", "Result", "Simulation", "Table", "load", "loads", "run",
           "read_out", "linear", "equilibrium", "curve", "aero_map", "stability", "sweep", "rainflow",
           "damage_equivalent_load", "__version__"]


def _yaml(value, nested=False):
    """A Python value as the YAML text of a `--set KEY=VALUE` override.

    A str at the top is YAML text itself, as on the command line ("{type: arkode}", "[1, 2]");
    inside a list or dict it is a string. NaN and infinities go as .nan / .inf: the case reader
    rejects them where a finite number is expected, naming the key.
    """
    if isinstance(value, str):
        return json.dumps(value) if nested else value
    if value is None:
        return "null"
    if isinstance(value, bool) or (type(value).__name__ == "bool_"):  # numpy.bool_ too
        return "true" if value else "false"
    if isinstance(value, numbers.Integral):
        return str(int(value))
    if isinstance(value, numbers.Real):
        x = float(value)
        if math.isnan(x):
            return ".nan"
        if math.isinf(x):
            return ".inf" if x > 0 else "-.inf"
        return repr(x)
    if isinstance(value, dict):
        return "{" + ", ".join(f"{json.dumps(str(k))}: {_yaml(v, True)}" for k, v in value.items()) + "}"
    if hasattr(value, "tolist") and not isinstance(value, (bytes, bytearray)):  # numpy arrays
        return _yaml(value.tolist(), nested)
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_yaml(v, True) for v in value) + "]"
    raise TypeError(f"{type(value).__name__} cannot be written as a case value (give a number, bool, str, "
                    "list or dict)")


def _override(key, value):
    if not isinstance(key, str) or not key or "=" in key or key != key.strip():
        raise InputError(f"set: {key!r} is not a key path (e.g. \"platform.hull.members.3.cd\")")
    try:
        text = _yaml(value)
    except TypeError as e:
        raise InputError(f"set: {key}: {e}") from None
    return f"{key}={text}"


def _overrides(set):
    """`set=` of load/run: a list of "key.path=VALUE" strings (as --set), or a dict key -> value."""
    if set is None:
        return []
    if isinstance(set, str):
        set = [set]
    if isinstance(set, dict):
        return [_override(k, v) for k, v in set.items()]
    out = []
    for s in set:
        if isinstance(s, (tuple, list)) and len(s) == 2:
            out.append(_override(s[0], s[1]))
        elif isinstance(s, str) and "=" in s:
            out.append(s)
        else:
            raise InputError(f"set: {s!r}: expected \"key.path=VALUE\"")
    return out


class Model:
    """A case: its validated definition (C++ SystemDefinition) and where it came from.

    Made by fowtsim.load(path) or fowtsim.loads(text). set() applies an override as `--set` does
    (the case is re-read with all of them, so every check of the reader applies); a rejected value
    leaves the model as it was.
    """

    def __init__(self, case, path=None, text=None, name=None, overrides=()):
        self._case = case
        self._path = path
        self._text = text
        self._name = name
        self._overrides = list(overrides)

    def _reload(self, overrides):
        if self._text is not None:
            return _core.load_text(self._text, self._name, overrides)
        return _core.load_path(self._path, overrides)

    def set(self, key, value):
        """Sets `key` (a --set key path: "simulation.t_end", "platform.hull.members.3.cd",
        "environment.waves.0.hs") to `value`; returns the model. Raises InputError (the message names
        the key path) for an unknown key, a value of the wrong type or out of range, NaN."""
        ov = self._overrides + [_override(key, value)]
        self._case = self._reload(ov)
        self._overrides = ov
        return self

    @classmethod
    def from_dict(cls, d, base_dir=None, name="dict"):
        """A model from Python data with the keys of the YAML case file (docs/case_format.md):
        {"fowtsim": 1, "environment": {...}, "platform": {...}, ...}. Files it names (sections,
        airfoils, WAMIT data ...) are found relative to `base_dir` (default: the current folder);
        `name` stands for the file in messages. Raises InputError as load() does."""
        if not isinstance(d, dict):
            raise InputError(f"from_dict: expected a dict of the case's sections, got {type(d).__name__}")
        import os
        try:
            text = _yaml(d)
        except TypeError as e:
            raise InputError(f"from_dict: {e}") from None
        where = os.path.join(str(base_dir) if base_dir is not None else os.getcwd(), f"<{name}>")
        return cls(_core.load_text(text, where, []), text=text, name=where)

    def to_dict(self):
        """The case as Python data, as written, with the overrides applied: the keys of the YAML
        file, values as YAML reads them (numbers, bools, None, str, lists, dicts). A section kept in
        its own file stays its file name unless an override reaches into it (then it is read in;
        such a file must be in the case's folder). Model.from_dict(m.to_dict(), base_dir=<the case's
        folder>) is the same model."""
        if self._text is not None:
            text, name = self._text, self._name
        else:
            with open(self._path, encoding="utf-8") as f:
                text = f.read()
            name = self._path
        return _core.case_tree(text, name, self._overrides)

    @property
    def folder(self):
        """The folder the case's relative file names are read from."""
        import os
        return os.path.dirname(os.path.abspath(self._path if self._path is not None else self._name))

    def copy(self):
        """An independent model with the same case and overrides."""
        return Model(self._case, self._path, self._text, self._name, self._overrides)

    @property
    def path(self):
        """The case file (None for a model from text)."""
        return self._path

    @property
    def overrides(self):
        """The overrides applied so far, as --set strings."""
        return list(self._overrides)

    @property
    def title(self):
        return self._case.title

    @property
    def t_end(self):
        return self._case.t_end

    @property
    def dt(self):
        return self._case.dt

    @property
    def content_hash(self):
        """FNV-1a 64 of the case file's bytes, as in the .out's title."""
        return self._case.content_hash

    def __repr__(self):
        src = self._path if self._path is not None else self._name
        return f"fowtsim.Model({src!r}, overrides={self._overrides!r})"


def load(path, set=None):
    """Reads and validates a case file (YAML, docs/case_format.md) -> Model. `set`: overrides, a list
    of "key.path=VALUE" strings as the CLI's --set, or a dict {key path: value}."""
    path = str(path)
    ov = _overrides(set)
    return Model(_core.load_path(path, ov), path=path, overrides=ov)


def loads(text, name="<text>", set=None):
    """A case from YAML text -> Model; `name` stands for the file in messages. Files the case names
    are found relative to the current directory."""
    ov = _overrides(set)
    return Model(_core.load_text(text, name, ov), text=text, name=name, overrides=ov)


class Result:
    """A time series: `channels` (dict name -> numpy float64 array, in output order), `units`
    (dict name -> unit), `summary` (dict: steps, wall_s, speed ...; empty for a file read), `title`
    (the title lines of a .out)."""

    def __init__(self, names, units, columns, summary=None, title=None):
        self.channels = dict(zip(names, columns))
        self.units = dict(zip(names, units))
        self.summary = dict(summary or {})
        self.title = list(title or [])

    @property
    def names(self):
        return list(self.channels)

    @property
    def time(self):
        return self.channels[self.names[0]]

    def __getitem__(self, name):
        return self.channels[name]

    def __contains__(self, name):
        return name in self.channels

    def __len__(self):
        return len(self.time) if self.channels else 0

    def to_pandas(self):
        """A pandas DataFrame of the channels (the units in df.attrs["units"]); needs pandas."""
        try:
            import pandas
        except ImportError as e:
            raise ImportError("Result.to_pandas needs pandas (Debian: python3-pandas)") from e
        df = pandas.DataFrame(self.channels)
        df.attrs["units"] = dict(self.units)
        return df

    def __repr__(self):
        return f"fowtsim.Result({len(self.channels)} channels x {len(self)} rows)"


def _model(model):
    return model if isinstance(model, Model) else load(model)


def run(model, t_end=None, dt=None, channels=None, threads=None, progress=None):
    """Runs the time-domain simulation of `model` (a Model or a case path) -> Result; no file written.

    t_end, dt [s] and channels (a list of channel names) replace the case's for this run (as
    --set simulation.t_end=..., simulation.dt=..., outputs.channels=[...]). threads: for the setup of
    the wave kinematics (default: OMP_NUM_THREADS, else every core; the result does not depend on
    it). progress: called with the fraction done. The GIL is released while the run goes, so
    Python threads can run several models at once.
    """
    m = _model(model)
    extra = []
    if t_end is not None:
        extra.append(_override("simulation.t_end", t_end))
    if dt is not None:
        extra.append(_override("simulation.dt", dt))
    if channels is not None:
        if isinstance(channels, str):
            channels = [channels]
        extra.append(_override("outputs.channels", list(channels)))
    case = m._reload(m._overrides + extra) if extra else m._case
    names, units, cols, summary = _core.run(case, int(threads or 0), progress)
    return Result(names, units, cols, summary)


class Simulation:
    """A run step by step, for co-simulation and controllers written in Python (docs/python.md).

        sim = fowtsim.Simulation(model)          # built; the case's controller in charge
        while sim.step():                         # one step of the case's dt; False once t_end is reached
            w = sim.value("RotSpeed")             # any output channel at the state reached
            sim.set_pitch(my_pitch(w))            # demands from Python from now on (rad; 1 or 3 values)
        res = sim.finish()                        # the rows of the run as a Result (record=True)

    The run is the same as fowtsim.run's until a demand is overridden: set_torque(Nm) and
    set_pitch(rad) hold in place of the controller's demands (it keeps being sampled) until set to
    None. q, v: the state (pose, tower modes, rotor azimuth; velocities); time, done.
    """

    def __init__(self, model, threads=None, record=True):
        m = _model(model)
        self._sim = _core.Simulation(m._case, int(threads or 0), bool(record))
        self._names = list(self._sim.names)

    def step(self, n=1):
        """Takes n steps of the case's dt (fewer if the run ends); True while it can go on."""
        return self._sim.step(int(n))

    def advance_to(self, t):
        """Steps to time t [s] (the first step time at or after it); True while the run can go on."""
        return self._sim.advance_to(float(t))

    @property
    def time(self):
        return self._sim.time

    @property
    def done(self):
        return self._sim.done

    @property
    def names(self):
        """The run's output channels (outputs.channels)."""
        return list(self._names)

    @property
    def units(self):
        return dict(zip(self._names, self._sim.units))

    def values(self):
        """The output channels at the state reached -> dict name -> float."""
        return dict(zip(self._names, self._sim.values().tolist()))

    def value(self, name):
        """One output channel at the state reached (InputError if it is not among names)."""
        return self._sim.value(str(name))

    @property
    def q(self):
        """Position state: surge sway heave [m], the orientation quaternion (4), tower modes, azimuth [rad]."""
        return self._sim.q

    @property
    def v(self):
        """Velocity state: surge..heave rates [m/s], body angular velocity [rad/s], tower modes, rotor speed [rad/s]."""
        return self._sim.v

    def set_torque(self, torque):
        """Holds the generator torque demand [N m] (None: back to the controller's)."""
        self._sim.set_torque(None if torque is None else float(torque))

    def set_pitch(self, pitch):
        """Holds the blade pitch demand [rad]: one collective value or three (None: the controller's)."""
        if pitch is None:
            self._sim.set_pitch(None)
        elif isinstance(pitch, numbers.Real):
            self._sim.set_pitch([float(pitch)])
        else:
            self._sim.set_pitch([float(p) for p in pitch])

    def finish(self):
        """Ends the run (the controller's last call) -> Result of the rows so far (empty with record=False)."""
        names, units, cols, summary = self._sim.finish()
        if not cols:
            return Result([], [], [], summary)
        return Result(names, units, cols, summary)

    def __repr__(self):
        return f"fowtsim.Simulation(t = {self.time} s{', done' if self.done else ''})"


def read_out(path):
    """Reads an OpenFAST text .out or binary .outb (fowtsim's or OpenFAST's) -> Result (summary empty)."""
    names, units, cols, title = _core.read_out(str(path))
    return Result(names, units, cols, title=title)


def linear(model):
    """`fowtsim linear` without files: the static equilibrium, the linear model and its modes and
    RAOs on the case's frequencies and headings (its `linear:` section). Returns a dict:

      dof_names            retained DOFs (surge ... yaw, then tower modes)
      equilibrium          {surge, sway, heave [m], roll, pitch, yaw [rad]}
      operating_point      {rotor_speed_rads, pitch_rad} or None
      M, B, K              (n, n) arrays, SI (kg, N s/m, N/m; rotations in rad); B_aero, K_aero, B_drag
      modes                {frequency_hz, period_s, damped_period_s, damping_ratio (arrays),
                            dominant (DOF names), shape (complex, modes x n)}
      omega_rads, frequency_hz, period_s, headings_rad, headings_deg    (arrays)
      rao                  complex (headings, frequencies, n): response per unit wave amplitude,
                           m/m and rad/m, phase = lead over the elevation at the origin
      rotational           per DOF, whether it is a rotation (rad)
      drag_linearisation   {iterations, converged, change}
    """
    import numpy as np
    r = _core.linear(_model(model)._case)
    r["frequency_hz"] = r["omega_rads"] / (2.0 * np.pi)
    r["period_s"] = 2.0 * np.pi / r["omega_rads"]
    r["headings_deg"] = np.degrees(r["headings_rad"])
    return r


def rainflow(x):
    """Rainflow cycles of the series x (ASTM E1049-85 5.4.4, half cycles counted 0.5; the same count as
    `fowtsim fatigue`) -> (ranges, means, counts), three numpy arrays in the order the cycles close."""
    return _core.rainflow(x)


def damage_equivalent_load(x, m, n_eq=None, duration=None, f_eq=1.0):
    """The damage-equivalent load of the series x for Wöhler exponent m: (sum n S^m / n_eq)^(1/m).
    n_eq: the equivalent cycles; or give the series' duration [s] for MLife's n_eq = f_eq duration."""
    if n_eq is None:
        if duration is None:
            raise InputError("damage_equivalent_load: give n_eq, or the series' duration [s] (n_eq = f_eq duration)")
        n_eq = float(f_eq) * float(duration)
    return _core.damage_equivalent_load(x, float(m), float(n_eq))


class Table(dict):
    """A table as a dict of columns: name -> numpy array (float64, or str for text columns), in the
    order and with the names (units in the name) of the CSV file the CLI writes for it."""

    @property
    def columns(self):
        return list(self)

    @property
    def n_rows(self):
        return len(next(iter(self.values()))) if self else 0

    def rows(self, **where):
        """The rows where every given column equals the given value -> Table (e.g. rows(stage="linear"))."""
        import numpy as np
        keep = np.ones(self.n_rows, dtype=bool)
        for k, v in where.items():
            if k not in self:
                raise KeyError(f"no column {k!r} (columns: {', '.join(self)})")
            keep &= self[k] == v
        return Table({k: c[keep] for k, c in self.items()})

    def to_pandas(self):
        """A pandas DataFrame of the columns; needs pandas."""
        try:
            import pandas
        except ImportError as e:
            raise ImportError("Table.to_pandas needs pandas (Debian: python3-pandas)") from e
        return pandas.DataFrame(dict(self))

    def __repr__(self):
        return f"fowtsim.Table({len(self)} columns x {self.n_rows} rows: {', '.join(list(self)[:6])}" + \
            (", ...)" if len(self) > 6 else ")")


def _table(d):
    import numpy as np
    return Table({k: (v if isinstance(v, np.ndarray) else np.array(v, dtype=str)) for k, v in d.items()})


def _floats(what, values, allow_scalar=True):
    """A sequence of finite numbers from Python data, or InputError naming `what`."""
    if allow_scalar and isinstance(values, numbers.Real) and not isinstance(values, bool):
        values = [values]
    if isinstance(values, (str, bytes)) or not hasattr(values, "__iter__"):
        raise InputError(f"{what}: expected a list of numbers, got {type(values).__name__} {values!r}")
    out = []
    for v in values:
        if isinstance(v, bool) or not isinstance(v, numbers.Real):
            raise InputError(f"{what}: expected numbers, got {type(v).__name__} {v!r}")
        x = float(v)
        if not math.isfinite(x):
            raise InputError(f"{what}: expected finite numbers, got {x}")
        out.append(x)
    return out


def equilibrium(model):
    """The static equilibrium in calm water with the mean wind and current (what `fowtsim linear`
    linearises about; the case's initial offsets and waves are left out) -> dict:

      pose              {surge, sway, heave [m], roll, pitch, yaw [rad]} of the platform reference point
      q, v              the state (as Simulation.q / .v)
      operating_point   {rotor_speed_rads, pitch_rad, gen_torque_Nm, thrust_N} or None (no rotor)
      channels, units   the case's output channels at the equilibrium (outputs.channels; OpenFAST units)

    Raises NumericalError when no equilibrium is found."""
    return _core.equilibrium(_model(model)._case)


def curve(model, winds=None):
    """`fowtsim curve` without files: the steady operating point of the case's rotor and baseline
    controller at each hub-height wind speed [m/s] (default 3, 4, ... 25) -> Table with the columns of
    <case>_curve.csv: wind_m/s, RotSpeed_rpm, BldPitch_deg, GenPwr_kW, RotPwr_kW, RotThrust_kN,
    RotTorq_kNm, GenTq_kNm, RtAeroCp_-, RtAeroCt_-, region3 (1.0 above rated)."""
    w = list(range(3, 26)) if winds is None else winds
    return _table(_core.curve(_model(model)._case, _floats("curve: winds [m/s]", w)))


def aero_map(model, rpm, tsr=None, pitch_deg=None):
    """`fowtsim curve --map` without files: Cp and Ct of the rotor at a fixed speed `rpm` over the
    tip-speed ratios `tsr` (default 2 to 16 by 0.5) and pitch angles `pitch_deg` (default -2 to 30 by
    2) -> Table with the columns of <case>_aeromap.csv (tsr_-, pitch_deg, wind_m/s, Cp_-, Ct_-,
    RotPwr_kW, RotThrust_kN)."""
    t = [2.0 + 0.5 * i for i in range(29)] if tsr is None else tsr
    p = [-2.0 + 2.0 * i for i in range(17)] if pitch_deg is None else pitch_deg
    r = _floats("curve: rpm", rpm)
    if len(r) != 1:
        raise InputError("curve: rpm: one rotor speed [rpm]")
    return _table(_core.aero_map(_model(model)._case, r[0], _floats("curve: tsr", t), _floats("curve: pitch_deg", p)))


def stability(model):
    """`fowtsim stability` without files: intact and damaged static stability -> dict:

      gz                 Table, the columns of <case>_stability_gz.csv (condition, axis_deg, heel_deg,
                         gz_m, righting_moment_MNm, heeling_moment_MNm, heave_m, trim_deg,
                         downflooding_freeboard_m)
      summary            Table, the columns of <case>_stability.csv (condition, axis_deg,
                         displacement_t, gm_m, ..., area_ratio, criterion); NaN where the CSV is empty
      equilibrium        {condition: {surge ... yaw, heel [m, rad]} or None (no equilibrium)}
      equilibrium_error  {condition: why} for those without one
      has_windage        whether the platform has `windage` (a wind heeling moment)"""
    r = _core.stability(_model(model)._case)
    r["gz"] = _table(r["gz"])
    r["summary"] = _table(r["summary"])
    return r


class SweepResult:
    """fowtsim.sweep's result: `summary` (Table: design, stage, status, the parameters, the metrics; the
    rows and columns of OUTPUT/summary.csv, NaN where it is empty), `parameters` (their names),
    `output_dir`, `files` (written), `computed`, `reused` (design stages), `failed` (rows failed),
    `threads`, `wall_s`, `complete` (False: other MPI ranks still run designs)."""

    def __init__(self, d):
        import numpy as np
        s = _table(d.pop("summary"))
        if "design" in s:
            s["design"] = s["design"].astype(np.int64)
        self.summary = s
        self.__dict__.update(d)

    def stage(self, name):
        """The summary's rows of one stage ("linear", "time_domain") -> Table."""
        return self.summary.rows(stage=name)

    def to_pandas(self):
        return self.summary.to_pandas()

    def __repr__(self):
        return f"fowtsim.SweepResult({self.summary.n_rows} rows, {self.computed} computed, {self.reused} reused, " \
               f"{self.failed} failed -> {self.output_dir})"


def sweep(study, threads=None, output=None, hdf5=False, progress=None):
    """`fowtsim sweep STUDY.yaml` (docs/sweep.md): every design through the study's stages, `threads`
    designs at once (default: the study's `threads:`, else OMP_NUM_THREADS or every core). As the
    CLI, each stage's result is a file in OUTPUT/designs/ (so a repeated call reuses them) and
    OUTPUT/summary.csv is written; OUTPUT is `output` or the study's `output:`. `progress`: called
    with each of the CLI's progress lines (e.g. print). -> SweepResult (its .summary a Table)."""
    if threads is not None and (isinstance(threads, bool) or not isinstance(threads, numbers.Integral) or threads < 1):
        raise InputError(f"sweep: threads: expected a whole number >= 1, got {threads!r}")
    return SweepResult(_core.sweep(str(study), "" if output is None else str(output), int(threads or 0), bool(hdf5),
                                   progress))
