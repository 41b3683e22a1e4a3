"""`pip install .`: the package base_roughness (python/base_roughness) with
its compiled module _core, built by the project's own CMake build (target
_core, tests and benchmarks off) in setuptools' build folder, and the data
the library reads (slip thresholds, Table I presets, protocols, example bases) inside
the package, where base_roughness/_location.py points it.

The version is the CMake project's (pyproject.toml repeats it; a test keeps
them equal)."""
import glob
import os
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext
from setuptools.command.build_py import build_py

ROOT = os.path.dirname(os.path.abspath(__file__))
DATA = ["slip_thresholds.json", "presets", "protocols", "examples"]


class CMakeBuild(build_ext):
    """Configures and builds the target _core with CMake, for this interpreter."""

    def build_extension(self, ext):
        build = os.path.join(os.path.abspath(self.build_temp), "cmake")
        configure = ["cmake", "-S", ROOT, "-B", build, "-DCMAKE_BUILD_TYPE=Release", "-DDEM_BUILD_TESTS=OFF",
                     "-DDEM_BUILD_BENCH=OFF", "-DPython3_EXECUTABLE=" + sys.executable]
        jobs = str(os.cpu_count() or 2)
        try:
            subprocess.run(configure, check=True)
            subprocess.run(["cmake", "--build", build, "--target", "_core", "-j", jobs], check=True)
        except FileNotFoundError:
            sys.exit("base_roughness: cmake not found: install the packages of scripts/setup.sh first")
        except subprocess.CalledProcessError as e:
            sys.exit("base_roughness: the CMake build failed (%s); the packages of scripts/setup.sh are needed" % e)
        built = glob.glob(os.path.join(build, "python", "base_roughness", "_core*.so"))
        if len(built) != 1:
            sys.exit("base_roughness: expected one _core module in %s, found %d" % (build, len(built)))
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(built[0], target)


class BuildPy(build_py):
    """The package's Python files, its data, and where it finds them."""

    def run(self):
        super().run()
        package = os.path.join(self.build_lib, "base_roughness")
        data = os.path.join(package, "data")
        shutil.rmtree(data, ignore_errors=True)
        os.makedirs(data)
        for name in DATA:
            source = os.path.join(ROOT, "data", name)
            if os.path.isdir(source):
                shutil.copytree(source, os.path.join(data, name))
            else:
                shutil.copyfile(source, os.path.join(data, name))
        with open(os.path.join(package, "_location.py"), "w") as f:
            f.write("# Written by setup.py: the data directory relative to this package.\nDATA_RELATIVE = \"data\"\n")


setup(
    package_dir={"": "python"},
    packages=["base_roughness"],
    package_data={"base_roughness": ["py.typed"]},
    ext_modules=[Extension("base_roughness._core", sources=[])],
    cmdclass={"build_ext": CMakeBuild, "build_py": BuildPy},
    options={"build": {"build_base": os.path.join("build", "pip")}, "egg_info": {"egg_base": os.path.join("build", "pip")}},
    zip_safe=False,
)
