# Type stub fragment: kinematics and IK (merged into _core.pyi).
from typing import Optional, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike
FloatArray = npt.NDArray[np.float64]

class PlanarArm:
    def __init__(self, lengths: ArrayLike, base: ArrayLike = (0.0, 0.0),
                 base_angle: float = 0.0) -> None: ...
    @property
    def n(self) -> int: ...
    @property
    def lengths(self) -> FloatArray: ...
    @property
    def base(self) -> FloatArray: ...
    @property
    def base_angle(self) -> float: ...
    @property
    def reach(self) -> float: ...
    @property
    def inner_reach(self) -> float: ...
    def fk(self, q: ArrayLike) -> FloatArray: ...            # (n+1, 2)
    def fk_batch(self, Q: ArrayLike) -> FloatArray: ...      # (m, n+1, 2)
    def end_effector(self, q: ArrayLike) -> FloatArray: ...  # (2,)
    def jacobian(self, q: ArrayLike) -> FloatArray: ...      # (2, n)
    def segments(self, q: ArrayLike) -> FloatArray: ...      # (n, 2, 2)

class IKStatus:
    converged: IKStatus
    max_iterations: IKStatus
    unreachable: IKStatus
    singular: IKStatus
    @property
    def name(self) -> str: ...
    @property
    def value(self) -> int: ...

class IKResult:
    @property
    def q(self) -> FloatArray: ...
    @property
    def status(self) -> IKStatus: ...
    @property
    def iterations(self) -> int: ...
    @property
    def error(self) -> float: ...
    @property
    def limited(self) -> bool: ...

def ik_jacobian(arm: PlanarArm, target: ArrayLike, q0: ArrayLike, tol: float = 1e-10,
                max_iter: int = 200, damping: Optional[float] = None,
                lower: Optional[ArrayLike] = None,
                upper: Optional[ArrayLike] = None) -> IKResult: ...

class HalfAngleIK:
    @property
    def elbow_up(self) -> FloatArray: ...    # (2,) or (m, 2)
    @property
    def elbow_down(self) -> FloatArray: ...  # (2,) or (m, 2)
    @property
    def reachable(self) -> Union[bool, npt.NDArray[np.bool_]]: ...

def ik_halfangle(L1: float, L2: float, targets: ArrayLike, base: ArrayLike = (0.0, 0.0),
                 base_angle: float = 0.0) -> HalfAngleIK: ...
