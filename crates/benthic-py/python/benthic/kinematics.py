"""Animal kinematics (paper Fig. 1C-D, Table 1; docs/kinematics.md): tracked pelvis, mouth and
leg tips reduced to the per-individual means and standard deviations of Table 1, by the Rust
pipeline of ``benthic kinematics`` (``benthic_tasks::kinematics``).

* ``benthic.kinematics(files, **settings)``: tracking files, as ``benthic kinematics`` reads them
  (Kinovea's CSV and text exports, DeepLabCut single- and multi-animal CSV, SLEAP's analysis CSV,
  the plain CSV).
* :func:`reduce`: NumPy arrays, ``points`` of shape (frames, parts, 2) with ``time`` (s) or frame
  numbers (give ``fps``).
* :func:`from_movement`: a pose dataset of `movement <https://movement.neuroinformatics.dev>`_
  (``movement.io.load_poses.from_dlc_file``, ``from_sleap_file``, ``from_lp_file``, ...), every
  individual or one; the way DeepLabCut's ``.h5`` files reach the pipeline.

The keywords are the settings of ``benthic kinematics`` (``parts``, ``px_per_cm``, ``fps``,
``pcutoff``, ``y_axis``, ``view``, ``span``, ``steps``, ...); all return the :class:`benthic.Result`
of ``benthic.kinematics(files)`` (``individuals``, ``warnings``, ``table``, figures ``fig1c_NAME``,
``fig1d_NAME``, ``save(folder)``). This module adds no computation: it hands the arrays to Rust.
"""

import pathlib
import sys
import types

import numpy as np

from benthic import _benthic

__all__ = ["files", "reduce", "from_movement"]


def files(paths, **settings):
    """``benthic kinematics FILES``: the tracked files (one individual each) and the settings."""
    return _benthic.kinematics(paths, **settings)


def _track(name, time, parts, points, confidence, units, y_down):
    """One track as ``_benthic.kinematics_arrays`` reads it (which checks the arrays)."""
    return (str(name), time, parts, points, confidence, str(units), bool(y_down))


def reduce(points, time=None, *, parts, confidence=None, units="px", name="track", **settings):
    """Reduces one track given as arrays: ``points`` (frames, parts, 2) with NaN where missing,
    ``parts`` the names of its parts (the four of ``settings["parts"]`` among them), ``time`` in
    seconds per frame (``None``: frame numbers, give ``fps``), ``confidence`` (frames, parts)
    cut off at ``pcutoff`` like DeepLabCut's likelihood, ``units`` px, mm, cm or m. y grows upward
    unless ``y_axis="down"``."""
    t = _track(name, time, parts, points, confidence, units, False)
    return _benthic.kinematics_arrays([t], **settings)


def from_movement(ds, *, individual=None, units="px", name=None, **settings):
    """Reduces a ``movement`` pose dataset (``position`` with dims time, space, keypoints,
    individuals; ``confidence``; ``time`` in seconds, or frames with ``fps``): every individual
    (one row of Table 1 each, named ``NAME_INDIVIDUAL``) or the one named ``individual``. Image
    coordinates: y grows downward (``y_axis`` overrides); the confidence is cut off at
    ``pcutoff`` (0.6), as the CLI cuts DeepLabCut's likelihood. ``name`` defaults to the stem of
    the dataset's source file."""
    if not all(hasattr(ds, a) for a in ("attrs", "data_vars")) or "position" not in ds:
        raise ValueError(
            f"invalid ds = {type(ds).__name__}: expected a movement pose dataset (an xarray "
            "Dataset with position)"
        )
    if name is None:
        src = ds.attrs.get("source_file")
        name = pathlib.Path(str(src)).stem if src else "track"
    # The layout movement writes; without it xarray raised KeyError or "iteration over a 0-d array".
    dims = tuple(str(d) for d in ds["position"].dims)
    if not {"time", "space", "keypoints", "individuals"} <= set(dims):
        raise ValueError(
            f"invalid ds: position has dims {dims}: expected time, space, keypoints and "
            "individuals (a movement pose dataset)"
        )
    space = [str(c) for c in ds["space"].values]
    if not {"x", "y"} <= set(space):
        raise ValueError(f"invalid ds: space = {space}: expected the coordinates x and y")
    individuals = [str(i) for i in ds["individuals"].values]
    if individual is not None:
        if str(individual) not in individuals:
            raise ValueError(
                f"invalid individual = {individual!r}: expected one of the dataset's "
                f"individuals ({', '.join(individuals)})"
            )
        individuals = [str(individual)]
    seconds = ds.attrs.get("time_unit") == "seconds"
    time = np.asarray(ds["time"].values, dtype=np.float64) if seconds else None
    if not seconds and "fps" not in settings and ds.attrs.get("fps") is not None:
        settings["fps"] = float(ds.attrs["fps"])
    parts = [str(k) for k in ds["keypoints"].values]
    tracks = []
    for ind in individuals:
        pos = ds["position"].sel(individuals=ind, space=["x", "y"])
        points = pos.transpose("time", "keypoints", "space").values
        conf = None
        if "confidence" in ds:
            c = ds["confidence"].sel(individuals=ind).transpose("time", "keypoints").values
            if not np.all(np.isnan(c)):
                conf = c
        label = name if len(individuals) == 1 and individual is None else f"{name}_{ind}"
        tracks.append(_track(label, time, parts, points, conf, units, True))
    return _benthic.kinematics_arrays(tracks, **settings)


class _KinematicsModule(types.ModuleType):
    """``benthic.kinematics`` is this module and, called, ``benthic kinematics`` on files."""

    def __call__(self, files=None, **settings):
        """``benthic kinematics`` (Fig. 1C-D, Table 1): files and the pipeline settings (see
        :mod:`benthic.kinematics` for arrays and ``movement`` datasets)."""
        return _benthic.kinematics(files, **settings)


sys.modules[__name__].__class__ = _KinematicsModule
