"""The table file: one compressed ``.npz`` of plain arrays plus a JSON metadata string, checked on read.

Layout (format version 2; ``S`` slots = non-empty voxels, ``M`` max components, ``D`` coordinates):

==================  =============  ================================================================
array               dtype, shape   meaning
==================  =============  ================================================================
metadata            str, ()        JSON: format_version, robot_name, model_hash, representation,
                                   grid, build parameters and seed, code version, accuracy report,
                                   ``arrays_sha256``
metadata_sha256     str, ()        sha256 of the metadata JSON text
grid_origin         float32 (3,)   lower corner of voxel (0, 0, 0), base frame, [m]
grid_resolution     float32 ()     voxel edge, [m]
grid_shape          int32 (3,)     (nx, ny, nz)
voxel_slot          int32 (V,)     flat voxel -> slot; -1 sampled and empty, -2 not sampled
voxel_attempts      int32 (V,)     IK attempts made in each voxel
voxel_reachable     int32 (V,)     attempts that IK solved
slot_voxel          int32 (S,)     slot -> flat voxel
slot_r              float32 (S,)   reachable fraction r_v
slot_log_z          float32 (S,)   log of the mixture's mass on the chart domain
slot_ref_quat       float32 (S,4)  reference rotation (x, y, z, w) (tangent; identity otherwise)
slot_n_components   int8 (S,)      m; 0 = uniform model (too few samples to fit)
weights             float32 (S,M)  mixture weights (0 = padding)
means               float32 (S,M,D)
chol                float32 (S,M,D,D)  lower Cholesky factors of the covariances
slot_c_n_components int8 (S,)      complement (unreachable-class) mixture: -1 none, 0 uniform, m
slot_c_log_z        float32 (S,)   its log mass on the chart domain
c_weights           float32 (S,Mc) its weights, means, Cholesky factors
c_means             float32 (S,Mc,D)
c_chol              float32 (S,Mc,D,D)
calib_x, calib_y    float32 (K,)   recalibration knots, K = 0: none; format 1: an isotonic map
                                   P_bayes -> P; format 2 may instead hold score-mode maps (first
                                   knot < 0): one monotone map per voxel class from an unclipped
                                   log-odds score to P (``gmmgrasp.tables.calibration``)
post_nodes          float64 (M,5)  format 3, optional: the post-model's tree nodes, each tree's root
post_roots          int32 (T,)     and the monotone map after the trees (``gmmgrasp.tables.postmodel``;
post_map            float64 (K,2)  ``metadata["post_model"]``)
==================  =============  ================================================================

Format 2 changed no array: a format-1 file loads as before (its arrays and hashes unchanged), and a
format-1 reader refuses a format-2 file at the ``format-version`` check rather than misread its maps.
Format 3 adds the optional post-model arrays: a table has all three or none, a table without them keeps
the hash it had, and a table with them is written as format 3, so that a format-2 reader refuses it
rather than serve P without the correction.

The reachable-class mixture (``weights``, ...) is what samplers draw from and what the raw density
reports; mostly reachable voxels (r_v > 0.5 at build time) serve their calibrated probability from
the complement mixture, ``P = 1 - clip((1 - r_v) p_u(x) / (Z_u h(x)), 0, 1)``.

The archive's zip comment (its last 64 bytes) is the hex sha256 of every byte before it, so a
flipped byte anywhere, even in zip headers that no CRC covers, fails the ``checksum`` check.

Every failure raises ``TableError(path, check, message)`` with one of the checks ``exists``,
``readable``, ``arrays``, ``metadata``, ``format-version``, ``checksum``, ``model-hash``,
``consistency``.
"""

from __future__ import annotations

import hashlib
import io
import json
import os
import struct
import tempfile
import zipfile
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import numpy.typing as npt

from gmmgrasp.errors import TableError

FORMAT_VERSION = 3
#: The format a table with a post-model needs (``post_nodes``, ``post_roots``, ``post_map``).
POST_MODEL_FORMAT = 3

#: name -> (dtype, ndim) of every array besides the two metadata strings.
ARRAY_SPEC: dict[str, tuple[str, int]] = {
    "grid_origin": ("float32", 1),
    "grid_resolution": ("float32", 0),
    "grid_shape": ("int32", 1),
    "voxel_slot": ("int32", 1),
    "voxel_attempts": ("int32", 1),
    "voxel_reachable": ("int32", 1),
    "slot_voxel": ("int32", 1),
    "slot_r": ("float32", 1),
    "slot_log_z": ("float32", 1),
    "slot_ref_quat": ("float32", 2),
    "slot_n_components": ("int8", 1),
    "weights": ("float32", 2),
    "means": ("float32", 3),
    "chol": ("float32", 4),
    "slot_c_n_components": ("int8", 1),
    "slot_c_log_z": ("float32", 1),
    "c_weights": ("float32", 2),
    "c_means": ("float32", 3),
    "c_chol": ("float32", 4),
    "calib_x": ("float32", 1),
    "calib_y": ("float32", 1),
}
#: name -> (dtype, ndim) of the optional arrays: checked and hashed when present.
OPTIONAL_SPEC: dict[str, tuple[str, int]] = {
    "post_nodes": ("float64", 2),
    "post_roots": ("int32", 1),
    "post_map": ("float64", 2),
}

_DIGEST_LEN = 64  # hex sha256
_EOCD = b"PK\x05\x06"
_EOCD_LEN = 22

SLOT_EMPTY = -1
SLOT_NOT_SAMPLED = -2


def arrays_sha256(arrays: Mapping[str, npt.NDArray[Any]]) -> str:
    """sha256 over the numeric arrays: name, dtype, shape and C-order bytes, in sorted name order (the
    optional ones where present)."""
    h = hashlib.sha256()
    for name in sorted([*ARRAY_SPEC, *(k for k in OPTIONAL_SPEC if k in arrays)]):
        a = np.asarray(arrays[name], order="C")
        h.update(name.encode())
        h.update(a.dtype.str.encode())
        h.update(repr(a.shape).encode())
        h.update(a.tobytes())
    return h.hexdigest()


def signed_npz_bytes(payload: Mapping[str, npt.NDArray[Any]]) -> bytes:
    """A compressed npz of ``payload`` whose zip comment is the sha256 of every byte before it."""
    buf = io.BytesIO()
    np.savez_compressed(buf, **payload)  # type: ignore[arg-type]  # numpy's stub types **kwds oddly
    with zipfile.ZipFile(buf, "a") as zf:
        zf.comment = b"0" * _DIGEST_LEN  # placeholder, replaced by the digest of everything before it
    body = buf.getvalue()[:-_DIGEST_LEN]
    return body + hashlib.sha256(body).hexdigest().encode()


def write_table_file(
    path: Path | str, arrays: Mapping[str, npt.NDArray[Any]], metadata: dict[str, Any]
) -> str:
    """Write a table atomically (temp file in the same folder, fsync, rename); returns the sha256.

    ``metadata`` gets ``format_version`` (if absent) and ``arrays_sha256``; arrays are cast to the
    dtypes of ``ARRAY_SPEC`` (and ``OPTIONAL_SPEC``, those present).
    """
    path = Path(path)
    spec = {**ARRAY_SPEC, **{k: v for k, v in OPTIONAL_SPEC.items() if k in arrays}}
    cast = {name: np.asarray(arrays[name], dtype=dt, order="C") for name, (dt, _) in spec.items()}
    meta = dict(metadata)
    meta.setdefault("format_version", FORMAT_VERSION)
    meta["arrays_sha256"] = arrays_sha256(cast)
    text = json.dumps(meta, sort_keys=True, allow_nan=False)
    payload: dict[str, npt.NDArray[Any]] = dict(cast)
    payload["metadata"] = np.array(text)
    payload["metadata_sha256"] = np.array(hashlib.sha256(text.encode()).hexdigest())
    data = signed_npz_bytes(payload)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes 0600; a table is a shared, readable asset
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return str(meta["arrays_sha256"])


def read_table_file(path: Path | str) -> tuple[dict[str, npt.NDArray[Any]], dict[str, Any]]:
    """Read and check a table file: structure, metadata, format version, checksums.

    The robot model hash is checked by ``load_table`` (it needs the robot).
    """
    path = Path(path)
    arrays = _read_arrays(path, _read_signed(path))
    metadata = _read_metadata(path, arrays)
    _check_format_version(path, metadata)
    _check_arrays(path, arrays, metadata)
    return arrays, metadata


def _read_signed(path: Path) -> bytes:
    """The file's bytes, after checking the sha256 trailer that ``write_table_file`` appends."""
    if not path.is_file():
        raise TableError(path, "exists", "no such file")
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise TableError(path, "readable", f"cannot read: {exc}") from exc
    end = len(data) - _DIGEST_LEN - _EOCD_LEN
    if (
        end < 0
        or data[end : end + 4] != _EOCD
        or struct.unpack("<H", data[end + 20 : end + 22])[0] != _DIGEST_LEN
    ):
        raise TableError(path, "readable", "truncated, or not a table file (no signed zip trailer)")
    if hashlib.sha256(data[:-_DIGEST_LEN]).hexdigest().encode() != data[-_DIGEST_LEN:]:
        raise TableError(path, "checksum", "file sha256 does not match its trailer (corrupted or edited)")
    return data


def _read_arrays(path: Path, data: bytes) -> dict[str, npt.NDArray[Any]]:
    """Every array of the npz archive ``data`` (never unpickling)."""
    arrays: dict[str, npt.NDArray[Any]] = {}
    try:
        with np.load(io.BytesIO(data), allow_pickle=False) as npz:
            names = set(npz.files)
            for name in names:
                arrays[name] = npz[name]
    except (zipfile.BadZipFile, zipfile.LargeZipFile, OSError, EOFError, ValueError, KeyError) as exc:
        # truncation shows as BadZipFile/EOFError, a flipped byte in compressed data as a CRC error
        raise TableError(
            path, "readable", f"not a readable npz archive ({type(exc).__name__}: {exc})"
        ) from exc
    except Exception as exc:  # zlib.error and friends: still a damaged file, never a crash
        raise TableError(
            path, "readable", f"not a readable npz archive ({type(exc).__name__}: {exc})"
        ) from exc
    return arrays


def _read_metadata(path: Path, arrays: dict[str, npt.NDArray[Any]]) -> dict[str, Any]:
    """The metadata JSON object, after checking it against its own sha256."""
    for name in ("metadata", "metadata_sha256"):
        if name not in arrays or arrays[name].dtype.kind != "U" or arrays[name].ndim != 0:
            raise TableError(path, "metadata", f"missing or malformed {name!r} string")
    text = str(arrays["metadata"])
    if hashlib.sha256(text.encode()).hexdigest() != str(arrays["metadata_sha256"]):
        raise TableError(path, "checksum", "metadata text does not match metadata_sha256")
    try:
        metadata = json.loads(text)
    except json.JSONDecodeError as exc:
        raise TableError(path, "metadata", f"metadata is not JSON: {exc}") from exc
    if not isinstance(metadata, dict):
        raise TableError(path, "metadata", "metadata JSON is not an object")
    return metadata


def _check_format_version(path: Path, metadata: dict[str, Any]) -> None:
    version = metadata.get("format_version")
    if not isinstance(version, int) or isinstance(version, bool):
        raise TableError(path, "format-version", f"format_version missing or not an integer: {version!r}")
    if version > FORMAT_VERSION:
        raise TableError(
            path,
            "format-version",
            f"file has format version {version}, this code reads up to {FORMAT_VERSION}",
        )
    if version < 1:
        raise TableError(path, "format-version", f"unknown format version {version}")


def _check_arrays(path: Path, arrays: dict[str, npt.NDArray[Any]], metadata: dict[str, Any]) -> None:
    """Every array of ``ARRAY_SPEC`` with its dtype and rank, the string fields, the arrays' sha256."""
    for name, (dtype, ndim) in (*ARRAY_SPEC.items(), *OPTIONAL_SPEC.items()):
        if name not in arrays:
            if name in OPTIONAL_SPEC:
                continue
            raise TableError(path, "arrays", f"array {name!r} is missing")
        a = arrays[name]
        if a.dtype != np.dtype(dtype) or a.ndim != ndim:
            raise TableError(
                path, "arrays", f"array {name!r} is {a.dtype}{list(a.shape)}, expected {dtype} ndim {ndim}"
            )
    for key in ("robot_name", "model_hash", "representation", "arrays_sha256"):
        if not isinstance(metadata.get(key), str):
            raise TableError(path, "metadata", f"metadata field {key!r} missing or not a string")
    arrays_digest = arrays_sha256(arrays)
    if arrays_digest != metadata["arrays_sha256"]:
        raise TableError(
            path,
            "checksum",
            f"arrays sha256 {arrays_digest[:16]}... != recorded {metadata['arrays_sha256'][:16]}...",
        )
