"""One compiled-kernel cache for every checkout of the same source (``scripts/serve.sh`` turns it on).

numba caches each ``cache=True`` kernel in the ``__pycache__`` beside its source, so a fresh clone
compiles every kernel again on its first start (2-3 minutes of a core here). With

    NUMBA_CACHE_LOCATOR_CLASSES=gmmgrasp.kernel_cache.SharedSourceLocator,InTreeCacheLocator
    GMMGRASP_KERNEL_CACHE_DIR=~/.cache/gmmgrasp/kernels

the kernels of this package are cached under ``<dir>/<digest>/<module's folder>``, where ``<digest>``
is a sha256 of every ``.py`` file of the package. Another clone of the same source finds them
there; a change to any file of the package gives a new digest and so compiles everything afresh.
That is stricter than numba's own check (each file's content alone), on purpose: a kernel inlines
the kernels it calls from other files, and a cache shared between checkouts would otherwise hand
one checkout another's callee. Functions outside the package, or with the variable unset, fall
through to the next locator in the list (numba's in-tree one). numba keys each entry further by
its own version, the signature, the function's bytecode and the CPU.
"""

from __future__ import annotations

import hashlib
import os
from functools import lru_cache
from pathlib import Path

from numba.core.caching import InTreeCacheLocator

ENV = "GMMGRASP_KERNEL_CACHE_DIR"
PACKAGE_DIR = Path(__file__).resolve().parent


@lru_cache(maxsize=1)
def source_digest() -> str:
    """sha256 over the relative path and bytes of every ``.py`` file of the package (hex, 16 chars)."""
    h = hashlib.sha256()
    for path in sorted(PACKAGE_DIR.rglob("*.py")):
        h.update(path.relative_to(PACKAGE_DIR).as_posix().encode() + b"\0")
        h.update(path.read_bytes() + b"\0")
    return h.hexdigest()[:16]


def cache_dir(py_file: str | os.PathLike[str]) -> Path | None:
    """Where the kernels of ``py_file`` are cached, or None (variable unset, file outside the package)."""
    root = os.environ.get(ENV)
    if not root:
        return None
    try:
        rel = Path(py_file).resolve().parent.relative_to(PACKAGE_DIR)
    except ValueError:
        return None
    return Path(root).expanduser() / source_digest() / rel


class SharedSourceLocator(InTreeCacheLocator):  # type: ignore[misc,unused-ignore]  # numba: no stubs
    """numba's in-tree locator (content stamp, line-number disambiguator), with the cache moved to
    ``cache_dir``: the same folder for every checkout of the same source."""

    def __init__(self, py_func: object, py_file: str) -> None:
        super().__init__(py_func, py_file)
        where = cache_dir(py_file)
        assert where is not None  # from_function returned early otherwise
        self._cache_path = str(where)

    @classmethod
    def from_function(cls, py_func: object, py_file: str) -> SharedSourceLocator | None:
        if cache_dir(py_file) is None:
            return None
        locator: SharedSourceLocator | None = super().from_function(py_func, py_file)
        return locator
