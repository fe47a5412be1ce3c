"""The registry behind ``motionlab.exercises``: the feedback type, the
decorator that registers a checker, and the readers that turn a student's
answer into numbers (or a clear "expected ..." message)."""
from __future__ import annotations

import dataclasses
import math
from typing import Callable, Dict, Tuple

import numpy as np


@dataclasses.dataclass
class Feedback:
    exercise: str
    correct: bool
    message: str

    def __bool__(self) -> bool:
        return self.correct

    def __repr__(self) -> str:
        mark = "correct" if self.correct else "not yet"
        return f"[{self.exercise}] {mark}: {self.message}"

    def _repr_markdown_(self) -> str:
        mark = "✅ **correct**" if self.correct else "❌ **not yet**"
        return f"{mark} — {self.message}"


class Malformed(ValueError):
    """The answer cannot be read as the expected type or shape."""


@dataclasses.dataclass
class Exercise:
    key: str
    task: str
    checker: Callable[[object], Tuple[bool, str]]
    hint: str = ""
    expects: str = ""


EXERCISES: Dict[str, Exercise] = {}


def exercise(key: str, task: str, hint: str = "", expects: str = ""):
    """Registers the decorated checker ``fn(answer) -> (ok, message)`` under ``key``."""
    def deco(fn):
        if key in EXERCISES:
            raise ValueError(f"exercise: key {key!r} registered twice")
        EXERCISES[key] = Exercise(key, task, fn, hint, expects)
        return fn

    return deco


def floats(answer, what: str) -> np.ndarray:
    """The answer as a float array; strings, booleans and NaN/inf are refused."""
    if isinstance(answer, (str, bytes)):
        raise Malformed(f"got the text {answer!r}; expected {what}")
    try:
        a = np.asarray(answer, dtype=float)
    except (TypeError, ValueError):
        raise Malformed(f"could not turn {type(answer).__name__} into numbers; expected {what}") from None
    if not np.all(np.isfinite(a)):
        raise Malformed(f"the answer contains NaN or inf; expected {what}")
    return a


def vec(answer, n: int, what: str) -> np.ndarray:
    """Exactly ``n`` finite numbers (any nesting), flattened."""
    a = floats(answer, what).ravel()
    if a.size != n:
        raise Malformed(f"expected {what} ({n} number{'s' if n != 1 else ''}), got {a.size}")
    return a


def mat(answer, shape: Tuple[int, int], what: str) -> np.ndarray:
    a = floats(answer, what)
    if a.shape != shape:
        raise Malformed(f"expected {what} of shape {shape}, got shape {a.shape}")
    return a


def num(answer, what: str) -> float:
    """One finite number."""
    return float(vec(answer, 1, what)[0])


def close(a, b, tol: float) -> bool:
    return bool(np.all(np.abs(np.asarray(a, float) - np.asarray(b, float)) <= tol))


def rel_close(a: float, b: float, rtol: float = 1e-3, atol: float = 1e-12) -> bool:
    return abs(a - b) <= max(rtol * abs(b), atol)


def wrap(a):
    """Angles wrapped to [-pi, pi)."""
    return np.remainder(np.asarray(a, float) + math.pi, 2 * math.pi) - math.pi
