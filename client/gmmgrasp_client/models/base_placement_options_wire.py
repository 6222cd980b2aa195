from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar, cast

from attrs import define as _attrs_define

from ..models.base_placement_options_wire_combine_type_0 import BasePlacementOptionsWireCombineType0
from ..types import UNSET, Unset

T = TypeVar("T", bound="BasePlacementOptionsWire")


@_attrs_define
class BasePlacementOptionsWire:
    """Base placement tunables; omitted fields take the search's defaults (``placement.PlacementOptions``).

    Attributes:
        time_budget (float | Unset): bound on the whole call, in [s] (at most the setting `limits.max_plan_time`; beyond
            it a 413) Default: 2.0.
        n_grasps (int | None | Unset): candidate grasps scored at every base (default 64) (at most the setting
            `limits.max_placement_grasps`; beyond it a 413)
        combine (BasePlacementOptionsWireCombineType0 | None | Unset): a base's score from its grasps' probabilities:
            max (default; the grasps of one object are far from independent) or any = 1 - prod(1 - p)
        coarse_resolution (float | None | Unset): coarse grid step, [m] (default 0.15)
        yaw_steps (int | None | Unset): coarse yaws over a full turn (default 12)
        refine (int | None | Unset): best coarse bases searched again on the fine grid (default 8)
        fine_resolution (float | None | Unset): fine grid step, [m] (default 0.05)
        fine_yaw_steps (int | None | Unset): fine yaws over one coarse yaw step (default 3)
        min_separation (float | None | Unset): ranked bases at least this far apart, [m] (default 0.25) ...
        min_yaw_separation (float | None | Unset): ... or turned at least this much, [rad] (default pi/4)
        footprint_padding (float | None | Unset): clearance between the footprint and floor obstacles, [m] (default
            0.05)
        verify (bool | Unset): check the best bases with IK and collision checks Default: True.
        verify_candidates (int | None | Unset): bases verified at most, best first, until one passes (default 5)
        verify_grasps (int | None | Unset): grasps tried per verified base, most probable first (default 16)
        grid (bool | Unset): return the coarse score map Default: False.
    """

    time_budget: float | Unset = 2.0
    n_grasps: int | Unset | None = UNSET
    combine: BasePlacementOptionsWireCombineType0 | Unset | None = UNSET
    coarse_resolution: float | Unset | None = UNSET
    yaw_steps: int | Unset | None = UNSET
    refine: int | Unset | None = UNSET
    fine_resolution: float | Unset | None = UNSET
    fine_yaw_steps: int | Unset | None = UNSET
    min_separation: float | Unset | None = UNSET
    min_yaw_separation: float | Unset | None = UNSET
    footprint_padding: float | Unset | None = UNSET
    verify: bool | Unset = True
    verify_candidates: int | Unset | None = UNSET
    verify_grasps: int | Unset | None = UNSET
    grid: bool | Unset = False

    def to_dict(self) -> dict[str, Any]:
        time_budget = self.time_budget

        n_grasps: int | Unset | None
        if isinstance(self.n_grasps, Unset):
            n_grasps = UNSET
        else:
            n_grasps = self.n_grasps

        combine: str | Unset | None
        if isinstance(self.combine, Unset):
            combine = UNSET
        elif isinstance(self.combine, BasePlacementOptionsWireCombineType0):
            combine = self.combine.value
        else:
            combine = self.combine

        coarse_resolution: float | Unset | None
        if isinstance(self.coarse_resolution, Unset):
            coarse_resolution = UNSET
        else:
            coarse_resolution = self.coarse_resolution

        yaw_steps: int | Unset | None
        if isinstance(self.yaw_steps, Unset):
            yaw_steps = UNSET
        else:
            yaw_steps = self.yaw_steps

        refine: int | Unset | None
        if isinstance(self.refine, Unset):
            refine = UNSET
        else:
            refine = self.refine

        fine_resolution: float | Unset | None
        if isinstance(self.fine_resolution, Unset):
            fine_resolution = UNSET
        else:
            fine_resolution = self.fine_resolution

        fine_yaw_steps: int | Unset | None
        if isinstance(self.fine_yaw_steps, Unset):
            fine_yaw_steps = UNSET
        else:
            fine_yaw_steps = self.fine_yaw_steps

        min_separation: float | Unset | None
        if isinstance(self.min_separation, Unset):
            min_separation = UNSET
        else:
            min_separation = self.min_separation

        min_yaw_separation: float | Unset | None
        if isinstance(self.min_yaw_separation, Unset):
            min_yaw_separation = UNSET
        else:
            min_yaw_separation = self.min_yaw_separation

        footprint_padding: float | Unset | None
        if isinstance(self.footprint_padding, Unset):
            footprint_padding = UNSET
        else:
            footprint_padding = self.footprint_padding

        verify = self.verify

        verify_candidates: int | Unset | None
        if isinstance(self.verify_candidates, Unset):
            verify_candidates = UNSET
        else:
            verify_candidates = self.verify_candidates

        verify_grasps: int | Unset | None
        if isinstance(self.verify_grasps, Unset):
            verify_grasps = UNSET
        else:
            verify_grasps = self.verify_grasps

        grid = self.grid

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if time_budget is not UNSET:
            field_dict["time_budget"] = time_budget
        if n_grasps is not UNSET:
            field_dict["n_grasps"] = n_grasps
        if combine is not UNSET:
            field_dict["combine"] = combine
        if coarse_resolution is not UNSET:
            field_dict["coarse_resolution"] = coarse_resolution
        if yaw_steps is not UNSET:
            field_dict["yaw_steps"] = yaw_steps
        if refine is not UNSET:
            field_dict["refine"] = refine
        if fine_resolution is not UNSET:
            field_dict["fine_resolution"] = fine_resolution
        if fine_yaw_steps is not UNSET:
            field_dict["fine_yaw_steps"] = fine_yaw_steps
        if min_separation is not UNSET:
            field_dict["min_separation"] = min_separation
        if min_yaw_separation is not UNSET:
            field_dict["min_yaw_separation"] = min_yaw_separation
        if footprint_padding is not UNSET:
            field_dict["footprint_padding"] = footprint_padding
        if verify is not UNSET:
            field_dict["verify"] = verify
        if verify_candidates is not UNSET:
            field_dict["verify_candidates"] = verify_candidates
        if verify_grasps is not UNSET:
            field_dict["verify_grasps"] = verify_grasps
        if grid is not UNSET:
            field_dict["grid"] = grid

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        d = dict(src_dict)
        time_budget = d.pop("time_budget", UNSET)

        def _parse_n_grasps(data: object) -> int | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        n_grasps = _parse_n_grasps(d.pop("n_grasps", UNSET))

        def _parse_combine(data: object) -> BasePlacementOptionsWireCombineType0 | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                combine_type_0 = BasePlacementOptionsWireCombineType0(data)

                return combine_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(BasePlacementOptionsWireCombineType0 | None | Unset, data)

        combine = _parse_combine(d.pop("combine", UNSET))

        def _parse_coarse_resolution(data: object) -> float | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        coarse_resolution = _parse_coarse_resolution(d.pop("coarse_resolution", UNSET))

        def _parse_yaw_steps(data: object) -> int | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        yaw_steps = _parse_yaw_steps(d.pop("yaw_steps", UNSET))

        def _parse_refine(data: object) -> int | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        refine = _parse_refine(d.pop("refine", UNSET))

        def _parse_fine_resolution(data: object) -> float | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        fine_resolution = _parse_fine_resolution(d.pop("fine_resolution", UNSET))

        def _parse_fine_yaw_steps(data: object) -> int | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        fine_yaw_steps = _parse_fine_yaw_steps(d.pop("fine_yaw_steps", UNSET))

        def _parse_min_separation(data: object) -> float | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        min_separation = _parse_min_separation(d.pop("min_separation", UNSET))

        def _parse_min_yaw_separation(data: object) -> float | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        min_yaw_separation = _parse_min_yaw_separation(d.pop("min_yaw_separation", UNSET))

        def _parse_footprint_padding(data: object) -> float | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        footprint_padding = _parse_footprint_padding(d.pop("footprint_padding", UNSET))

        verify = d.pop("verify", UNSET)

        def _parse_verify_candidates(data: object) -> int | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        verify_candidates = _parse_verify_candidates(d.pop("verify_candidates", UNSET))

        def _parse_verify_grasps(data: object) -> int | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        verify_grasps = _parse_verify_grasps(d.pop("verify_grasps", UNSET))

        grid = d.pop("grid", UNSET)

        base_placement_options_wire = cls(
            time_budget=time_budget,
            n_grasps=n_grasps,
            combine=combine,
            coarse_resolution=coarse_resolution,
            yaw_steps=yaw_steps,
            refine=refine,
            fine_resolution=fine_resolution,
            fine_yaw_steps=fine_yaw_steps,
            min_separation=min_separation,
            min_yaw_separation=min_yaw_separation,
            footprint_padding=footprint_padding,
            verify=verify,
            verify_candidates=verify_candidates,
            verify_grasps=verify_grasps,
            grid=grid,
        )

        return base_placement_options_wire
