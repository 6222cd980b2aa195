from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

if TYPE_CHECKING:
    from ..models.placement_grasp import PlacementGrasp
    from ..models.placement_verification import PlacementVerification
    from ..models.pose import Pose


T = TypeVar("T", bound="BasePlacement")


@_attrs_define
class BasePlacement:
    """A base pose: the mobile base frame at ``(x, y)`` [m] turned ``yaw`` [rad] on the map's floor.

    Attributes:
        x (float):
        y (float):
        yaw (float):
        score (float): the combined probability that a grasp is reachable from here
        pose (Pose): ``geometry_msgs/Pose``: position in [m] and orientation (x, y, z, w) of a frame.
        arm_base_pose (Pose): ``geometry_msgs/Pose``: position in [m] and orientation (x, y, z, w) of a frame.
        grasps (list[PlacementGrasp]): up to five candidate grasps here: the verified one first, then the most probable
        verified (bool | None): null: not checked; else whether IK and collision checks pass
        verification (None | PlacementVerification):
    """

    x: float
    y: float
    yaw: float
    score: float
    pose: Pose
    arm_base_pose: Pose
    grasps: list[PlacementGrasp]
    verified: bool | None
    verification: PlacementVerification | None

    def to_dict(self) -> dict[str, Any]:
        from ..models.placement_verification import PlacementVerification

        x = self.x

        y = self.y

        yaw = self.yaw

        score = self.score

        pose = self.pose.to_dict()

        arm_base_pose = self.arm_base_pose.to_dict()

        grasps = []
        for grasps_item_data in self.grasps:
            grasps_item = grasps_item_data.to_dict()
            grasps.append(grasps_item)

        verified: bool | None
        verified = self.verified

        verification: dict[str, Any] | None
        if isinstance(self.verification, PlacementVerification):
            verification = self.verification.to_dict()
        else:
            verification = self.verification

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "x": x,
                "y": y,
                "yaw": yaw,
                "score": score,
                "pose": pose,
                "arm_base_pose": arm_base_pose,
                "grasps": grasps,
                "verified": verified,
                "verification": verification,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.placement_grasp import PlacementGrasp
        from ..models.placement_verification import PlacementVerification
        from ..models.pose import Pose

        d = dict(src_dict)
        x = d.pop("x")

        y = d.pop("y")

        yaw = d.pop("yaw")

        score = d.pop("score")

        pose = Pose.from_dict(d.pop("pose"))

        arm_base_pose = Pose.from_dict(d.pop("arm_base_pose"))

        grasps = []
        _grasps = d.pop("grasps")
        for grasps_item_data in _grasps:
            grasps_item = PlacementGrasp.from_dict(grasps_item_data)

            grasps.append(grasps_item)

        def _parse_verified(data: object) -> bool | None:
            if data is None:
                return data
            return cast(bool | None, data)

        verified = _parse_verified(d.pop("verified"))

        def _parse_verification(data: object) -> PlacementVerification | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                verification_type_0 = PlacementVerification.from_dict(data)

                return verification_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PlacementVerification, data)

        verification = _parse_verification(d.pop("verification"))

        base_placement = cls(
            x=x,
            y=y,
            yaw=yaw,
            score=score,
            pose=pose,
            arm_base_pose=arm_base_pose,
            grasps=grasps,
            verified=verified,
            verification=verification,
        )

        return base_placement
