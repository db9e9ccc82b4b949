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
    alpha0: float,
    gamma: float,
    *,
    kappa: float = 0.0,
    sweep: Sweep = "consistent",
    impact: Impact = "magnitude",
    v_min: float = 0.0,
    v_max: float = 10.0,
    samples: int = 4000,
) -> List[FixedPointDict]: ...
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
    """The planar stance-and-impact engine (MODEL.md sections 2-3)."""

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
        speed: float = 0.0,
        first: Optional[LegLike] = None,
        decoupled: bool = True,
        mass: float = 1.0,
        inertia: float = 1.0,
        leg_length: float = 1.0,
        kappa: float = 0.0,
        sweep: Sweep = "consistent",
    ) -> "Walker": ...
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
