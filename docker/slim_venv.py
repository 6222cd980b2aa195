"""Image build step: drop from the service's venv what ``gmmgrasp serve`` never loads (issue 20: <= 800 MB).

    python slim_venv.py [--no-strip] VENV SPECS_DIR

``--no-strip`` leaves out step 6 (``scripts/setup.sh`` slims a serving venv that way: uv hard-links
the venv's files to its cache, and strip rewrites a hard-linked file in place, cache and all).

The wheels the service depends on carry their build and test material: C++ headers, CMake and
pkg-config files and static libraries (cmeel's packages: pinocchio, coal, boost, assimp), test
suites, every robot of example-robot-data, and each shared library up to three times (a wheel cannot
hold symlinks, so ``libX.so``, ``libX.so.6`` and ``libX.so.6.0.5`` are three copies). No tool does
this for a venv, hence this script. It removes, in this order, and prints what each step saved:

1. ``cmeel.prefix/{include,share/cmake,share/doc,lib/cmake,lib/pkgconfig}`` and ``*.a``;
2. directories named ``tests`` in installed packages;
3. example-robot-data files that no robot spec in SPECS_DIR refers to (its URDF, SRDF and the
   ``package://`` meshes the URDF names);
4. duplicate copies of a shared library (replaced by a relative symlink to the longest name);
5. cmeel libraries that no extension module links (``ldd`` of every extension module gives the set);
6. symbols not needed for dynamic linking (``strip --strip-unneeded``, where binutils is installed),
   kept for any library that no longer loads once stripped.

The Dockerfile imports the service's compiled dependencies right after, and the numba warm-up of the
service stage exercises IK, collision, reachability and grasps on every robot.
"""

from __future__ import annotations

import hashlib
import os
import re
import shutil
import stat
import subprocess
import sys
import tomllib
from collections import defaultdict
from pathlib import Path

_PACKAGE_URI = re.compile(r"package://([^\"'\s]+)")
_LDD_PATH = re.compile(r"=>\s+(/\S+)")


def _size(path: Path) -> int:
    if path.is_symlink() or not path.exists():
        return 0
    if path.is_file():
        return path.stat().st_size
    total = 0
    for folder, _, files in os.walk(path):  # os.walk + lstat: a third of pathlib's rglob + stat
        for name in files:
            st = os.lstat(os.path.join(folder, name))
            if stat.S_ISREG(st.st_mode):
                total += st.st_size
    return total


def _remove(path: Path) -> int:
    saved = _size(path)
    if path.is_dir() and not path.is_symlink():
        _rmtree(path)
    elif path.exists() or path.is_symlink():
        path.unlink()
    return saved


def _rmtree(path: Path) -> None:
    """``shutil.rmtree(path)``, its directories removed by threads: on a file system mounted with
    ``discard`` (the development machine's ext4) each rmdir waits about 3 ms for the device, so the
    ~2,000 directories of a slimming took 6 s one after another (2,000 in 8 threads: 0.4 s)."""
    folders = []
    for folder, subdirs, files in os.walk(path):  # top-down, symlinks to folders not followed
        for name in files:
            os.unlink(os.path.join(folder, name))
        for name in subdirs:
            if os.path.islink(os.path.join(folder, name)):
                os.unlink(os.path.join(folder, name))
        folders.append(Path(folder))
    _rmdir_deepest_first(folders, only_empty=False)


def _rmdir_deepest_first(folders: list[Path], only_empty: bool) -> None:
    """rmdir ``folders`` one depth at a time, deepest first (a folder's subfolders are gone before it
    is removed), each depth's in parallel; with ``only_empty``, only those empty by then."""
    from concurrent.futures import ThreadPoolExecutor

    def rmdir(folder: Path) -> None:
        if not only_empty or not any(folder.iterdir()):
            folder.rmdir()

    by_depth: dict[int, list[Path]] = defaultdict(list)
    for folder in folders:
        by_depth[len(folder.parts)].append(folder)
    with ThreadPoolExecutor(max_workers=8) as pool:
        for depth in sorted(by_depth, reverse=True):
            list(pool.map(rmdir, by_depth[depth]))


def _is_elf(path: Path) -> bool:
    with path.open("rb") as f:
        return f.read(4) == b"\x7fELF"


def _shared_objects(root: Path) -> list[Path]:
    return [p for p in root.rglob("*.so*") if p.is_file() and not p.is_symlink() and _is_elf(p)]


def build_material(site: Path) -> int:
    prefix = site / "cmeel.prefix"
    saved = sum(
        _remove(prefix / sub) for sub in ("include", "share/cmake", "share/doc", "lib/cmake", "lib/pkgconfig")
    )
    return saved + sum(_remove(p) for p in site.rglob("*.a") if p.is_file())


def test_suites(site: Path) -> int:
    return sum(_remove(d) for d in sorted(site.glob("*/**/tests"), reverse=True) if d.is_dir())


def robot_data(site: Path, specs_dir: Path) -> int:
    robots = site / "cmeel.prefix" / "share" / "example-robot-data" / "robots"
    if not robots.is_dir():
        return 0
    keep: set[Path] = set()
    for spec in specs_dir.glob("*.toml"):
        for value in _strings(tomllib.loads(spec.read_text())):
            if value.startswith("example-robot-data:"):
                path = robots / value.split(":", 1)[1]
                keep.add(path)
                if path.suffix == ".urdf" and path.is_file():  # package://example-robot-data/robots/...
                    keep |= {robots.parents[1] / m for m in _PACKAGE_URI.findall(path.read_text())}
    missing = [p for p in keep if not p.is_file()]
    if missing:
        raise SystemExit(f"robot files named by the specs are missing: {missing}")
    saved = sum(_remove(p) for p in robots.rglob("*") if p.is_file() and p not in keep)
    _rmdir_deepest_first([d for d in robots.rglob("*") if d.is_dir() and not d.is_symlink()], only_empty=True)
    return saved


def _strings(value: object) -> list[str]:
    if isinstance(value, str):
        return [value]
    if isinstance(value, dict):
        return [s for v in value.values() for s in _strings(v)]
    if isinstance(value, list):
        return [s for v in value for s in _strings(v)]
    return []


def duplicate_libraries(site: Path) -> int:
    groups: dict[tuple[Path, int, str], list[Path]] = defaultdict(list)
    for lib in _shared_objects(site):
        digest = hashlib.sha256(lib.read_bytes()).hexdigest()
        groups[(lib.parent, lib.stat().st_size, digest)].append(lib)
    saved = 0
    for (_, size, _), paths in groups.items():
        if len(paths) < 2:
            continue
        real = max(paths, key=lambda p: (len(p.name), p.name))  # libX.so.6.0.5 over libX.so.6, libX.so
        for p in paths:
            if p != real:
                p.unlink()
                p.symlink_to(real.name)
                saved += size
    return saved


def unlinked_libraries(site: Path) -> int:
    lib_dir = site / "cmeel.prefix" / "lib"
    if not lib_dir.is_dir():
        return 0
    candidates = [p for p in lib_dir.glob("lib*.so*") if p.is_file() or p.is_symlink()]
    extensions = [p for p in _shared_objects(site) if p.parent != lib_dir]
    needed: set[Path] = set()
    for i in range(0, len(extensions), 50):  # one ldd for 50 files
        batch = [str(p) for p in extensions[i : i + 50]]
        out = subprocess.run(["ldd", *batch], capture_output=True, text=True, timeout=300).stdout
        needed |= {Path(m).resolve() for m in _LDD_PATH.findall(out)}
    saved = 0
    for lib in candidates:
        if lib.resolve() not in needed:
            saved += _remove(lib)
    return saved


def _loads(lib: Path) -> bool:
    """Whether ``lib`` still loads (dlopen in a fresh interpreter, which exports libpython's symbols)."""
    probe = subprocess.run(
        [sys.executable, "-c", "import ctypes, sys; ctypes.CDLL(sys.argv[1])", str(lib)],
        capture_output=True,
        timeout=120,
    )
    return probe.returncode == 0


def strip_symbols(site: Path) -> int:
    """``strip --strip-unneeded`` each library that loads before and after; any other is restored.

    Libraries that auditwheel rewrote with patchelf (numpy's OpenBLAS, for one) are corrupted by
    strip ("ELF load command address/offset not page-aligned"): the load check catches those.
    """
    if shutil.which("strip") is None:
        return 0
    saved = 0
    for lib in _shared_objects(site):
        if not _loads(lib):  # needs something loaded first: left as it is
            continue
        backup = lib.with_name(lib.name + ".unstripped")
        shutil.copy2(lib, backup)
        subprocess.run(["strip", "--strip-unneeded", str(lib)], check=True, timeout=300)
        if _loads(lib):
            saved += backup.stat().st_size - lib.stat().st_size
            backup.unlink()
        else:
            backup.replace(lib)
    return saved


def main(argv: list[str]) -> int:
    strip = "--no-strip" not in argv
    venv, specs_dir = (Path(a) for a in argv if a != "--no-strip")
    (site,) = venv.glob("lib/python3*/site-packages")
    total = _size(site)
    steps = (
        ("build material", lambda: build_material(site)),
        ("test suites", lambda: test_suites(site)),
        ("unused robot data", lambda: robot_data(site, specs_dir)),
        ("duplicate libraries", lambda: duplicate_libraries(site)),
        ("unlinked libraries", lambda: unlinked_libraries(site)),
        ("symbols", lambda: strip_symbols(site) if strip else 0),
    )
    saved = 0
    for name, step in steps:
        saved += (part := step())
        print(f"slim_venv: {name}: -{part / 1e6:.0f} MB", flush=True)
    print(f"slim_venv: site-packages {total / 1e6:.0f} -> {(total - saved) / 1e6:.0f} MB", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
