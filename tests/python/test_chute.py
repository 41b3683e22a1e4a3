"""load_chute: a chute run's files as a dict and structured arrays, the
columns as the files name them; errors on unfinished or malformed runs."""
import csv
import json
import math
import os
import shutil

import numpy as np
import pytest

import base_roughness as br

RUN = os.path.join(os.path.dirname(__file__), "..", "..", "data", "results", "steady_3d", "theta26")


def test_a_run_reads_as_its_files():
    run = br.load_chute(RUN)
    with open(os.path.join(RUN, "summary.json")) as f:
        assert run.summary == json.load(f)
    assert run.ratio == pytest.approx(run.summary["ratio"])
    for name, table in (("profile.csv", run.profile), ("timeseries.csv", run.timeseries)):
        with open(os.path.join(RUN, name), newline="") as f:
            rows = list(csv.reader(f))
        assert list(table.dtype.names) == rows[0]
        assert table.shape == (len(rows) - 1,)
        for k, col in enumerate(rows[0]):
            if table.dtype[col].kind == "f":
                want = np.array([float(r[k]) for r in rows[1:]])
                assert np.array_equal(table[col], want, equal_nan=True), col
            else:
                assert list(table[col]) == [r[k] for r in rows[1:]], col
    assert run.timeseries.dtype["phase"].kind == "U"
    assert run.profile["vx_m_s"].dtype == np.float64
    assert "summary.json" in run.files


def test_unfinished_and_malformed_runs_are_refused(tmp_path):
    with pytest.raises(OSError, match="not a folder"):
        br.load_chute(str(tmp_path / "nothing"))
    for f in ("summary.json", "profile.csv"):
        shutil.copy(os.path.join(RUN, f), tmp_path / f)
    with pytest.raises(OSError, match="timeseries.csv"):
        br.load_chute(str(tmp_path))
    (tmp_path / "timeseries.csv").write_text("time_s,phase\n0.1,flowing\n0.2\n")
    with pytest.raises(ValueError, match=r"timeseries.csv:3: 1 fields, the header has 2"):
        br.load_chute(str(tmp_path))
    (tmp_path / "timeseries.csv").write_text("time_s,phase\n0.1,flowing\n")
    (tmp_path / "summary.json").write_text("{\"ratio\": 0.1,")
    with pytest.raises(ValueError, match="summary.json:1: not valid JSON"):
        br.load_chute(str(tmp_path))
    (tmp_path / "summary.json").write_text("{}")
    with pytest.raises(ValueError, match="not the summary of a chute"):
        br.load_chute(str(tmp_path))


def test_cut_files_are_refused_naming_the_file(tmp_path):
    for f in ("summary.json", "profile.csv", "timeseries.csv"):
        shutil.copy(os.path.join(RUN, f), tmp_path / f)
    assert br.load_chute(str(tmp_path)).ratio > 0
    for name, keep, match in (("profile.csv", 0.5, "profile.csv:.*ends inside the flow"),
                              ("timeseries.csv", 0.5, "timeseries.csv:.*the file is cut")):
        lines = open(os.path.join(RUN, name)).read().splitlines(keepends=True)
        (tmp_path / name).write_text("".join(lines[:int(len(lines) * keep)]))  # cut at a row's end
        with pytest.raises(ValueError, match=match):
            br.load_chute(str(tmp_path))
        shutil.copy(os.path.join(RUN, name), tmp_path / name)
    # A row lost from the middle of the profile: no longer one grid.
    lines = open(os.path.join(RUN, "profile.csv")).read().splitlines(keepends=True)
    (tmp_path / "profile.csv").write_text("".join(lines[:10] + lines[11:]))
    with pytest.raises(ValueError, match="profile.csv: the heights y_m are not one uniform grid"):
        br.load_chute(str(tmp_path))


def test_the_base_a_run_was_on_reads_from_its_folder(tmp_path):
    for f in ("summary.json", "profile.csv", "timeseries.csv"):
        shutil.copy(os.path.join(RUN, f), tmp_path / f)
    assert br.load_chute(str(tmp_path)).base() is None  # a run from before base.csv
    made = br.generate_base("hex", 1.0, dim=3)
    made.write(str(tmp_path / "base.csv"))
    base = br.load_chute(str(tmp_path)).base()
    assert base.dim == 3
    assert np.array_equal(base.centres, made.centres)
    assert base.roughness(1.0).Ra == pytest.approx(made.roughness(1.0).Ra, abs=1e-12)
