"""Container healthcheck for table builds: healthy while a checkpoint or table was written recently."""

from __future__ import annotations

import sys
import time
from pathlib import Path

MAX_SILENCE_S = 15 * 60  # a chunk takes seconds to minutes; 15 min of silence means a stuck build


def main(directory: str) -> int:
    root = Path(directory)
    newest = max((p.stat().st_mtime for p in root.rglob("*") if p.is_file()), default=None)
    if newest is None:  # nothing written yet: the build is still planning voxels
        return 0 if time.time() - root.stat().st_mtime < MAX_SILENCE_S else 1
    return 0 if time.time() - newest < MAX_SILENCE_S else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else "/data/tables"))
