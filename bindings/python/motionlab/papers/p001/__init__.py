"""Paper 001: collision-free path and trajectory planning of a two-link
planar arm (potential field, Jacobian and half-angle IK, cubic splines).

Its room: ``scenario`` (``data/p001/scenario.yaml``, also
``motionlab.scenarios.p001``), ``figures`` (figures 3-9, tables 1-3, the
claims; also ``motionlab.figures.p001``) and ``exercises`` (lesson 01).

>>> from motionlab import papers
>>> papers.info("p001").title.startswith("Two-link planar arm")
True
"""
#: The heading of the paper's section in the figure report.
TITLE = "Two-link planar arm: potential-field path, Jacobian IK, cubic splines (seed 001)"
#: The lessons whose exercises live here.
LESSONS = ("01",)
#: Relative time of the paper's items in the figure command (see ``motionlab.papers``).
FIGURE_COST = 1
