"""Models of benthic bipedalism (Giardina and Mahadevan) in Python.

Everything is computed by the benthic Rust crates through the compiled module
:mod:`benthic._benthic`; this package adds no physics, no validation and no drawing of its own.
Every subcommand of the ``benthic`` CLI has a function here named after it, over the same library
task (``benthic_tasks``): its keywords are the task's settings (the serde form, which is also the
subcommand's TOML / JSON form), bad values raise ``ValueError`` with the library's one-line
message, and it returns a :class:`Result` (NumPy arrays of the main series, ``summary`` /
``to_dict()`` with the content of the CLI's ``--json``, ``save(folder)`` writing the CLI's files,
``figure()`` drawing the CLI's figures; see :mod:`benthic.figures`).

* :func:`fixed_points` (``fixed-points``), :func:`iterate`, :func:`bifurcation` (Fig. 3),
  :func:`drag` (Fig. S2, ``critical=True``), :func:`two_param`, :func:`basins`,
  :func:`orbit_diagram`, :func:`simulate`, :func:`robot` (Fig. 6), :func:`kinematics` (Fig. 1C-D,
  Table 1; the module :mod:`benthic.kinematics` also takes NumPy arrays and ``movement`` pose
  datasets), :func:`train` (DDPG, Fig. 5), :func:`rollout`, :func:`study` (the learning studies),
  :func:`reproduce` (every figure and table of the paper), :func:`explore` (the interactive
  explorer, served to the browser and shown inline in Jupyter); :func:`capabilities` lists them
  all.
* :class:`StepMap`: the step map (paper eq. 2), its multiplier (eq. 5), ``iterate`` and ``run``;
  :func:`bifurcation_diagram` (any parameter, continuation settings), :func:`zero_cost_gaits`.
* :class:`Walker`: the planar stance-and-impact engine, its trajectories and ``render()``.
* :class:`DragBody`, :func:`stance_motion`, :func:`terminal_speed`, :func:`critical_drag`: drag.
* :class:`Env`, :class:`VecEnv`: the learning environment of the paper's Methods;
  :mod:`benthic.envs` wraps them as the Gymnasium environment ``benthic/SkateWalk-v0``
  (requires ``gymnasium``).
"""

from benthic import _benthic
from benthic._benthic import (
    ENV_SETTINGS,
    DragBody,
    Env,
    Explorer,
    Figure,
    Result,
    StepMap,
    VecEnv,
    Walker,
    __version__,
    basins,
    bifurcation,
    bifurcation_diagram,
    critical_drag,
    defaults,
    drag,
    explore,
    fixed_points,
    iterate,
    orbit_diagram,
    reproduce,
    robot,
    rollout,
    simulate,
    study,
    synthetic_tracks,
    train,
    stance_motion,
    terminal_speed,
    two_param,
    zero_cost_gaits,
)
from benthic import kinematics  # a module, callable as benthic kinematics on files

__all__ = [
    "ENV_SETTINGS",
    "DragBody",
    "Env",
    "Explorer",
    "Figure",
    "Result",
    "StepMap",
    "VecEnv",
    "Walker",
    "__version__",
    "basins",
    "bifurcation",
    "bifurcation_diagram",
    "capabilities",
    "critical_drag",
    "defaults",
    "drag",
    "explore",
    "fixed_points",
    "iterate",
    "kinematics",
    "orbit_diagram",
    "reproduce",
    "robot",
    "rollout",
    "synthetic_tracks",
    "train",
    "simulate",
    "stance_motion",
    "study",
    "terminal_speed",
    "two_param",
    "zero_cost_gaits",
]


def _capabilities():
    """The table ``benthic_tasks::capabilities::CAPABILITIES``: one dict per CLI subcommand with
    ``cli`` (the subcommand), ``python`` (the function of this package) and ``what``."""
    return _benthic._capabilities()


def capabilities():
    """Every CLI subcommand and its function here, as ``(cli, python, what)`` tuples."""
    return [(c["cli"], c["python"], c["what"]) for c in _benthic._capabilities()]


def __getattr__(name: str):
    # `benthic.envs` needs gymnasium, which `import benthic` does not: import it on first use.
    if name in ("envs", "figures"):
        import importlib

        return importlib.import_module(f"benthic.{name}")
    raise AttributeError(f"module 'benthic' has no attribute {name!r}")
