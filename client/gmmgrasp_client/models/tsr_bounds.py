from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.angle_interval import AngleInterval
    from ..models.interval import Interval


T = TypeVar("T", bound="TSRBounds")


@_attrs_define
class TSRBounds:
    """Berenson's ``Bw``: displacement bounds of the TSR frame, x/y/z in [m], roll/pitch/yaw in [rad].

    Angles are fixed-axis roll-pitch-yaw (``R = Rz(yaw) Ry(pitch) Rx(roll)``); an angle interval
    means every angle congruent mod 2 pi to a value in it, ``[-pi, pi]`` is a full turn.

        Attributes:
            x (Interval | Unset): A closed interval ``[lower, upper]``; ``lower <= upper`` is checked by the server.
            y (Interval | Unset): A closed interval ``[lower, upper]``; ``lower <= upper`` is checked by the server.
            z (Interval | Unset): A closed interval ``[lower, upper]``; ``lower <= upper`` is checked by the server.
            roll (AngleInterval | Unset): A closed interval of angles ``[lower, upper]`` in [rad], each within a full turn
                of zero;
                ``lower <= upper`` and ``upper - lower <= 2 pi`` are checked by the server.
            pitch (AngleInterval | Unset): A closed interval of angles ``[lower, upper]`` in [rad], each within a full turn
                of zero;
                ``lower <= upper`` and ``upper - lower <= 2 pi`` are checked by the server.
            yaw (AngleInterval | Unset): A closed interval of angles ``[lower, upper]`` in [rad], each within a full turn of
                zero;
                ``lower <= upper`` and ``upper - lower <= 2 pi`` are checked by the server.
    """

    x: Interval | Unset = UNSET
    y: Interval | Unset = UNSET
    z: Interval | Unset = UNSET
    roll: AngleInterval | Unset = UNSET
    pitch: AngleInterval | Unset = UNSET
    yaw: AngleInterval | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        x: dict[str, Any] | Unset = UNSET
        if not isinstance(self.x, Unset):
            x = self.x.to_dict()

        y: dict[str, Any] | Unset = UNSET
        if not isinstance(self.y, Unset):
            y = self.y.to_dict()

        z: dict[str, Any] | Unset = UNSET
        if not isinstance(self.z, Unset):
            z = self.z.to_dict()

        roll: dict[str, Any] | Unset = UNSET
        if not isinstance(self.roll, Unset):
            roll = self.roll.to_dict()

        pitch: dict[str, Any] | Unset = UNSET
        if not isinstance(self.pitch, Unset):
            pitch = self.pitch.to_dict()

        yaw: dict[str, Any] | Unset = UNSET
        if not isinstance(self.yaw, Unset):
            yaw = self.yaw.to_dict()

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if x is not UNSET:
            field_dict["x"] = x
        if y is not UNSET:
            field_dict["y"] = y
        if z is not UNSET:
            field_dict["z"] = z
        if roll is not UNSET:
            field_dict["roll"] = roll
        if pitch is not UNSET:
            field_dict["pitch"] = pitch
        if yaw is not UNSET:
            field_dict["yaw"] = yaw

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.angle_interval import AngleInterval
        from ..models.interval import Interval

        d = dict(src_dict)
        _x = d.pop("x", UNSET)
        x: Interval | Unset
        if isinstance(_x, Unset):
            x = UNSET
        else:
            x = Interval.from_dict(_x)

        _y = d.pop("y", UNSET)
        y: Interval | Unset
        if isinstance(_y, Unset):
            y = UNSET
        else:
            y = Interval.from_dict(_y)

        _z = d.pop("z", UNSET)
        z: Interval | Unset
        if isinstance(_z, Unset):
            z = UNSET
        else:
            z = Interval.from_dict(_z)

        _roll = d.pop("roll", UNSET)
        roll: AngleInterval | Unset
        if isinstance(_roll, Unset):
            roll = UNSET
        else:
            roll = AngleInterval.from_dict(_roll)

        _pitch = d.pop("pitch", UNSET)
        pitch: AngleInterval | Unset
        if isinstance(_pitch, Unset):
            pitch = UNSET
        else:
            pitch = AngleInterval.from_dict(_pitch)

        _yaw = d.pop("yaw", UNSET)
        yaw: AngleInterval | Unset
        if isinstance(_yaw, Unset):
            yaw = UNSET
        else:
            yaw = AngleInterval.from_dict(_yaw)

        tsr_bounds = cls(
            x=x,
            y=y,
            z=z,
            roll=roll,
            pitch=pitch,
            yaw=yaw,
        )

        return tsr_bounds
