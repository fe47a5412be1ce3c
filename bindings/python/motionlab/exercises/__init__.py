"""Short exercises for the lessons, each with a checker that explains what is
right or wrong in a student's answer.

>>> import motionlab as ml
>>> fb = ml.exercises.check("01.1", (190.0, 51.96))
>>> fb.correct
True
>>> ml.exercises.list_exercises("03")[0][0]
'03.1'
>>> ml.exercises.check("03.1", None).message.startswith("no answer given")
True

The checkers compute the expected answer with motionlab itself *or* from the
closed form named in the task, so a student can also use them to test their
own implementation. A lesson's exercises live with the paper it teaches,
in ``motionlab/papers/pNNN/exercises.py`` (or ``exercises_<topic>.py``),
registered with the decorator ``exercise`` of ``motionlab.exercises._registry``
and found by scanning ``motionlab.papers`` (:func:`paper` names the paper of
a lesson); a malformed answer (nothing, text, NaN, a wrong shape) gives a
``Feedback`` that says what is expected, never an exception.
"""
from __future__ import annotations

from typing import List, Tuple

from ._registry import EXERCISES as _EXERCISES
from ._registry import Exercise, Feedback, Malformed

__all__ = ["Feedback", "Exercise", "check", "list_exercises", "task", "hint", "lessons", "paper"]


def _registered():
    """The registry, after importing every paper's exercise modules (each
    registers its exercises on import; a paper added later is found too)."""
    from .. import papers

    papers.load("exercises")
    return _EXERCISES


def list_exercises(lesson: str = "") -> List[Tuple[str, str]]:
    """(key, task) of every exercise, optionally of one lesson ("01").

    >>> import motionlab as ml
    >>> [k for k, _ in ml.exercises.list_exercises("05")][:2]
    ['05.1', '05.2']
    """
    return [(k, e.task) for k, e in sorted(_registered().items()) if k.startswith(lesson)]


def lessons() -> List[str]:
    """The lessons that have exercises.

    >>> import motionlab as ml
    >>> ml.exercises.lessons()
    ['01', '02', '03', '04', '05']
    """
    return sorted({k.split(".")[0] for k in _registered()})


def paper(lesson: str) -> str:
    """The paper whose package holds a lesson's exercises.

    >>> import motionlab as ml
    >>> ml.exercises.paper("03"), ml.exercises.paper("04")
    ('p000', 'p003')
    """
    from .. import papers

    found = {papers.paper_of(e.checker.__module__) for k, e in _registered().items() if k.split(".")[0] == lesson}
    if len(found) != 1:
        raise ValueError(f"lesson: no exercises for lesson {lesson!r}; lessons with exercises: {', '.join(lessons())}")
    return found.pop()


def task(key: str) -> str:
    """The text of one exercise.

    >>> import motionlab as ml
    >>> ml.exercises.task("05.1").startswith("Solve the LCP")
    True
    """
    return _get(key).task


def hint(key: str) -> str:
    """A hint for one exercise.

    >>> import motionlab as ml
    >>> "det J" in ml.exercises.hint("01.2")
    True
    """
    return _get(key).hint or "No hint for this one: re-read the lesson section it follows."


def _get(key: str) -> Exercise:
    reg = _registered()
    if key not in reg:
        raise ValueError(f"exercise: unknown exercise {key!r}; known: {', '.join(sorted(reg))}")
    return reg[key]


def check(key: str, answer) -> Feedback:
    """Checks a student's answer to exercise ``key`` and explains the verdict.

    An unknown ``key`` is a ``ValueError``; anything wrong with the answer
    itself is a ``Feedback`` with ``correct=False`` saying what is expected.

    >>> import motionlab as ml
    >>> ml.exercises.check("04.3", "202.5").correct
    False
    """
    ex = _get(key)
    expects = f" Expected {ex.expects}." if ex.expects else ""
    if answer is None or answer is Ellipsis:
        # The notebooks' answer cells start out as ``answer = None``.
        return Feedback(key, False, f"no answer given yet (could not read an answer from None).{expects} {ex.task}")
    try:
        ok, msg = ex.checker(answer)
    except Malformed as err:
        ok, msg = False, f"could not read the answer: {err}. {ex.task}"
    except Exception as err:   # a checker must never let a student's input crash the cell
        ok, msg = False, f"could not read the answer ({type(err).__name__}: {err}).{expects} {ex.task}"
    return Feedback(key, bool(ok), msg)
