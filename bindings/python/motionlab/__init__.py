"""motionlab: run, measure and explore four papers on robot motion planning.

The algorithms live in the C++ extension ``motionlab._core``; this package
re-exports them and adds what a classroom needs around them: ``scenarios``
(the papers' data), ``render`` (offscreen figures), ``figures`` and
``report`` (the papers' figures and tables), ``exercises`` (lesson checkers),
``experiments`` (seeded parameter sweeps, in-process, on a process pool or
Dask). Everything specific to one paper lives in its own package,
``motionlab.papers.pNNN``, which the generic modules find by scanning.

>>> import motionlab as ml
>>> arm = ml.PlanarArm([60.0, 60.0], base=(100.0, 0.0))
>>> arm.fk([0.0, 0.0])[-1].tolist()
[220.0, 0.0]
"""
from . import _core
from ._core import *  # noqa: F401,F403
from . import _pickle  # noqa: F401,E402  (pickling of the model objects: see its module notes)
from . import exercises, scenarios  # noqa: E402

try:  # the renderer is optional at build time (MOTIONLAB_RENDERER=OFF)
    from . import render  # noqa: E402
except ImportError:  # pragma: no cover
    render = None
from . import figures, report  # noqa: E402  (figures imports render lazily)
from . import experiments  # noqa: E402  (pandas, tqdm and dask are imported when a sweep runs)
from . import papers  # noqa: E402

# Every paper's modules, imported once the generic modules above are whole:
# importing them registers their figures and exercises.
papers.load()

__version__ = _core.__version__
