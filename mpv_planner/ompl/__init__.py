"""OMPL's planners in our reduced C-space, validated by our checker: :mod:`.bridge`
(:func:`~.bridge.plan`, :func:`~.bridge.plan_between`) over the unrolled space
(:mod:`.unrolled`), our validity wiring (:mod:`.validity`) and the planner run
(:mod:`.solve`).

Recovery's fallback and planned detours, and the OMPL baselines, all plan through it.
"""
