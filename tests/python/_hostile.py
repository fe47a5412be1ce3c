"""Hostile and nearly-valid inputs for the property-based API fuzzing.

``hostile()`` draws anything a student might pass by mistake (None, strings,
objects, complex numbers, ragged lists, arrays of the wrong shape, dtype or
size, NaN/inf, huge and tiny magnitudes); the ``vec``/``mat``/``num``
helpers draw inputs of the right shape with random finite values so the
valid path of every entry point is exercised too.

``Entry`` describes one public callable: how to get it (``target``, given a
freshly built ``self`` object for methods), a strategy per keyword argument
for its nearly-valid inputs, and what its result may legitimately contain.
``check_call`` runs one call under a wall-clock guard and asserts the
contract: a valid result, or ValueError/TypeError naming an argument.
"""
from __future__ import annotations

import dataclasses
import enum
import faulthandler
import math
import os
import sys
import warnings
from typing import Any, Callable, Dict, Optional, Sequence, Tuple

import numpy as np
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

# A call slower than this is treated as a hang: faulthandler dumps every
# thread's stack and exits the process, so CI fails loudly instead of blocking.
CALL_TIMEOUT = float(os.environ.get("MOTIONLAB_FUZZ_TIMEOUT", "60"))

NASTY_FLOATS = [0.0, -0.0, 1e-300, -1e-300, 5e-324, 1e300, -1e300, 1.7976931348623157e308,
                -1.7976931348623157e308, math.nan, math.inf, -math.inf, 1e-9, -1.0, 2.0 ** 53]


class _Opaque:
    """An arbitrary object with no numeric meaning."""

    def __repr__(self):
        return "<opaque>"


def any_float():
    return st.one_of(st.sampled_from(NASTY_FLOATS), st.floats(allow_nan=True, allow_infinity=True))


def hostile_scalar():
    return st.one_of(
        st.none(),
        any_float(),
        st.integers(-(2 ** 70), 2 ** 70),
        st.sampled_from([-1, 0, 1, 2, -(2 ** 31), 2 ** 31, 2 ** 63]),
        st.booleans(),
        st.text(max_size=6),
        st.sampled_from(["", "nan", "1.5", "inf", "zzz", "astar", "\x00", "é"]),
        st.complex_numbers(max_magnitude=1e3),
        st.builds(_Opaque),
        st.just(object()),
        st.just(b"\x00\x01"),
        st.just({}),
        st.just({"a": 1}),
        st.just(()),
        st.just([]),
    )


_shapes = hnp.array_shapes(min_dims=0, max_dims=3, min_side=0, max_side=5)


def hostile_array():
    float_arrays = hnp.arrays(np.float64, _shapes, elements=any_float())
    return st.one_of(
        float_arrays,
        hnp.arrays(np.float64, hnp.array_shapes(min_dims=1, max_dims=2, min_side=0, max_side=4),
                   elements=st.floats(-1e3, 1e3)),
        hnp.arrays(np.int64, _shapes, elements=st.integers(-10, 10)),
        hnp.arrays(np.bool_, _shapes),
        hnp.arrays(np.complex128, _shapes, elements=st.complex_numbers(max_magnitude=10)),
        hnp.arrays(np.float32, _shapes, elements=st.floats(-10, 10, width=32)),
        hnp.arrays(hnp.unicode_string_dtypes(max_len=3), _shapes),
        st.lists(st.floats(allow_nan=True, allow_infinity=True), max_size=5),
        st.lists(st.lists(any_float(), max_size=4), max_size=4),  # possibly ragged
        st.lists(st.one_of(st.floats(-5, 5), st.text(max_size=2), st.none()), min_size=1, max_size=4),
        st.just(np.empty((0,))),
        st.just(np.empty((0, 2))),
        st.just(np.empty((3, 0))),
        st.just(np.array([object(), object()], dtype=object)),
        st.just(np.array([[1.0, 2.0], [3.0, 4.0]])[:, ::-1]),  # non-contiguous view
        st.just(np.zeros((2, 2, 2, 2))),
    )


def hostile():
    """Anything at all."""
    return st.one_of(hostile_scalar(), hostile_array())


# ------------------------------------------------------------ nearly valid

def num(lo=-10.0, hi=10.0):
    return st.floats(lo, hi, allow_nan=False, allow_infinity=False)


def pos(lo=1e-3, hi=10.0):
    return st.floats(lo, hi, allow_nan=False, allow_infinity=False)


def ints(lo=0, hi=10):
    return st.integers(lo, hi)


def vec(n, lo=-10.0, hi=10.0, as_list=None):
    """A length-n vector of finite values in [lo, hi] (array or list)."""
    n_st = n if isinstance(n, st.SearchStrategy) else st.just(n)
    arr = n_st.flatmap(lambda k: hnp.arrays(np.float64, (k,), elements=num(lo, hi)))
    if as_list is False:
        return arr
    return st.one_of(arr, arr.map(lambda a: a.tolist()))


def mat(rows, cols, lo=-10.0, hi=10.0):
    r_st = rows if isinstance(rows, st.SearchStrategy) else st.just(rows)
    c_st = cols if isinstance(cols, st.SearchStrategy) else st.just(cols)
    arr = st.tuples(r_st, c_st).flatmap(lambda rc: hnp.arrays(np.float64, rc, elements=num(lo, hi)))
    return st.one_of(arr, arr.map(lambda a: a.tolist()))


def point(lo=-10.0, hi=10.0):
    return st.one_of(st.tuples(num(lo, hi), num(lo, hi)), vec(2, lo, hi))


# ------------------------------------------------------------ entries

@dataclasses.dataclass
class Entry:
    """One public callable under test.

    ``target(self_obj)`` returns the callable (``self_obj`` is None unless
    ``make`` builds one for a method). ``args`` maps keyword names to
    nearly-valid strategies; ``required`` names those that cannot be left
    out. ``nonfinite`` lists result attributes that may hold inf (e.g. a
    path length of an unreachable goal); ``names`` extra words an error
    message may start with (option names, nested fields).
    """

    target: Callable[[Any], Callable]
    args: Dict[str, st.SearchStrategy]
    make: Optional[Callable[[], Any]] = None
    positional: Sequence[str] = ()
    nonfinite: Tuple[str, ...] = ()
    names: Tuple[str, ...] = ()
    exceptions: Tuple[type, ...] = ()  # further documented exception types
    weight: float = 1.0  # fraction of the profile's max_examples (slow entries)
    post: Optional[Callable[[Any, dict], None]] = None  # extra property on success


@dataclasses.dataclass
class Outcome:
    kind: str  # "ok", "ValueError", "TypeError", ...
    message: str = ""


def _is_finite_input(x, depth=0) -> bool:
    if depth > 4:
        return True
    if isinstance(x, (bool, int, str, bytes)) or x is None:
        return True
    if isinstance(x, float):
        return math.isfinite(x)
    if isinstance(x, complex):
        return math.isfinite(x.real) and math.isfinite(x.imag)
    if isinstance(x, np.ndarray):
        if x.dtype.kind in "fc":
            return bool(np.all(np.isfinite(x)))
        if x.dtype.kind == "O":
            return all(_is_finite_input(v, depth + 1) for v in x.ravel())
        return True
    if isinstance(x, dict):
        return all(_is_finite_input(v, depth + 1) for v in x.values())
    if isinstance(x, (list, tuple)):
        return all(_is_finite_input(v, depth + 1) for v in x)
    return True


def _is_moderate_input(x, limit=1e6, depth=0) -> bool:
    """True when every number in x is finite and of modest magnitude."""
    if depth > 4:
        return True
    if isinstance(x, bool) or x is None or isinstance(x, (str, bytes)):
        return True
    if isinstance(x, (int, float)):
        return math.isfinite(x) and abs(x) <= limit and (x == 0 or abs(x) >= 1e-12)
    if isinstance(x, np.ndarray):
        if x.dtype.kind in "fiu":
            v = x.astype(float).ravel()
            return bool(np.all(np.isfinite(v)) and np.all(np.abs(v) <= limit)
                        and np.all((v == 0) | (np.abs(v) >= 1e-12)))
        return x.dtype.kind == "b"
    if isinstance(x, (list, tuple)):
        return all(_is_moderate_input(v, limit, depth + 1) for v in x)
    if isinstance(x, dict):
        return all(_is_moderate_input(v, limit, depth + 1) for v in x.values())
    return True


def _props(obj):
    """Read-only properties of a pybind11 result object (or dataclass fields)."""
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        return [f.name for f in dataclasses.fields(obj)]
    out = []
    for klass in type(obj).__mro__:
        for k, v in vars(klass).items():
            if isinstance(v, property) and not k.startswith("_"):
                out.append(k)
    return out


def _is_enum(x) -> bool:
    return hasattr(type(x), "__members__") and hasattr(x, "name") and hasattr(x, "value")


def check_result(value, finite: bool, nonfinite=(), path="result", depth=0):
    """Walks a result: enum values must be members; floats must not be NaN
    (and, when ``finite``, not inf either) unless the field is in ``nonfinite``."""
    if depth > 4:
        return
    leaf = path.rsplit(".", 1)[-1]
    allow_inf = leaf in nonfinite or "*" in nonfinite
    if _is_enum(value) and not isinstance(value, enum.Enum):
        members = type(value).__members__
        assert value.name in members and members[value.name] == value, \
            f"{path}: status {value!r} is not a member of {type(value).__name__}"
        assert value.name == value.name.lower(), f"{path}: enum name {value.name!r} is not lowercase"
        return
    if isinstance(value, (bool, np.bool_, int, str, bytes)) or value is None:
        return
    if isinstance(value, (float, np.floating)):
        assert not math.isnan(value) or leaf in nonfinite or "*" in nonfinite, \
            f"{path}: NaN from finite input"
        if finite and not allow_inf:
            assert math.isfinite(value), f"{path}: {value} from finite moderate input"
        return
    if isinstance(value, np.ndarray):
        if value.dtype.kind in "fc" and value.size:
            if not allow_inf:
                assert not np.isnan(value).any(), f"{path}: NaN from finite input"
                if finite:
                    assert np.isfinite(value).all(), f"{path}: inf from finite moderate input"
        return
    if isinstance(value, dict):
        for k, v in list(value.items())[:50]:
            check_result(v, finite, nonfinite, f"{path}.{k}", depth + 1)
        return
    if isinstance(value, (list, tuple)):
        for i, v in enumerate(value[:50]):
            check_result(v, finite, nonfinite, f"{path}[{i}]" if leaf not in nonfinite else path, depth + 1)
        return
    if type(value).__module__.startswith("motionlab") or dataclasses.is_dataclass(value):
        for k in _props(value):
            try:
                v = getattr(value, k)
            except (ValueError, TypeError):
                continue
            check_result(v, finite, nonfinite, f"{path}.{k}", depth + 1)


def _message_names_argument(msg: str, names) -> bool:
    head = msg.split(":", 1)[0].strip()
    words = set(names)
    if head in words:
        return True
    # pybind11's own TypeError lists the signature, which names every argument
    if "incompatible function arguments" in msg or "incompatible constructor arguments" in msg:
        return True
    # "name[3]: ..." or "name.field: ..." or "name (x): ..."
    for w in words:
        if head.startswith(w) and head[len(w):len(w) + 1] in ("[", ".", " ", "("):
            return True
    return False


def run_guarded(fn, *args, **kwargs):
    faulthandler.dump_traceback_later(CALL_TIMEOUT, exit=True, file=sys.stderr)
    try:
        with warnings.catch_warnings():
            # a silent cast is a silent wrong answer: make it fail the property
            warnings.simplefilter("error", np.exceptions.ComplexWarning)
            return fn(*args, **kwargs)
    finally:
        faulthandler.cancel_dump_traceback_later()


def check_call(entry: Entry, name: str, kwargs: dict, hostile_used: bool) -> Outcome:
    """Runs one call and asserts the contract; returns what happened."""
    obj = entry.make() if entry.make is not None else None
    fn = entry.target(obj)
    pos_args = [kwargs.pop(k) for k in entry.positional if k in kwargs]
    inputs = list(pos_args) + list(kwargs.values())
    argnames = set(entry.args) | set(entry.names)
    try:
        result = run_guarded(fn, *pos_args, **kwargs)
    except (ValueError, TypeError) as e:
        msg = str(e)
        assert _message_names_argument(msg, argnames), \
            f"{name}: {type(e).__name__} message does not start with an argument name " \
            f"{sorted(argnames)}: {msg!r}"
        return Outcome(type(e).__name__, msg)
    except entry.exceptions as e:  # documented extras (e.g. OSError for file paths)
        return Outcome(type(e).__name__, str(e))
    finite = all(_is_moderate_input(x) for x in inputs) and not hostile_used
    if all(_is_finite_input(x) for x in inputs):
        check_result(result, finite, entry.nonfinite)
    if entry.post is not None and not hostile_used:
        entry.post(result, kwargs)
    return Outcome("ok")
