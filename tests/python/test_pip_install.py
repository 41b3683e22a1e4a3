"""`pip install --no-build-isolation .` into a virtual environment made with
--system-site-packages (numpy, setuptools and wheel from Debian; no package
index reachable): the package builds through CMake, installs with its data,
and gives outside the trees what the build tree's module gives."""
import json
import os
import re
import subprocess
import warnings

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


@pytest.fixture(scope="module")
def venv(tmp_path_factory):
    env_dir = tmp_path_factory.mktemp("venv")
    subprocess.run(["/usr/bin/python3", "-m", "venv", "--system-site-packages", str(env_dir)], check=True)
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "DEM_DATA_DIR")}
    done = subprocess.run([str(env_dir / "bin" / "pip"), "install", "--no-build-isolation", "--no-index", ROOT],
                          env=env, capture_output=True, text=True, timeout=3000)
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-3000:]
    return env_dir, env


def test_the_installed_package_finds_its_data_and_gives_the_build_trees_numbers(venv, tmp_path):
    env_dir, env = venv
    probe = (
        "import json, base_roughness as br\n"
        "b = br.generate_base('poured', phi=1.0, hb=1.8, box_x=0.04, box_z=0.03, base_seed=3)\n"
        "r = b.roughness(1.0)\n"
        "print(json.dumps({'file': br.__file__, 'version': br.__version__, 'data': br.data_directory(),\n"
        "                  'thresholds': br.thresholds()['source'], 'Ra': r.Ra}))\n")
    out = subprocess.run([str(env_dir / "bin" / "python"), "-c", probe], cwd=tmp_path, env=env, check=True,
                         capture_output=True, text=True)
    got = json.loads(out.stdout.strip().splitlines()[-1])
    package = os.path.dirname(got["file"])
    assert package.startswith(str(env_dir)), got["file"]
    assert got["data"] == os.path.join(package, "data")
    assert got["thresholds"] == os.path.join(package, "data", "slip_thresholds.json")
    for kept in ("presets/3d", "examples", "slip_thresholds.json"):
        assert os.path.exists(os.path.join(package, "data", kept)), kept
    cmake_version = re.search(r"project\(\w+ VERSION ([0-9.]+)", open(os.path.join(ROOT, "CMakeLists.txt")).read())
    pyproject_version = re.search(r'^version = "([0-9.]+)"', open(os.path.join(ROOT, "pyproject.toml")).read(), re.M)
    assert got["version"] == cmake_version.group(1) == pyproject_version.group(1)
    # The same base from the build tree's module (PYTHONPATH of this test): the same R_a, to the last bit.
    import base_roughness as here
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", here.RoughnessWarning)  # this small base traps particles
        base = here.generate_base("poured", phi=1.0, hb=1.8, box_x=0.04, box_z=0.03, base_seed=3)
        assert base.roughness(1.0).Ra == got["Ra"]


def test_pip_uninstall_removes_it(venv, tmp_path):
    env_dir, env = venv
    subprocess.run([str(env_dir / "bin" / "pip"), "uninstall", "-y", "base-roughness"], env=env, check=True,
                   capture_output=True)
    gone = subprocess.run([str(env_dir / "bin" / "python"), "-c", "import base_roughness"], cwd=tmp_path, env=env,
                          capture_output=True, text=True)
    assert gone.returncode != 0 and "No module named 'base_roughness'" in gone.stderr
