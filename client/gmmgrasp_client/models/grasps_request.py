from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.grasps_request_sampler import GraspsRequestSampler
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.box_object import BoxObject
    from ..models.cylinder_object import CylinderObject
    from ..models.gripper_params import GripperParams
    from ..models.pose import Pose
    from ..models.template_options_wire import TemplateOptionsWire
    from ..models.tsr import TSR


T = TypeVar("T", bound="GraspsRequest")


@_attrs_define
class GraspsRequest:
    """N grasps for an object at ``object_pose`` (base frame), from an object template or explicit TSRs.

    Attributes:
        object_pose (Pose): ``geometry_msgs/Pose``: position in [m] and orientation (x, y, z, w) of a frame.
        object_ (BoxObject | CylinderObject | None | Unset): a template (give this or tsrs)
        tsrs (list[TSR] | None | Unset): TSRs in the object frame (give this or object) (at most the setting
            `limits.max_tsrs`; beyond it a 413)
        n (int | Unset): grasps to return (at most the setting `limits.max_grasps`; beyond it a 413) Default: 10.
        sampler (GraspsRequestSampler | Unset):  Default: GraspsRequestSampler.GMM.
        seed (int | None | Unset): makes the draw deterministic
        gripper (GripperParams | None | Unset): override the robot's gripper
        template_options (None | TemplateOptionsWire | Unset):
    """

    object_pose: Pose
    object_: BoxObject | CylinderObject | Unset | None = UNSET
    tsrs: list[TSR] | Unset | None = UNSET
    n: int | Unset = 10
    sampler: GraspsRequestSampler | Unset = GraspsRequestSampler.GMM
    seed: int | Unset | None = UNSET
    gripper: GripperParams | Unset | None = UNSET
    template_options: TemplateOptionsWire | Unset | None = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.box_object import BoxObject
        from ..models.cylinder_object import CylinderObject
        from ..models.gripper_params import GripperParams
        from ..models.template_options_wire import TemplateOptionsWire

        object_pose = self.object_pose.to_dict()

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

        n = self.n

        sampler: str | Unset = UNSET
        if not isinstance(self.sampler, Unset):
            sampler = self.sampler.value

        seed: int | Unset | None
        if isinstance(self.seed, Unset):
            seed = UNSET
        else:
            seed = self.seed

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

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "object_pose": object_pose,
            }
        )
        if object_ is not UNSET:
            field_dict["object"] = object_
        if tsrs is not UNSET:
            field_dict["tsrs"] = tsrs
        if n is not UNSET:
            field_dict["n"] = n
        if sampler is not UNSET:
            field_dict["sampler"] = sampler
        if seed is not UNSET:
            field_dict["seed"] = seed
        if gripper is not UNSET:
            field_dict["gripper"] = gripper
        if template_options is not UNSET:
            field_dict["template_options"] = template_options

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.box_object import BoxObject
        from ..models.cylinder_object import CylinderObject
        from ..models.gripper_params import GripperParams
        from ..models.pose import Pose
        from ..models.template_options_wire import TemplateOptionsWire
        from ..models.tsr import TSR

        d = dict(src_dict)
        object_pose = Pose.from_dict(d.pop("object_pose"))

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

        n = d.pop("n", UNSET)

        _sampler = d.pop("sampler", UNSET)
        sampler: GraspsRequestSampler | Unset
        if isinstance(_sampler, Unset):
            sampler = UNSET
        else:
            sampler = GraspsRequestSampler(_sampler)

        def _parse_seed(data: object) -> int | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        seed = _parse_seed(d.pop("seed", UNSET))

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

        grasps_request = cls(
            object_pose=object_pose,
            object_=object_,
            tsrs=tsrs,
            n=n,
            sampler=sampler,
            seed=seed,
            gripper=gripper,
            template_options=template_options,
        )

        return grasps_request
