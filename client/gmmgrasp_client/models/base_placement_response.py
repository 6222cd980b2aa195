from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.base_placement_response_reason_type_0 import BasePlacementResponseReasonType0

if TYPE_CHECKING:
    from ..models.base_placement import BasePlacement
    from ..models.base_placement_statistics import BasePlacementStatistics
    from ..models.score_grid_wire import ScoreGridWire


T = TypeVar("T", bound="BasePlacementResponse")


@_attrs_define
class BasePlacementResponse:
    """Ranked base poses, or on failure a reason code (a result, not an error: the request was fine).

    With verification the first placement is the best that passed it; ``not_verified`` still ranks the
    placements by the table's estimate.

        Attributes:
            success (bool):
            reason (BasePlacementResponseReasonType0 | None): null on success
            message (str):
            mobile_base_frame (str):
            mount_height (float): the arm's base frame over the floor used, [m]
            placements (list[BasePlacement]):
            grid (None | ScoreGridWire):
            statistics (BasePlacementStatistics): What the call did; times in [s]. Field for field
                ``placement.PlacementStatistics``.
    """

    success: bool
    reason: BasePlacementResponseReasonType0 | None
    message: str
    mobile_base_frame: str
    mount_height: float
    placements: list[BasePlacement]
    grid: ScoreGridWire | None
    statistics: BasePlacementStatistics

    def to_dict(self) -> dict[str, Any]:
        from ..models.score_grid_wire import ScoreGridWire

        success = self.success

        reason: str | None
        if isinstance(self.reason, BasePlacementResponseReasonType0):
            reason = self.reason.value
        else:
            reason = self.reason

        message = self.message

        mobile_base_frame = self.mobile_base_frame

        mount_height = self.mount_height

        placements = []
        for placements_item_data in self.placements:
            placements_item = placements_item_data.to_dict()
            placements.append(placements_item)

        grid: dict[str, Any] | None
        if isinstance(self.grid, ScoreGridWire):
            grid = self.grid.to_dict()
        else:
            grid = self.grid

        statistics = self.statistics.to_dict()

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "success": success,
                "reason": reason,
                "message": message,
                "mobile_base_frame": mobile_base_frame,
                "mount_height": mount_height,
                "placements": placements,
                "grid": grid,
                "statistics": statistics,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.base_placement import BasePlacement
        from ..models.base_placement_statistics import BasePlacementStatistics
        from ..models.score_grid_wire import ScoreGridWire

        d = dict(src_dict)
        success = d.pop("success")

        def _parse_reason(data: object) -> BasePlacementResponseReasonType0 | None:
            if data is None:
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                reason_type_0 = BasePlacementResponseReasonType0(data)

                return reason_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(BasePlacementResponseReasonType0 | None, data)

        reason = _parse_reason(d.pop("reason"))

        message = d.pop("message")

        mobile_base_frame = d.pop("mobile_base_frame")

        mount_height = d.pop("mount_height")

        placements = []
        _placements = d.pop("placements")
        for placements_item_data in _placements:
            placements_item = BasePlacement.from_dict(placements_item_data)

            placements.append(placements_item)

        def _parse_grid(data: object) -> ScoreGridWire | None:
            if data is None:
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                grid_type_0 = ScoreGridWire.from_dict(data)

                return grid_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | ScoreGridWire, data)

        grid = _parse_grid(d.pop("grid"))

        statistics = BasePlacementStatistics.from_dict(d.pop("statistics"))

        base_placement_response = cls(
            success=success,
            reason=reason,
            message=message,
            mobile_base_frame=mobile_base_frame,
            mount_height=mount_height,
            placements=placements,
            grid=grid,
            statistics=statistics,
        )

        return base_placement_response
