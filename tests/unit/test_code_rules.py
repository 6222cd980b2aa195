"""Two rules of CONTRIBUTING.md that no linter checks: every ignore says why, and functions stay short.

* Every ``# noqa`` and ``# type: ignore`` names its codes and is followed by ``# <why>`` on its line
  (``# type: ignore[arg-type]  # a wrong value on purpose``). ruff's PGH004 wants the codes only.
* No function under ``service/`` is over ``MAX_FUNCTION_LINES`` lines, numba kernels apart (one flat
  loop nest each, on purpose: see pyproject.toml's per-file ignores).

Both read the files as text and run nothing, so they take well under a second.
"""

from __future__ import annotations

import ast
import io
import re
import tokenize
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
#: The folders whose Python files the ignore rule reads.
CHECKED = ("service", "tests", "bench", "scripts")
#: Generated or installed code, not ours.
SKIPPED = ("client/gmmgrasp_client", ".venv", "service/gmmgrasp.egg-info")
#: Temporary exceptions to the ignore rule, by path prefix (none left).
IGNORES_PENDING: tuple[str, ...] = ()
MAX_FUNCTION_LINES = 80
#: Temporary exceptions to the length rule: (path, qualified name) (none left).
LONG_FUNCTIONS_PENDING: set[tuple[str, str]] = set()

_PRAGMA = re.compile(
    r"#\s*(?P<kind>noqa|type:\s*ignore)\b(?P<codes>\[[^\]]*\]|:\s*[A-Z]+[0-9]+(?:\s*,\s*[A-Z]+[0-9]+)*)?"
)
_REASON = re.compile(r"\s*#\s*\S.{3,}")


def ignore_problem(comment: str) -> str | None:
    """What is wrong with the ignore pragmas in one comment token, or None if each has codes and a reason."""
    for m in _PRAGMA.finditer(comment):
        if m.group("codes") is None:
            return f"{m.group('kind')} without codes"
        if not _REASON.match(comment[m.end() :]):
            return f"{m.group('kind')}{m.group('codes')} without '# reason' after it"
    return None


def _python_files(top: str) -> list[Path]:
    skipped = [ROOT / s for s in SKIPPED]
    return sorted(p for p in (ROOT / top).rglob("*.py") if not any(p.is_relative_to(s) for s in skipped))


def _rel(path: Path) -> str:
    return path.relative_to(ROOT).as_posix()


def ignores_without_reason(paths: list[Path]) -> list[str]:
    out = []
    for path in paths:
        with path.open("rb") as f:
            tokens = list(tokenize.tokenize(f.readline))
        for tok in tokens:
            if tok.type == tokenize.COMMENT and (problem := ignore_problem(tok.string)):
                out.append(f"{_rel(path)}:{tok.start[0]}: {problem}: {tok.string}")
    return out


@pytest.mark.parametrize(
    ("comment", "ok"),
    [
        ("# noqa: E402  # after the sys.path line", True),
        ("# type: ignore[arg-type]  # a wrong value on purpose", True),
        ("# type: ignore[misc,unused-ignore]  # numba: no stubs", True),
        ("# fmt: skip", True),
        ("# the noqa-free way", True),
        ("# noqa", False),
        ("# noqa: E731", False),
        ("# type: ignore", False),
        ("# type: ignore[union-attr]", False),
        ("# type: ignore[union-attr]  #", False),
        ("# noqa: E501, W291", False),
    ],
)
def test_the_ignore_rule_itself(comment: str, ok: bool) -> None:
    assert (ignore_problem(comment) is None) == ok, comment


def test_every_ignore_names_its_codes_and_says_why() -> None:
    paths = [p for top in CHECKED for p in _python_files(top)]
    pending = [p for p in paths if IGNORES_PENDING and _rel(p).startswith(IGNORES_PENDING)]
    assert pending or not IGNORES_PENDING, "the pending exception lists folders without files: remove it"
    bad = ignores_without_reason([p for p in paths if p not in pending])
    assert not bad, "ignores without a code or a reason:\n" + "\n".join(bad)


def long_functions(source: str) -> list[tuple[str, int]]:
    """(qualified name, lines) of the functions in ``source`` over ``MAX_FUNCTION_LINES``, numba kernels
    (decorated with anything named ``*jit*``) left out."""
    out: list[tuple[str, int]] = []

    def visit(node: ast.AST, prefix: str) -> None:
        for child in ast.iter_child_nodes(node):
            if isinstance(child, ast.ClassDef):
                visit(child, f"{prefix}{child.name}.")
            elif isinstance(child, ast.FunctionDef | ast.AsyncFunctionDef):
                decorators = [ast.unparse(d) for d in child.decorator_list]
                lines = (child.end_lineno or child.lineno) - child.lineno + 1
                if lines > MAX_FUNCTION_LINES and not any("jit" in d for d in decorators):
                    out.append((f"{prefix}{child.name}", lines))
                visit(child, f"{prefix}{child.name}.")

    visit(ast.parse(source), "")
    return out


def test_the_length_rule_itself() -> None:
    body = "".join(f"        x{i} = {i}\n" for i in range(MAX_FUNCTION_LINES))
    short = "".join(f"    x{i} = {i}\n" for i in range(MAX_FUNCTION_LINES - 1))
    source = f"class A:\n    def f(self) -> None:\n{body}"
    source += f"@nb.njit(cache=True)\ndef kernel() -> None:\n{body.replace('        ', '    ')}"
    source += f"def g() -> None:\n{short}"
    assert long_functions(source) == [("A.f", MAX_FUNCTION_LINES + 1)]


def test_no_function_under_service_is_over_80_lines() -> None:
    found = {(_rel(p), f): n for p in _python_files("service") for f, n in long_functions(p.read_text())}
    assert set(LONG_FUNCTIONS_PENDING) <= set(found), "a pending long function got shorter: remove it"
    too_long = {k: n for k, n in found.items() if k not in LONG_FUNCTIONS_PENDING}
    assert not too_long, f"functions over {MAX_FUNCTION_LINES} lines: {too_long}"


def test_comments_are_read_as_tokens_not_text() -> None:
    """A pragma inside a string is not a comment: only real comments count."""
    source = 's = "# noqa"  # type: ignore[assignment]  # a reason given\n'
    tokens = tokenize.generate_tokens(io.StringIO(source).readline)
    comments = [t.string for t in tokens if t.type == tokenize.COMMENT]
    assert comments == ["# type: ignore[assignment]  # a reason given"]
    assert ignore_problem(comments[0]) is None
