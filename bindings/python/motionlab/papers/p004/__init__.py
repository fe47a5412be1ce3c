"""Paper 004: complementarity-based dynamic simulation for kinodynamic
motion planning (LCPs, time stepping, kinodynamic RRTs).

Its room: ``scenario`` (``data/p004/examples.yaml``, also
``motionlab.scenarios.p004``), ``figures`` (figures 2-10, tables 1-2, the
claims; also ``motionlab.figures.p004``), ``tasks`` (one kinodynamic RRT,
for sweeps) and ``exercises`` (lesson 05).

>>> from motionlab import papers
>>> papers.info("p004").figure_cost > papers.info("p001").figure_cost
True
"""
#: The heading of the paper's section in the figure report.
TITLE = "Complementarity time stepping and kinodynamic RRT (seed 004)"
#: The lessons whose exercises live here.
LESSONS = ("05",)
#: Relative time of the paper's items in the figure command (see ``motionlab.papers``).
FIGURE_COST = 4
