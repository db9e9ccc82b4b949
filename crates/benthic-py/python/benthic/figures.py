"""The figures of ``benthic-figures``, drawn from the results of :mod:`benthic` (no drawing code in
Python: each function picks a recipe of the Rust crate for a result).

>>> import benthic, benthic.figures
>>> d = benthic.bifurcation(alpha0=2.25)
>>> benthic.figures.bifurcation(d).save("fig3.svg")      # or .png; .svg() -> str, .png() -> bytes

Every function returns a :class:`Figure` (``save(path)``, ``svg()``, ``png()``, ``rgb()``,
``resized(width, height)``; shown inline by Jupyter). ``result.figure(name)`` is the same.
"""

from __future__ import annotations

from benthic._benthic import Figure, Result, walk_gif

__all__ = [
    "Figure",
    "basins",
    "bifurcation",
    "drag",
    "energy",
    "figure",
    "leg_angles",
    "orbit_diagram",
    "snapshots",
    "trajectory",
    "two_param",
    "walk_gif",
]


def figure(result: Result, name: str | None = None) -> Figure:
    """The figure ``name`` of any result (default: its first); ``result.figures`` lists them."""
    if not isinstance(result, Result):
        raise ValueError(
            f"invalid result = {type(result).__name__}: expected a benthic.Result "
            "(what benthic.bifurcation(...), benthic.simulate(...), ... return)"
        )
    return result.figure(name)


def _of(kind: str, name: str):
    def make(result: Result) -> Figure:
        if not isinstance(result, Result) or result.kind != kind:
            got = result.kind if isinstance(result, Result) else type(result).__name__
            raise ValueError(
                f"invalid result = {got}: benthic.figures.{make.__name__} draws a "
                f"benthic.{kind}(...) result"
            )
        return result.figure(name)

    make.__name__ = name
    make.__doc__ = f"The {name!r} figure of a ``benthic.{kind}(...)`` result."
    return make


#: Fig. 3: branches (stable solid, unstable dashed) and special points of ``benthic.bifurcation``.
bifurcation = _of("bifurcation", "bifurcation")
#: Fig. S2: one diagram per drag value of ``benthic.drag``.
drag = _of("drag", "fig_s2")
#: The regime map and the fold / period-doubling curves of ``benthic.two_param``.
two_param = _of("two_param", "two_param")
#: The basins of the slow and fast gaits of ``benthic.basins``.
basins = _of("basins", "basins")
#: The orbit diagram and Lyapunov exponents of ``benthic.orbit_diagram``.
orbit_diagram = _of("orbit_diagram", "orbit_diagram")
#: Centre of mass and footfalls of ``benthic.simulate`` (Fig. 1C look).
trajectory = _of("simulate", "trajectory")
#: Leg angles over time of ``benthic.simulate`` (Fig. 1D look).
leg_angles = _of("simulate", "leg_angles")
#: Energy bookkeeping of ``benthic.simulate``.
energy = _of("simulate", "energy")
#: Snapshots of the walker on its path (Fig. 2B) of ``benthic.simulate``.
snapshots = _of("simulate", "snapshots")
