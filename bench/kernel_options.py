"""What numba's compile options would save a start that must compile, and what they cost the IK.

The IK kernels (``kinematics/_kernels.py``: ``ik_batch_kernel`` with ``_solve_pose`` and its callees
inlined at numba IR level) are the dearest to compile (~20 s of CPU). For each variant, the package of
one commit (``--rev``, from ``git archive``) is copied, edited as the variant says, and a fresh process
with an empty numba cache of its own compiles the IK kernels (``ArmKinematics.warmup`` for panda) and
then solves 2000 random reachable poses five times (the best CPU time is kept):

- ``as is``: the kernels as committed;
- ``no IR inlining``: the kinematics' ``inline="always"`` callees compiled as separate functions (LLVM
  may still inline them);
- ``NUMBA_OPT=1`` / ``NUMBA_OPT=2``: LLVM's optimisation level (default 3).

    .venv/bin/python bench/kernel_options.py     # table + bench/results/kernel_options.json
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

from common import default_json_path, machine_info, print_table, write_json

ROOT = Path(__file__).resolve().parents[1]
CHILD = """
import json, time
import numpy as np
from gmmgrasp.kinematics import kinematics_for
from gmmgrasp.robots import available_robots, load_robot
kin = kinematics_for(load_robot(available_robots()["panda"]))
c0 = time.process_time()
kin.warmup()
compile_cpu = time.process_time() - c0
q = np.random.default_rng(0).uniform(kin.chain.lower, kin.chain.upper, size=(2000, kin.dof))
T = kin.fk_batch(q)
best = np.inf
for _ in range(5):
    t = time.process_time()
    res = kin.ik_batch(T, rng=1)
    best = min(best, time.process_time() - t)
ok = float(np.mean(res.success))
print(json.dumps({"compile_cpu_s": compile_cpu, "ik_2000_cpu_s": best, "success": ok}))
"""
INLINE = '_jit_inline = njit(cache=True, nogil=True, error_model="numpy", inline="always")'
VARIANTS: dict[str, tuple[dict[str, str], tuple[str, str] | None]] = {
    "as is": ({}, None),
    "no IR inlining": ({}, (INLINE, INLINE.replace(', inline="always"', ""))),
    "NUMBA_OPT=1": ({"NUMBA_OPT": "1"}, None),
    "NUMBA_OPT=2": ({"NUMBA_OPT": "2"}, None),
}


def _package(rev: str, dst: Path, edit: tuple[str, str] | None) -> Path:
    dst.mkdir(parents=True)
    archive = subprocess.run(["git", "archive", rev, "service"], cwd=ROOT, capture_output=True, check=True)
    subprocess.run(["tar", "-x", "-C", str(dst)], input=archive.stdout, check=True)
    if edit is not None:
        path = dst / "service" / "gmmgrasp" / "kinematics" / "_kernels.py"
        text = path.read_text()
        if text.count(edit[0]) != 1:
            raise SystemExit(f"the variant's line is not in {path.name} at {rev}: {edit[0]}")
        path.write_text(text.replace(edit[0], edit[1]))
    return dst / "service"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rev", default="HEAD")
    ap.add_argument("--json", type=Path, default=default_json_path("kernel_options"))
    args = ap.parse_args()
    result: dict[str, Any] = {
        "machine": machine_info(),
        "load_average_start": os.getloadavg(),
        "rev": args.rev,
    }
    runs = {}
    scratch = Path(tempfile.mkdtemp(prefix="gmmgrasp-kernel-options-"))
    try:
        for i, (name, (extra, edit)) in enumerate(VARIANTS.items()):
            source = _package(args.rev, scratch / f"v{i}", edit)
            env = {
                **os.environ,
                **extra,
                "PYTHONPATH": str(source),
                "NUMBA_CACHE_DIR": str(scratch / f"c{i}"),
            }
            for var in ("GMMGRASP_KERNEL_CACHE_DIR", "NUMBA_CACHE_LOCATOR_CLASSES"):
                env.pop(var, None)
            proc = subprocess.run([sys.executable, "-c", CHILD], env=env, capture_output=True, text=True)
            if proc.returncode != 0:
                raise SystemExit(f"{name} failed:\n{proc.stderr[-3000:]}")
            runs[name] = json.loads(proc.stdout.strip().splitlines()[-1])
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    result["runs"] = runs
    result["load_average_end"] = os.getloadavg()
    base = runs["as is"]
    rows = [
        [name, f"{r['compile_cpu_s']:.1f}", f"{r['ik_2000_cpu_s'] * 1e3:.1f}",
         f"{r['ik_2000_cpu_s'] / base['ik_2000_cpu_s']:.2f}", f"{r['success']:.3f}"]
        for name, r in runs.items()
    ]  # fmt: skip
    head = ["variant", "IK compile CPU [s]", "IK 2000 poses CPU [ms]", "vs as is", "success"]
    print_table(head, rows, title=f"numba options and the IK kernels (rev {args.rev})")
    print(f"load average: {result['load_average_start']} -> {result['load_average_end']}")
    write_json(args.json, result)


if __name__ == "__main__":
    main()
