"""Benchmarks: the paper's tables and figures, recovery speed, and checker speed.

* :mod:`.runs`: one run (scenario x planner x seed) as a pure function of its task;
* :mod:`.cluster`: running many, serially or on a Dask cluster;
* :mod:`.campaign`: ``mpv bench``: the runs of a campaign and its outputs;
* :mod:`.report`: Tables I-III in markdown, runs as CSV;
* :mod:`.plots`: Fig. 6;
* :mod:`.ompl_log`: OMPL benchmark logs and the Planner Arena database;
* :mod:`.speed`: ``mpv bench --speed``: recovery against re-planning and validation;
* :mod:`.collision_speed`: ``mpv bench --collision``: checker states/s, and the dispatch.
"""
