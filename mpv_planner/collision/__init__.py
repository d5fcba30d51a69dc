"""Collision checking of states, batches and motions (:mod:`.checker`), on the compiled
kernels of :mod:`mpv_planner.kernels` and FCL."""
