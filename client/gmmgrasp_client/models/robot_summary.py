from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

if TYPE_CHECKING:
    from ..models.table_info import TableInfo


T = TypeVar("T", bound="RobotSummary")


@_attrs_define
class RobotSummary:
    """One served robot in the robot list.

    Attributes:
        name (str):
        dof (int):
        base_frame (str):
        tip_frame (str):
        model_hash (str):
        table (None | TableInfo): null when the robot is served without a table
    """

    name: str
    dof: int
    base_frame: str
    tip_frame: str
    model_hash: str
    table: TableInfo | None

    def to_dict(self) -> dict[str, Any]:
        from ..models.table_info import TableInfo

        name = self.name

        dof = self.dof

        base_frame = self.base_frame

        tip_frame = self.tip_frame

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
                "dof": dof,
                "base_frame": base_frame,
                "tip_frame": tip_frame,
                "model_hash": model_hash,
                "table": table,
            }
        )

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.table_info import TableInfo

        d = dict(src_dict)
        name = d.pop("name")

        dof = d.pop("dof")

        base_frame = d.pop("base_frame")

        tip_frame = d.pop("tip_frame")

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

        robot_summary = cls(
            name=name,
            dof=dof,
            base_frame=base_frame,
            tip_frame=tip_frame,
            model_hash=model_hash,
            table=table,
        )

        return robot_summary
