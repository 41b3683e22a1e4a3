"""R_a from Python against the programs, the per-void arrays against the
per-layer values, the frame rules, and the checks on bad arrays."""
import math
import os
import tracemalloc

import numpy as np
import pytest

import base_roughness as br
from conftest import run_json

EXAMPLES = [("hex_dense_streamwise.csv", 3, 1.0), ("line_eps0.4.csv", 2, 1.0), ("staggered_delta1.2.csv", 2, 1.0),
            ("hex_dense_streamwise.csv", 3, 0.5), ("line_eps0.4.csv", 2, 2.0)]

# Every base type of `base`, both dimensions, in boxes small enough for a test.
GENERATED = [
    (3, "hex", {"eps": 0.3}), (3, "optimal", {}), (3, "optimal", {"layers": 2}), (3, "layer", {"eta": 0.4}),
    (3, "two-layer", {"eta": 0.3}), (3, "flat", {}), (3, "hex", {"orientation": "spanwise", "eps": 0.1}),
    (3, "poured", {"box_x": 0.04, "box_z": 0.03, "hb": 1.8}),
    (2, "line", {"eps": 0.6}), (2, "staggered", {"delta": 1.4}), (2, "arcs", {"delta": 0.5}), (2, "optimal", {}),
    (2, "poured", {"box_x": 0.06}), (2, "flat", {}),
]


def same_layers(a, b):
    assert len(a) == len(b)
    for la, lb in zip(a, b):
        assert la.keys() == lb.keys()
        for k in la:
            if isinstance(la[k], float) and la[k] is not None and lb[k] is not None:
                assert la[k] == pytest.approx(lb[k], rel=1e-12, abs=1e-15), k
            else:
                assert la[k] == lb[k], k


@pytest.mark.parametrize("name,dim,phi", EXAMPLES)
def test_examples_equal_the_program(name, dim, phi, data_dir):
    path = os.path.join(data_dir, "examples", name)
    cli = run_json(dim, "roughness", "--base", path, "--phi", str(phi))
    base = br.read_base(path, dim=dim)
    r = base.roughness(phi)
    assert r.Ra == pytest.approx(cli["Ra"], rel=1e-12)
    assert r.Rp == pytest.approx(cli["Rp"], rel=1e-12)
    assert r.cls == cli["class"]
    assert r.Rp_non_slip == cli["Rp_non_slip"]
    same_layers(r.layers, cli["layers"])
    assert r.report["critical"] == cli["critical"]


@pytest.mark.parametrize("dim,kind,options", GENERATED)
def test_generated_bases_equal_the_program(dim, kind, options, tmp_path):
    phi = 1.0
    base = br.generate_base(kind, phi, dim=dim, base_seed=3, **options)
    # The same request through `base --json`: the same base, the same report.
    words = ["base", "--type", kind, "--phi", str(phi), "--seed", "3"]
    for k, v in options.items():
        words += ["--" + k.replace("_", "-"), str(v)]
    cli = run_json(dim, *words)
    assert base.report["Ra"] == pytest.approx(cli["Ra"], rel=1e-12)
    assert base.report["particles"] == cli["particles"]
    if kind == "flat":
        assert base.centres.shape == (0, dim)
        return
    # R_a of the arrays equals R_a of the file the module writes, read by the program.
    r = base.roughness(phi)
    assert r.Ra == pytest.approx(base.report["Ra"], rel=1e-12)
    path = str(tmp_path / "base.csv")
    base.write(path)
    read_back = run_json(dim, "roughness", "--base", path, "--phi", str(phi))
    assert read_back["Ra"] == pytest.approx(r.Ra, rel=1e-12)
    same_layers(r.layers, read_back["layers"])


def test_per_void_arrays_make_the_layer_values():
    base = br.generate_base("layer", 1.0, eta=0.45, base_seed=2)
    r = base.roughness(1.0)
    n = base.centres.shape[0]
    assert r.Ra_ij.shape == r.w_ij.shape == r.area_ij.shape == r.layer_ij.shape
    assert r.void_particles.shape == (r.Ra_ij.shape[0], 3)
    assert r.void_particles.min() >= 0 and r.void_particles.max() < n
    assert r.particle_layer.shape == (n,)
    for layer in r.layers:
        if layer["kind"] != "particles":
            continue
        here = r.layer_ij == layer["index"]
        assert here.sum() == layer["voids"]
        assert r.Ra_ij[here].mean() == pytest.approx(layer["Ra_mean"], rel=1e-12)
        assert r.w_ij[here].mean() == pytest.approx(layer["w"], rel=1e-12)
        # A void's particles belong to its layer (0-based particle layer = index - 2).
        assert np.all(r.particle_layer[r.void_particles[here]] == layer["index"] - 2)
    # A Delaunay triangle's area from its vertices (minimum image) is area_ij.
    L, W = base.box
    p = base.centres[r.void_particles]
    a = p[:, 1, [0, 2]] - p[:, 0, [0, 2]]
    b = p[:, 2, [0, 2]] - p[:, 0, [0, 2]]
    for v in (a, b):
        v[:, 0] -= L * np.round(v[:, 0] / L)
        v[:, 1] -= W * np.round(v[:, 1] / W)
    area = 0.5 * np.abs(a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0])
    assert np.allclose(area, r.area_ij, rtol=1e-9)


@pytest.mark.parametrize("vertical,order,sign", [("z", [0, 2, 1], 1), ("-z", [0, 2, 1], -1), ("x", [1, 0, 2], 1)])
def test_any_vertical_axis_gives_the_same_ra(vertical, order, sign):
    base = br.generate_base("two-layer", 1.0, eta=0.3, base_seed=5)  # two layers: upside down differs
    ref = base.roughness(1.0)
    flipped = base.centres.copy()
    flipped[:, 1] *= -1
    assert br.roughness(flipped, base.diameters, base.box, 1.0, vertical="-y").Ra == pytest.approx(ref.Ra, rel=1e-12)
    assert abs(br.roughness(flipped, base.diameters, base.box, 1.0, vertical="y").Ra - ref.Ra) > 0.01
    # The same base with its up axis as column `vertical` (the lateral axes
    # keep their order), the box in the order of the lateral columns.
    c = base.centres[:, order].copy()
    up = order.index(1)
    c[:, up] *= sign
    r = br.roughness(c, base.diameters, base.box, 1.0, vertical=vertical)
    assert r.Ra == pytest.approx(ref.Ra, rel=1e-12)
    assert r.report["source"]["vertical"] == vertical
    # Detected without being told.
    detected = br.roughness(c, base.diameters, base.box, 1.0)
    assert detected.Ra == pytest.approx(ref.Ra, rel=1e-12)
    assert detected.report["source"]["vertical"] == vertical


def test_one_diameter_for_all_and_the_dimension_from_the_shape():
    base = br.generate_base("line", 1.0, dim=2, eps=0.4)
    r = br.roughness(base.centres, float(base.diameters[0]), base.box[0], 1.0)
    assert r.Ra == pytest.approx(base.report["Ra"], rel=1e-12)
    assert r.void_particles.shape[1] == 2
    with pytest.raises(ValueError, match="centres: expected shape"):
        br.roughness(base.centres, base.diameters, base.box, 1.0, dim=3)


def bad_inputs():
    c = np.random.default_rng(1).random((20, 3)) * [0.05, 0.005, 0.05]
    d = np.full(20, 0.005)
    nan = c.copy()
    nan[3, 1] = np.nan
    neg = d.copy()
    neg[4] = -0.005
    return [
        ("wrong shape", dict(centres=c[:, :1].copy(), diameters=d, dim=3), "shape"),
        ("1-D centres", dict(centres=c.ravel(), diameters=d, dim=3), "2-D"),
        ("NaN", dict(centres=nan, diameters=d), r"centres\[3, 1\] is not finite"),
        ("negative diameter", dict(centres=c, diameters=neg), r"diameters\[4\]"),
        ("zero diameter", dict(centres=c, diameters=0.0), "positive"),
        ("non-contiguous", dict(centres=np.asfortranarray(c), diameters=d), "C-contiguous"),
        ("a slice", dict(centres=np.zeros((20, 6))[:, ::2], diameters=d), "C-contiguous"),
        ("float32", dict(centres=c.astype(np.float32), diameters=d), "float64"),
        ("int", dict(centres=(c * 1000).astype(np.int64), diameters=d), "float64"),
        ("a list", dict(centres=c.tolist(), diameters=d, dim=3), "numpy array"),
        ("diameters of another length", dict(centres=c, diameters=d[:5]), "5 values for 20"),
        ("diameters float32", dict(centres=c, diameters=d.astype(np.float32)), "float64"),
    ]


@pytest.mark.parametrize("what,args,message", bad_inputs(), ids=[b[0] for b in bad_inputs()])
def test_bad_arrays_raise_value_error(what, args, message):
    with pytest.raises(ValueError, match=message):
        br.roughness(args["centres"], args["diameters"], (0.05, 0.05), 1.0, dim=args.get("dim"), vertical="y")


@pytest.mark.parametrize("kwargs,message", [
    (dict(box=(0.05,)), "2 periodic lengths"), (dict(box=(0.05, -1.0)), "positive"), (dict(phi=0.0), "phi"),
    (dict(convention="bent"), "convention: unknown convention 'bent'"),
    (dict(substrate="mud"), "substrate: unknown substrate"), (dict(vertical="w"), "vertical"),
    (dict(triangulation="magic"), "triangulation: unknown method"),
])
def test_bad_options_raise_value_error(kwargs, message):
    base = br.generate_base("hex", 1.0, eps=0.3)
    args = dict(box=base.box, phi=1.0)
    args.update(kwargs)
    with pytest.raises(ValueError, match=message):
        br.roughness(base.centres, base.diameters, args.pop("box"), args.pop("phi"), **args)


def test_input_is_read_in_place_and_outputs_are_not_copied():
    base = br.generate_base("layer", 1.0, eta=0.5, box_x=0.5, box_z=0.5, base_seed=1, mc_sweeps=20)
    centres = np.ascontiguousarray(base.centres)
    before = centres.copy()
    n_bytes = centres.nbytes
    assert n_bytes > 100_000
    tracemalloc.start()
    try:
        r = base.roughness(1.0)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    # numpy reports its buffers to tracemalloc: a converted copy of the
    # centres would show as at least their size. The per-void outputs are
    # the library's own buffers, handed over (not traced, not copied).
    assert peak < n_bytes / 4, (peak, n_bytes)
    assert np.array_equal(centres, before)
    for a in (r.Ra_ij, r.w_ij, r.area_ij, r.layer_ij, r.void_particles, r.particle_layer):
        assert not a.flags.owndata and type(a.base).__name__ == "PyCapsule"


def test_warnings_of_the_program_are_python_warnings():
    with pytest.warns(br.RoughnessWarning, match="trapped"):
        base = br.generate_base("hex", 1.0, eps=1.2)  # voids a flow particle falls into
    r = base.roughness(1.0)  # raised once, by the generation; still in the report
    assert any("trapped" in w for w in r.warnings)


def test_bounds_and_classes_equal_the_program():
    for dim in (2, 3):
        cli = run_json(dim, "bounds", "--phi-min", "0.5", "--phi-max", "2", "--phi-step", "0.5")
        for row in cli["rows"]:
            b = br.bounds(row["phi"], dim)
            assert set(b) == set(row)
            for k in row:
                assert b[k] == pytest.approx(row[k], rel=1e-12), (dim, k)
    t = br.thresholds()
    assert br.slip_class(t["Ra_slip_below"] - 1e-9) == "slip"
    assert br.slip_class(t["Ra_slip_below"]) == "transition"
    assert br.slip_class(t["Ra_non_slip_from"]) == "non-slip"
    assert br.phi_0() == pytest.approx(2 / math.sqrt(3) - 1, rel=1e-15)
    with pytest.raises(ValueError):
        br.slip_class(float("nan"))


@pytest.mark.parametrize("kind,options", [("triangles", {"delta": 0.5, "eps": 0.3}), ("triangles", {"delta": 1.0}),
                                          ("drum", {"drum_radius": 0.05, "eps": 0.4})])
def test_profile_bases_equal_the_program(kind, options):
    rep = br.profile_base(kind, 1.0, **options)
    words = ["base", "--type", kind, "--phi", "1"]
    for k, v in options.items():
        words += ["--" + k.replace("_", "-"), str(v)]
    assert rep == run_json(2, *words)
    assert 0.0 < rep["Ra"] <= 1.0 and rep["class"] in ("slip", "transition", "non-slip")


def test_a_drum_wide_as_a_plane_is_the_line_base():
    # Beads on a drum wall of radius 1000 d: the line of discs at the same spacing.
    line = br.generate_base("line", 1.0, dim=2, eps=0.4).report["Ra"]
    drum = br.profile_base("drum", 1.0, drum_radius=5.0, eps=0.4)["Ra"]
    assert drum == pytest.approx(line, abs=1e-3)


def test_profile_base_errors_are_the_programs():
    with pytest.raises(ValueError, match="--type drum needs --drum-radius"):
        br.profile_base("drum", 1.0)
    with pytest.raises(ValueError, match="not a profile base"):
        br.profile_base("line", 1.0)
    with pytest.raises(ValueError, match="not a periodic base of particles"):
        br.generate_base("triangles", 1.0, dim=2)


def test_a_huge_generated_base_is_refused_at_once():
    # 100 m x 100 m of 5 mm spheres: refused before anything is made (it ran for minutes).
    with pytest.raises(ValueError, match="would hold about"):
        br.generate_base("hex", box_x=100, box_z=100)


def test_a_base_raises_each_warning_once_at_the_callers_line():
    import warnings
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        base = br.generate_base("hex", 1.0, eps=1.2)  # every void traps a flow particle: warned
        base.roughness(1.0)
        base.roughness(1.0)
    ours = [w for w in caught if issubclass(w.category, br.RoughnessWarning)]
    assert len(ours) == 1 and "voids of the top layer" in str(ours[0].message), [str(w.message) for w in ours]
    assert ours[0].filename == __file__, ours[0].filename
    # A plain roughness() call of the same particles warns, at its own line.
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        br.roughness(base.centres, base.diameters, base.box, 1.0, vertical="y")
    assert [w.filename for w in caught if issubclass(w.category, br.RoughnessWarning)] == [__file__]
