from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.base_placement_options_wire import BasePlacementOptionsWire
    from ..models.box_footprint import BoxFootprint
    from ..models.box_object import BoxObject
    from ..models.box_obstacle import BoxObstacle
    from ..models.box_region import BoxRegion
    from ..models.circle_footprint import CircleFootprint
    from ..models.cylinder_object import CylinderObject
    from ..models.cylinder_obstacle import CylinderObstacle
    from ..models.gripper_params import GripperParams
    from ..models.interval import Interval
    from ..models.mesh_obstacle import MeshObstacle
    from ..models.polygon_region import PolygonRegion
    from ..models.pose import Pose
    from ..models.sphere_obstacle import SphereObstacle
    from ..models.template_options_wire import TemplateOptionsWire
    from ..models.tsr import TSR


T = TypeVar("T", bound="BasePlacementRequest")


@_attrs_define
class BasePlacementRequest:
    """Where should the mobile base stand to grasp the object? Every pose and obstacle is in one map
    frame whose floor is z = 0 (not the robot's base frame).

        Attributes:
            object_pose (Pose): ``geometry_msgs/Pose``: position in [m] and orientation (x, y, z, w) of a frame.
            region (BoxRegion | PolygonRegion): where the mobile base frame's origin may stand
            object_ (BoxObject | CylinderObject | None | Unset): a template (give this or tsrs)
            tsrs (list[TSR] | None | Unset): TSRs in the object frame (give this or object) (at most the setting
                `limits.max_tsrs`; beyond it a 413)
            target (BoxObstacle | CylinderObstacle | MeshObstacle | None | SphereObstacle | Unset): collision shape of the
                object, map frame (default: the template's shape; none for tsrs)
            gripper (GripperParams | None | Unset):
            template_options (None | TemplateOptionsWire | Unset):
            yaw (Interval | Unset): A closed interval ``[lower, upper]``; ``lower <= upper`` is checked by the server.
            mount_height (float | None | Unset): the arm's base frame over the floor, [m]; default: the robot spec's
            footprint (BoxFootprint | CircleFootprint | None | Unset): the mobile base's outline; default: the robot spec's
            floor_obstacles (list[BoxObstacle] | Unset): boxes standing on the floor, map frame: they block the base (where
                their bottom is below the mount) and the arm; the bound holds for floor_obstacles and obstacles together (at
                most the setting `limits.max_obstacles`; beyond it a 413)
            obstacles (list[BoxObstacle | CylinderObstacle | MeshObstacle | SphereObstacle] | Unset): obstacles for the arm
                only, map frame, without the target (at most the setting `limits.max_obstacles`; beyond it a 413)
            n (int | Unset): placements to return Default: 5.
            seed (int | None | Unset): grasp candidates and IK restarts; null: fresh entropy Default: 0.
            options (BasePlacementOptionsWire | None | Unset):
    """

    object_pose: Pose
    region: BoxRegion | PolygonRegion
    object_: BoxObject | CylinderObject | Unset | None = UNSET
    tsrs: list[TSR] | Unset | None = UNSET
    target: BoxObstacle | CylinderObstacle | MeshObstacle | SphereObstacle | Unset | None = UNSET
    gripper: GripperParams | Unset | None = UNSET
    template_options: TemplateOptionsWire | Unset | None = UNSET
    yaw: Interval | Unset = UNSET
    mount_height: float | Unset | None = UNSET
    footprint: BoxFootprint | CircleFootprint | Unset | None = UNSET
    floor_obstacles: list[BoxObstacle] | Unset = UNSET
    obstacles: list[BoxObstacle | CylinderObstacle | MeshObstacle | SphereObstacle] | Unset = UNSET
    n: int | Unset = 5
    seed: int | Unset | None = 0
    options: BasePlacementOptionsWire | Unset | None = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.base_placement_options_wire import BasePlacementOptionsWire
        from ..models.box_footprint import BoxFootprint
        from ..models.box_object import BoxObject
        from ..models.box_obstacle import BoxObstacle
        from ..models.box_region import BoxRegion
        from ..models.circle_footprint import CircleFootprint
        from ..models.cylinder_object import CylinderObject
        from ..models.cylinder_obstacle import CylinderObstacle
        from ..models.gripper_params import GripperParams
        from ..models.mesh_obstacle import MeshObstacle
        from ..models.sphere_obstacle import SphereObstacle
        from ..models.template_options_wire import TemplateOptionsWire

        object_pose = self.object_pose.to_dict()

        region: dict[str, Any]
        if isinstance(self.region, BoxRegion):
            region = self.region.to_dict()
        else:
            region = self.region.to_dict()

        object_: dict[str, Any] | Unset | None
        if isinstance(self.object_, Unset):
            object_ = UNSET
        elif isinstance(self.object_, CylinderObject) or isinstance(self.object_, BoxObject):
            object_ = self.object_.to_dict()
        else:
            object_ = self.object_

        tsrs: list[dict[str, Any]] | Unset | None
        if isinstance(self.tsrs, Unset):
            tsrs = UNSET
        elif isinstance(self.tsrs, list):
            tsrs = []
            for tsrs_type_0_item_data in self.tsrs:
                tsrs_type_0_item = tsrs_type_0_item_data.to_dict()
                tsrs.append(tsrs_type_0_item)

        else:
            tsrs = self.tsrs

        target: dict[str, Any] | Unset | None
        if isinstance(self.target, Unset):
            target = UNSET
        elif (
            isinstance(self.target, BoxObstacle)
            or isinstance(self.target, SphereObstacle)
            or isinstance(self.target, CylinderObstacle)
            or isinstance(self.target, MeshObstacle)
        ):
            target = self.target.to_dict()
        else:
            target = self.target

        gripper: dict[str, Any] | Unset | None
        if isinstance(self.gripper, Unset):
            gripper = UNSET
        elif isinstance(self.gripper, GripperParams):
            gripper = self.gripper.to_dict()
        else:
            gripper = self.gripper

        template_options: dict[str, Any] | Unset | None
        if isinstance(self.template_options, Unset):
            template_options = UNSET
        elif isinstance(self.template_options, TemplateOptionsWire):
            template_options = self.template_options.to_dict()
        else:
            template_options = self.template_options

        yaw: dict[str, Any] | Unset = UNSET
        if not isinstance(self.yaw, Unset):
            yaw = self.yaw.to_dict()

        mount_height: float | Unset | None
        if isinstance(self.mount_height, Unset):
            mount_height = UNSET
        else:
            mount_height = self.mount_height

        footprint: dict[str, Any] | Unset | None
        if isinstance(self.footprint, Unset):
            footprint = UNSET
        elif isinstance(self.footprint, CircleFootprint) or isinstance(self.footprint, BoxFootprint):
            footprint = self.footprint.to_dict()
        else:
            footprint = self.footprint

        floor_obstacles: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.floor_obstacles, Unset):
            floor_obstacles = []
            for floor_obstacles_item_data in self.floor_obstacles:
                floor_obstacles_item = floor_obstacles_item_data.to_dict()
                floor_obstacles.append(floor_obstacles_item)

        obstacles: list[dict[str, Any]] | Unset = UNSET
        if not isinstance(self.obstacles, Unset):
            obstacles = []
            for obstacles_item_data in self.obstacles:
                obstacles_item: dict[str, Any]
                if (
                    isinstance(obstacles_item_data, BoxObstacle)
                    or isinstance(obstacles_item_data, SphereObstacle)
                    or isinstance(obstacles_item_data, CylinderObstacle)
                ):
                    obstacles_item = obstacles_item_data.to_dict()
                else:
                    obstacles_item = obstacles_item_data.to_dict()

                obstacles.append(obstacles_item)

        n = self.n

        seed: int | Unset | None
        if isinstance(self.seed, Unset):
            seed = UNSET
        else:
            seed = self.seed

        options: dict[str, Any] | Unset | None
        if isinstance(self.options, Unset):
            options = UNSET
        elif isinstance(self.options, BasePlacementOptionsWire):
            options = self.options.to_dict()
        else:
            options = self.options

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "object_pose": object_pose,
                "region": region,
            }
        )
        if object_ is not UNSET:
            field_dict["object"] = object_
        if tsrs is not UNSET:
            field_dict["tsrs"] = tsrs
        if target is not UNSET:
            field_dict["target"] = target
        if gripper is not UNSET:
            field_dict["gripper"] = gripper
        if template_options is not UNSET:
            field_dict["template_options"] = template_options
        if yaw is not UNSET:
            field_dict["yaw"] = yaw
        if mount_height is not UNSET:
            field_dict["mount_height"] = mount_height
        if footprint is not UNSET:
            field_dict["footprint"] = footprint
        if floor_obstacles is not UNSET:
            field_dict["floor_obstacles"] = floor_obstacles
        if obstacles is not UNSET:
            field_dict["obstacles"] = obstacles
        if n is not UNSET:
            field_dict["n"] = n
        if seed is not UNSET:
            field_dict["seed"] = seed
        if options is not UNSET:
            field_dict["options"] = options

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.base_placement_options_wire import BasePlacementOptionsWire
        from ..models.box_footprint import BoxFootprint
        from ..models.box_object import BoxObject
        from ..models.box_obstacle import BoxObstacle
        from ..models.box_region import BoxRegion
        from ..models.circle_footprint import CircleFootprint
        from ..models.cylinder_object import CylinderObject
        from ..models.cylinder_obstacle import CylinderObstacle
        from ..models.gripper_params import GripperParams
        from ..models.interval import Interval
        from ..models.mesh_obstacle import MeshObstacle
        from ..models.polygon_region import PolygonRegion
        from ..models.pose import Pose
        from ..models.sphere_obstacle import SphereObstacle
        from ..models.template_options_wire import TemplateOptionsWire
        from ..models.tsr import TSR

        d = dict(src_dict)
        object_pose = Pose.from_dict(d.pop("object_pose"))

        def _parse_region(data: object) -> BoxRegion | PolygonRegion:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                region_type_0 = BoxRegion.from_dict(data)

                return region_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            region_type_1 = PolygonRegion.from_dict(data)

            return region_type_1

        region = _parse_region(d.pop("region"))

        def _parse_object_(data: object) -> BoxObject | CylinderObject | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                object_type_0_type_0 = CylinderObject.from_dict(data)

                return object_type_0_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                object_type_0_type_1 = BoxObject.from_dict(data)

                return object_type_0_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(BoxObject | CylinderObject | None | Unset, data)

        object_ = _parse_object_(d.pop("object", UNSET))

        def _parse_tsrs(data: object) -> list[TSR] | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                tsrs_type_0 = []
                _tsrs_type_0 = data
                for tsrs_type_0_item_data in _tsrs_type_0:
                    tsrs_type_0_item = TSR.from_dict(tsrs_type_0_item_data)

                    tsrs_type_0.append(tsrs_type_0_item)

                return tsrs_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[TSR] | None | Unset, data)

        tsrs = _parse_tsrs(d.pop("tsrs", UNSET))

        def _parse_target(
            data: object,
        ) -> BoxObstacle | CylinderObstacle | MeshObstacle | SphereObstacle | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                target_type_0_type_0 = BoxObstacle.from_dict(data)

                return target_type_0_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                target_type_0_type_1 = SphereObstacle.from_dict(data)

                return target_type_0_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                target_type_0_type_2 = CylinderObstacle.from_dict(data)

                return target_type_0_type_2
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                target_type_0_type_3 = MeshObstacle.from_dict(data)

                return target_type_0_type_3
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(BoxObstacle | CylinderObstacle | MeshObstacle | None | SphereObstacle | Unset, data)

        target = _parse_target(d.pop("target", UNSET))

        def _parse_gripper(data: object) -> GripperParams | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                gripper_type_0 = GripperParams.from_dict(data)

                return gripper_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(GripperParams | None | Unset, data)

        gripper = _parse_gripper(d.pop("gripper", UNSET))

        def _parse_template_options(data: object) -> TemplateOptionsWire | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                template_options_type_0 = TemplateOptionsWire.from_dict(data)

                return template_options_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | TemplateOptionsWire | Unset, data)

        template_options = _parse_template_options(d.pop("template_options", UNSET))

        _yaw = d.pop("yaw", UNSET)
        yaw: Interval | Unset
        if isinstance(_yaw, Unset):
            yaw = UNSET
        else:
            yaw = Interval.from_dict(_yaw)

        def _parse_mount_height(data: object) -> float | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        mount_height = _parse_mount_height(d.pop("mount_height", UNSET))

        def _parse_footprint(data: object) -> BoxFootprint | CircleFootprint | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                footprint_type_0_type_0 = CircleFootprint.from_dict(data)

                return footprint_type_0_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                footprint_type_0_type_1 = BoxFootprint.from_dict(data)

                return footprint_type_0_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(BoxFootprint | CircleFootprint | None | Unset, data)

        footprint = _parse_footprint(d.pop("footprint", UNSET))

        _floor_obstacles = d.pop("floor_obstacles", UNSET)
        floor_obstacles: list[BoxObstacle] | Unset = UNSET
        if _floor_obstacles is not UNSET:
            floor_obstacles = []
            for floor_obstacles_item_data in _floor_obstacles:
                floor_obstacles_item = BoxObstacle.from_dict(floor_obstacles_item_data)

                floor_obstacles.append(floor_obstacles_item)

        _obstacles = d.pop("obstacles", UNSET)
        obstacles: list[BoxObstacle | CylinderObstacle | MeshObstacle | SphereObstacle] | Unset = UNSET
        if _obstacles is not UNSET:
            obstacles = []
            for obstacles_item_data in _obstacles:

                def _parse_obstacles_item(
                    data: object,
                ) -> BoxObstacle | CylinderObstacle | MeshObstacle | SphereObstacle:
                    try:
                        if not isinstance(data, dict):
                            raise TypeError()
                        obstacles_item_type_0 = BoxObstacle.from_dict(data)

                        return obstacles_item_type_0
                    except (TypeError, ValueError, AttributeError, KeyError):
                        pass
                    try:
                        if not isinstance(data, dict):
                            raise TypeError()
                        obstacles_item_type_1 = SphereObstacle.from_dict(data)

                        return obstacles_item_type_1
                    except (TypeError, ValueError, AttributeError, KeyError):
                        pass
                    try:
                        if not isinstance(data, dict):
                            raise TypeError()
                        obstacles_item_type_2 = CylinderObstacle.from_dict(data)

                        return obstacles_item_type_2
                    except (TypeError, ValueError, AttributeError, KeyError):
                        pass
                    if not isinstance(data, dict):
                        raise TypeError()
                    obstacles_item_type_3 = MeshObstacle.from_dict(data)

                    return obstacles_item_type_3

                obstacles_item = _parse_obstacles_item(obstacles_item_data)

                obstacles.append(obstacles_item)

        n = d.pop("n", UNSET)

        def _parse_seed(data: object) -> int | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        seed = _parse_seed(d.pop("seed", UNSET))

        def _parse_options(data: object) -> BasePlacementOptionsWire | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                options_type_0 = BasePlacementOptionsWire.from_dict(data)

                return options_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(BasePlacementOptionsWire | None | Unset, data)

        options = _parse_options(d.pop("options", UNSET))

        base_placement_request = cls(
            object_pose=object_pose,
            region=region,
            object_=object_,
            tsrs=tsrs,
            target=target,
            gripper=gripper,
            template_options=template_options,
            yaw=yaw,
            mount_height=mount_height,
            footprint=footprint,
            floor_obstacles=floor_obstacles,
            obstacles=obstacles,
            n=n,
            seed=seed,
            options=options,
        )

        return base_placement_request
