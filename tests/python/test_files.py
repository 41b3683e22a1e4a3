"""Bases read from files written by LAMMPS, LIGGGHTS, MercuryDPM and Yade
(tests/data/bases, several vertical axes) through the module and through
the program: the same R_a; the writers read back; errors as the program's."""
import os
import subprocess

import numpy as np
import pytest

import base_roughness as br
from conftest import program, run_json

FIXTURES = os.path.join(os.path.dirname(__file__), "..", "data", "bases")

FILES = ["poured_x.dump", "poured_y.dump", "poured_z.dump", "poured_-z.dump", "poured_x.data", "poured_z.data",
         "poured_-z.data", "poured_z.dump.gz", "poured_z_scaled.dump", "liggghts_poured_z.dump",
         "mercury_poured.data", "poured_reference.csv"]


@pytest.mark.parametrize("name", FILES)
def test_file_read_equals_the_program(name):
    path = os.path.join(FIXTURES, name)
    cli = run_json(3, "roughness", "--base", path, "--phi", "1")
    base = br.read_base(path)
    r = base.roughness(1.0)
    assert r.Ra == pytest.approx(cli["Ra"], rel=1e-12)
    assert base.source["vertical"] == cli["source"]["vertical"]
    assert base.source["format"] == cli["source"]["format"]
    assert base.centres.shape == (cli["particles"], 3)


def test_lammps_orientations_agree_with_each_other():
    ra = {name: br.read_base(os.path.join(FIXTURES, name)).roughness(1.0).Ra
          for name in ("poured_reference.csv", "poured_x.dump", "poured_y.dump", "poured_z.dump", "poured_-z.dump")}
    ref = ra.pop("poured_reference.csv")
    for name, value in ra.items():
        assert value == pytest.approx(ref, rel=1e-9), name


def test_reading_options_are_the_programs():
    path = os.path.join(FIXTURES, "poured_with_flow_z.dump")
    cli = run_json(3, "roughness", "--base", path, "--phi", "1", "--types", "1", "--vertical", "z")
    base = br.read_base(path, types=[1], vertical="z")
    assert base.source["selection"] == cli["source"]["selection"]
    assert base.roughness(1.0).Ra == pytest.approx(cli["Ra"], rel=1e-12)


@pytest.mark.parametrize("name", ["liggghts_poured_z.vtk", "yade_poured.txt"])
def test_a_file_without_a_box_needs_one(name):
    path = os.path.join(FIXTURES, name)
    base = br.read_base(path)
    assert base.box is None
    with pytest.raises(ValueError, match="no periodic box"):
        base.roughness(1.0)
    cli = run_json(3, "roughness", "--base", path, "--phi", "1", "--box-x", "0.04", "--box-z", "0.04")
    assert base.roughness(1.0, box=(0.04, 0.04)).Ra == pytest.approx(cli["Ra"], rel=1e-12)


def program_error(*args):
    out = subprocess.run([program(3), *args], capture_output=True, text=True)
    assert out.returncode == 2
    return out.stderr.strip().split(": error: ", 1)[1]


def test_errors_carry_the_programs_message():
    path = os.path.join(FIXTURES, "poured_with_flow_z.dump")
    message = program_error("roughness", "--base", path, "--phi", "1", "--types", "5")
    with pytest.raises(ValueError) as e:
        br.read_base(path, types=[5])
    assert str(e.value) == message
    message = program_error("base", "--type", "layer", "--eta", "-1")
    with pytest.raises(ValueError) as e:
        br.generate_base("layer", 1.0, eta=-1)
    assert str(e.value) == message
    with pytest.raises(ValueError, match="unrecognised option|unknown option"):
        br.read_base(path, colour="red")
    with pytest.raises(ValueError, match="--type|type"):
        br.generate_base("pyramid", 1.0)
    with pytest.raises(OSError, match="no_such_file"):
        br.read_base(os.path.join(FIXTURES, "no_such_file.csv"))


@pytest.mark.parametrize("suffix", [".csv", ".data", ".vtp"])
def test_written_bases_read_back(suffix, tmp_path):
    base = br.generate_base("layer", 1.0, eta=0.4, base_seed=4)
    path = str(tmp_path / ("base" + suffix))
    base.write(path, phi=1.0 if suffix == ".vtp" else None)
    back = br.read_base(path)
    assert back.centres.shape == base.centres.shape
    order = np.lexsort(back.centres.T)
    assert np.allclose(back.centres[order], base.centres[np.lexsort(base.centres.T)], atol=1e-12)
    assert back.roughness(1.0).Ra == pytest.approx(base.report["Ra"], rel=1e-9)
    assert sorted(os.listdir(tmp_path))[0].startswith("base")  # no temporary left


def test_write_vtp_needs_phi(tmp_path):
    base = br.generate_base("hex", 1.0)
    with pytest.raises(ValueError, match="give phi"):
        base.write(str(tmp_path / "b.vtp"))
    with pytest.raises(ValueError, match="must end in"):
        base.write(str(tmp_path / "b.txt"))
    assert os.listdir(tmp_path) == []
