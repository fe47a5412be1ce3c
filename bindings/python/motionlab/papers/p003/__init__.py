"""Paper 003: path planning for a holonomic mobile robot with EMCOA, GA and
A* on grid maps, driven with LiDAR replanning.

Its room: ``scenario`` (the maps of ``data/p003/``, also
``motionlab.scenarios.p003``), ``runner`` (the four global planners behind
one call, the paper's settings, the path scorer), ``tasks`` (one plan and
drive, for sweeps; the seed comparison, also
``python -m motionlab.papers.p003 compare``), ``figures`` (figures 6-9,
tables 3-5, the claims) and ``exercises`` (lesson 04).

>>> from motionlab import papers
>>> papers.info("p003").lessons
('04',)
"""
#: The heading of the paper's section in the figure report.
TITLE = "Evolutionary mobile-robot planning: A*, GA, cuckoo optimisation (seed 003)"
#: The lessons whose exercises live here.
LESSONS = ("04",)
#: Relative time of the paper's items in the figure command (see ``motionlab.papers``).
FIGURE_COST = 3
