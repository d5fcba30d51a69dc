"""OMPL's planners in our reduced C-space, validated by our checker (:mod:`.bridge`).

Recovery's fallback and planned detours, and the OMPL baselines, all plan through it.
"""
