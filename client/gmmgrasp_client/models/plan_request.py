from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.plan_request_sampler import PlanRequestSampler
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.box_object import BoxObject
    from ..models.box_obstacle import BoxObstacle
    from ..models.cylinder_object import CylinderObject
    from ..models.cylinder_obstacle import CylinderObstacle
    from ..models.gripper_params import GripperParams
    from ..models.mesh_obstacle import MeshObstacle
    from ..models.plan_options_wire import PlanOptionsWire
    from ..models.pose import Pose
    from ..models.sphere_obstacle import SphereObstacle
    from ..models.template_options_wire import TemplateOptionsWire
    from ..models.tsr import TSR


T = TypeVar("T", bound="PlanRequest")


@_attrs_define
class PlanRequest:
    """Plan from ``start`` to a grasp of the object, avoiding ``obstacles`` (all in the base frame).

    Attributes:
        object_pose (Pose): ``geometry_msgs/Pose``: position in [m] and orientation (x, y, z, w) of a frame.
        start (list[float] | None | Unset): start joint positions; default: home; exactly `dof` values of the robot, in
            its `joint_names` order
        object_ (BoxObject | CylinderObject | None | Unset): a template (give this or tsrs)
        tsrs (list[TSR] | None | Unset): TSRs in the object frame (give this or object) (at most the setting
            `limits.max_tsrs`; beyond it a 413)
        target (BoxObstacle | CylinderObstacle | MeshObstacle | None | SphereObstacle | Unset): collision shape of the
            grasped object (default: the template's shape; none for tsrs)
        obstacles (list[BoxObstacle | CylinderObstacle | MeshObstacle | SphereObstacle] | Unset): the scene, without the
            target (at most the setting `limits.max_obstacles`; beyond it a 413)
        gripper (GripperParams | None | Unset):
        template_options (None | TemplateOptionsWire | Unset):
        sampler (PlanRequestSampler | Unset):  Default: PlanRequestSampler.GMM.
        seed (int | None | Unset): grasp sampling and IK restarts; null: fresh entropy Default: 0.
        options (None | PlanOptionsWire | Unset):
    """

    object_pose: Pose
    start: list[float] | Unset | None = UNSET
    object_: BoxObject | CylinderObject | Unset | None = UNSET
    tsrs: list[TSR] | Unset | None = UNSET
    target: BoxObstacle | CylinderObstacle | MeshObstacle | SphereObstacle | Unset | None = UNSET
    obstacles: list[BoxObstacle | CylinderObstacle | MeshObstacle | SphereObstacle] | Unset = UNSET
    gripper: GripperParams | Unset | None = UNSET
    template_options: TemplateOptionsWire | Unset | None = UNSET
    sampler: PlanRequestSampler | Unset = PlanRequestSampler.GMM
    seed: int | Unset | None = 0
    options: PlanOptionsWire | Unset | None = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.box_object import BoxObject
        from ..models.box_obstacle import BoxObstacle
        from ..models.cylinder_object import CylinderObject
        from ..models.cylinder_obstacle import CylinderObstacle
        from ..models.gripper_params import GripperParams
        from ..models.mesh_obstacle import MeshObstacle
        from ..models.plan_options_wire import PlanOptionsWire
        from ..models.sphere_obstacle import SphereObstacle
        from ..models.template_options_wire import TemplateOptionsWire

        object_pose = self.object_pose.to_dict()

        start: list[float] | Unset | None
        if isinstance(self.start, Unset):
            start = UNSET
        elif isinstance(self.start, list):
            start = self.start

        else:
            start = self.start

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

        sampler: str | Unset = UNSET
        if not isinstance(self.sampler, Unset):
            sampler = self.sampler.value

        seed: int | Unset | None
        if isinstance(self.seed, Unset):
            seed = UNSET
        else:
            seed = self.seed

        options: dict[str, Any] | Unset | None
        if isinstance(self.options, Unset):
            options = UNSET
        elif isinstance(self.options, PlanOptionsWire):
            options = self.options.to_dict()
        else:
            options = self.options

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "object_pose": object_pose,
            }
        )
        if start is not UNSET:
            field_dict["start"] = start
        if object_ is not UNSET:
            field_dict["object"] = object_
        if tsrs is not UNSET:
            field_dict["tsrs"] = tsrs
        if target is not UNSET:
            field_dict["target"] = target
        if obstacles is not UNSET:
            field_dict["obstacles"] = obstacles
        if gripper is not UNSET:
            field_dict["gripper"] = gripper
        if template_options is not UNSET:
            field_dict["template_options"] = template_options
        if sampler is not UNSET:
            field_dict["sampler"] = sampler
        if seed is not UNSET:
            field_dict["seed"] = seed
        if options is not UNSET:
            field_dict["options"] = options

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.box_object import BoxObject
        from ..models.box_obstacle import BoxObstacle
        from ..models.cylinder_object import CylinderObject
        from ..models.cylinder_obstacle import CylinderObstacle
        from ..models.gripper_params import GripperParams
        from ..models.mesh_obstacle import MeshObstacle
        from ..models.plan_options_wire import PlanOptionsWire
        from ..models.pose import Pose
        from ..models.sphere_obstacle import SphereObstacle
        from ..models.template_options_wire import TemplateOptionsWire
        from ..models.tsr import TSR

        d = dict(src_dict)
        object_pose = Pose.from_dict(d.pop("object_pose"))

        def _parse_start(data: object) -> list[float] | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                start_type_0 = cast(list[float], data)

                return start_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        start = _parse_start(d.pop("start", UNSET))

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

        _sampler = d.pop("sampler", UNSET)
        sampler: PlanRequestSampler | Unset
        if isinstance(_sampler, Unset):
            sampler = UNSET
        else:
            sampler = PlanRequestSampler(_sampler)

        def _parse_seed(data: object) -> int | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        seed = _parse_seed(d.pop("seed", UNSET))

        def _parse_options(data: object) -> PlanOptionsWire | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                options_type_0 = PlanOptionsWire.from_dict(data)

                return options_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | PlanOptionsWire | Unset, data)

        options = _parse_options(d.pop("options", UNSET))

        plan_request = cls(
            object_pose=object_pose,
            start=start,
            object_=object_,
            tsrs=tsrs,
            target=target,
            obstacles=obstacles,
            gripper=gripper,
            template_options=template_options,
            sampler=sampler,
            seed=seed,
            options=options,
        )

        return plan_request
