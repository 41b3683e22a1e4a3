"""Results of a chute run (``dem2d|dem3d chute`` or ``analyze``) as numpy arrays.

The column names are those of the files (docs/chute.md): nothing is renamed,
so ``run.profile["vx_m_s"]`` is the column ``vx_m_s`` of ``profile.csv``.
"""
from __future__ import annotations

import csv
import json
import math
import os
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional

import numpy as np

__all__ = ["ChuteRun", "load_chute", "read_csv_table"]


def _number(text: str) -> Optional[float]:
    try:
        return float(text)
    except ValueError:
        return None


def read_csv_table(path: str) -> np.ndarray:
    """A CSV file with a header row as a numpy structured array.

    Every column whose values are all numbers (``nan``, ``inf`` included) is
    float64, any other column a string; the field names are the header's,
    unchanged. Raises OSError when the file cannot be read and ValueError,
    naming the file and line, for a row with another number of fields than
    the header or a file without a header.
    """
    with open(path, newline="", encoding="utf-8") as f:
        rows = list(csv.reader(f))
    if not rows or not rows[0]:
        raise ValueError(f"{path}:1: no header row")
    header = [h.strip() for h in rows[0]]
    if len(set(header)) != len(header):
        raise ValueError(f"{path}:1: a column name appears twice in the header")
    body = rows[1:]
    for i, row in enumerate(body):
        if len(row) != len(header):
            raise ValueError(f"{path}:{i + 2}: {len(row)} fields, the header has {len(header)}")
    columns: List[Any] = []
    dtypes = []
    for k, name in enumerate(header):
        values = [row[k] for row in body]
        numbers = [_number(v) for v in values]
        if all(x is not None for x in numbers):
            columns.append(numbers)
            dtypes.append((name, np.float64))
        else:
            width = max((len(v) for v in values), default=1)
            columns.append(values)
            dtypes.append((name, f"U{max(width, 1)}"))
    table = np.empty(len(body), dtype=dtypes)
    for (name, _), values in zip(dtypes, columns):
        table[name] = values
    return table


@dataclass
class ChuteRun:
    """One chute run's output folder, read.

    Attributes:
        path: the folder.
        summary: ``summary.json`` as a dict (steady state, ``v_xb``, ``v_xs``,
            their ratio, flow state, flow height, rheology; docs/chute.md).
        profile: ``profile.csv``, one row per height bin.
        timeseries: ``timeseries.csv``, one row per sample in time.
        files: every file of the folder, by name.

    ``base()`` reads the base the run was on (``base.csv``).
    """

    path: str
    summary: Dict[str, Any]
    profile: np.ndarray
    timeseries: np.ndarray
    files: List[str] = field(default_factory=list)

    @property
    def ratio(self) -> float:
        """``v_xb / v_xs``: the summary's ``ratio``; nan when the run has
        none (a flow not steady: its last state's is
        ``summary["last_state"]["ratio"]``)."""
        value = self.summary.get("ratio")
        return math.nan if value is None else float(value)

    def base(self):
        """The base the run was on: its ``base.csv`` (which ``chute``,
        ``analyze`` and ``--engine lammps`` write into the run's folder),
        read by :func:`read_base` in the run's dimension; ``None`` for a
        folder without it (a run of an earlier version)."""
        path = os.path.join(self.path, "base.csv")
        if not os.path.isfile(path):
            return None
        from . import read_base  # the package imports this module first
        return read_base(path, "csv", dim=int(self.summary.get("dim", 3)))


def load_chute(path: str) -> ChuteRun:
    """Reads the output folder of ``chute`` or ``analyze``.

    Raises OSError when the folder or one of ``summary.json``,
    ``profile.csv``, ``timeseries.csv`` is missing (a run still going, or
    stopped before it wrote them), ValueError for a malformed file.
    """
    if not os.path.isdir(path):
        raise OSError(f"{path}: not a folder (give the --out folder of a chute or analyze run)")
    missing = [f for f in ("summary.json", "profile.csv", "timeseries.csv")
               if not os.path.isfile(os.path.join(path, f))]
    if missing:
        raise OSError(f"{path}: no {', '.join(missing)} (not a finished chute or analyze run)")
    summary_path = os.path.join(path, "summary.json")
    with open(summary_path, encoding="utf-8") as f:
        try:
            summary = json.load(f)
        except json.JSONDecodeError as e:
            raise ValueError(f"{summary_path}:{e.lineno}: not valid JSON: {e.msg}") from None
    if not isinstance(summary, dict) or "flow_state" not in summary or "inputs" not in summary:
        raise ValueError(f"{summary_path}: not the summary of a chute or analyze run (no flow_state or inputs)")
    run = ChuteRun(
        path=path,
        summary=summary,
        profile=read_csv_table(os.path.join(path, "profile.csv")),
        timeseries=read_csv_table(os.path.join(path, "timeseries.csv")),
        files=sorted(os.listdir(path)),
    )
    _check_whole(run)
    return run


def _check_whole(run: ChuteRun) -> None:
    """ValueError naming the file when profile.csv or timeseries.csv is cut:
    the files are written whole (atomically), so a cut one was damaged after.
    The profile runs from the flat plane to 2 d_p above the highest flow
    particle, on a uniform grid: it ends where there is no material; the time
    series ends at the summary's simulated time."""
    profile_path = os.path.join(run.path, "profile.csv")
    p = run.profile
    names = p.dtype.names or ()
    if len(p) < 2 or "y_m" not in names or "phi" not in names:
        raise ValueError(f"{profile_path}: {len(p)} rows, not a whole profile (no y_m and phi over the depth)")
    y = p["y_m"].astype(float)
    steps = np.diff(y)
    if not np.all(steps > 0) or np.max(steps) - np.min(steps) > 1e-6 * max(abs(np.max(steps)), 1e-300):
        raise ValueError(f"{profile_path}: the heights y_m are not one uniform grid (rows lost or out of order)")
    phi = p["phi"].astype(float)
    if np.nanmax(phi) > 0 and phi[-1] > 1e-3 * np.nanmax(phi):
        raise ValueError(f"{profile_path}:{len(p) + 1}: the profile ends inside the flow (packing fraction "
                         f"{phi[-1]:.3g} at its last row, y = {y[-1]:.6g} m): the file is cut")
    series_path = os.path.join(run.path, "timeseries.csv")
    t = run.timeseries
    end = run.summary.get("simulated_time")
    if len(t) == 0 or "time_s" not in (t.dtype.names or ()):
        raise ValueError(f"{series_path}: no rows")
    if isinstance(end, (int, float)) and abs(float(t["time_s"][-1]) - end) > 1e-6 * max(1.0, abs(end)):
        raise ValueError(f"{series_path}:{len(t) + 1}: the time series ends at {float(t['time_s'][-1]):.6g} s, "
                         f"the summary at {end:.6g} s: the file is cut")
