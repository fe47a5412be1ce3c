"""Paper 000: soft-computing trajectory planning for two planar arms that
share a workspace (line-obstacle fields and C-space, then the fuzzy-GA
planner).

Its room: ``scenario`` (the data of ``data/p000/``, also
``motionlab.scenarios.p000``), ``figures_cspace`` (figures 1-5) and
``figures_planner`` (figures 12-14, tables 3 and 5, the claims), ``tasks``
(the planner on one case, for sweeps), ``exercises_cspace`` (lesson 02) and
``exercises_planner`` (lesson 03).

>>> from motionlab import papers
>>> papers.info("p000").lessons
('02', '03')
"""
#: The heading of the paper's section in the figure report.
TITLE = "Fuzzy-GA planner for two arms sharing a workspace (seed 000)"
#: The lessons whose exercises live here.
LESSONS = ("02", "03")
#: Relative time of the paper's items in the figure command (the papers with
#: the larger values are started first when papers run side by side; the
#: order was measured with ``python -m motionlab.figures --profile``).
FIGURE_COST = 2
