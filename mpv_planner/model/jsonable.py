"""Values made JSON-safe: numpy scalars and arrays to Python, non-finite floats to None.

One helper for every JSON the project writes (the ``mpv recover --json`` object, the
node's service responses, the benchmark files), so that ``NaN`` never reaches a file or a
message (``json.dumps`` would write the non-standard token ``NaN``).
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from typing import Any

import numpy as np


def jsonable(value: Any) -> Any:
    """``value`` with numpy types turned into Python ones and NaN / ±inf into None.

    Mappings become dicts with string keys, tuples, lists and arrays become lists.

    Notes:
        O(size of ``value``). The plain types are tested first by exact type: a 10,000
        obstacle world in a ``~/query`` answer is mostly strings and floats, and the
        ``Mapping`` ABC test costs several times a type test.
    """
    kind = type(value)
    if kind is str or kind is int or kind is bool or value is None:
        return value
    if kind is float:
        return value if math.isfinite(value) else None
    if kind is dict:
        return {str(k): jsonable(v) for k, v in value.items()}
    if kind is list or kind is tuple:
        return [jsonable(v) for v in value]
    if isinstance(value, np.ndarray):
        return jsonable(value.tolist())
    if isinstance(value, np.generic):
        return jsonable(value.item())
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, Mapping):
        return {str(k): jsonable(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [jsonable(v) for v in value]
    return value


def dumps(value: Any, **kwargs: Any) -> str:
    """``json.dumps`` of :func:`jsonable` ``(value)``; never writes NaN."""
    return json.dumps(jsonable(value), allow_nan=False, **kwargs)
