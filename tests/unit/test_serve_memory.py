"""``serve.release_start_up_libraries``: LLVM's resident code dropped after the kernels are loaded, and
read back from the file, unchanged, when a kernel is compiled later."""

from __future__ import annotations

import json
import subprocess
import sys

PROBE = """
import json
import numba
import numpy as np
from gmmgrasp.serve import release_start_up_libraries

def llvm_kb():
    kb, path = 0, ""
    for line in open("/proc/self/smaps"):
        key = line.split(" ", 1)[0]
        if "-" in key and not key.endswith(":"):
            fields = line.split()
            path = fields[5] if len(fields) > 5 else ""
        elif key == "Rss:" and "libllvmlite" in path:
            kb += int(line.split()[1])
    return kb

@numba.njit
def twice(x):
    return 2.0 * x.sum()

first = twice(np.arange(4.0))
before = llvm_kb()
dropped = release_start_up_libraries()
after = llvm_kb()

@numba.njit
def squares(x):
    return (x * x).sum()

print(json.dumps({"first": first, "before": before, "dropped": dropped, "after": after,
                  "later": squares(np.arange(4.0)), "again": twice(np.arange(3.0)), "back": llvm_kb()}))
"""


def test_llvm_pages_are_dropped_and_read_back_for_a_later_compile() -> None:
    out = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True, check=True).stdout
    r = json.loads(out.strip().splitlines()[-1])
    assert r["before"] > 20_000  # LLVM's code and constants resident after one compile [kB]
    assert r["after"] < r["before"] / 4 and r["dropped"] > r["before"] / 1024 / 2
    # compiled after the drop, and the kernel compiled before it: both still compute the same
    assert (r["first"], r["later"], r["again"]) == (12.0, 14.0, 6.0)
    assert r["back"] > r["after"]  # the compile read LLVM's pages back in
