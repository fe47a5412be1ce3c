"""Pickling of the extension's model objects, so they can be sent to worker
processes (``multiprocessing``, ``concurrent.futures``, Dask) and copied with
``copy.deepcopy``.

One rule for every class: an object is pickled as the arguments of its public
constructor, read back from its public properties, and unpickled by calling
that constructor again. So an unpickled object is validated like a new one
and behaves identically (same outputs, bit for bit, on the same inputs):
every class listed here is fully described by its constructor arguments
(the caches some keep, e.g. a map's clearance, are rebuilt on first use).

Not pickled: result objects (convert the fields you need), ``Lidar`` (its
noise generator advances with every scan and its state is not readable, so a
copy could not continue the same sequence), ``KinoRRT`` (build it in the
worker from its arguments), ``render.Figure``.

>>> import pickle, motionlab as ml
>>> arm = pickle.loads(pickle.dumps(ml.PlanarArm([1.0, 2.0], base=(0.5, 0.0))))
>>> arm.fk([0.1, 0.2]).tolist() == ml.PlanarArm([1.0, 2.0], base=(0.5, 0.0)).fk([0.1, 0.2]).tolist()
True
"""
import copyreg

import numpy as np

from . import _core


def _call(factory, args, kwargs):
    """Unpickling: ``factory(*args, **kwargs)`` (the public constructor)."""
    return factory(*args, **kwargs)


def _by_constructor(cls, state):
    """Registers ``cls`` to pickle as ``cls(*args, **kwargs)`` with
    ``(args, kwargs) = state(obj)``."""
    copyreg.pickle(cls, lambda obj: (_call, (cls,) + tuple(state(obj))))


def _grid_map(occupied, unknown, resolution, origin):
    m = _core.GridMap(occupied & ~unknown, resolution, origin)
    if unknown.any():
        m.add_obstacle(cells=np.argwhere(unknown), state="unknown")
    return m


def _fuzzy(fll):
    return _core.FuzzySystem.from_fll(fll)


def _ga(coding, n_vars, bits, scale, lower, upper, options):
    if coding == "binary":
        return _core.GA.binary(n_vars, bits, scale, **options)
    return _core.GA.real(lower, upper, **options)


def _register():
    _by_constructor(_core.PlanarArm, lambda a: ((a.lengths, a.base, a.base_angle), {}))
    _by_constructor(_core.TwoArmCell, lambda c: ((c.arm_a, c.arm_b), {}))
    _by_constructor(_core.Segment, lambda s: ((s.a, s.b), {}))
    _by_constructor(_core.PotentialField,
                    lambda f: ((f.goal, f.obstacles), dict(zeta=f.zeta, d=f.d, eta=f.eta, rho0=f.rho0)))
    _by_constructor(_core.LineObstacleField,
                    lambda f: ((f.segments, f.goal), dict(s=f.s, r=f.r, beta=f.beta, m=f.m)))
    copyreg.pickle(_core.GridMap, lambda m: (_grid_map, (m.occupied, m.unknown, m.resolution, m.origin)))
    # The FLL text is the system's complete description (its round trip is exact).
    copyreg.pickle(_core.FuzzySystem, lambda fs: (_fuzzy, (fs.to_fll(),)))
    for cls in (_core.Sphere, _core.Rastrigin, _core.Rosenbrock, _core.Ackley):
        _by_constructor(cls, lambda f: ((f.dim,), {}))
    _by_constructor(_core.ViaPointCost,
                    lambda c: ((c.map, c.start, c.goal),
                               dict(k=c.k, r_o=c.r_o, gamma=c.gamma, c_coll=c.c_coll, inflate=c.inflate)))
    copyreg.pickle(_core.GA, lambda g: (_ga, (g.coding, g.dim, g.bits, g.scale, g.lower, g.upper, g.options)))
    for cls in (_core.COA, _core.MCOA, _core.EMCOA):
        _by_constructor(cls, lambda c: ((c.lower, c.upper), c.options))
    _by_constructor(_core.Mecanum, lambda b: ((b.r, b.half_wheelbase, b.half_track), {}))
    _by_constructor(_core.PointRobot, lambda r: ((), dict(polygons=r.polygons, circles=r.circles, mass=r.mass_value)))
    _by_constructor(_core.TwoLinkDynamics, lambda r: ((r.circles,), r.params))


_register()

# The classes _register covers (tests/python/test_pickle.py checks each one).
PICKLED = tuple(sorted(cls.__name__ for cls in copyreg.dispatch_table if getattr(cls, "__module__", "")
                       == _core.__name__))
