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

**Shipped kernels.** The repository carries the serving kernels compiled on the machine the tables are
built on (``kernels/numba/``, the same layout, made by ``scripts/bake_kernels.sh``; ``kernels/MANIFEST.json``
says for which numba, NumPy, Python and CPU). When the cache has no index for a kernel's digest and the
shipped folder has one, the locator copies that kernel's files into the cache first (the data files,
then the index; ``GMMGRASP_SHIPPED_KERNELS_DIR`` names another folder, empty: none). numba then checks
them as its own: the index's stamp (the kernel digest, not the file's mtime, so a fresh clone's new
mtimes change nothing), its numba version, and per entry the signature, the bytecode and the CPU (the
target triple, CPU name and features): on another CPU, or with another numba, the entry does not
match and the kernel compiles, as with no shipped files. A kernel edited since the bake has another
digest, so its shipped files are never found (``tests/unit/test_shipped_kernels.py`` fails until it is
baked again).

``cache_dir(py_file)`` is a folder for data that the code of one module computes and that is worth
keeping between starts (``collision.spheres``' mesh covers), keyed by that file's content.
"""

from __future__ import annotations

import ast
import builtins
import dis
import enum
import hashlib
import importlib
import inspect
import os
import shutil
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
#: The shipped kernels' folder (set: that folder, empty: none; unset: ``kernels/`` of the checkout).
SHIPPED_ENV = "GMMGRASP_SHIPPED_KERNELS_DIR"
PACKAGE_DIR = Path(__file__).resolve().parent
MANIFEST = "MANIFEST.json"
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


@cache
def _module_functions(
    path: str, mtime_ns: int, size: int
) -> dict[str, tuple[types.CodeType, str, tuple[str, ...]]]:
    """The top-level functions of a module's source: name -> (the body's code object, the decorators'
    syntax trees as text, the names the decorators read). ``mtime_ns``, ``size``: a changed file is
    read again."""
    tree = ast.parse(Path(path).read_text(), path)
    out = {}
    for node in tree.body:
        if not isinstance(node, ast.FunctionDef):
            continue
        decorators = "\n".join(ast.dump(d) for d in node.decorator_list)
        names = tuple(
            sorted({n.id for d in node.decorator_list for n in ast.walk(d) if isinstance(n, ast.Name)})
        )
        bare = ast.FunctionDef(
            name=node.name, args=node.args, body=node.body, decorator_list=[], returns=None,
            type_comment=None, lineno=node.lineno, col_offset=node.col_offset,
        )  # fmt: skip
        module = compile(ast.Module(body=[bare], type_ignores=[]), path, "exec", dont_inherit=True)
        co = next(c for c in module.co_consts if isinstance(c, types.CodeType))
        out[node.name] = (co, decorators, names)
    return out


class _Digest:
    """One walk over a kernel and everything it compiles from, into one sha256."""

    def __init__(self) -> None:
        self.h = hashlib.sha256(f"numba {numba.__version__} numpy {np.__version__}".encode())
        self.seen: set[int] = set()
        self.forwards: set[str] = set()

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
                self.forward(name, g)

    def forward(self, name: str, g: dict[str, Any]) -> None:
        """A global not bound yet: a function defined further down the same module is read from its
        source (its body compiled here, its decorators as written, with the values of the names they
        use); anything else cannot be digested."""
        path = g.get("__file__")
        st = os.stat(path) if path else None
        found = _module_functions(path, st.st_mtime_ns, st.st_size).get(name) if path and st else None
        if found is None:
            raise UnresolvedGlobalError(name)
        key = f"{path}:{name}"
        self.put("forward", name)
        if key in self.forwards:
            return
        self.forwards.add(key)
        co, decorators, decorator_names = found
        self.put(decorators)
        for n in decorator_names:
            if n in g:
                self.value(g[n], ())
        self.code(co, g)

    def container(self, v: tuple[Any, ...] | list[Any] | dict[Any, Any]) -> None:
        self.put(type(v).__name__, len(v))
        if isinstance(v, dict):
            for k in sorted(v, key=repr):
                self.value(k, ())
                self.value(v[k], ())
        else:
            for x in v:
                self.value(x, ())

    def value(self, v: Any, attrs: tuple[str, ...]) -> None:
        if isinstance(v, Dispatcher):
            self.function(v.py_func, v.targetoptions)
        elif v is None or isinstance(v, (bool, int, float, complex, str, bytes, np.generic, enum.Enum)):
            self.put(type(v).__name__, v)
        elif isinstance(v, (tuple, list, dict)):
            self.container(v)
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
        elif isinstance(v, types.FunctionType) and v.__closure__:  # e.g. njit(...)'s decorator: its options
            self.put("closure", v.__module__, v.__qualname__)
            for cell in v.__closure__:
                self.value(cell.cell_contents, ())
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
        shipped = shipped_root()
        if shipped is not None:
            install_shipped(
                shipped / "numba" / rel, Path(self._cache_path), filename_base(py_func, py_file, self.digest)
            )
        return self


def shipped_root() -> Path | None:
    """The shipped kernels' folder: ``GMMGRASP_SHIPPED_KERNELS_DIR`` (empty: none), else ``kernels/`` of
    the checkout the package runs from, when it holds a manifest."""
    value = os.environ.get(SHIPPED_ENV)
    if value is not None:
        return Path(value).expanduser() if value else None
    folder = PACKAGE_DIR.parents[1] / "kernels"
    return folder if (folder / MANIFEST).is_file() else None


def filename_base(py_func: types.FunctionType, py_file: str, digest: str) -> str:
    """The name numba gives a kernel's cache files (``numba.core.caching.CacheImpl``), before ``.nbi``
    and ``.<n>.nbc``, with the kernel digest as its disambiguator."""
    fullname = f"{Path(py_file).stem}.{py_func.__qualname__}".replace("<", "").replace(">", "")
    return f"{fullname}-{digest}.py{sys.version_info[0]}{sys.version_info[1]}{getattr(sys, 'abiflags', '')}"


def install_shipped(source: Path, dest: Path, base: str) -> bool:
    """Copy the shipped cache files of one kernel (``<base>.nbi`` and its ``<base>.<n>.nbc``) from
    ``source`` into ``dest`` when ``dest`` has no index for it; whether it copied. Each file is written
    under a temporary name and renamed, the index last, so another process never reads an index whose
    data files are not there yet."""
    index = dest / f"{base}.nbi"
    shipped_index = source / f"{base}.nbi"
    if index.exists() or not shipped_index.is_file():
        return False
    try:
        for data in sorted(source.glob(f"{base}.*.nbc")):
            _copy(data, dest / data.name)
        _copy(shipped_index, index)
    except OSError:  # the kernel compiles, as without shipped files
        return False
    return True


def _copy(src: Path, dst: Path) -> None:
    tmp = dst.with_name(f"{dst.name}.tmp.{os.getpid()}")
    try:
        shutil.copyfile(src, tmp)
        os.replace(tmp, dst)
    finally:
        tmp.unlink(missing_ok=True)


def host_codegen_key() -> tuple[str, str, str]:
    """What numba's cache index keys each entry by besides the signature and bytecode: the target
    triple, CPU name and CPU features of this process's code generator."""
    from numba.core.registry import cpu_target

    triple, name, features = cpu_target.target_context.codegen().magic_tuple()
    return str(triple), str(name), str(features)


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


def kernel_modules() -> list[str]:
    """The modules of the package that define cached kernels (their source says ``cache=True``)."""
    out = []
    for path in sorted(PACKAGE_DIR.rglob("*.py")):
        if path.name != "kernel_cache.py" and "cache=True" in path.read_text():
            parts = path.relative_to(PACKAGE_DIR).with_suffix("").parts
            out.append(".".join((PACKAGE, *(parts[:-1] if parts[-1] == "__init__" else parts))))
    return out


def package_kernels() -> list[dict[str, Any]]:
    """Every cached kernel of ``kernel_modules()`` (imported here), with where the shared cache keeps
    it: function, digest, exact, folder (under ``<dir>/numba``) and file name base. Meaningful with the
    shared cache set up in this process before the kernels were decorated (the variables above)."""
    for name in kernel_modules():
        importlib.import_module(name)
    out = []
    for row in cached_kernels():
        module, _, qualname = row["function"].rpartition(".")
        disp = getattr(sys.modules[module], qualname)
        py_file = inspect.getfile(disp.py_func)
        folder = _package_folder(py_file)
        if row["digest"] is None or folder is None:
            continue  # not in the shared cache
        row["folder"] = folder.as_posix()
        row["base"] = filename_base(disp.py_func, py_file, row["digest"])
        out.append(row)
    return sorted(out, key=lambda r: str(r["function"]))
