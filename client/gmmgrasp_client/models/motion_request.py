from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.box_obstacle import BoxObstacle
    from ..models.cylinder_obstacle import CylinderObstacle
    from ..models.joint_goal import JointGoal
    from ..models.mesh_obstacle import MeshObstacle
    from ..models.motion_options_wire import MotionOptionsWire
    from ..models.pose_goal import PoseGoal
    from ..models.sphere_obstacle import SphereObstacle
    from ..models.tsr_goal import TSRGoal


T = TypeVar("T", bound="MotionRequest")


@_attrs_define
class MotionRequest:
    """Plan from ``start`` to one goal (joints, TCP pose or TSR set), avoiding ``obstacles`` (base frame).

    ``target``: an object the hand may touch all along the motion (held, or about to be grasped); every
    other link treats it as an obstacle. It is not one of ``obstacles``.

        Attributes:
            goal (JointGoal | PoseGoal | TSRGoal):
            start (list[float] | None | Unset): start joint positions; default: home; exactly `dof` values of the robot, in
                its `joint_names` order
            target (BoxObstacle | CylinderObstacle | MeshObstacle | None | SphereObstacle | Unset): held object: the hand's
                geometries may touch it, no other link may
            obstacles (list[BoxObstacle | CylinderObstacle | MeshObstacle | SphereObstacle] | Unset): the scene, without the
                target (at most the setting `limits.max_obstacles`; beyond it a 413)
            seed (int | None | Unset): IK seeds and restarts, TSR samples; null: fresh entropy Default: 0.
            options (MotionOptionsWire | None | Unset):
    """

    goal: JointGoal | PoseGoal | TSRGoal
    start: list[float] | Unset | None = UNSET
    target: BoxObstacle | CylinderObstacle | MeshObstacle | SphereObstacle | Unset | None = UNSET
    obstacles: list[BoxObstacle | CylinderObstacle | MeshObstacle | SphereObstacle] | Unset = UNSET
    seed: int | Unset | None = 0
    options: MotionOptionsWire | Unset | None = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.box_obstacle import BoxObstacle
        from ..models.cylinder_obstacle import CylinderObstacle
        from ..models.joint_goal import JointGoal
        from ..models.mesh_obstacle import MeshObstacle
        from ..models.motion_options_wire import MotionOptionsWire
        from ..models.pose_goal import PoseGoal
        from ..models.sphere_obstacle import SphereObstacle

        goal: dict[str, Any]
        if isinstance(self.goal, JointGoal) or isinstance(self.goal, PoseGoal):
            goal = self.goal.to_dict()
        else:
            goal = self.goal.to_dict()

        start: list[float] | Unset | None
        if isinstance(self.start, Unset):
            start = UNSET
        elif isinstance(self.start, list):
            start = self.start

        else:
            start = self.start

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

        seed: int | Unset | None
        if isinstance(self.seed, Unset):
            seed = UNSET
        else:
            seed = self.seed

        options: dict[str, Any] | Unset | None
        if isinstance(self.options, Unset):
            options = UNSET
        elif isinstance(self.options, MotionOptionsWire):
            options = self.options.to_dict()
        else:
            options = self.options

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "goal": goal,
            }
        )
        if start is not UNSET:
            field_dict["start"] = start
        if target is not UNSET:
            field_dict["target"] = target
        if obstacles is not UNSET:
            field_dict["obstacles"] = obstacles
        if seed is not UNSET:
            field_dict["seed"] = seed
        if options is not UNSET:
            field_dict["options"] = options

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.box_obstacle import BoxObstacle
        from ..models.cylinder_obstacle import CylinderObstacle
        from ..models.joint_goal import JointGoal
        from ..models.mesh_obstacle import MeshObstacle
        from ..models.motion_options_wire import MotionOptionsWire
        from ..models.pose_goal import PoseGoal
        from ..models.sphere_obstacle import SphereObstacle
        from ..models.tsr_goal import TSRGoal

        d = dict(src_dict)

        def _parse_goal(data: object) -> JointGoal | PoseGoal | TSRGoal:
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                goal_type_0 = JointGoal.from_dict(data)

                return goal_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                goal_type_1 = PoseGoal.from_dict(data)

                return goal_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            goal_type_2 = TSRGoal.from_dict(data)

            return goal_type_2

        goal = _parse_goal(d.pop("goal"))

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

        def _parse_seed(data: object) -> int | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        seed = _parse_seed(d.pop("seed", UNSET))

        def _parse_options(data: object) -> MotionOptionsWire | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                options_type_0 = MotionOptionsWire.from_dict(data)

                return options_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(MotionOptionsWire | None | Unset, data)

        options = _parse_options(d.pop("options", UNSET))

        motion_request = cls(
            goal=goal,
            start=start,
            target=target,
            obstacles=obstacles,
            seed=seed,
            options=options,
        )

        return motion_request
