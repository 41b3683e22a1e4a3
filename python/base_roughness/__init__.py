"""The base-roughness indicator R_a of bumpy bases for granular chute flows.

Jing, Kwok, Leung & Sobral, "Characterization of base roughness for granular
chute flows": R_a (Eqs. 1-9), R_p (Eq. 11), the slip classes, the bounds of
Fig. 9, the bases of Table I and the results of chute runs, on numpy arrays.
The same library as the programs ``dem2d`` and ``dem3d``: a value computed
here equals the programs' (``roughness --json``, ``base --json``).

Units are SI (m). Frames: this library's frame is x stream-wise, y up,
z span-wise (3D). Arrays given to it may be in any frame: ``vertical``
names the column that is up (``"z"``, ``"-z"``, ...); without it the
vertical is detected as for particle files (docs/base-files.md). A box is
the periodic lengths along the lateral axes, in the order of the columns
(``(Lx, Ly)`` for z up, ``(Lx, Lz)`` for y up; a number in 2D).

Arrays are read in place: float64, C-contiguous, finite, else ValueError
(``numpy.ascontiguousarray(a, dtype=float)`` makes one). Bad input raises
ValueError with the message the programs print; a file that cannot be read,
OSError. Warnings of the programs are ``RoughnessWarning``\\ s.
"""
from __future__ import annotations

import contextvars
import json
import os
import sys
import warnings
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _core
from ._location import DATA_RELATIVE
from .chute import ChuteRun, load_chute, read_csv_table

__version__: str = _core.__version__

__all__ = [
    "Base", "ChuteRun", "Roughness", "RoughnessWarning", "bounds", "data_directory", "generate_base",
    "load_chute", "phi_0", "profile_base", "read_base", "read_csv_table", "roughness", "slip_class", "thresholds", "write_base",
]

# The installed package finds the installed data beside it ($DEM_DATA_DIR wins).
if DATA_RELATIVE is not None:
    _core.set_data_directory(os.path.normpath(os.path.join(os.path.dirname(__file__), DATA_RELATIVE)))

Box = Union[float, Sequence[float]]


class RoughnessWarning(UserWarning):
    """A warning the programs print (trapping voids, a box replaced, ...)."""


_HERE = os.path.dirname(os.path.abspath(__file__))
# The warnings a base has raised already (Base.roughness sets it for its call).
_RAISED: contextvars.ContextVar[Optional[set]] = contextvars.ContextVar("raised", default=None)


def _warn(messages: Sequence[str]) -> None:
    """Each message as a RoughnessWarning at the caller's line (the first
    frame outside this package), once per base: a message the base raised
    already (when it was generated or read) is not raised again."""
    level, frame = 1, sys._getframe(0)
    while frame is not None and os.path.dirname(os.path.abspath(frame.f_code.co_filename)) == _HERE:
        frame, level = frame.f_back, level + 1
    raised = _RAISED.get()
    for m in messages:
        if raised is not None and m in raised:
            continue
        warnings.warn(m, RoughnessWarning, stacklevel=level)
        if raised is not None:
            raised.add(m)


def _dim_of(centres: Any, dim: Optional[int]) -> int:
    if dim is not None:
        if dim not in (2, 3):
            raise ValueError(f"dim: expected 2 or 3, got {dim}")
        return dim
    shape = getattr(centres, "shape", None)
    if shape is None or len(shape) != 2 or shape[1] not in (2, 3):
        raise ValueError(f"centres: expected a numpy array of shape (N, 2) or (N, 3), got shape {shape}"
                         " (or give dim)")
    return int(shape[1])


def _words(options: Dict[str, Any]) -> List[str]:
    """Keyword arguments as the programs' options: ``fixed_only=True`` is
    ``--fixed-only``, ``types=[1, 3]`` is ``--types 1,3``."""
    words: List[str] = []
    for key, value in options.items():
        if value is None or value is False:
            continue
        words.append("--" + key.replace("_", "-"))
        if value is True:
            continue
        if isinstance(value, (list, tuple)):
            words.append(",".join(str(v) for v in value))
        else:
            words.append(str(value))
    return words


def data_directory() -> str:
    """The data directory in use (slip thresholds, presets): ``$DEM_DATA_DIR``,
    else the installed one, else the source tree's ``data/``."""
    return _core.data_directory()


def thresholds(path: Optional[str] = None) -> Dict[str, Any]:
    """The slip-class thresholds (``slip_thresholds.json``; ``path`` another file):
    ``Ra_slip_below``, ``Ra_non_slip_from``, ``Rp_non_slip_above``, ``source``."""
    return _core.thresholds(path or "")


@dataclass
class Roughness:
    """The roughness of a base at one size ratio Phi.

    Attributes:
        Ra: the roughness indicator R_a (Eq. 9: the layers' R_aj of Eq. 8a
            folded from the flat plane up).
        Rp: R_p (Eq. 11), the layers as equivalent regular voids.
        cls: the slip class of R_a: ``"slip"``, ``"transition"`` or
            ``"non-slip"`` (sections III.E-F, thresholds()).
        Rp_non_slip: whether R_p predicts a non-slip base (section IV.A).
        layers: per layer, bottom first (the flat plane, index 1, first when
            ``substrate="flat"``), the values of the JSON report: ``index``,
            ``kind``, ``particles``, ``voids``, ``height`` (m), ``critical_void``
            (A_cr m^2 or L_cr m), ``Ra_mean`` (R_aj), ``Ra_std``, ``w`` (w_j,
            Eq. 8b), ``eta``, ``c``, ``Rp``, ``Ra_folded``, ...
        Ra_ij: local roughness R_aij of every void (Eq. 7, capped), layer
            after layer.
        w_ij: its weight w_ij (Eq. 8b).
        area_ij: its size: the area A_ij of a Delaunay triangle (3D, m^2) or
            the length L_ij of a gap (2D, m).
        layer_ij: the layer of the void (paper numbering, lowest particle
            layer 2).
        void_particles: (n_voids, 3) in 3D, (n_voids, 2) in 2D: the rows of
            ``centres`` spanning each void.
        particle_layer: the 0-based particle layer of every row of ``centres``.
        report: the whole report, the object ``roughness --json`` prints.
        warnings: what the programs would warn about.
    """

    Ra: float
    Rp: float
    cls: str
    Rp_non_slip: bool
    layers: List[Dict[str, Any]]
    Ra_ij: np.ndarray
    w_ij: np.ndarray
    area_ij: np.ndarray
    layer_ij: np.ndarray
    void_particles: np.ndarray
    particle_layer: np.ndarray
    report: Dict[str, Any]
    warnings: List[str] = field(default_factory=list)


def roughness(centres: np.ndarray, diameters: Union[np.ndarray, float], box: Box, phi: float, *,
              dim: Optional[int] = None, convention: str = "geometric", critical: Optional[str] = None,
              delta: float = 1.0, substrate: str = "flat", vertical: Optional[str] = None,
              layer_tolerance: float = 0.5, triangulation: str = "images", mean_diameter: bool = False,
              thresholds: Optional[str] = None, wall: Optional[float] = None,
              labels: Optional[Sequence[int]] = None) -> Roughness:
    """R_a, R_p and the slip class of a base of spheres (3D) or discs (2D).

    Args:
        centres: (N, 3) or (N, 2) float64 array of particle centres, m.
        diameters: (N,) float64 array, or one number: the base particles'
            diameter d, m (one size; ``mean_diameter=True`` accepts a
            polydisperse base at its mean).
        box: the periodic lengths along the lateral axes, m (module doc).
        phi: the size ratio Phi = d_p / d of flow to base particles.
        dim: 2 or 3; default: from ``centres.shape``.
        convention: 3D reading of the most stable void A_m (Eq. 2b):
            ``"geometric"`` or ``"printed"`` (docs/definitions.md).
        critical: the critical void (2D length L_cr, 3D area A_cr):
            ``"standard"`` (Eq. 6), ``"arcs"`` (Eq. 14; 3D: spherical caps) or
            ``"staggered"`` (Eq. 15; 3D: the double layer), with ``delta``
            the arcs' height or the staggered layer's thickness over d
            (docs/definitions.md).
        substrate: ``"flat"``, the flat plane under the base (layer 1), or
            ``"repeat"``, the lowest layer continuing below.
        vertical: the column that is up (``"y"``, ``"z"``, ``"-z"``, ...);
            default: detected (docs/base-files.md).
        layer_tolerance: the layer rule: centroids within this many d above
            a layer's lowest join it.
        triangulation: 3D voids: ``"images"`` or ``"periodic"`` (CGAL).
        thresholds: another slip-threshold file (JSON).
        wall: the height of the flat plane along ``vertical`` (m); default:
            the bottom of the lowest particle.
        labels: explicit layer labels (ordinal, lowest = lowest layer).

    Returns:
        Roughness: R_a and every per-layer and per-void value.
    """
    d = _dim_of(centres, dim)
    out = _core.roughness(d, centres, diameters, box, float(phi), vertical, convention, critical, float(delta),
                          substrate, float(layer_tolerance), triangulation, bool(mean_diameter), thresholds or "",
                          None if wall is None else float(wall), None if labels is None else list(labels))
    report = json.loads(out["json"])
    _warn(out["warnings"])
    return Roughness(Ra=report["Ra"], Rp=report["Rp"], cls=report["class"], Rp_non_slip=report["Rp_non_slip"],
                     layers=report["layers"], Ra_ij=out["Ra_ij"], w_ij=out["w_ij"], area_ij=out["area_ij"],
                     layer_ij=out["layer_ij"], void_particles=out["void_particles"],
                     particle_layer=out["particle_layer"], report=report, warnings=list(out["warnings"]))


@dataclass
class Base:
    """A base: its particles in this library's frame (x stream-wise, y up,
    z span-wise), m.

    Attributes:
        centres: (N, dim) array of centres.
        diameters: (N,) array of diameters.
        box: the periodic lengths (L,) or (L, W), m; None when the file gave none.
        wall: the height y of the flat plane under the base, when given.
        labels: explicit layer labels, when the file had them.
        critical: the critical-void model the base is built for,
            ``(kind, delta)``, when it has one (staggered layers and arcs,
            2D or 3D).
        source: how a file was read (the report's ``source`` object).
        report: for a generated base, its report (``base --json``: ``Hb``,
            ``eta``, ``Ra``, ``Rp``, ``class``, ``roughness``, ...).
    """

    centres: np.ndarray
    diameters: np.ndarray
    box: Optional[Tuple[float, ...]]
    wall: Optional[float] = None
    labels: Optional[np.ndarray] = None
    critical: Optional[Tuple[str, float]] = None
    source: Optional[Dict[str, Any]] = None
    report: Optional[Dict[str, Any]] = None
    _raised: set = field(default_factory=set, repr=False, compare=False)

    @property
    def dim(self) -> int:
        return int(self.centres.shape[1])

    def roughness(self, phi: float, **options: Any) -> Roughness:
        """R_a of this base at size ratio ``phi`` (options as roughness())."""
        if self.box is None and "box" not in options:
            raise ValueError("this base has no periodic box: give box=")
        if self.critical is not None and "critical" not in options:
            options["critical"], options["delta"] = self.critical
        options.setdefault("wall", self.wall)
        options.setdefault("labels", None if self.labels is None else self.labels.tolist())
        box = options.pop("box", self.box)
        token = _RAISED.set(self._raised)
        try:
            return roughness(self.centres, self.diameters, box, phi, vertical="y", **options)
        finally:
            _RAISED.reset(token)

    def write(self, path: str, *, format: str = "auto", phi: Optional[float] = None) -> None:
        """Writes the base (write_base())."""
        if self.box is None:
            raise ValueError("this base has no periodic box to write")
        critical, delta = self.critical if self.critical is not None else (None, 1.0)
        write_base(path, self.centres, self.diameters, self.box, format=format, vertical="y", wall=self.wall,
                   labels=None if self.labels is None else self.labels.tolist(), phi=phi, critical=critical,
                   delta=delta)


def _base_of(out: Dict[str, Any]) -> Base:
    box = out["box"]
    return Base(centres=out["centres"], diameters=out["diameters"], box=None if box is None else tuple(box),
                wall=out["wall"], labels=out["labels"],
                critical=None if out["critical"] is None else tuple(out["critical"]))


def read_base(path: str, format: str = "auto", *, dim: int = 3, **options: Any) -> Base:
    """Reads a base from a particle file, as ``roughness --base`` does.

    Formats (``format``, default detected from the content): this project's
    CSV, plain text, LAMMPS data and dump files (gzipped too), LIGGGHTS
    dumps, VTK (.vtp, .vtu, legacy .vtk), MercuryDPM .data files.

    Args:
        path: the file.
        format: ``auto``, ``csv``, ``xyzr`` (plain text), ``lammps-data``,
            ``lammps-dump``, ``vtk``, ``mercury``.
        dim: 3 (spheres) or 2 (discs).
        **options: the reading options of the programs, underscores for
            dashes: ``vertical="z"``, ``streamwise="x"``, ``types=[1, 3]``,
            ``fixed_only=True``, ``below=0.01``, ``frame="last"``,
            ``columns="x,y,z,d"``, ``length_unit="mm"``, ``scale=0.001``
            (docs/base-files.md).

    Returns:
        Base: in this library's frame, with ``source`` saying how it was read.
    """
    if dim not in (2, 3):
        raise ValueError(f"dim: expected 2 or 3, got {dim}")
    out = _core.read_base(dim, os.fspath(path), _words({"format": format, **options}))
    base = _base_of(out)
    token = _RAISED.set(base._raised)
    try:
        _warn(out["warnings"])
    finally:
        _RAISED.reset(token)
    base.source = json.loads(out["source"])
    return base


def write_base(path: str, centres: np.ndarray, diameters: Union[np.ndarray, float], box: Box, *,
               format: str = "auto", dim: Optional[int] = None, vertical: Optional[str] = None,
               wall: Optional[float] = None, labels: Optional[Sequence[int]] = None,
               phi: Optional[float] = None, critical: Optional[str] = None, delta: float = 1.0) -> None:
    """Writes a base, atomically: ``.csv`` (this project's CSV, with its box
    line), ``.data`` (LAMMPS data file, atom_style sphere, for read_data) or
    ``.vtp`` (VTK PolyData for ParaView, each particle with its layer and
    R_a: needs ``phi``). Arrays and ``critical``, ``delta`` (the
    critical-void model the base is built for, its ``# critical`` line) as
    roughness(); the file is in this library's frame (y up)."""
    d = _dim_of(centres, dim)
    _core.write_base(d, os.fspath(path), centres, diameters, box, vertical,
                     None if wall is None else float(wall), None if labels is None else list(labels), format,
                     None if phi is None else float(phi), critical, float(delta))


def generate_base(type: str, phi: float = 1.0, *, dim: int = 3, thresholds: Optional[str] = None,
                  **options: Any) -> Base:
    """Generates a base of the paper's Table I, as ``base --type`` does.

    Args:
        type: 3D ``poured`` (Sets 1-6, 10), ``layer`` and ``two-layer``
            (Set 7), ``hex``, ``optimal`` (Set 8), ``flat`` (Set 9); 2D
            ``line`` (Set 11), ``staggered``, ``arcs`` (Figs. 17-18),
            ``optimal``, ``poured``, ``flat`` (docs/table1-bases.md).
        phi: the size ratio Phi = d_p / d the base is made for.
        dim: 3 or 2.
        **options: the generator options of ``base``, underscores for dashes:
            ``d`` (m; default d_p / Phi with d_p = 5 mm), ``box_x``,
            ``box_z`` (m; default 30 and 10 d_p), ``hb`` (poured: H_b / d),
            ``eta`` (layer), ``orientation`` (hex), ``eps`` (spacing
            L_ij / d - 1), ``delta`` (2D), ``layers``, ``base_seed`` (old name ``seed``),
            ``mc_sweeps``.

    Returns:
        Base: in this library's frame (top of the base at y = 0), with
        ``report`` the object ``base --json`` prints (``Ra``, ``Rp``,
        ``class``, ``Hb``, ``eta``, the full ``roughness`` report).
    """
    if dim not in (2, 3):
        raise ValueError(f"dim: expected 2 or 3, got {dim}")
    out = _core.generate_base(dim, str(type), _words({"phi": phi, **options}), thresholds or "")
    base = _base_of(out)
    token = _RAISED.set(base._raised)
    try:
        _warn(out["warnings"])
    finally:
        _RAISED.reset(token)
    base.report = json.loads(out["report"])
    return base


def profile_base(type: str, phi: float = 1.0, *, thresholds: Optional[str] = None,
                 **options: Any) -> Dict[str, Any]:
    """R_a of a 2D base of section IV.D that is a profile, not a line of
    discs, as ``dem2d base --type T --json`` reports it (generate_base
    refuses these: the engine does not take them).

    Args:
        type: ``triangles`` (Fig. 17b: isosceles teeth of width b = d,
            height ``delta`` b, apex spacing (1 + ``eps``) b) or ``drum``
            (Fig. 17d: beads of diameter d inside a drum wall of radius
            ``drum_radius`` m, chords (1 + ``eps``) d).
        phi: the size ratio Phi = d_p / d (d_p / b for the teeth).
        **options: ``d`` (m), ``eps``, ``delta``, ``drum_radius``, as
            ``base``'s options with underscores for dashes.

    Returns:
        dict: ``Ra``, ``class``, ``method`` and the lengths of the type
        (``L_m``, ``L_cr``, ``Rai``... for the teeth; ``l_m``, ``l_cr``,
        ``beads``... for the drum; docs/definitions.md).
    """
    return json.loads(_core.profile_base(str(type), _words({"phi": phi, **options}), thresholds or ""))


def bounds(phi: float, dim: int = 3, convention: str = "geometric") -> Dict[str, float]:
    """The bounds of R_a at size ratio Phi (Fig. 9; ``bounds`` command):
    ``lower`` (a close-packed layer), ``upper`` (the cap of Eq. 7b, reached
    by the optimal packing), ``dense_on_flat`` (a close-packed layer folded on
    the flat plane, Eq. 9), ``eta_optimal`` (the optimal packing's density,
    Eq. 10) and ``eps_optimal`` (its spacing); the keys of ``bounds --json``."""
    return json.loads(_core.bounds(dim, float(phi), convention))


def phi_0() -> float:
    """Phi_0 = 2/sqrt(3) - 1: the largest flow sphere that percolates through
    a close-packed 3D layer (section III.C)."""
    return _core.phi_0()


def slip_class(Ra: float, thresholds: Optional[str] = None) -> str:
    """The slip class of a value of R_a: ``"slip"`` (Zone I),
    ``"transition"`` (Zone II) or ``"non-slip"`` (Zone III), by the
    thresholds of ``slip_thresholds.json`` (or the file ``thresholds``)."""
    return _core.slip_class(float(Ra), thresholds or "")
