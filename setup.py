"""`pip install .` of the Python module fowtsim (docs/python.md, "Installing with pip").

setuptools (Debian's python3-setuptools) drives the project's own CMake build: the extension
fowtsim._core is the CMake target fowtsim_python (python/CMakeLists.txt), built for the interpreter
running pip, and python/fowtsim/*.py go beside it. Nothing is downloaded: with Debian's packages,

    python3 -m venv --system-site-packages ~/fowt-venv        # numpy from python3-numpy
    ~/fowt-venv/bin/pip install --no-build-isolation .        # setuptools, wheel, pybind11 from Debian

Environment (all optional):
  FOWTSIM_CMAKE_BUILD_DIR  the CMake build folder to (re)use, e.g. `build` (an existing build is
                           only brought up to date, its configuration kept: it must be for the same
                           interpreter as pip's); default <FOWTSIM_BUILD_BASE>/cmake
  FOWTSIM_PREBUILT         a CMake build folder whose python/fowtsim/_core*.so is taken as it is
                           (no CMake run; the packaging test does this)
  FOWTSIM_BUILD_BASE       where setuptools and CMake put their files; default build-pip/ here
  FOWTSIM_BUILD_JOBS       parallel jobs of the CMake build (default: the CPU count)
"""
import glob
import os
import re
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = os.path.dirname(os.path.abspath(__file__))


def version():
    """The project's version, from CMakeLists.txt's project() (FOWT_VERSION in the module)."""
    with open(os.path.join(HERE, "CMakeLists.txt"), encoding="utf-8") as f:
        m = re.search(r"project\(fowtsim VERSION ([0-9.]+)", f.read())
    if not m:
        raise RuntimeError("setup.py: no `project(fowtsim VERSION x.y.z` in CMakeLists.txt")
    return m.group(1)


BUILD_BASE = os.path.abspath(os.environ.get("FOWTSIM_BUILD_BASE", os.path.join(HERE, "build-pip")))


def cached_python(folder):
    """The interpreter an existing CMake build folder builds the module for (None: a new folder)."""
    cache = os.path.join(folder, "CMakeCache.txt")
    if not os.path.exists(cache):
        return None
    with open(cache, encoding="utf-8", errors="replace") as f:
        for line in f:
            if line.startswith("Python3_EXECUTABLE:"):
                return line.split("=", 1)[1].strip()
    return ""


class CMakeBuild(build_ext):
    """Builds fowtsim._core with CMake (or takes a prebuilt one) instead of compiling sources."""

    def build_extension(self, ext):
        prebuilt = os.environ.get("FOWTSIM_PREBUILT")
        if prebuilt:
            folder = os.path.abspath(prebuilt)
        else:
            folder = os.path.abspath(os.environ.get("FOWTSIM_CMAKE_BUILD_DIR", os.path.join(BUILD_BASE, "cmake")))
            self.cmake(folder)
        found = sorted(glob.glob(os.path.join(folder, "python", "fowtsim", "_core*.so")))
        if not found:
            raise RuntimeError(f"setup.py: no python/fowtsim/_core*.so in {folder} (build the target fowtsim_python there, "
                               "or unset FOWTSIM_PREBUILT)")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(found[-1], target)

    def cmake(self, folder):
        if shutil.which("cmake") is None:
            raise RuntimeError("setup.py: the build needs cmake (Debian: cmake) and the packages of `make deps`")
        cached = cached_python(folder)
        if cached is None:  # a new folder: only what the module needs
            configure = ["cmake", "-S", HERE, "-B", folder, "-DCMAKE_BUILD_TYPE=Release", "-DFOWT_PYTHON=ON",
                         f"-DPython3_EXECUTABLE={sys.executable}", "-DFOWT_BUILD_TESTS=OFF", "-DFOWT_BUILD_BENCH=OFF"]
            if shutil.which("ninja"):
                configure += ["-G", "Ninja"]
            subprocess.check_call(configure)
        elif os.path.realpath(cached) != os.path.realpath(sys.executable):
            # an existing build folder keeps its interpreter (its tests run with it): not re-pointed here
            raise RuntimeError(f"setup.py: {folder} builds the module for {cached}, pip runs {sys.executable} "
                               f"({os.path.realpath(sys.executable)}): give another FOWTSIM_CMAKE_BUILD_DIR")
        jobs = os.environ.get("FOWTSIM_BUILD_JOBS", str(os.cpu_count() or 1))
        subprocess.check_call(["cmake", "--build", folder, "-j", jobs, "--target", "fowtsim_python"])


os.makedirs(BUILD_BASE, exist_ok=True)
setup(
    version=version(),
    packages=["fowtsim"],
    package_dir={"": "python"},
    ext_modules=[Extension("fowtsim._core", sources=[])],
    cmdclass={"build_ext": CMakeBuild},
    # setuptools' own folders away from the CMake build folders (build/ is the CLI's).
    options={"build": {"build_base": os.path.join(BUILD_BASE, "setuptools")},
             "egg_info": {"egg_base": BUILD_BASE}},
    zip_safe=False,
)
