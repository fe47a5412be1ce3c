# Type stubs for the potential-field module of motionlab._core (merged into _core.pyi).
import enum
from typing import List, Tuple, Union

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike
NDArray = npt.NDArray[np.float64]

class PlanStatus(enum.Enum):
    reached = 0
    local_minimum = 1
    oscillation = 2
    max_iterations = 3

class PotentialField:
    def __init__(
        self,
        goal: ArrayLike,
        obstacles: ArrayLike,
        zeta: float = 1.0,
        d: float = 20.0,
        eta: float = 2e4,
        rho0: float = 15.0,
    ) -> None: ...
    @property
    def goal(self) -> NDArray: ...
    @property
    def obstacles(self) -> NDArray: ...
    @property
    def zeta(self) -> float: ...
    @property
    def d(self) -> float: ...
    @property
    def eta(self) -> float: ...
    @property
    def rho0(self) -> float: ...
    # A single point (2,) gives a float; m points (m, 2) give an (m,) array.
    def potential(self, P: ArrayLike) -> Union[float, NDArray]: ...
    def attractive(self, P: ArrayLike) -> Union[float, NDArray]: ...
    def repulsive(self, P: ArrayLike) -> Union[float, NDArray]: ...
    # (2,) -> (2,); (m, 2) -> (m, 2)
    def force(self, P: ArrayLike) -> NDArray: ...
    def attractive_force(self, P: ArrayLike) -> NDArray: ...
    def repulsive_force(self, P: ArrayLike) -> NDArray: ...
    def clearance(self, P: ArrayLike) -> Union[float, NDArray]: ...
    # U, Fx, Fy, each of shape (len(ys), len(xs))
    def grid(self, xs: ArrayLike, ys: ArrayLike) -> Tuple[NDArray, NDArray, NDArray]: ...

class GradientPath:
    @property
    def path(self) -> NDArray: ...
    @property
    def status(self) -> PlanStatus: ...
    @property
    def iterations(self) -> int: ...
    @property
    def escapes(self) -> int: ...
    @property
    def final_distance(self) -> float: ...
    @property
    def walk_segments(self) -> List[Tuple[int, int]]: ...

def plan_gradient(
    field: PotentialField,
    start: ArrayLike,
    step: float = 1.0,
    goal_tol: float = 1.0,
    max_iter: int = 5000,
    escape: bool = False,
    seed: int = 0,
    n_walk: int = 20,
    max_escapes: int = 10,
) -> GradientPath: ...
