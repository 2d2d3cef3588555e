"""`pip install .` (pyproject.toml, setup.py; docs/python.md "Installing with pip"): the packaging
metadata, and an install into a fresh venv with Debian's packages only (--system-site-packages,
--no-build-isolation, --no-index: nothing downloaded) of this build's extension (FOWTSIM_PREBUILT,
so the test compiles nothing), imported from outside the source tree."""
import os
import pathlib
import re
import subprocess
import sys

import pytest

import fowtsim
from conftest import SOURCE

try:
    import tomllib  # Python 3.11
except ImportError:  # pragma: no cover
    tomllib = None


def cmake_version():
    m = re.search(r"project\(fowtsim VERSION ([0-9.]+)", (SOURCE / "CMakeLists.txt").read_text())
    return m.group(1)


@pytest.mark.skipif(tomllib is None, reason="tomllib needs Python 3.11")
def test_metadata():
    meta = tomllib.loads((SOURCE / "pyproject.toml").read_text())
    # a backend Debian ships (python3-setuptools, python3-wheel): nothing to download
    assert meta["build-system"]["build-backend"] == "setuptools.build_meta"
    assert meta["project"]["name"] == "fowtsim" and "version" in meta["project"]["dynamic"]
    assert meta["project"]["dependencies"] == ["numpy"]
    assert (SOURCE / meta["project"]["readme"]).is_file()
    assert fowtsim.__version__ == cmake_version()  # FOWT_VERSION, the wheel's version (setup.py)


def build_dir():
    d = os.environ.get("FOWTSIM_BUILD_DIR")
    if not d:
        pytest.skip("FOWTSIM_BUILD_DIR (the CMake build folder) not set")
    return pathlib.Path(d)


def test_pip_install_into_a_venv_and_import(tmp_path):
    try:
        import ensurepip  # noqa: F401  (Debian: python3-venv)
        import setuptools  # noqa: F401
        import wheel  # noqa: F401
    except ImportError as e:
        pytest.skip(f"venv, setuptools and wheel needed: {e}")
    build = build_dir()
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], check=True)
    py = venv / "bin" / "python"
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PIP_INDEX_URL")}
    env.update(FOWTSIM_PREBUILT=str(build), FOWTSIM_BUILD_BASE=str(tmp_path / "pip-build"), PIP_NO_INPUT="1",
               PIP_DISABLE_PIP_VERSION_CHECK="1")
    before = set(p.relative_to(SOURCE) for p in (SOURCE / "python").rglob("*"))
    p = subprocess.run([str(py), "-m", "pip", "install", "--no-build-isolation", "--no-index", "--no-cache-dir", str(SOURCE)],
                       env=env, capture_output=True, text=True, cwd=tmp_path)
    assert p.returncode == 0, p.stdout + p.stderr
    # nothing left in the source tree (setuptools' folders go to FOWTSIM_BUILD_BASE)
    after = set(p.relative_to(SOURCE) for p in (SOURCE / "python").rglob("*"))
    assert not (after - before), sorted(after - before)
    assert not list(SOURCE.glob("*.egg-info"))
    code = ("import fowtsim, sys; print(fowtsim.__file__); print(fowtsim.__version__); "
            f"m = fowtsim.load({str(SOURCE / 'cases' / 'oc4' / 'free_decay_heave.yaml')!r}); "
            "r = fowtsim.run(m, t_end=0.5); print(len(r))")
    q = subprocess.run([str(py), "-c", code], env=env, capture_output=True, text=True, cwd=tmp_path)
    assert q.returncode == 0, q.stderr
    where, version, rows = q.stdout.split()
    assert pathlib.Path(where).resolve().is_relative_to(venv.resolve())  # the installed copy, not the build's
    assert version == cmake_version()
    assert int(rows) > 1
