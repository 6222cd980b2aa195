from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.template_options_wire_box_faces_type_0_item import TemplateOptionsWireBoxFacesType0Item
from ..types import UNSET, Unset

T = TypeVar("T", bound="TemplateOptionsWire")


@_attrs_define
class TemplateOptionsWire:
    """Which template grasps to generate; omitted fields take the template defaults.

    Attributes:
        clearance (float | None | Unset): free space between the object and the palm at the deepest grasp, [m]
        jaw_clearance (float | None | Unset): free space between the object and each open jaw, [m]
        min_grasp_depth (float | None | Unset): shallowest grasp: fingertips this far past a rim or face edge, [m]
        max_short_of_axis (float | None | Unset): cylinder side grasps: farthest the fingertips may stop short of the
            axis, in radii
        edge_margin (float | None | Unset): fingers stay this far from an object's edges when sliding, [m]
        side (bool | None | Unset): cylinder: side grasps
        top (bool | None | Unset): cylinder: top-cap grasps
        bottom (bool | None | Unset): cylinder: bottom-cap grasps
        include_flipped (bool | None | Unset): also the gripper turned half a turn
        box_faces (list[TemplateOptionsWireBoxFacesType0Item] | None | Unset): box faces to approach
        max_tilt (float | None | Unset): box grasps: farthest the hand may turn about its closing axis from a face's
            normal, towards a neighbouring face in box_faces, [rad] (default pi/4; 0: face-normal grasps only)
    """

    clearance: float | Unset | None = UNSET
    jaw_clearance: float | Unset | None = UNSET
    min_grasp_depth: float | Unset | None = UNSET
    max_short_of_axis: float | Unset | None = UNSET
    edge_margin: float | Unset | None = UNSET
    side: bool | Unset | None = UNSET
    top: bool | Unset | None = UNSET
    bottom: bool | Unset | None = UNSET
    include_flipped: bool | Unset | None = UNSET
    box_faces: list[TemplateOptionsWireBoxFacesType0Item] | Unset | None = UNSET
    max_tilt: float | Unset | None = UNSET

    def to_dict(self) -> dict[str, Any]:
        clearance: float | Unset | None
        if isinstance(self.clearance, Unset):
            clearance = UNSET
        else:
            clearance = self.clearance

        jaw_clearance: float | Unset | None
        if isinstance(self.jaw_clearance, Unset):
            jaw_clearance = UNSET
        else:
            jaw_clearance = self.jaw_clearance

        min_grasp_depth: float | Unset | None
        if isinstance(self.min_grasp_depth, Unset):
            min_grasp_depth = UNSET
        else:
            min_grasp_depth = self.min_grasp_depth

        max_short_of_axis: float | Unset | None
        if isinstance(self.max_short_of_axis, Unset):
            max_short_of_axis = UNSET
        else:
            max_short_of_axis = self.max_short_of_axis

        edge_margin: float | Unset | None
        if isinstance(self.edge_margin, Unset):
            edge_margin = UNSET
        else:
            edge_margin = self.edge_margin

        side: bool | Unset | None
        if isinstance(self.side, Unset):
            side = UNSET
        else:
            side = self.side

        top: bool | Unset | None
        if isinstance(self.top, Unset):
            top = UNSET
        else:
            top = self.top

        bottom: bool | Unset | None
        if isinstance(self.bottom, Unset):
            bottom = UNSET
        else:
            bottom = self.bottom

        include_flipped: bool | Unset | None
        if isinstance(self.include_flipped, Unset):
            include_flipped = UNSET
        else:
            include_flipped = self.include_flipped

        box_faces: list[str] | Unset | None
        if isinstance(self.box_faces, Unset):
            box_faces = UNSET
        elif isinstance(self.box_faces, list):
            box_faces = []
            for box_faces_type_0_item_data in self.box_faces:
                box_faces_type_0_item = box_faces_type_0_item_data.value
                box_faces.append(box_faces_type_0_item)

        else:
            box_faces = self.box_faces

        max_tilt: float | Unset | None
        if isinstance(self.max_tilt, Unset):
            max_tilt = UNSET
        else:
            max_tilt = self.max_tilt

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if clearance is not UNSET:
            field_dict["clearance"] = clearance
        if jaw_clearance is not UNSET:
            field_dict["jaw_clearance"] = jaw_clearance
        if min_grasp_depth is not UNSET:
            field_dict["min_grasp_depth"] = min_grasp_depth
        if max_short_of_axis is not UNSET:
            field_dict["max_short_of_axis"] = max_short_of_axis
        if edge_margin is not UNSET:
            field_dict["edge_margin"] = edge_margin
        if side is not UNSET:
            field_dict["side"] = side
        if top is not UNSET:
            field_dict["top"] = top
        if bottom is not UNSET:
            field_dict["bottom"] = bottom
        if include_flipped is not UNSET:
            field_dict["include_flipped"] = include_flipped
        if box_faces is not UNSET:
            field_dict["box_faces"] = box_faces
        if max_tilt is not UNSET:
            field_dict["max_tilt"] = max_tilt

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)

        def _parse_clearance(data: object) -> float | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        clearance = _parse_clearance(d.pop("clearance", UNSET))

        def _parse_jaw_clearance(data: object) -> float | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        jaw_clearance = _parse_jaw_clearance(d.pop("jaw_clearance", UNSET))

        def _parse_min_grasp_depth(data: object) -> float | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        min_grasp_depth = _parse_min_grasp_depth(d.pop("min_grasp_depth", UNSET))

        def _parse_max_short_of_axis(data: object) -> float | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        max_short_of_axis = _parse_max_short_of_axis(d.pop("max_short_of_axis", UNSET))

        def _parse_edge_margin(data: object) -> float | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        edge_margin = _parse_edge_margin(d.pop("edge_margin", UNSET))

        def _parse_side(data: object) -> bool | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        side = _parse_side(d.pop("side", UNSET))

        def _parse_top(data: object) -> bool | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        top = _parse_top(d.pop("top", UNSET))

        def _parse_bottom(data: object) -> bool | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        bottom = _parse_bottom(d.pop("bottom", UNSET))

        def _parse_include_flipped(data: object) -> bool | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(bool | None | Unset, data)

        include_flipped = _parse_include_flipped(d.pop("include_flipped", UNSET))

        def _parse_box_faces(data: object) -> list[TemplateOptionsWireBoxFacesType0Item] | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                box_faces_type_0 = []
                _box_faces_type_0 = data
                for box_faces_type_0_item_data in _box_faces_type_0:
                    box_faces_type_0_item = TemplateOptionsWireBoxFacesType0Item(box_faces_type_0_item_data)

                    box_faces_type_0.append(box_faces_type_0_item)

                return box_faces_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[TemplateOptionsWireBoxFacesType0Item] | None | Unset, data)

        box_faces = _parse_box_faces(d.pop("box_faces", UNSET))

        def _parse_max_tilt(data: object) -> float | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        max_tilt = _parse_max_tilt(d.pop("max_tilt", UNSET))

        template_options_wire = cls(
            clearance=clearance,
            jaw_clearance=jaw_clearance,
            min_grasp_depth=min_grasp_depth,
            max_short_of_axis=max_short_of_axis,
            edge_margin=edge_margin,
            side=side,
            top=top,
            bottom=bottom,
            include_flipped=include_flipped,
            box_faces=box_faces,
            max_tilt=max_tilt,
        )

        return template_options_wire
