"""SUMO's departLane / departPos / departSpeed values, read into the engine's choices
(sim/departure.hpp; docs/sumo.md, "Departures") for vehicles added while a run goes."""
from __future__ import annotations

from typing import Tuple, Union

from ._core import InputError

_LANES = {"best": 1, "free": 2, "random": 3}
_POSITIONS = {"base": 0, "random": 2, "free": 3, "random_free": 4, "last": 5}
_SPEEDS = {"max": 1, "desired": 2, "speedLimit": 3, "random": 4}

Value = Union[str, int, float]


def _number(name: str, value: Value) -> float:
    try:
        return float(value)
    except (TypeError, ValueError):
        raise InputError(f"{name} {value!r}: not a number nor one of the supported keywords") from None


def lane(value: Value) -> Tuple[int, int]:
    """(mode, lane index): mode 0 is the lane index given ("first" is 0)."""
    v = str(value)
    if v == "first":
        return 0, 0
    if v in _LANES:
        return _LANES[v], 0
    k = _number("departLane", value)
    if k != int(k) or k < 0:
        raise InputError(f"departLane {value!r}: a lane index (0 = rightmost), 'first', 'best', 'free' or 'random'")
    return 0, int(k)


def position(value: Value) -> Tuple[int, float]:
    v = str(value)
    if v in _POSITIONS:
        return _POSITIONS[v], 0.0
    return 1, _number("departPos", value)


def speed(value: Value) -> Tuple[int, float]:
    v = str(value)
    if v in _SPEEDS:
        return _SPEEDS[v], 0.0
    s = _number("departSpeed", value)
    if s < 0.0:
        raise InputError(f"departSpeed {value!r}: a speed >= 0 m/s or 'max', 'desired', 'speedLimit', 'random'")
    return 0, s
