"""One compiled-kernel cache for every checkout, keyed by what each kernel compiles from (``scripts/serve.sh``
turns it on).

numba caches each ``cache=True`` kernel in the ``__pycache__`` beside its source, so a fresh clone
compiles every kernel again on its first start (about 65 s of CPU for the serving kernels here). With

    NUMBA_CACHE_LOCATOR_CLASSES=gmmgrasp.kernel_cache.SharedSourceLocator,InTreeCacheLocator
    GMMGRASP_KERNEL_CACHE_DIR=~/.cache/gmmgrasp/kernels

a kernel of this package is cached under ``<dir>/numba/<module's folder>/``, in files named by its
**kernel digest** (``kernel_digest``): a sha256 over everything numba compiles into it, that is its
bytecode, constants, defaults and closure, its decorator's options (``inline``, ``error_model``, ...),
the value of every global it reads (numbers, tuples, arrays, the attributes it reads of this
package's modules) and, recursively, the same of every kernel it calls (a caller links or inlines its
callees' code, so a changed callee must change the caller's key), plus numba's and NumPy's
versions. Another clone, or a later commit, whose kernel compiles from the same things finds it
there: an edit of the service that touches no kernel keeps every kernel, and an edit of a kernel
recompiles that kernel and its callers only. Versions sit side by side (the digest is in the file
name), so checkouts of different commits on one machine do not evict each other's kernels;
``scripts/setup.sh`` keeps the five newest versions of each kernel (``prune``).

The digest is taken when numba sets the cache up, at the kernel's decoration: a global that the
kernel reads but that is not bound yet then (a callee defined further down its module) cannot be
hashed, and such a kernel falls back to a digest of the whole package's source (``source_digest``:
any edit of the package recompiles it; ``bench/kernels.py`` lists them). A global rebound after the
decoration is not seen (numba freezes globals at compile time): kernels here read constants only.
Functions outside the package, or with the variable unset, fall through to the next locator in the
list (numba's in-tree one). numba keys each entry further by its own version, the signature, the
function's bytecode and the CPU.

``cache_dir(py_file)`` is a folder for data that the code of one module computes and that is worth
keeping between starts (``collision.spheres``' mesh covers), keyed by that file's content.
"""

from __future__ import annotations

import builtins
import dis
import enum
import hashlib
import os
import sys
import types
from functools import cache, lru_cache
from pathlib import Path
from typing import Any

import numba
import numpy as np
from numba.core.caching import _CacheLocator
from numba.core.dispatcher import Dispatcher

ENV = "GMMGRASP_KERNEL_CACHE_DIR"
PACKAGE_DIR = Path(__file__).resolve().parent
PACKAGE = __name__.split(".")[0]
_GLOBAL_OPS = frozenset({"LOAD_GLOBAL", "LOAD_NAME"})
_ATTR_OPS = frozenset({"LOAD_ATTR", "LOAD_METHOD"})


@lru_cache(maxsize=1)
def source_digest() -> str:
    """sha256 over the relative path and bytes of every ``.py`` file of the package (hex, 16 chars)."""
    h = hashlib.sha256()
    for path in sorted(PACKAGE_DIR.rglob("*.py")):
        h.update(path.relative_to(PACKAGE_DIR).as_posix().encode() + b"\0")
        h.update(path.read_bytes() + b"\0")
    return h.hexdigest()[:16]


@cache
def file_digest(path: str) -> str:
    """sha256 of one file's bytes (hex, 16 chars)."""
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()[:16]


def _root() -> Path | None:
    root = os.environ.get(ENV)
    return Path(root).expanduser() if root else None


def _package_folder(py_file: str | os.PathLike[str]) -> Path | None:
    try:
        return Path(py_file).resolve().parent.relative_to(PACKAGE_DIR)
    except ValueError:
        return None


def cache_dir(py_file: str | os.PathLike[str]) -> Path | None:
    """A folder for data computed by the code of ``py_file`` (a module of this package), keyed by that
    file's content: ``<dir>/data/<module's folder>/<file digest>``; None when the variable is unset or
    the file is outside the package."""
    root, rel = _root(), _package_folder(py_file)
    if root is None or rel is None:
        return None
    return root / "data" / rel / file_digest(str(Path(py_file).resolve()))


class UnresolvedGlobalError(LookupError):
    """A global that a kernel reads is not bound (yet): its value cannot be part of the digest."""


@cache
def _names(co: types.CodeType) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """The global names and the attribute names that ``co`` reads, each sorted."""
    ins = list(dis.get_instructions(co))
    return (
        tuple(sorted({str(i.argval) for i in ins if i.opname in _GLOBAL_OPS})),
        tuple(sorted({str(i.argval) for i in ins if i.opname in _ATTR_OPS})),
    )


class _Digest:
    """One walk over a kernel and everything it compiles from, into one sha256."""

    def __init__(self) -> None:
        self.h = hashlib.sha256(f"numba {numba.__version__} numpy {np.__version__}".encode())
        self.seen: set[int] = set()

    def put(self, *parts: object) -> None:
        for p in parts:
            self.h.update(p if isinstance(p, bytes) else repr(p).encode())
            self.h.update(b"\0")

    def function(self, f: types.FunctionType, options: dict[str, Any] | None) -> None:
        self.put("function", f.__module__, f.__qualname__, sorted((options or {}).items(), key=str))
        if id(f) in self.seen:  # recursion, or a callee reached twice: once is enough
            return
        self.seen.add(id(f))
        self.code(f.__code__, f.__globals__)
        for d in f.__defaults__ or ():
            self.value(d, ())
        for cell in f.__closure__ or ():
            self.value(cell.cell_contents, ())

    def code(self, co: types.CodeType, g: dict[str, Any]) -> None:
        self.put(co.co_code, co.co_names, co.co_varnames, co.co_argcount, co.co_kwonlyargcount, co.co_flags)
        global_names, attrs = _names(co)
        for c in co.co_consts:
            if isinstance(c, types.CodeType):
                self.code(c, g)
            else:
                self.value(c, attrs)
        for name in global_names:
            if name in g:
                self.put("global", name)
                self.value(g[name], attrs)
            elif hasattr(builtins, name):
                self.put("builtin", name)
            else:
                raise UnresolvedGlobalError(name)

    def value(self, v: Any, attrs: tuple[str, ...]) -> None:
        if isinstance(v, Dispatcher):
            self.function(v.py_func, v.targetoptions)
        elif v is None or isinstance(v, (bool, int, float, complex, str, bytes, np.generic, enum.Enum)):
            self.put(type(v).__name__, v)
        elif isinstance(v, (tuple, list)):
            self.put(type(v).__name__, len(v))
            for x in v:
                self.value(x, attrs)
        elif isinstance(v, np.ndarray):
            self.put("ndarray", v.dtype.str, v.shape, np.ascontiguousarray(v).tobytes())
        elif isinstance(v, types.ModuleType):
            self.put("module", v.__name__)
            if v.__name__.split(".")[0] == PACKAGE:  # what the kernel may read of it
                for a in attrs:
                    if hasattr(v, a):
                        self.put("attribute", a)
                        self.value(getattr(v, a), ())
        elif isinstance(v, types.FunctionType) and v.__module__.split(".")[0] == PACKAGE:
            self.function(v, None)
        elif isinstance(v, (type, types.FunctionType, types.BuiltinFunctionType)):
            self.put("callable", getattr(v, "__module__", None), getattr(v, "__qualname__", None))
        else:  # a numba type, an objmode context, a library object: its type and a stable repr
            r = repr(v)
            self.put("object", type(v).__module__, type(v).__qualname__, "" if " at 0x" in r else r)


def kernel_digest(py_func: types.FunctionType, options: dict[str, Any] | None = None) -> str:
    """The kernel digest of ``py_func`` compiled with the dispatcher options ``options`` (hex, 16
    chars); raises ``UnresolvedGlobalError`` when a global it reads is not bound."""
    d = _Digest()
    d.function(py_func, options)
    return d.h.hexdigest()[:16]


def _decorating_dispatcher(py_func: object) -> Dispatcher | None:
    """The dispatcher being set up for ``py_func``: numba builds the cache in ``enable_caching``,
    called right after the dispatcher is created, so it is ``self`` in a frame up the stack."""
    frame: types.FrameType | None = sys._getframe(1)
    for _ in range(16):
        if frame is None:
            break
        me = frame.f_locals.get("self")
        if isinstance(me, Dispatcher) and me.py_func is py_func:
            return me
        frame = frame.f_back
    return None


def digest_for(py_func: types.FunctionType) -> tuple[str, bool]:
    """``(digest, exact)``: the kernel digest, or ``("pkg-" + source_digest(), False)`` when it cannot be
    taken (a global not bound yet, the dispatcher not found)."""
    disp = _decorating_dispatcher(py_func)
    if disp is not None:
        try:
            return kernel_digest(py_func, disp.targetoptions), True
        except UnresolvedGlobalError:
            pass
    return "pkg-" + source_digest(), False


class SharedSourceLocator(_CacheLocator):  # type: ignore[misc,unused-ignore]  # numba: no stubs
    """The cache of this package's kernels: ``<dir>/numba/<module's folder>/``, files named by the
    kernel digest, which is also the index's freshness stamp."""

    def __init__(self, py_func: types.FunctionType, py_file: str, where: Path) -> None:
        self._py_file = py_file
        self._cache_path = str(where)
        self.digest, self.exact = digest_for(py_func)

    def get_cache_path(self) -> str:
        return self._cache_path

    def get_source_stamp(self) -> str:
        return self.digest

    def get_disambiguator(self) -> str:
        return self.digest

    @classmethod
    def from_function(cls, py_func: types.FunctionType, py_file: str) -> SharedSourceLocator | None:
        root, rel = _root(), _package_folder(py_file)
        if root is None or rel is None:
            return None
        self = cls(py_func, py_file, root / "numba" / rel)
        try:
            self.ensure_cache_path()
        except OSError:  # not writable: numba's next locator
            return None
        return self


def cached_kernels() -> list[dict[str, Any]]:
    """Every cached dispatcher of the package's imported modules: name, digest, exact (for benches)."""
    out = []
    for name, mod in list(sys.modules.items()):
        if name.split(".")[0] != PACKAGE:
            continue
        for obj in list(vars(mod).values()):
            if isinstance(obj, Dispatcher) and obj.py_func.__module__ == name:
                impl = getattr(getattr(obj, "_cache", None), "_impl", None)
                loc = getattr(impl, "locator", None)
                out.append(
                    {"function": f"{name}.{obj.py_func.__qualname__}",
                     "digest": getattr(loc, "digest", None), "exact": getattr(loc, "exact", None)}
                )  # fmt: skip
    return out
