from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, TypeVar, cast

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.table_info_metadata import TableInfoMetadata


T = TypeVar("T", bound="TableInfo")


@_attrs_define
class TableInfo:
    """The reachability table loaded for a robot, with the accuracy report of its build.

    Attributes:
        file (str): file name of the table in the tables directory
        sha256 (None | str | Unset):
        format_version (int | None | Unset):
        representation (None | str | Unset):
        resolution (float | None | Unset): voxel edge length, in [m]
        voxels (int | None | Unset): voxels in the grid
        nonempty_voxels (int | None | Unset): voxels with a fitted GMM
        model_hash (None | str | Unset):
        metadata (TableInfoMetadata | Unset): the table's metadata JSON (build parameters, accuracy report)
    """

    file: str
    sha256: str | Unset | None = UNSET
    format_version: int | Unset | None = UNSET
    representation: str | Unset | None = UNSET
    resolution: float | Unset | None = UNSET
    voxels: int | Unset | None = UNSET
    nonempty_voxels: int | Unset | None = UNSET
    model_hash: str | Unset | None = UNSET
    metadata: TableInfoMetadata | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        file = self.file

        sha256: str | Unset | None
        if isinstance(self.sha256, Unset):
            sha256 = UNSET
        else:
            sha256 = self.sha256

        format_version: int | Unset | None
        if isinstance(self.format_version, Unset):
            format_version = UNSET
        else:
            format_version = self.format_version

        representation: str | Unset | None
        if isinstance(self.representation, Unset):
            representation = UNSET
        else:
            representation = self.representation

        resolution: float | Unset | None
        if isinstance(self.resolution, Unset):
            resolution = UNSET
        else:
            resolution = self.resolution

        voxels: int | Unset | None
        if isinstance(self.voxels, Unset):
            voxels = UNSET
        else:
            voxels = self.voxels

        nonempty_voxels: int | Unset | None
        if isinstance(self.nonempty_voxels, Unset):
            nonempty_voxels = UNSET
        else:
            nonempty_voxels = self.nonempty_voxels

        model_hash: str | Unset | None
        if isinstance(self.model_hash, Unset):
            model_hash = UNSET
        else:
            model_hash = self.model_hash

        metadata: dict[str, Any] | Unset = UNSET
        if not isinstance(self.metadata, Unset):
            metadata = self.metadata.to_dict()

        field_dict: dict[str, Any] = {}

        field_dict.update(
            {
                "file": file,
            }
        )
        if sha256 is not UNSET:
            field_dict["sha256"] = sha256
        if format_version is not UNSET:
            field_dict["format_version"] = format_version
        if representation is not UNSET:
            field_dict["representation"] = representation
        if resolution is not UNSET:
            field_dict["resolution"] = resolution
        if voxels is not UNSET:
            field_dict["voxels"] = voxels
        if nonempty_voxels is not UNSET:
            field_dict["nonempty_voxels"] = nonempty_voxels
        if model_hash is not UNSET:
            field_dict["model_hash"] = model_hash
        if metadata is not UNSET:
            field_dict["metadata"] = metadata

        return field_dict

    @classmethod
    def from_dict(cls: type[T], src_dict: Mapping[str, Any]) -> T:
        from ..models.table_info_metadata import TableInfoMetadata

        d = dict(src_dict)
        file = d.pop("file")

        def _parse_sha256(data: object) -> str | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        sha256 = _parse_sha256(d.pop("sha256", UNSET))

        def _parse_format_version(data: object) -> int | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        format_version = _parse_format_version(d.pop("format_version", UNSET))

        def _parse_representation(data: object) -> str | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        representation = _parse_representation(d.pop("representation", UNSET))

        def _parse_resolution(data: object) -> float | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(float | None | Unset, data)

        resolution = _parse_resolution(d.pop("resolution", UNSET))

        def _parse_voxels(data: object) -> int | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        voxels = _parse_voxels(d.pop("voxels", UNSET))

        def _parse_nonempty_voxels(data: object) -> int | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(int | None | Unset, data)

        nonempty_voxels = _parse_nonempty_voxels(d.pop("nonempty_voxels", UNSET))

        def _parse_model_hash(data: object) -> str | Unset | None:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        model_hash = _parse_model_hash(d.pop("model_hash", UNSET))

        _metadata = d.pop("metadata", UNSET)
        metadata: TableInfoMetadata | Unset
        if isinstance(_metadata, Unset):
            metadata = UNSET
        else:
            metadata = TableInfoMetadata.from_dict(_metadata)

        table_info = cls(
            file=file,
            sha256=sha256,
            format_version=format_version,
            representation=representation,
            resolution=resolution,
            voxels=voxels,
            nonempty_voxels=nonempty_voxels,
            model_hash=model_hash,
            metadata=metadata,
        )

        return table_info
