from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Literal, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.pose import Pose
    from ..models.tsr import TSR


T = TypeVar("T", bound="TSRGoal")


@_attrs_define
class TSRGoal:
    """Any TCP pose inside a TSR set (the TSR wire model of grasps and plan).

    Attributes:
        type_ (Literal['tsrs']):
        tsrs (list[TSR]): TSRs; a goal pose lies in at least one (at most the setting `limits.max_tsrs`; beyond it a
            413)
        object_pose (None | Pose | Unset): frame of the TSRs in the base frame (default: the base frame itself)
    """

    type_: Literal["tsrs"]
    tsrs: list[TSR]
    object_pose: Pose | Unset | None = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.pose import Pose

        type_ = self.type_

        tsrs = []
        for tsrs_item_data in self.tsrs:
            tsrs_item = tsrs_item_data.to_dict()
            tsrs.append(tsrs_item)

        object_pose: dict[str, Any] | Unset | None
        if isinstance(self.object_pose, Unset):
            object_pose = UNSET
        elif isinstance(self.object_pose, Pose):
            object_pose = self.object_pose.to_dict()
        else:
            object_pose = self.object_pose

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "type": type_,
                "tsrs": tsrs,
            }
        )
        if object_pose is not UNSET:
            field_dict["object_pose"] = object_pose

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.pose import Pose
        from ..models.tsr import TSR

        d = dict(src_dict)
        type_ = cast(Literal["tsrs"], d.pop("type"))
        if type_ != "tsrs":
            raise ValueError(f"type must match const 'tsrs', got '{type_}'")

        tsrs = []
        _tsrs = d.pop("tsrs")
        for tsrs_item_data in _tsrs:
            tsrs_item = TSR.from_dict(tsrs_item_data)

            tsrs.append(tsrs_item)

        def _parse_object_pose(data: object) -> Pose | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                object_pose_type_0 = Pose.from_dict(data)

                return object_pose_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Pose | Unset, data)

        object_pose = _parse_object_pose(d.pop("object_pose", UNSET))

        tsr_goal = cls(
            type_=type_,
            tsrs=tsrs,
            object_pose=object_pose,
        )

        return tsr_goal
