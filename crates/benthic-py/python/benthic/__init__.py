"""Models of benthic bipedalism (Giardina and Mahadevan) in Python.

Everything is computed by the benthic Rust crates (``benthic-model``, ``benthic-analysis``,
``benthic-rl``) through the compiled module :mod:`benthic._benthic`; this package adds no physics
of its own. Units are nondimensional unless a docstring says otherwise: speeds in ``omega L``,
torques ``gamma = T / (m omega^2 L^2)``, time in stances.

* :class:`StepMap`: the step map (paper eq. 2), its multiplier (eq. 5), ``iterate`` and ``run``
  (energy bookkeeping), with optional fluid drag ``kappa``.
* :func:`fixed_points` (eq. 4), :func:`bifurcation_diagram` (Fig. 3: branches and special points),
  :func:`zero_cost_gaits`.
* :class:`Walker`: the planar stance-and-impact engine and its sampled trajectories.
* :class:`DragBody`, :func:`stance_motion`, :func:`terminal_speed`, :func:`critical_drag`: drag.
* :class:`Env`, :class:`VecEnv`: the learning environment of the paper's Methods;
  :mod:`benthic.envs` wraps them as the Gymnasium environment ``benthic/SkateWalk-v0``
  (requires ``gymnasium``).
"""

from benthic._benthic import (
    ENV_SETTINGS,
    DragBody,
    Env,
    StepMap,
    VecEnv,
    Walker,
    __version__,
    bifurcation_diagram,
    critical_drag,
    fixed_points,
    stance_motion,
    terminal_speed,
    zero_cost_gaits,
)

__all__ = [
    "ENV_SETTINGS",
    "DragBody",
    "Env",
    "StepMap",
    "VecEnv",
    "Walker",
    "__version__",
    "bifurcation_diagram",
    "critical_drag",
    "fixed_points",
    "stance_motion",
    "terminal_speed",
    "zero_cost_gaits",
]


def __getattr__(name: str):
    # `benthic.envs` needs gymnasium, which `import benthic` does not: import it on first use.
    if name == "envs":
        import importlib

        return importlib.import_module("benthic.envs")
    raise AttributeError(f"module 'benthic' has no attribute {name!r}")
