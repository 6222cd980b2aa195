from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

if TYPE_CHECKING:
    from ..models.gripper_info import GripperInfo
    from ..models.joint_info import JointInfo
    from ..models.pose import Pose
    from ..models.table_info import TableInfo


T = TypeVar("T", bound="RobotInfo")


@_attrs_define
class RobotInfo:
    """One robot: joints, limits, frames, TCP, gripper and table (with its accuracy report).

    Attributes:
        name (str):
        description (str):
        dof (int):
        joint_names (list[str]):
        joints (list[JointInfo]):
        base_frame (str):
        tip_frame (str):
        tcp_in_tip (Pose): ``geometry_msgs/Pose``: position in [m] and orientation (x, y, z, w) of a frame.
        gripper (GripperInfo): Parallel-jaw gripper parameters used by the object templates, in [m].
        model_hash (str):
        table (None | TableInfo):
    """

    name: str
    description: str
    dof: int
    joint_names: list[str]
    joints: list[JointInfo]
    base_frame: str
    tip_frame: str
    tcp_in_tip: Pose
    gripper: GripperInfo
    model_hash: str
    table: TableInfo | None

    def to_dict(self) -> dict[str, Any]:
        from ..models.table_info import TableInfo

        name = self.name

        description = self.description

        dof = self.dof

        joint_names = self.joint_names

        joints = []
        for joints_item_data in self.joints:
            joints_item = joints_item_data.to_dict()
            joints.append(joints_item)

        base_frame = self.base_frame

        tip_frame = self.tip_frame

        tcp_in_tip = self.tcp_in_tip.to_dict()

        gripper = self.gripper.to_dict()

        model_hash = self.model_hash

        table: dict[str, Any] | None
        if isinstance(self.table, TableInfo):
            table = self.table.to_dict()
        else:
            table = self.table

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "name": name,
                "description": description,
                "dof": dof,
                "joint_names": joint_names,
                "joints": joints,
                "base_frame": base_frame,
                "tip_frame": tip_frame,
                "tcp_in_tip": tcp_in_tip,
                "gripper": gripper,
                "model_hash": model_hash,
                "table": table,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.gripper_info import GripperInfo
        from ..models.joint_info import JointInfo
        from ..models.pose import Pose
        from ..models.table_info import TableInfo

        d = dict(src_dict)
        name = d.pop("name")

        description = d.pop("description")

        dof = d.pop("dof")

        joint_names = cast(list[str], d.pop("joint_names"))

        joints = []
        _joints = d.pop("joints")
        for joints_item_data in _joints:
            joints_item = JointInfo.from_dict(joints_item_data)

            joints.append(joints_item)

        base_frame = d.pop("base_frame")

        tip_frame = d.pop("tip_frame")

        tcp_in_tip = Pose.from_dict(d.pop("tcp_in_tip"))

        gripper = GripperInfo.from_dict(d.pop("gripper"))

        model_hash = d.pop("model_hash")

        def _parse_table(data: object) -> TableInfo | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                table_type_0 = TableInfo.from_dict(data)

                return table_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | TableInfo, data)

        table = _parse_table(d.pop("table"))

        robot_info = cls(
            name=name,
            description=description,
            dof=dof,
            joint_names=joint_names,
            joints=joints,
            base_frame=base_frame,
            tip_frame=tip_frame,
            tcp_in_tip=tcp_in_tip,
            gripper=gripper,
            model_hash=model_hash,
            table=table,
        )

        return robot_info
