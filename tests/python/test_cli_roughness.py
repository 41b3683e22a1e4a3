"""The programs' roughness, bounds and base commands on good and bad input:
exit codes, messages that name the file, line and option, JSON keys and
values, files written or not; the files of other codes (tests/data/bases);
nothing lost, nothing misleading. Each check its own test."""
import json
import math
import os
import re
import shutil
import subprocess

import pytest

from conftest import FIXTURES, described, expect_error, expect_json, expect_ok, expect_warning, program, run

GOOD_ROWS = "0.001,0.0025,0.0025,0.005\n0.006,0.0025,0.0025,0.005\n0.0035,0.0025,0.007,0.005\n"
ROUGHNESS_KEYS = ("convention", "dim", "phi", "Ra", "Rp", "class", "layers")
LAYER_KEYS = ("index", "particles", "voids", "Ra_mean", "Ra_std", "Ra_min", "Ra_max", "w", "eta")
BASE_KEYS = ("type", "method", "d", "phi", "box", "particles", "Hb", "Hb_over_d", "wall", "top", "eta", "psi6", "Ra",
             "Rp", "class", "roughness")


def write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


# --- Built-in examples --------------------------------------------------------

@pytest.mark.parametrize("dim", [2, 3])
def test_the_built_in_example_prints_its_roughness(dim):
    expect_ok(dim, "roughness", stdout="R_a")


@pytest.mark.parametrize("dim", [2, 3])
def test_the_json_report_has_its_keys(dim):
    j = expect_json(dim, "roughness", "--json")
    assert all(k in j for k in ROUGHNESS_KEYS), j.keys()
    assert j["dim"] == dim and len(j["layers"]) >= 2
    assert all(k in layer for layer in j["layers"] for k in LAYER_KEYS)
    assert all(math.isfinite(j[k]) for k in ("phi", "Ra", "Rp"))
    if dim == 3:
        assert j["convention"] == "geometric"


# --- A dense stream-wise hexagonal layer: R_a = 1/sqrt(3) (geometric), 1/4 (printed)

@pytest.mark.parametrize("convention,ra", [("geometric", 1 / math.sqrt(3)), ("printed", 0.25)])
def test_a_dense_hexagonal_layer(tmp_path, convention, ra):
    d, rows, per_row = 0.005, 6, 4
    gap = d * math.sqrt(3) / 2
    lines = ["x,y,z,d"] + ["%.17g,%.17g,%.17g,%.17g" % (r * gap, 0.0025, (k + (0.5 if r % 2 else 0.0)) * d, d)
                           for r in range(rows) for k in range(per_row)]
    f = write(tmp_path, "dense.csv", "\n".join(lines) + "\n")
    j = expect_json(3, "roughness", "--base", f, "--phi", 1, "--box-x", "%.17g" % (rows * gap), "--box-z",
                    "%.17g" % (per_row * d), "--convention", convention, "--json")
    layer = [lay for lay in j["layers"] if lay["index"] == 2]
    assert j["convention"] == convention and len(layer) == 1 and layer[0]["particles"] == 24
    assert abs(layer[0]["Ra_mean"] - ra) <= 1e-9, layer[0]


# --- Bad files: exit 2, the file and line named, nothing on stdout -------------

BAD_FILES = [
    ("nonnumber.csv", 3, "# box 0.05 0.05\nx,y,z,d\n0.001,0.0025,0.0025,0.005\n0.006,abc,0.0025,0.005\n",
     "nonnumber.csv:4:|abc|number"),
    ("missingcol.csv", 3, "# box 0.05 0.05\nx,y,d\n0.001,0.0025,0.005\n", "missingcol.csv:2:|missing|'z'"),
    ("extracol.csv", 3, "# box 0.05 0.05\nx,y,z,d,colour\n0.001,0.0025,0.0025,0.005,1\n", "extracol.csv:2:|colour"),
    ("nan.csv", 3, "# box 0.05 0.05\nx,y,z,d\n" + GOOD_ROWS + "NaN,0.0025,0.0025,0.005\n", "nan.csv:6:|'NaN'"),
    ("negd.csv", 3, "# box 0.05 0.05\nx,y,z,d\n0.001,0.0025,0.0025,-0.005\n", "negd.csv:3:|positive"),
    ("negd2d.csv", 2, "# box 0.05\nx,y,d\n0.001,0.0025,-0.005\n", "negd2d.csv:3:|positive"),
    ("wallabove.csv", 3, "# box 0.05 0.05\n# wall 0.01\nx,y,z,d\n" + GOOD_ROWS, "wallabove.csv:2:|above the top"),
    ("nobox.csv", 3, "x,y,z,d\n" + GOOD_ROWS, "nobox.csv|box"),
    ("poly.csv", 3, "# box 0.05 0.05\nx,y,z,d\n0.01,0.0025,0.01,0.005\n0.02,0.0025,0.01,0.006\n0.015,0.0025,0.03,0.005\n",
     "poly.csv|polydisperse"),
    ("outlier.csv", 3, "# box 0.05 0.05\nx,y,z,d\n" + GOOD_ROWS + "0.02,1000,0.02,0.005\n",
     "outlier.csv|above the rest of the base|particle 4"),
    ("below.csv", 3, "# box 0.05 0.05\nx,y,z,d\n" + GOOD_ROWS + "0.02,-1000,0.02,0.005\n", "below the rest"),
    ("twice.csv", 3, "# box 0.05 0.05\nx,y,z,d\n" + GOOD_ROWS + "0.006,0.0025,0.0025,0.005\n",
     "twice.csv|particles 2 and 4|same place"),
    ("zup.csv", 3, "# box 0.04 0.0433\nx,y,z,d\n" + "".join("%g,0.0,0.0025,0.005\n" % (0.0025 + 0.005 * k) for k in range(7))
     + "0.0025,0.02,0.0025,0.005\n0.0075,0.03,0.0025,0.005\n0.0125,0.04,0.0025,0.005\n", "zup.csv|--vertical z"),
]


@pytest.mark.parametrize("name,dim,text,words", BAD_FILES, ids=[b[0] for b in BAD_FILES])
def test_a_bad_base_file_is_refused_naming_where(tmp_path, name, dim, text, words):
    vtp = tmp_path / "out.vtp"
    expect_error(dim, words, "roughness", "--base", write(tmp_path, name, text), "--phi", 1, "--vtk", vtp)
    assert not vtp.exists()  # a refused base writes nothing


@pytest.mark.parametrize("one,two", [("box 0.05 0.05", "box 0.06 0.05"), ("wall -0.01", "wall -0.02"),
                                     ("critical arcs 0.5", "critical arcs 0.6")])
def test_a_repeated_header_line_is_refused(tmp_path, one, two):
    key = one.split()[0]
    box = "" if key == "box" else "# box 0.05 0.05\n"
    f = write(tmp_path, "dup.csv", "# %s\n# %s\n%sx,y,z,d\n%s" % (one, two, box, GOOD_ROWS))
    expect_error(3, "dup.csv:2:|second '# %s'|line 1" % key, "roughness", "--base", f, "--phi", 1)


def test_200000_copies_of_one_sphere_are_refused_at_once(tmp_path):
    f = write(tmp_path, "copies.csv", "# box 0.05 0.05\nx,y,z,d\n" + "0.01,0.0025,0.01,0.005\n" * 200000)
    expect_error(3, "particles 1 and 2|same place", "roughness", "--base", f, "--phi", 1)


def test_a_missing_base_file_is_named(tmp_path):
    p = run(3, "roughness", "--base", tmp_path / "does_not_exist.csv", "--phi", 1)
    assert p.returncode != 0 and "does_not_exist.csv" in p.stderr and not p.stdout, described(p)


BAD_OPTIONS = [
    (3, "--convention|foo", ["roughness", "--convention", "foo"]),
    (3, "--phi", ["roughness", "--phi", "0"]),
    (3, "--phi", ["roughness", "--phi", "-1"]),
    (2, "--phi", ["roughness", "--phi", "0"]),
    (3, "frobnicate", ["frobnicate"]),
    (2, "frobnicate", ["frobnicate"]),
    (3, "--phi-step", ["bounds", "--phi-step", "0"]),
    (2, "--convention", ["roughness", "--convention", "printed"]),
    (2, "--convention", ["bounds", "--convention", "printed"]),
    (2, "(0, 1]", ["base", "--target-ra", "1.5"]),
    (2, "--drum-radius", ["base", "--type", "drum"]),
    (2, "--delta|1.866", ["base", "--type", "staggered", "--delta", "2"]),
    (2, "--type|line", ["base", "--type", "hex"]),
    (3, "--seed|-1|negative", ["base", "--type", "layer", "--seed", "-1"]),
    (3, "--base-seed|--seed|not both", ["base", "--type", "layer", "--eta", "0.3", "--seed", "3", "--base-seed", "3"]),
    (3, "--vertical|--base", ["roughness", "--vertical", "z"]),
]


@pytest.mark.parametrize("dim,words,args", BAD_OPTIONS, ids=[" ".join(map(str, b[2])) for b in BAD_OPTIONS])
def test_a_bad_option_is_refused_naming_it(dim, words, args):
    expect_error(dim, words, *args)


def test_a_base_file_needs_the_flow_size(tmp_path):
    f = write(tmp_path, "good.csv", "# box 0.05 0.05\nx,y,z,d\n" + GOOD_ROWS)
    expect_error(3, "--phi", "roughness", "--base", f)


def test_a_layer_of_one_particle(tmp_path):
    # Two voids of half the box, each of weight A_cr/A = (3 sqrt(3)/4 d^2)/(1250 mm^2) at Phi = 1, capped at 1.
    f = write(tmp_path, "one.csv", "# box 0.05 0.05\nx,y,z,d\n0.01,0.0025,0.01,0.005\n")
    expect_ok(3, "roughness", "--base", f, "--phi", 1, stdout="R_a = 0.02598")


# --- Warnings ------------------------------------------------------------------

@pytest.mark.parametrize("name,rows,words", [
    ("outside.csv", "0.001,0.0025,0.0025,0.005\n0.056,0.0025,0.0025,0.005\n0.0035,0.0025,0.007,0.005\n", "wrapped"),
    ("overlap.csv", GOOD_ROWS + "0.002,0.0025,0.0025,0.005\n", "overlapping")])
def test_what_is_fixed_or_doubtful_is_warned(tmp_path, name, rows, words):
    expect_warning(3, words, "roughness", "--base", write(tmp_path, name, "# box 0.05 0.05\nx,y,z,d\n" + rows), "--phi", 1)


def test_a_particle_standing_proud_is_named(tmp_path):
    line = tmp_path / "line04.csv"
    expect_ok(2, "base", "--type", "line", "--eps", 0.4, "--out", line)
    rows, done = [], False
    for r in line.read_text().splitlines():
        if r[:1].isdigit() and not done:
            f = r.split(",")
            f[1] = repr(float(f[1]) + 0.37 * 0.005)
            r, done = ",".join(f), True
        rows.append(r)
    proud = write(tmp_path, "proud.csv", "\n".join(rows) + "\n")
    expect_warning(2, "particle 1 in input order) 0.37 d above", "roughness", "--base", proud, "--phi", 1)


# --- bounds --------------------------------------------------------------------

@pytest.mark.parametrize("dim", [2, 3])
def test_bounds_prints_its_table(dim):
    expect_ok(dim, "bounds", stdout="phi")


def test_bounds_at_phi_1():
    r3 = expect_json(3, "bounds", "--json", "--phi-min", 1, "--phi-max", 1)
    assert r3["dim"] == 3 and len(r3["rows"]) == 1
    r = r3["rows"][0]
    assert abs(r["phi"] - 1) <= 1e-12 and abs(r["upper"] - 1) <= 1e-12 and abs(r["lower"] - 1 / math.sqrt(3)) <= 1e-9
    r2 = expect_json(2, "bounds", "--json", "--phi-min", 1, "--phi-max", 1)
    r = r2["rows"][0]
    assert r2["dim"] == 2 and abs(r["lower"] - 0.5) <= 1e-12 and abs(r["eta_optimal"] - math.pi / 8) <= 1e-9


# --- ParaView and pictures ------------------------------------------------------

def test_roughness_vtk_writes_the_particles_and_the_voids(tmp_path):
    expect_ok(3, "roughness", "--vtk", tmp_path / "ex.vtp")
    assert b"Ra_mean" in (tmp_path / "ex.vtp").read_bytes() and b'"w"' in (tmp_path / "ex_voids.vtp").read_bytes()
    expect_ok(2, "roughness", "--vtk", tmp_path / "ex2.vtp")
    assert (tmp_path / "ex2.vtp").stat().st_size > 0 and not (tmp_path / "ex2_voids.vtp").exists()
    expect_error(3, "--vtk|.vtp", "roughness", "--vtk", tmp_path / "ex.txt")
    assert not (tmp_path / "ex.txt").exists()


@pytest.mark.parametrize("dim", [2, 3])
def test_base_png_draws_a_picture_and_its_script(tmp_path, dim):
    expect_ok(dim, "base", "--type", "poured", "--hb", 1.4, "--png", tmp_path / "pic.png")
    assert (tmp_path / "pic.png").read_bytes()[:4] == b"\x89PNG" and "pngcairo" in (tmp_path / "pic.gp").read_text()


@pytest.fixture
def hex_base(tmp_path):
    j = expect_json(3, "base", "--type", "hex", "--json", "--out", tmp_path / "hex.csv", "--vtk", tmp_path / "hex.vtp")
    return j, tmp_path / "hex.csv"


def test_base_hex_keys_closed_form_and_files(hex_base, tmp_path):
    j, path = hex_base
    assert all(k in j for k in BASE_KEYS) and j["type"] == "hex"
    assert abs(j["Ra"] - 0.57735) < 1e-4 and abs(j["eta"][0] - 0.6046) < 1e-4 and abs(j["Hb_over_d"] - 1.0) < 1e-12
    assert all((tmp_path / f).stat().st_size > 0 for f in ("hex.csv", "hex.vtp", "hex_voids.vtp"))
    assert abs(expect_json(3, "roughness", "--base", path, "--phi", 1, "--json")["Ra"] - 0.57735) < 1e-4


def test_roughness_png_draws_the_top_layers_voids(hex_base, tmp_path):
    _, path = hex_base
    expect_ok(3, "roughness", "--base", path, "--phi", 1, "--png", tmp_path / "hexpic.png")
    assert (tmp_path / "hexpic.png").stat().st_size > 0 and (tmp_path / "hexpic.gp").read_text().count("polygon") > 10
    expect_error(3, "--png|.png", "roughness", "--base", path, "--phi", 1, "--png", tmp_path / "hexpic.svg")


def test_the_other_names_of_options_give_the_same(hex_base):
    _, path = hex_base
    assert expect_ok(3, "roughness", "--input", path, "--phi", 1, "--json").stdout == \
        expect_ok(3, "roughness", "--base", path, "--phi", 1, "--json").stdout
    expect_error(3, "--base|--input|not both", "roughness", "--base", path, "--input", path, "--phi", 1)
    seed = expect_ok(3, "base", "--type", "layer", "--eta", 0.3, "--seed", 3, "--json").stdout
    j = json.loads(seed)
    assert seed == expect_ok(3, "base", "--type", "layer", "--eta", 0.3, "--base-seed", 3, "--json").stdout
    assert abs(j["eta"][0] / 0.3 - 1) < 0.01 and j["psi6"] is not None and 0 <= j["psi6"] <= 1


# --- base: the generators of Table I ---------------------------------------------

def test_base_staggered_is_delta_d_thick():
    j = expect_json(2, "base", "--type", "staggered", "--delta", 1.2, "--json")
    assert abs(j["Hb_over_d"] - 1.2) < 1e-9 and j["roughness"]["critical"]["model"] == "staggered"


@pytest.mark.parametrize("dim", [2, 3])
@pytest.mark.parametrize("model,delta", [("arcs", 0.5), ("staggered", 1.2)])
def test_a_base_without_delta_takes_its_types_own(dim, model, delta):
    j = expect_json(dim, "base", "--type", model, "--json")
    assert j["roughness"]["critical"] == {"model": model, "delta": delta}, j["roughness"]["critical"]
    assert abs(j["Hb_over_d"] - delta) < 1e-9, j["Hb_over_d"]


@pytest.mark.parametrize("eps,open_fraction", [(1, 1), (0.4, 0)])
def test_a_line_whose_voids_trap_a_flow_particle_says_so(eps, open_fraction):
    p = expect_ok(2, "base", "--type", "line", "--eps", eps, "--json")
    j = json.loads(p.stdout)
    assert j["roughness"]["layers"][-1]["open_fraction"] == open_fraction and j["open_fraction"] == [open_fraction]
    if open_fraction:
        assert any("trapped" in w for w in j["roughness"]["warnings"]) and "trapped" in p.stderr, described(p)
    else:
        assert not j["roughness"]["warnings"], j["roughness"]["warnings"]


def test_the_optimal_packing_traps_in_its_top_layer_only():
    assert expect_json(3, "base", "--type", "optimal", "--layers", 2, "--json")["open_fraction"] == [0, 1]


@pytest.mark.parametrize("model,args", [("staggered", ["--delta", "1.2"]), ("arcs", ["--delta", "0.5", "--eps", "1"])])
def test_a_base_of_a_critical_model_carries_it_in_its_file(tmp_path, model, args):
    out = tmp_path / (model + ".csv")
    ra = expect_json(2, "base", "--type", model, *args, "--json", "--out", out)["Ra"]
    assert any(line.startswith("# critical %s " % model) for line in out.read_text().splitlines())
    j = expect_json(2, "roughness", "--base", out, "--phi", 1, "--json")
    assert j["critical"]["model"] == model and abs(j["Ra"] - ra) < 1e-12
    expect_error(2, "--delta without --critical", "roughness", "--base", out, "--phi", 1, "--delta", 0.7)
    j = expect_json(2, "roughness", "--base", out, "--phi", 1, "--critical", "standard", "--json")
    assert j["critical"]["model"] == "standard" and abs(j["Ra"] - ra) > 1e-3


def test_the_design_mode_reaches_its_target():
    j = expect_json(3, "base", "--target-ra", 0.7, "--json")
    assert j["design"]["reached"] is True and abs(j["Ra"] - 0.7) <= 0.02


def test_a_flat_base_file_has_no_roughness(tmp_path):
    expect_ok(3, "base", "--type", "flat", "--out", tmp_path / "flat.csv")
    j = expect_json(3, "roughness", "--base", tmp_path / "flat.csv", "--phi", 1, "--json")
    assert j["Ra"] == 0 and j["class"] == "slip"


def test_the_profiles_of_section_iv_d():
    j = expect_json(2, "base", "--type", "triangles", "--delta", 0.5, "--eps", 1, "--json")
    assert abs(j["Ra"] - 0.5) < 1e-12 and j["contact"] == "flanks"
    j = expect_json(2, "base", "--type", "drum", "--drum-radius", 1000, "--eps", 0.4, "--phi", 1, "--json")
    assert abs(j["Ra"] - 0.7) < 1e-4


def test_a_profile_has_no_particles_to_write_or_to_run_on(tmp_path):
    expect_error(2, "--out|profile", "base", "--type", "triangles", "--out", tmp_path / "teeth.csv")
    expect_error(2, "triangles|not a periodic", "chute", "--base-type", "triangles", "--time", 0.01, "--out",
                 tmp_path / "teeth_chute")


BAD_BASES = [("--eta", ["--type", "layer", "--eta", "-0.1"]), ("close packing", ["--type", "layer", "--eta", "0.7"]),
             ("--hb", ["--type", "poured", "--hb", "0.5"]), ("smaller", ["--type", "hex", "--box-x", "0.001"]),
             ("--type", ["--type", "pyramid"]), ("number", ["--target-ra", "abc"]),
             ("--type", ["--type", "hex", "--target-ra", "0.5"])]


@pytest.mark.parametrize("words,args", BAD_BASES, ids=[" ".join(b[1]) for b in BAD_BASES])
def test_a_bad_base_request_writes_no_file(tmp_path, words, args):
    expect_error(3, words, "base", *args, "--out", tmp_path / "bad.csv")
    assert not (tmp_path / "bad.csv").exists()


def test_a_base_in_a_10_m_box_is_refused_at_once(tmp_path):
    expect_error(3, "would hold about|particles", "base", "--type", "layer", "--box-x", 10, "--box-z", 10, "--out",
                 tmp_path / "huge.csv", timeout=20)


# --- Base files of other codes (tests/data/bases, made by LAMMPS and LIGGGHTS) ----

def test_a_lammps_dump_z_up():
    j = expect_json(3, "roughness", "--base", os.path.join(FIXTURES, "dense_z.dump"), "--phi", 1, "--json")
    s = j["source"]
    assert abs(j["Ra"] - 1 / math.sqrt(3)) < 1e-9 and s["format"] == "lammps-dump" and s["vertical"] == "z"
    assert (s["particles_in_file"], s["particles_taken"], s["particles_left_out"]) == (80, 80, 0)
    assert "non-periodic" in s["vertical_reason"]


def test_a_dump_of_base_and_flow_with_types():
    s = expect_json(3, "roughness", "--base", os.path.join(FIXTURES, "poured_with_flow_z.dump"), "--phi", 1,
                    "--types", 1, "--json")["source"]
    assert (s["particles_in_file"], s["particles_taken"], s["selection"]) == (222, 78, "types 1")


def test_a_liggghts_vtk_file_with_its_box_given():
    vtk = os.path.join(FIXTURES, "liggghts_poured_z.vtk")
    expect_ok(3, "roughness", "--base", vtk, "--phi", 1, "--box-x", 0.04, "--box-z", 0.04, stdout="R_a = 0.83")
    expect_error(3, "no periodic box|--box-x", "roughness", "--base", vtk, "--phi", 1)


def test_a_lammps_2d_data_file():
    expect_ok(2, "roughness", "--base", os.path.join(FIXTURES, "line2d.data"), "--phi", 1, stdout="R_a = 0.7 ")


BAD_READS = [("cut.dump.gz|cut short", None), ("--types 5|select no particle", ["--types", "5"]),
             ("--vertical|-z", ["--vertical", "w"]), ("--format|lammps-dump", ["--format", "pdb"]),
             ("dense_z.dump|not a LAMMPS data file", ["--format", "lammps-data"])]


@pytest.mark.parametrize("words,args", BAD_READS, ids=[b[0] for b in BAD_READS])
def test_a_file_read_wrongly_is_refused(tmp_path, words, args):
    if args is None:
        cut = tmp_path / "cut.dump.gz"
        cut.write_bytes(open(os.path.join(FIXTURES, "poured_z.dump.gz"), "rb").read()[:1500])
        expect_error(3, words, "roughness", "--base", cut, "--phi", 1)
        return
    f = "poured_with_flow_z.dump" if "--types" in args else "dense_z.dump"
    expect_error(3, words, "roughness", "--base", os.path.join(FIXTURES, f), "--phi", 1, *args)


@pytest.mark.parametrize("ext", ["data", "vtp", "csv"])
def test_a_written_base_reads_back_with_its_roughness(tmp_path, ext):
    out = tmp_path / ("rt." + ext)
    ra = expect_json(3, "base", "--type", "poured", "--hb", 1.4, "--seed", 3, "--out", out, "--json")["Ra"]
    assert abs(expect_json(3, "roughness", "--base", out, "--phi", 1, "--json")["Ra"] - ra) < 1e-12
    if ext == "data":
        text = out.read_text()
        assert "Atoms # sphere" in text and " xlo xhi" in text
        if shutil.which("lmp"):
            (tmp_path / "in.read").write_text("units si\natom_style sphere\nboundary p f p\nread_data %s\n" % out)
            p = subprocess.run(["lmp", "-in", "in.read", "-log", "none"], cwd=tmp_path, capture_output=True, text=True)
            assert p.returncode == 0, p.stdout[-800:]


def test_an_output_of_no_known_extension_is_refused(tmp_path):
    expect_error(3, "--out|.data|--format", "base", "--type", "hex", "--out", tmp_path / "b.txt")


# --- Nothing lost, nothing misleading -------------------------------------------

@pytest.mark.parametrize("dim,args", [(3, ["roughness", "--json"]), (3, ["bounds"]), (2, ["roughness"])])
def test_a_full_standard_output_is_said(dim, args):
    with open("/dev/full", "w") as full:
        p = subprocess.run([program(dim), *args], stdout=full, stderr=subprocess.PIPE, text=True)
    assert p.returncode == 1 and "standard output failed" in p.stderr, p.stderr


CONFIGS = [("neg.cfg", "base-seed = -4\n", "neg.cfg:1:|--base-seed|negative"),
           ("bad1.cfg", "# a comment\nphi = 1\ntheta = abc\n", "bad1.cfg:3:|theta|abc"),
           ("bad2.cfg", "theta = 20\n\nfoo = 1\n", "bad2.cfg:3:|foo"),
           ("bad3.cfg", "theta = 20\nphi\n", "bad3.cfg:2:|'phi'"),
           ("bad4.cfg", "theta = 20\ntheta = 21\n", "bad4.cfg:2:|more than once")]


@pytest.mark.parametrize("name,text,words", CONFIGS, ids=[c[0] for c in CONFIGS])
def test_a_bad_config_file_is_named_with_its_line(tmp_path, name, text, words):
    expect_error(2, words, "chute", "--config", write(tmp_path, name, text), "--print-config")


def test_a_negative_seed_in_chute(tmp_path):
    expect_error(2, "--seed|negative", "chute", "--seed", -1, "--out", tmp_path / "negseed")


@pytest.mark.parametrize("words,args", [
    ("--theta|invalid", ["chute", "--theta", "%value%"]),
    ("unrecognised|original_token", ["chute", "--%original_token%"]),
    ("config_placeholder_hang.cfg:10:|mc-%original_token%",
     ["chute", "--base-type", "flat", "--config", os.path.join(FIXTURES, "..", "fuzz", "config_placeholder_hang.cfg"),
      "--print-config"])])
def test_boost_placeholders_in_options_end(tmp_path, words, args):
    # Boost's option errors loop for ever on their own placeholders (found by fuzzing --config).
    if "--print-config" not in args:
        args = args + ["--out", str(tmp_path / "pct")]
    expect_error(3, words, *args, timeout=10)


def test_a_huge_phi_blames_the_box_on_dp(tmp_path):
    expect_error(2, "narrower than 2.2 d_p|5e+06 m|--phi", "chute", "--phi", 1e9, "--out", tmp_path / "bigphi")


def test_a_full_disk_refuses_the_file_and_leaves_nothing(tmp_path):
    mnt = tmp_path / "full"
    mnt.mkdir()
    if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=64k", "tmpfs", str(mnt)], capture_output=True).returncode:
        pytest.skip("cannot mount a small tmpfs here")
    try:
        (mnt / "fill").write_bytes(b"\0" * 60 * 1024)
        p = run(3, "base", "--type", "hex", "--vtk", mnt / "hex.vtp")
        assert p.returncode == 1 and "writing the file failed" in p.stderr, described(p)
        assert os.listdir(mnt) == ["fill"]
    finally:
        subprocess.run(["umount", str(mnt)])


def test_a_read_only_folder_names_the_cause(tmp_path):
    if os.getuid() != 0 or not shutil.which("runuser"):
        pytest.skip("needs root to run as nobody")
    ro = tmp_path / "ro"
    ro.mkdir(mode=0o555)
    os.chmod(tmp_path, 0o755)
    p = subprocess.run(["runuser", "-u", "nobody", "--", program(3), "roughness", "--vtk", str(ro / "x.vtp")],
                       capture_output=True, text=True)
    assert p.returncode == 1 and "Permission denied" in p.stderr, p.stderr


# --- Special files: refused at once as input and output, links followed ---------

def test_a_fifo_is_neither_read_nor_replaced(tmp_path):
    fifo = tmp_path / "fifo.csv"
    os.mkfifo(fifo)
    expect_error(2, "fifo.csv|FIFO", "roughness", "--base", fifo, "--phi", 1, timeout=20)
    expect_error(2, "fifo.csv|FIFO|nothing written", "base", "--type", "line", "--out", fifo)
    assert fifo.is_fifo()


def test_a_directory_is_neither_a_config_nor_an_output(tmp_path):
    expect_error(2, "is a directory", "chute", "--config", tmp_path, "--out", tmp_path / "run")
    (tmp_path / "dir.csv").mkdir()
    expect_error(2, "dir.csv|directory", "base", "--type", "line", "--out", tmp_path / "dir.csv")


def test_a_symbolic_link_as_output_keeps_the_link(tmp_path):
    os.symlink("target.csv", tmp_path / "link.csv")
    expect_ok(2, "base", "--type", "line", "--out", tmp_path / "link.csv")
    assert (tmp_path / "link.csv").is_symlink() and (tmp_path / "target.csv").stat().st_size > 0


def test_a_character_device_is_not_replaced():
    if os.getuid() != 0:
        pytest.skip("only root could replace /dev/full")
    expect_error(2, "character device", "base", "--type", "line", "--format", "csv", "--out", "/dev/full")
    assert os.path.exists("/dev/full") and not os.path.isfile("/dev/full")


# --- Silent wrongs that are refused ------------------------------------------------

@pytest.fixture
def line_data(tmp_path):
    out = tmp_path / "line.data"
    expect_ok(2, "base", "--type", "line", "--out", out)
    return out


def test_a_data_file_declaring_fewer_atoms(tmp_path, line_data):
    text = line_data.read_text()
    n = next(int(line.split()[0]) for line in text.splitlines() if line.endswith(" atoms"))
    f = write(tmp_path, "fewer.data", text.replace("%d atoms" % n, "%d atoms" % (n - 1), 1))
    expect_error(2, "fewer.data:|more rows than the header", "roughness", "--base", f, "--phi", 1)


def test_a_denormal_diameter(tmp_path, line_data):
    lines = line_data.read_text().splitlines()
    k = next(i for i, line in enumerate(lines) if line.startswith("1 1 "))
    f = lines[k].split()
    f[2] = "1e-310"
    lines[k] = " ".join(f)
    bad = write(tmp_path, "denormal.data", "\n".join(lines) + "\n")
    expect_error(2, "denormal.data:|1e-310|outside 1e-9 to 1e3", "roughness", "--base", bad, "--phi", 1)


def test_a_stray_word_is_refused(line_data):
    expect_error(2, "unexpected argument 'b.dump'", "roughness", "--base", line_data, "b.dump", "--phi", 1)


def test_a_dump_declaring_1e12_atoms(tmp_path):
    f = write(tmp_path, "huge.dump", "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n999999999999\nITEM: BOX BOUNDS pp pp pp\n"
              "0 1\n0 1\n0 1\nITEM: ATOMS id type x y z radius\n1 1 0.5 0.5 0.5 0.01\n")
    expect_error(3, "huge.dump:|999999999999|truncated", "roughness", "--base", f, "--phi", 1)


def test_memory_running_out_names_what_and_writes_nothing(tmp_path):
    out = tmp_path / "oom.csv"
    p = subprocess.run(["bash", "-c", 'ulimit -v 200000 && exec "$@"', "sh", program(3), "base", "--type", "hex",
                        "--box-x", "0.45", "--box-z", "0.45", "--d", "0.0005", "--phi", "1", "--out", str(out)],
                       capture_output=True, text=True)
    assert p.returncode == 1, described(p)
    assert ("out of memory making the triangulation of base layer 2 (936000 particles, about 0.281 GB): its size is "
            "set by the base") in p.stderr, p.stderr
    assert not out.exists()


# --- Encodings -----------------------------------------------------------------------

@pytest.fixture
def line04(tmp_path):
    out = tmp_path / "line04.csv"
    expect_ok(2, "base", "--type", "line", "--eps", 0.4, "--out", out)
    return out


def test_a_utf8_byte_order_mark_is_skipped(tmp_path, line04):
    bom = tmp_path / "bom.csv"
    bom.write_bytes(b"\xef\xbb\xbf" + line04.read_bytes())
    expect_ok(2, "roughness", "--base", bom, "--phi", 1, stdout="R_a = 0.7")
    cfg = tmp_path / "bom.cfg"
    cfg.write_bytes(b"\xef\xbb\xbftheta = 27\n")
    expect_ok(2, "chute", "--config", cfg, "--print-config", stdout="theta = 27")


def test_utf16_and_cr_line_ends_are_named(tmp_path, line04):
    utf16 = tmp_path / "utf16.csv"
    utf16.write_bytes(line04.read_text().encode("utf-16"))
    expect_error(2, "UTF-16", "roughness", "--base", utf16, "--phi", 1)
    cr = tmp_path / "cr.csv"
    cr.write_bytes(line04.read_bytes().replace(b"\n", b"\r"))
    expect_error(2, "CR alone", "roughness", "--base", cr, "--phi", 1)


# --- Help, progress, the data directory ---------------------------------------------

@pytest.mark.parametrize("dim,command,word", [(3, "roughness", "--phi"), (3, "bounds", "--phi-step"),
                                              (2, "roughness", "--phi"), (2, "bounds", "--phi-step"),
                                              (3, "base", "--target-ra"), (2, "base", "--delta")])
def test_help(dim, command, word):
    expect_ok(dim, command, "--help", stdout=word)


@pytest.mark.parametrize("dim", [2, 3])
def test_help_shows_defaults_in_their_shortest_form(dim):
    for command in ("roughness", "bounds", "base", "chute", "sweep", "analyze"):
        long = [line for line in run(dim, command, "--help").stdout.splitlines()
                if re.search(r"\(=[-0-9.e+]*[0-9]\.[0-9]{8,}", line)]
        assert not long, (command, long)


def test_a_pour_on_a_terminal_shows_its_progress(tmp_path):
    if not shutil.which("script"):
        pytest.skip("no script(1) to give the command a terminal")
    out = tmp_path / "poured_tty.csv"
    p = subprocess.run(["script", "-qec", '"%s" base --type poured --hb 1.0 --box-x 0.04 --out "%s"' % (program(2), out),
                        "/dev/null"], capture_output=True, text=True)
    assert "pouring the base" in p.stdout + p.stderr and out.stat().st_size > 0
    p = run(2, "base", "--type", "poured", "--hb", 1.0, "--box-x", 0.04, "--out", tmp_path / "poured_pipe.csv")
    assert "pouring" not in p.stderr


def test_a_missing_data_directory_is_named_with_its_origin():
    env = dict(os.environ, DEM_DATA_DIR="/nonexistent")
    p = run(3, "roughness", env=env)
    assert p.returncode != 0 and ("/nonexistent/slip_thresholds.json: cannot open the slip-threshold file (the data "
                                  "directory, from $DEM_DATA_DIR)") in p.stderr, p.stderr
    p = run(3, "chute", "--set", 4, "--print-config", env=env)
    assert p.returncode != 0 and "no presets of Table I there" in p.stderr, p.stderr
