"""Options and codes shared by the compiled kernels."""

from __future__ import annotations

from typing import Any

from numba import types

FIXED, REVOLUTE, PRISMATIC = 0, 1, 2
"""Joint kinds of the kinematic table (continuous joints are revolute)."""
FREE, COLLIDING, UNDECIDED = 0, 1, 2
"""Broad-phase verdicts of a state (undecided: pairs left that only FCL can decide)."""
TRIPLE = types.UniTuple(types.int64, 3)
BOX, SPHERE, CYLINDER, MESH, HULL = 0, 1, 2, 3, 4
"""Shape codes of primitives and obstacles (half extents: box (x, y, z); sphere
(r, r, r); cylinder (r, r, length / 2) along its local z axis; mesh piece: the half
extents of its bounding box). A ``MESH`` piece's true geometry is its triangles: its
convex hull (or its box) can prove it free, never colliding. A ``HULL`` piece (the
checker's ``mesh_model="hulls"``) is its convex hull, decided exactly."""

OPTS: Any = dict(cache=True, nogil=True, fastmath=False, boundscheck=False)
