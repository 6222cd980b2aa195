from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.ik_options_wire import IKOptionsWire
    from ..models.pose import Pose


T = TypeVar("T", bound="IKRequest")


@_attrs_define
class IKRequest:
    """IK for one TCP pose in the base frame, seeded from ``seed`` (default: the robot's home).

    Attributes:
        pose (Pose): ``geometry_msgs/Pose``: position in [m] and orientation (x, y, z, w) of a frame.
        seed (list[float] | None | Unset): IK seed joint positions; default: home; exactly `dof` values of the robot, in
            its `joint_names` order
        options (IKOptionsWire | None | Unset):
        random_seed (int | None | Unset): seed of the restart generator, for reproducible answers
    """

    pose: Pose
    seed: list[float] | Unset | None = UNSET
    options: IKOptionsWire | Unset | None = UNSET
    random_seed: int | Unset | None = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.ik_options_wire import IKOptionsWire

        pose = self.pose.to_dict()

        seed: list[float] | Unset | None
        if isinstance(self.seed, Unset):
            seed = UNSET
        elif isinstance(self.seed, list):
            seed = self.seed

        else:
            seed = self.seed

        options: dict[str, Any] | Unset | None
        if isinstance(self.options, Unset):
            options = UNSET
        elif isinstance(self.options, IKOptionsWire):
            options = self.options.to_dict()
        else:
            options = self.options

        random_seed: int | Unset | None
        if isinstance(self.random_seed, Unset):
            random_seed = UNSET
        else:
            random_seed = self.random_seed

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "pose": pose,
            }
        )
        if seed is not UNSET:
            field_dict["seed"] = seed
        if options is not UNSET:
            field_dict["options"] = options
        if random_seed is not UNSET:
            field_dict["random_seed"] = random_seed

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.ik_options_wire import IKOptionsWire
        from ..models.pose import Pose

        d = dict(src_dict)
        pose = Pose.from_dict(d.pop("pose"))

        def _parse_seed(data: object) -> list[float] | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                seed_type_0 = cast(list[float], data)

                return seed_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        seed = _parse_seed(d.pop("seed", UNSET))

        def _parse_options(data: object) -> IKOptionsWire | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                options_type_0 = IKOptionsWire.from_dict(data)

                return options_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(IKOptionsWire | None | Unset, data)

        options = _parse_options(d.pop("options", UNSET))

        def _parse_random_seed(data: object) -> int | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        random_seed = _parse_random_seed(d.pop("random_seed", UNSET))

        ik_request = cls(
            pose=pose,
            seed=seed,
            options=options,
            random_seed=random_seed,
        )

        return ik_request
