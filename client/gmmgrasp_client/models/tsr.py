from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.pose import Pose
    from ..models.tsr_bounds import TSRBounds


T = TypeVar("T", bound="TSR")


@_attrs_define
class TSR:
    """A Task Space Region: grasp pose ``T_object_tcp = T0_w @ Tw(d) @ Tw_e`` for ``d`` within ``Bw``.

    Attributes:
        t0_w (Pose): ``geometry_msgs/Pose``: position in [m] and orientation (x, y, z, w) of a frame.
        tw_e (Pose): ``geometry_msgs/Pose``: position in [m] and orientation (x, y, z, w) of a frame.
        bw (TSRBounds): Berenson's ``Bw``: displacement bounds of the TSR frame, x/y/z in [m], roll/pitch/yaw in [rad].

            Angles are fixed-axis roll-pitch-yaw (``R = Rz(yaw) Ry(pitch) Rx(roll)``); an angle interval
            means every angle congruent mod 2 pi to a value in it, ``[-pi, pi]`` is a full turn.
        name (str | Unset): a free label Default: ''.
    """

    t0_w: Pose
    tw_e: Pose
    bw: TSRBounds
    name: str | Unset = ""

    def to_dict(self) -> dict[str, Any]:
        t0_w = self.t0_w.to_dict()

        tw_e = self.tw_e.to_dict()

        bw = self.bw.to_dict()

        name = self.name

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "T0_w": t0_w,
                "Tw_e": tw_e,
                "Bw": bw,
            }
        )
        if name is not UNSET:
            field_dict["name"] = name

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.pose import Pose
        from ..models.tsr_bounds import TSRBounds

        d = dict(src_dict)
        t0_w = Pose.from_dict(d.pop("T0_w"))

        tw_e = Pose.from_dict(d.pop("Tw_e"))

        bw = TSRBounds.from_dict(d.pop("Bw"))

        name = d.pop("name", UNSET)

        tsr = cls(
            t0_w=t0_w,
            tw_e=tw_e,
            bw=bw,
            name=name,
        )

        return tsr
