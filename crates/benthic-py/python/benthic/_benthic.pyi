"""Type stubs of the compiled module ``benthic._benthic`` (Rust, PyO3)."""

from typing import Any, Dict, List, Literal, Optional, Sequence, Tuple, TypedDict, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str
#: Every keyword argument of ``Env`` / ``VecEnv`` / ``SkateWalk-v0`` (the ``EnvConfig`` fields).
ENV_SETTINGS: List[str]

FloatArray = npt.NDArray[np.float64]
ArrayLike = npt.ArrayLike
Sweep = Literal["consistent", "velocity-only", "velocity_only"]
Impact = Literal["magnitude", "signed"]
LegLike = Union[int, float, Literal["left", "right"]]
RangeLike = Union[Tuple[float, float], Tuple[float, float, Literal["linear", "log"]], Dict[str, Any]]

class FixedPointDict(TypedDict):
    v: float
    multiplier: float
    stability: Literal["stable", "unstable", "neutral"]
    family: int
    multiplicity: int
    delta: float
    cost_of_transport: float
    residual: float

class SpecialPointDict(TypedDict):
    branch: int
    kind: Literal["fold", "zero_cost_fold", "branch_point", "period_doubling", "kink"]
    label: str
    param: float
    v: float
    orbit: FloatArray
    multiplier: float
    period: int
    param_tolerance: float
    v_tolerance: float

class BranchDict(TypedDict):
    period: int
    param: FloatArray
    v: FloatArray
    orbit: FloatArray
    multiplier: FloatArray
    stable: npt.NDArray[np.bool_]
    ends: Tuple[str, str]
    special_points: List[SpecialPointDict]

class DiagramDict(TypedDict):
    parameter: Literal["gamma", "alpha0", "kappa"]
    alpha0: float
    gamma: float
    kappa: float
    branches: List[BranchDict]
    special_points: List[SpecialPointDict]

class PartialsDict(TypedDict):
    value: float
    d_speed: float
    d_gamma: float
    d_alpha0: float
    d_kappa: float

class RangeDict(TypedDict):
    lo: float
    hi: float
    scaling: Literal["linear", "log"]

class EnvConfigDict(TypedDict):
    target_speed: float
    speed_weight: float
    progress_weight: float
    torque: RangeDict
    omega: RangeDict
    alpha0: RangeDict
    lateral_bound: float
    max_steps: int
    obs_scale: List[float]

class StateDict(TypedDict):
    time: float
    position: Tuple[float, float]
    velocity: Tuple[float, float]
    heading: float
    heading_rate: float

class StanceDict(TypedDict):
    leg: int
    torque: float
    frequency: float
    alpha0: float
    foot: Tuple[float, float]
    start: StateDict
    end: StateDict
    w_start: float
    w_end: float
    swept_angle: float
    impact_loss: float
    torque_work: float
    drag_loss: float

class StepInfo(TypedDict):
    step: int
    state: List[float]
    leg: int
    torque: float
    omega: float
    alpha0: float
    gamma: float
    v: float
    foot: Tuple[float, float]
    delta_y: float
    swept_angle: float
    impact_loss: float
    torque_work: float

class CriticalDragDict(TypedDict):
    alpha0: float
    kappa: float
    gamma: float
    v: float
    residual: List[float]
    kappa_step: float
    kappa_bisection: float
    cd: float

class StepMap:
    """The post-impact speed map (paper eq. 2) with optional drag ``kappa``."""

    def __init__(
        self, alpha0: float, gamma: float, kappa: float = 0.0, sweep: Sweep = "consistent", impact: Impact = "magnitude"
    ) -> None: ...
    @property
    def alpha0(self) -> float: ...
    @property
    def gamma(self) -> float: ...
    @property
    def kappa(self) -> float: ...
    @property
    def sweep(self) -> str: ...
    @property
    def impact(self) -> str: ...
    def replace(
        self,
        *,
        alpha0: Optional[float] = None,
        gamma: Optional[float] = None,
        kappa: Optional[float] = None,
        sweep: Optional[Sweep] = None,
        impact: Optional[Impact] = None,
    ) -> "StepMap": ...
    @overload
    def next(self, v: float) -> float: ...
    @overload
    def next(self, v: ArrayLike) -> FloatArray: ...
    @overload
    def multiplier(self, v: float) -> float: ...
    @overload
    def multiplier(self, v: ArrayLike) -> FloatArray: ...
    @overload
    def impact_angle(self, v: float) -> float: ...
    @overload
    def impact_angle(self, v: ArrayLike) -> FloatArray: ...
    def partials(self, v: float) -> PartialsDict: ...
    def iterate(self, v0: float, steps: int) -> FloatArray: ...
    def run(self, v0: float, steps: int) -> Dict[str, np.ndarray]: ...
    def fixed_points(self, v_min: float = 0.0, v_max: float = 10.0, samples: int = 4000) -> List[FixedPointDict]: ...

def fixed_points(
    alpha0: Optional[float] = None,
    gamma: Optional[float] = None,
    *,
    samples: int = 4000,
    kappa: float = ...,
    sweep: Sweep = ...,
    impact: Impact = ...,
    v_min: float = ...,
    v_max: float = ...,
) -> List[FixedPointDict]:
    """``benthic fixed-points``: the ``fixed_points`` of its ``--json`` (alpha0 2.25, gamma 0.1)."""
    ...
def zero_cost_gaits(alpha0: float, v_max: float = 10.0) -> List[Tuple[int, float]]: ...
def bifurcation_diagram(
    alpha0: float = 2.25,
    gamma: float = 0.0,
    *,
    kappa: float = 0.0,
    sweep: Sweep = "consistent",
    impact: Impact = "magnitude",
    parameter: Literal["gamma", "alpha0", "kappa"] = "gamma",
    p_min: Optional[float] = None,
    p_max: Optional[float] = None,
    v_min: float = 0.0,
    v_max: float = 3.0,
    max_period: int = 2,
    seeds: int = 16,
    h_init: float = 0.005,
    h_max: float = 0.02,
    max_points: int = 50000,
) -> DiagramDict: ...

class Walker:
    """The planar stance-and-impact engine (docs/model.md sections 2-3)."""

    def __init__(
        self,
        *,
        mass: float = 1.0,
        inertia: float = 1.0,
        leg_length: float = 1.0,
        kappa: float = 0.0,
        sweep: Sweep = "consistent",
        position: Tuple[float, float] = (0.0, 0.0),
        velocity: Tuple[float, float] = (0.0, 0.0),
        heading: float = 0.0,
        heading_rate: float = 0.0,
    ) -> None: ...
    @staticmethod
    def alternating(
        alpha0: float,
        torque: float,
        steps: int,
        *,
        frequency: float = 1.0,
        v0: float = 0.0,
        first_leg: Optional[LegLike] = None,
        decouple: bool = True,
        mass: float = 1.0,
        inertia: float = 1.0,
        leg_length: float = 1.0,
        kappa: float = 0.0,
        sweep: Sweep = "consistent",
    ) -> "Walker":
        """The open-loop gait of ``benthic.simulate`` (same setting names and defaults:
        ``v0``, ``first_leg``, ``decouple``, ...)."""
    def step(self, torque: float, frequency: float, alpha0: float, leg: LegLike) -> StanceDict: ...
    def run(self, commands: npt.NDArray[np.float64]) -> None: ...
    def sample(self, per_stance: int = 20) -> Dict[str, FloatArray]: ...
    def stances(self) -> Dict[str, FloatArray]: ...
    def footfalls(self) -> FloatArray: ...
    def __len__(self) -> int: ...
    @property
    def state(self) -> StateDict: ...
    @property
    def body(self) -> Dict[str, Any]: ...
    def render(self, width: int = 600, height: int = 400) -> npt.NDArray[np.uint8]: ...

class DragBody:
    """A body in a fluid (SI units): ``kappa = rho Cd A L / (2 m)``; defaults: the little skate."""

    def __init__(
        self,
        *,
        rho: float = 1025.0,
        cd: float = 0.5,
        area: float = 4.0e-4,
        mass: float = 0.012,
        leg_length: float = 0.0115,
    ) -> None: ...
    @property
    def rho(self) -> float: ...
    @property
    def cd(self) -> float: ...
    @property
    def area(self) -> float: ...
    @property
    def mass(self) -> float: ...
    @property
    def leg_length(self) -> float: ...
    @property
    def kappa(self) -> float: ...
    @property
    def kappa_per_cd(self) -> float: ...
    def with_cd(self, cd: float) -> "DragBody": ...
    @overload
    def cd_for_kappa(self, kappa: float) -> float: ...
    @overload
    def cd_for_kappa(self, kappa: ArrayLike) -> FloatArray: ...
    @overload
    def force(self, speed: float) -> float: ...
    @overload
    def force(self, speed: ArrayLike) -> FloatArray: ...

@overload
def stance_motion(w0: float, gamma: float, kappa: float, tau: float, sweep: Sweep = "consistent") -> Tuple[float, float]: ...
@overload
def stance_motion(
    w0: float, gamma: float, kappa: float, tau: ArrayLike, sweep: Sweep = "consistent"
) -> Tuple[FloatArray, FloatArray]: ...
def terminal_speed(gamma: float, kappa: float) -> float: ...
def critical_drag(alpha0: float = 2.25, *, sweep: Sweep = "consistent", body: Optional[DragBody] = None) -> CriticalDragDict: ...

class Env:
    """The paper's learning environment (``benthic_rl::env::Env``)."""

    def __init__(
        self,
        *,
        target_speed: float = ...,
        speed_weight: float = ...,
        progress_weight: float = ...,
        torque: RangeLike = ...,
        omega: RangeLike = ...,
        alpha0: RangeLike = ...,
        lateral_bound: float = ...,
        max_steps: int = ...,
        obs_scale: Sequence[float] = ...,
    ) -> None: ...
    @property
    def config(self) -> EnvConfigDict: ...
    def reset(self, seed: Optional[int] = None) -> FloatArray: ...
    def step(self, action: ArrayLike) -> Tuple[FloatArray, float, bool, bool, StepInfo]: ...
    def step_command(
        self, torque: float, omega: float, alpha0: float, leg: LegLike
    ) -> Tuple[FloatArray, float, bool, bool, StepInfo]: ...
    def command(self, action: ArrayLike) -> Tuple[float, float, float, int]: ...
    def action(self, torque: float, omega: float, alpha0: float, leg: LegLike) -> FloatArray: ...
    @property
    def observation(self) -> FloatArray: ...
    @property
    def state(self) -> FloatArray: ...
    @property
    def steps(self) -> int: ...
    def stances(self) -> Dict[str, FloatArray]: ...
    def footfalls(self) -> FloatArray: ...
    def sample(self, per_stance: int = 20) -> Dict[str, FloatArray]: ...
    def last_stance(self) -> Optional[StanceDict]: ...
    def render(self, width: int = 600, height: int = 400) -> npt.NDArray[np.uint8]: ...

class VecEnv:
    """``num_envs`` environments stepped in one call (next-step autoreset)."""

    def __init__(
        self,
        num_envs: int,
        *,
        target_speed: float = ...,
        speed_weight: float = ...,
        progress_weight: float = ...,
        torque: RangeLike = ...,
        omega: RangeLike = ...,
        alpha0: RangeLike = ...,
        lateral_bound: float = ...,
        max_steps: int = ...,
        obs_scale: Sequence[float] = ...,
    ) -> None: ...
    @property
    def num_envs(self) -> int: ...
    @property
    def config(self) -> EnvConfigDict: ...
    def reset(self, seed: Optional[int] = None) -> FloatArray: ...
    def step(
        self, actions: npt.NDArray[np.float64]
    ) -> Tuple[FloatArray, FloatArray, npt.NDArray[np.bool_], npt.NDArray[np.bool_], npt.NDArray[np.bool_]]: ...
    def render(self, width: int = 600, height: int = 400) -> List[npt.NDArray[np.uint8]]: ...
    def command(self, action: ArrayLike) -> Tuple[float, float, float, int]: ...

# --- The capabilities of the CLI (benthic_tasks), one function per subcommand -------------------

Progress = Any  # a callable progress(done, total, message)

class Figure:
    """A figure of ``benthic-figures`` drawn from a result."""
    @property
    def name(self) -> str: ...
    @property
    def size(self) -> Tuple[int, int]: ...
    def resized(self, width: int, height: int) -> "Figure": ...
    def svg(self) -> str: ...
    def png(self) -> bytes: ...
    def rgb(self) -> npt.NDArray[np.uint8]: ...
    def save(self, path: Any) -> Any:
        """Writes SVG (``.svg``) or PNG (``.png``), atomically; returns the path."""
        ...

class Result:
    """What every capability returns: series as NumPy arrays (items and attributes), the summary
    (the CLI's ``--json``), the CLI's files (``save``) and figures (``figure``)."""
    @property
    def kind(self) -> str: ...
    @property
    def settings(self) -> Dict[str, Any]: ...
    @property
    def summary(self) -> Any: ...
    def to_dict(self) -> Any: ...
    def keys(self) -> List[str]: ...
    @property
    def figures(self) -> List[str]: ...
    def figure(self, name: Optional[str] = None) -> Figure: ...
    def save(self, folder: Any, *, gif: bool = True) -> List[Any]: ...
    def __getitem__(self, key: str) -> Any: ...
    def __contains__(self, key: str) -> bool: ...
    def __getattr__(self, name: str) -> Any: ...

def iterate(**settings: Any) -> Result:
    """``benthic iterate``: alpha0, gamma, v0, steps, kappa, sweep, impact. Series: speeds, steps."""
    ...
def bifurcation(**settings: Any) -> Result:
    """``benthic bifurcation`` (Fig. 3): alpha0, kappa, sweep, impact, param, gamma_max, gamma,
    range, v_max, max_period. Series: branches, special_points. Figure: bifurcation."""
    ...
def simulate(**settings: Any) -> Result:
    """``benthic simulate``: alpha0, gamma, v0, steps, first_leg, inertia_ratio, decouple, kappa,
    mass, leg_length, frequency, torque, samples_per_step. Series: time, x, y, vx, vy, heading,
    stance_leg, alpha_left, alpha_right, foot_x, foot_y, kinetic_energy, rotational_energy,
    torque_work, footfalls, stances, walker. Figures: trajectory, leg_angles, energy, snapshots."""
    ...
def drag(*, critical: bool = False, progress: Optional[Progress] = None, **settings: Any) -> Result:
    """``benthic drag`` (Fig. S2) / ``drag --critical``: cd, kappa, rho, area, mass, leg_length,
    alpha0, sweep, gamma_max, v_max. Series: cases. Figure: fig_s2."""
    ...
def two_param(*, progress: Optional[Progress] = None, **settings: Any) -> Result:
    """``benthic two-param``: plane, alpha0, kappa, sweep, gamma_range, range, grid, v0, v_max,
    max_period. Series: gamma, second, fixed_points, stable_fixed_points, period, regime, curves."""
    ...
def basins(**settings: Any) -> Result:
    """``benthic basins``: alpha0, kappa, sweep, impact, gamma, gamma_range, v0_range, grid,
    max_steps, tol. Series: gamma, v0, outcome, period, steps, final_speed, thresholds."""
    ...
def orbit_diagram(*, progress: Optional[Progress] = None, **settings: Any) -> Result:
    """``benthic orbit-diagram``: alpha0, kappa, sweep, impact, gamma_range, columns, v0,
    transient, samples, max_period. Series: gamma, lyapunov, period, points, points_gamma,
    points_v."""
    ...
def robot(*, progress: Optional[Progress] = None, **settings: Any) -> Result:
    """``benthic robot`` (Fig. 6): sections body, motor, stops, servo, pads, bearing, camera,
    noise, protocol (dicts) or config (TOML path); gammas, trials, seed, back_emf."""
    ...
def kinematics(files: Any = None, **settings: Any) -> Result:
    """``benthic kinematics`` (Fig. 1C-D, Table 1): files and the pipeline settings."""
    ...
def kinematics_arrays(tracks: List[Any], **settings: Any) -> Result:
    """``benthic.kinematics.reduce``: tracks (name, time, parts, points, confidence, units, y_down)."""
    ...
def synthetic_tracks(folder: Any) -> List[Any]:
    """``benthic kinematics --synth DIR``: writes the synthetic tracking data set."""
    ...
def train(
    out: Any,
    *,
    resume: bool = False,
    config: Optional[Any] = None,
    progress: Optional[Any] = None,
    **settings: Any,
) -> Result:
    """``benthic train``: DDPG, TD3 or SAC (``algorithm=``, or ``agent={"algorithm": ...}``) into
    ``out``; ``progress(episode, total, stats)`` per episode."""
    ...
def rollout(
    *,
    policy: Optional[Any] = None,
    actions: Optional[Any] = None,
    env: Optional[Dict[str, Any]] = None,
    config: Optional[Any] = None,
) -> Result:
    """``benthic rollout``: a policy.json or actions (CSV path or (n, 4) array)."""
    ...
def study(
    out: Any,
    *,
    config: Optional[Any] = None,
    shard: Optional[str] = None,
    threads: Optional[int] = None,
    merge: Optional[Sequence[Any]] = None,
    reuse: Optional[Sequence[Any]] = None,
    progress: Optional[Any] = None,
    **settings: Any,
) -> Result:
    """``benthic study`` (alias ``sweep``) and ``study merge``; ``reuse``: finished study
    folders whose runs of the same settings are taken instead of rerun (``--reuse``);
    ``progress(event, run, info)``."""
    ...
def reproduce(
    out: Optional[Any] = None,
    *,
    quick: bool = False,
    only: Optional[Union[str, Sequence[str]]] = None,
    list: bool = False,
    progress: Optional[Progress] = None,
) -> Any:
    """``benthic reproduce``: every paper item into ``out``; ``list=True`` returns the items."""
    ...
class Explorer:
    """The explorer being served by :func:`explore`; a context manager; Jupyter displays the page."""
    @property
    def url(self) -> str: ...
    @property
    def port(self) -> int: ...
    @property
    def dir(self) -> str: ...
    @property
    def serving(self) -> bool: ...
    def stop(self) -> None: ...
    def __enter__(self) -> "Explorer": ...
    def __exit__(self, *args: Any) -> bool: ...
    def _repr_html_(self) -> str: ...

def explore(
    *,
    port: int = 0,
    dir: Optional[Any] = None,
    build: str = "if-missing",
) -> Explorer:
    """``benthic explore``: serves the browser explorer from a background thread (``port`` 0: any
    free port); ``build``: ``"if-missing"``, ``"always"`` or ``"never"``."""
    ...
def walk_gif(result: Result) -> bytes:
    """``walk.gif`` of a ``simulate`` result."""
    ...
def defaults(capability: str) -> Dict[str, Any]:
    """The default settings of a capability, as keywords."""
    ...
def _capabilities() -> List[Dict[str, str]]:
    """``benthic_tasks::capabilities::CAPABILITIES``: cli, python, what."""
    ...
