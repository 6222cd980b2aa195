"""``gmmgrasp verify-table``: exit codes, the report, and JSON with the accuracy fields."""

from __future__ import annotations

import json
from pathlib import Path

from typer.testing import CliRunner

from gmmgrasp.cli import app
from gmmgrasp.tables import read_table_file, write_table_file

runner = CliRunner()


def test_good_table(tiny_table_path: Path) -> None:
    res = runner.invoke(app, ["verify-table", str(tiny_table_path)])
    assert res.exit_code == 0, res.output
    assert "all passed" in res.output and "precision" in res.output and "Brier" in res.output
    res = runner.invoke(app, ["verify-table", str(tiny_table_path), "--json"])
    assert res.exit_code == 0, res.output
    meta = json.loads(res.output)
    assert meta["robot_name"] == "panda"
    assert 0.0 <= meta["accuracy"]["precision_at_recall_90"] <= 1.0
    assert 0.0 <= meta["accuracy"]["brier"] <= 1.0
    assert meta["verify"]["ok"] is True


def test_failures_exit_non_zero_and_name_file_and_check(tiny_table_path: Path, tmp_path: Path) -> None:
    truncated = tmp_path / "truncated.npz"
    truncated.write_bytes(tiny_table_path.read_bytes()[:-100])
    arrays, meta = read_table_file(tiny_table_path)
    arrays = {k: v for k, v in arrays.items() if k not in ("metadata", "metadata_sha256")}
    meta.pop("arrays_sha256")
    other = tmp_path / "other_model.npz"
    write_table_file(other, arrays, {**meta, "model_hash": "f" * 64})
    newer = tmp_path / "newer.npz"
    write_table_file(newer, arrays, {**meta, "format_version": 99})
    flipped = tmp_path / "flipped.npz"
    data = bytearray(tiny_table_path.read_bytes())
    data[len(data) // 3] ^= 0x01
    flipped.write_bytes(bytes(data))
    cases = {
        truncated: "readable",
        other: "model-hash",
        newer: "format-version",
        flipped: "checksum",
        tmp_path / "missing.npz": "exists",
    }
    for path, check in cases.items():
        res = runner.invoke(app, ["verify-table", str(path)])
        assert res.exit_code == 1, (path, res.output)
        assert str(path) in res.output and f"'{check}'" in res.output, res.output
        res = runner.invoke(app, ["verify-table", str(path), "--json"])
        assert res.exit_code == 1
        out = json.loads(res.output)["verify"]
        assert out["ok"] is False and out["check"] == check and out["file"] == str(path)
