"""The table file: round trip, atomic writes, and every check failing with the file and check named."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import numpy as np
import pytest

from gmmgrasp.errors import TableError
from gmmgrasp.robots import Robot, load_robot
from gmmgrasp.tables import FORMAT_VERSION, load_table, read_table_file, write_table_file
from gmmgrasp.tables.format import signed_npz_bytes


def _rewrite(src: Path, dst: Path, edit_meta=None, edit_arrays=None) -> Path:  # type: ignore[no-untyped-def]  # the metadata / array dict as the test edits it
    """Copy a table with edits, re-signed by the writer (so only the edited check can fail)."""
    arrays, meta = read_table_file(src)
    arrays = {k: v for k, v in arrays.items() if k not in ("metadata", "metadata_sha256")}
    meta = dict(meta)
    meta.pop("arrays_sha256")
    if edit_meta:
        edit_meta(meta)
    if edit_arrays:
        edit_arrays(arrays)
    write_table_file(dst, arrays, meta)
    return dst


def test_round_trip(tiny_table_path: Path, panda: Robot, tmp_path: Path) -> None:
    table = load_table(tiny_table_path, panda)
    assert table.robot_name == "panda" and table.model_hash == panda.model_hash
    assert table.path == tiny_table_path
    copy = _rewrite(tiny_table_path, tmp_path / "copy.npz")
    again = load_table(copy, panda)
    a1, _ = read_table_file(tiny_table_path)
    a2, _ = read_table_file(copy)
    for name in a1:
        if name not in ("metadata", "metadata_sha256"):
            np.testing.assert_array_equal(a1[name], a2[name])
    # npz readable without pickle, metadata is a JSON string
    with np.load(copy, allow_pickle=False) as npz:
        assert json.loads(str(npz["metadata"]))["format_version"] == 2  # format 3 only with a post-model
    assert again.n_slots == table.n_slots
    assert not list(tmp_path.glob(".*.tmp")), "atomic write left a temp file"


def _expect(path: Path, check: str, robot: Robot | None = None) -> TableError:
    with pytest.raises(TableError) as info:
        load_table(path, robot)
    assert info.value.check == check, str(info.value)
    assert str(path) in str(info.value)
    return info.value


def test_missing_file(tmp_path: Path) -> None:
    _expect(tmp_path / "nope.npz", "exists")


def test_truncated_file(tiny_table_path: Path, tmp_path: Path) -> None:
    data = tiny_table_path.read_bytes()
    bad = tmp_path / "truncated.npz"
    bad.write_bytes(data[: len(data) // 2])
    _expect(bad, "readable")


def test_flipped_byte_anywhere_is_caught(tiny_table_path: Path, tmp_path: Path) -> None:
    data = bytearray(tiny_table_path.read_bytes())
    rng = np.random.default_rng(0)
    positions = [*rng.choice(len(data), size=40, replace=False), 0, 10, len(data) - 1, len(data) - 70]
    for pos in positions:
        flipped = bytearray(data)
        flipped[pos] ^= 0x40
        bad = tmp_path / f"flipped_{pos}.npz"
        bad.write_bytes(bytes(flipped))
        with pytest.raises(TableError) as info:
            load_table(bad, load_robot("panda"))
        # the signed trailer covers every byte; a flip in the trailer's own header reads as unreadable
        assert info.value.check in ("checksum", "readable"), str(info.value)
        assert str(bad) in str(info.value)


def test_tampered_array_fails_the_checksum(tiny_table_path: Path, tmp_path: Path) -> None:
    arrays, _ = read_table_file(tiny_table_path)
    arrays["slot_r"] = arrays["slot_r"] * np.float32(0.5)
    bad = tmp_path / "tampered.npz"
    np.savez_compressed(bad, **arrays)  # type: ignore[arg-type]  # numpy's stub types **kwds as allow_pickle; no signed trailer
    _expect(bad, "readable")
    bad.write_bytes(signed_npz_bytes(arrays))  # signed file, stale arrays_sha256 in the metadata
    _expect(bad, "checksum")
    arrays["metadata"] = np.array(str(arrays["metadata"]).replace('"panda"', '"pandb"'))
    bad.write_bytes(signed_npz_bytes(arrays))  # edited metadata text vs metadata_sha256
    _expect(bad, "checksum")


def test_other_robot_model(tiny_table_path: Path, tmp_path: Path) -> None:
    err = _expect(tiny_table_path, "model-hash", load_robot("ur5"))
    assert "ur5" in str(err)

    def edit(meta: dict) -> None:  # type: ignore[type-arg]  # the metadata / array dict as the test edits it
        meta["model_hash"] = "0" * 64

    stale = _rewrite(tiny_table_path, tmp_path / "stale.npz", edit_meta=edit)
    err = _expect(stale, "model-hash", load_robot("panda"))
    assert "rebuild" in str(err)


def test_newer_format_version(tiny_table_path: Path, tmp_path: Path) -> None:
    def edit(meta: dict) -> None:  # type: ignore[type-arg]  # the metadata / array dict as the test edits it
        meta["format_version"] = FORMAT_VERSION + 1

    newer = _rewrite(tiny_table_path, tmp_path / "newer.npz", edit_meta=edit)
    err = _expect(newer, "format-version")
    assert str(FORMAT_VERSION + 1) in str(err)


def test_missing_array(tiny_table_path: Path, tmp_path: Path) -> None:
    arrays, _ = read_table_file(tiny_table_path)
    del arrays["chol"]
    bad = tmp_path / "missing.npz"
    bad.write_bytes(signed_npz_bytes(arrays))
    _expect(bad, "arrays")


def test_inconsistent_arrays(tiny_table_path: Path, tmp_path: Path) -> None:
    def edit(arrays: dict) -> None:  # type: ignore[type-arg]  # the metadata / array dict as the test edits it
        arrays["slot_r"] = arrays["slot_r"] + np.float32(2.0)

    bad = _rewrite(tiny_table_path, tmp_path / "inconsistent.npz", edit_arrays=edit)
    _expect(bad, "consistency")


def test_write_replaces_atomically(tiny_table_path: Path, tmp_path: Path) -> None:
    dst = tmp_path / "t.npz"
    shutil.copy(tiny_table_path, dst)
    inode = dst.stat().st_ino
    _rewrite(tiny_table_path, dst)
    assert dst.stat().st_ino != inode  # a new file renamed over the old one, never a partial write
    load_table(dst)
