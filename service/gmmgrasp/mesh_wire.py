"""A wire mesh's vertices and triangles as arrays, validated from the parsed JSON in vectorised passes.

A plan may carry 60,000 mesh vertices and 20,000 triangles (2.9 MB of JSON). Validated element by
element, as a ``Vector3`` TypedDict and a ``MeshTriangle`` model each, they cost ~65 ms of
pydantic-core and came back from the vetting process as 80,000 Python objects: pickled there (~70 ms),
unpickled in the service (~80 ms) and turned into arrays once more (~37 ms). The largest mesh,
refused at its last index, took 740 ms over HTTP at load 8 (issue 13).

``MeshVertices`` and ``MeshFaces`` hold read-only ``(N, 3)`` float64 and ``(F, 3)`` int64 arrays.
``MeshList`` (an ``Annotated`` marker) validates the parsed JSON list in blocks of ``BLOCK`` items:
Python's C-level ``map``/``set`` and one ``np.fromiter`` per block prove a block valid (exact dicts,
exact ``int``/``float`` values, finite and within the bounds). A block not proven valid is validated
by pydantic's own schema of the list (the item models, unchanged), so what is valid, every issue, its
location, message and count are pydantic's; only the blocks that need it pay its per-element cost.
The JSON schema and the serialised form are the list's (``openapi.yaml`` is unchanged).
"""

from __future__ import annotations

import contextlib
import functools
import operator
from collections.abc import Callable, Iterable, Iterator
from contextvars import ContextVar
from itertools import chain
from typing import Annotated, Any, NamedTuple

import numpy as np
import pydantic_core
from pydantic import ConfigDict, Field, GetCoreSchemaHandler, TypeAdapter, ValidationError
from pydantic_core import InitErrorDetails, PydanticCustomError, core_schema

#: Items proven valid per vectorised pass; a block that is not goes to pydantic whole (~1 ms).
BLOCK = 1024
#: Issues of the refused blocks re-located one by one (``errors()``: ~5 us each) when there are at most
#: this many; more (a flood of bad items), and pydantic validates the whole list (native locations).
MAX_RELOCATED = 80
#: A coordinate's bound, as ``schemas.Coordinate`` states it.
COORDINATE_BOUND = 1e6
_INT64_MAX = np.iinfo(np.int64).max
_MISSING = object()
_EXACT_FLOAT = 2.0**53  # every integer below it is a float64


class FloodCount:
    """What ``counting_floods`` counts: ``unlisted``, the issues of mesh items counted but not listed;
    ``listed``, the issues the mesh lists validated so far raised (listed)."""

    __slots__ = ("listed", "unlisted")

    def __init__(self) -> None:
        self.unlisted = 0
        self.listed = 0


#: Within ``counting_floods()``: its ``FloodCount``, else None.
_FLOOD: ContextVar[FloodCount | None] = ContextVar("gmmgrasp_mesh_flood", default=None)


@contextlib.contextmanager
def counting_floods() -> Iterator[FloodCount]:
    """Within it, a mesh list with more than ``MAX_RELOCATED`` issues lists only its first ones: the
    items after them are counted by ``count_vertex_issues`` / ``count_triangle_issues`` (as pydantic
    counts) instead of validated, and the count lands in the yielded ``FloodCount.unlisted``;
    ``wire.decode_request`` adds it to the issue total: pydantic spent ~1.6 us on each issue it made
    (60,000 empty vertices, 180,000 issues: 290 ms). Once the mesh lists validated so far have raised
    ``MAX_RELOCATED`` issues, a later list (validated later, so its issues come after those) is counted
    whole and raises one ``mesh_flood`` issue standing for all of them (256 meshes of 200 empty
    vertices: 250 ms validated, ~20 ms counted). Outside it, pydantic validates such a list whole, as
    the item models would."""
    flood = FloodCount()
    token = _FLOOD.set(flood)
    try:
        yield flood
    finally:
        _FLOOD.reset(token)


_XYZ = operator.itemgetter("x", "y", "z")
_COORDINATES = tuple(operator.itemgetter(k) for k in "xyz")
_INDICES = operator.itemgetter("vertex_indices")
_NUMBERS = frozenset({float, int})
_INTS = frozenset({int})


class _MeshArray:
    """A read-only array of a wire mesh; equal to another of the same kind with the same values."""

    __slots__ = ("array",)

    def __init__(self, array: np.ndarray) -> None:
        array.flags.writeable = False
        self.array = array

    def __len__(self) -> int:
        return int(self.array.shape[0])

    def __eq__(self, other: object) -> bool:
        if type(other) is not type(self) or not isinstance(other, _MeshArray):
            return NotImplemented
        return bool(np.array_equal(self.array, other.array))

    __hash__ = None  # type: ignore[assignment]  # mutable-equal semantics, like a list

    def __repr__(self) -> str:
        return f"{type(self).__name__}({len(self)} rows)"

    def __getstate__(self) -> np.ndarray:
        return self.array

    def __setstate__(self, array: np.ndarray) -> None:
        array.flags.writeable = False
        self.array = array


class MeshVertices(_MeshArray):
    """A mesh's vertices: ``array`` ``(N, 3)`` float64 (x, y, z), in [m] in the obstacle frame."""

    def __init__(self, array: np.ndarray) -> None:
        # a copy: the caller's array stays writable
        super().__init__(np.array(array, dtype=np.float64).reshape(-1, 3))

    def to_wire(self) -> list[dict[str, float]]:
        return [{"x": x, "y": y, "z": z} for x, y, z in self.array.tolist()]


class MeshFaces(_MeshArray):
    """A mesh's triangles: ``array`` ``(F, 3)`` int64 vertex indices.

    An index the schema accepts but int64 cannot hold (>= 2^63; never below a vertex count) is held
    as int64's largest value, and its triangle's exact indices in ``exact`` (triangle -> indices), so an
    error can name it and the wire form keeps it."""

    __slots__ = ("exact",)

    def __init__(self, array: np.ndarray, exact: dict[int, list[int]] | None = None) -> None:
        super().__init__(np.array(array, dtype=np.int64).reshape(-1, 3))  # a copy, as above
        self.exact = exact or {}

    def indices(self, j: int) -> list[int]:
        """Triangle ``j``'s vertex indices, exactly as sent."""
        return self.exact.get(j) or [int(i) for i in self.array[j]]

    def to_wire(self) -> list[dict[str, list[int]]]:
        rows = self.array.tolist()
        for j, exact in self.exact.items():
            rows[j] = exact
        return [{"vertex_indices": row} for row in rows]

    def __getstate__(self) -> tuple[np.ndarray, dict[int, list[int]]]:  # type: ignore[override]  # and ``exact``
        return self.array, self.exact

    def __setstate__(self, state: tuple[np.ndarray, dict[int, list[int]]]) -> None:  # type: ignore[override]  # and ``exact``
        super().__setstate__(state[0])
        self.exact = state[1]


def _vertices_block(items: list[Any]) -> np.ndarray | None:
    """The ``(n, 3)`` array of ``items`` if every item is surely a valid ``Vector3``, else ``None``
    (not proven: pydantic decides). NaN fails the bound's comparison, so it is refused too."""
    if set(map(type, items)) != {dict} or set(map(len, items)) != {3}:
        return None
    array = np.empty((len(items), 3))
    for k, get in enumerate(_COORDINATES):  # one column at a time: no tuple per vertex
        try:
            column = list(map(get, items))
        except KeyError:  # three keys, not x, y and z
            return None
        if not set(map(type, column)) <= _NUMBERS:
            return None
        try:
            array[:, k] = np.fromiter(column, np.float64, len(column))
        except OverflowError:  # an int beyond float64
            return None
    if not (np.abs(array) <= COORDINATE_BOUND).all():
        return None
    return array


def _faces_block(items: list[Any]) -> np.ndarray | None:
    """The ``(n, 3)`` array of ``items`` if every item is surely a valid ``MeshTriangle`` (indices JSON
    integers, or numbers without a fraction below 2^53), else ``None`` (pydantic decides: indices past
    int64, bad ones)."""
    if set(map(type, items)) != {dict} or set(map(len, items)) != {1}:
        return None
    try:
        rows = list(map(_INDICES, items))
    except KeyError:
        return None
    if set(map(type, rows)) != {list} or set(map(len, rows)) != {3}:
        return None
    flat = list(chain.from_iterable(rows))
    types = set(map(type, flat))
    if types <= _INTS:
        try:
            array = np.fromiter(flat, np.int64, len(flat))
        except OverflowError:  # >= 2^63 or < -2^63
            return None
    elif types <= _NUMBERS:  # 3.0 is the integer 3 (schemas.INTEGRAL); exact below 2^53
        try:
            values = np.fromiter(flat, np.float64, len(flat))
        except OverflowError:
            return None
        if not ((values < _EXACT_FLOAT) & (values == np.floor(values))).all():  # NaN, inf: False
            return None
        array = values.astype(np.int64)
    else:
        return None
    if not (array >= 0).all():
        return None
    return array.reshape(-1, 3)


def _bad_coordinates(column: list[Any]) -> int:
    """Present values of ``column`` (``_MISSING`` aside) that are not a valid coordinate."""
    numbers = [x for x in column if type(x) is float or type(x) is int]
    present = len(column) - column.count(_MISSING)
    in_bounds = sum(1 for x in numbers if -COORDINATE_BOUND <= x <= COORDINATE_BOUND)  # NaN: False
    return present - in_bounds


def count_vertex_issues(items: list[Any]) -> int:
    """The issues pydantic gives ``items`` as ``Vector3`` values: one per item that is not a dict, per
    missing, invalid or extra key; vectorised by column (60,000 items: ~20 ms)."""
    dicts = [v for v in items if type(v) is dict]
    issues = len(items) - len(dicts)
    present = 0
    for k in "xyz":
        column = [v.get(k, _MISSING) for v in dicts]
        missing = column.count(_MISSING)
        issues += missing + _bad_coordinates(column)
        present += len(column) - missing
    return issues + sum(map(len, dicts)) - present  # extra keys


def _valid_index(i: Any) -> bool:
    t = type(i)
    return (t is int and i >= 0) or (t is float and i.is_integer() and i >= 0)


def count_triangle_issues(items: list[Any], adapter: TypeAdapter[list[Any]]) -> int:
    """The issues pydantic gives ``items`` as ``MeshTriangle`` values: a dict of three indices by its
    bad indices and extra keys; the other items by ``adapter`` (pydantic), in one call (a list's issues
    are its items' issues; one call per item cost ~5 us each: 20,000 triangles of two indices, 100 ms)."""
    issues = 0
    others = []
    for t in items:
        indices = t.get("vertex_indices", _MISSING) if type(t) is dict else None
        if indices is _MISSING:
            issues += len(t) + 1  # missing, and every key it has is extra
        elif type(indices) is list and len(indices) == 3:
            issues += len(t) - 1 + sum(1 for i in indices if not _valid_index(i))
        else:
            others.append(t)
    if others:
        try:
            adapter.validate_python(others)
        except ValidationError as exc:
            issues += exc.error_count()
    return issues


def _vertices_of(valid: list[Any]) -> np.ndarray:
    """The array of items pydantic validated (``Vector3`` dicts)."""
    return np.array([_XYZ(v) for v in valid], dtype=np.float64).reshape(-1, 3)


def _faces_of(valid: list[Any], offset: int, exact: dict[int, list[int]]) -> np.ndarray:
    """The array of items pydantic validated (``MeshTriangle`` models); indices past int64 clipped to its
    largest value, their triangles' indices kept in ``exact`` (by position ``offset + j``)."""
    rows = []
    for j, t in enumerate(valid):
        indices = [int(i) for i in t.vertex_indices]
        if max(indices) > _INT64_MAX:
            exact[offset + j] = indices
            indices = [min(i, _INT64_MAX) for i in indices]
        rows.append(indices)
    return np.array(rows, dtype=np.int64).reshape(-1, 3)


def _first_errors(exc: ValidationError, limit: int) -> list[Any]:
    """The first ``limit`` issues of ``exc`` (``loc``, ``msg``, ``type``, ``input``): ``errors()`` builds
    a dict per issue (~5 us), so for many the Rust-side JSON is cut after the first ones instead."""
    if exc.error_count() <= limit:
        return exc.errors(include_url=False, include_context=False)
    text = exc.json(include_url=False, include_context=False)
    size = 16_384
    while True:
        items = pydantic_core.from_json(text[:size], allow_partial=True)
        complete = items if size >= len(text) else items[:-1]  # the last one may be cut short
        if len(complete) >= limit or size >= len(text):
            return list(complete[:limit])
        size *= 4


def _relocated(errors: Iterable[tuple[int, ValidationError]], limit: int) -> tuple[ValidationError, int]:
    """One ``ValidationError`` of the blocks' first ``limit`` issues, each located in the whole list
    (block start + its own index; pydantic-core prepends the field's location when a validator raises
    it), and how many issues it leaves out."""
    details: list[InitErrorDetails] = []
    left_out = 0
    for start, exc in errors:
        room = limit - len(details)
        left_out += max(0, exc.error_count() - room)
        for e in _first_errors(exc, room) if room > 0 else []:
            index, *rest = e["loc"]
            details.append(
                InitErrorDetails(
                    type=PydanticCustomError(e["type"], e["msg"]),  # no context: the text as it is
                    loc=(start + int(index), *rest),
                    input=e["input"],
                )
            )
    return ValidationError.from_exception_data("mesh", details), left_out


class Draft(NamedTuple):
    """One mesh list read by ``mesh_json.split`` (defined here: a vetting process, which never loads
    numba, unpickles it): ``kind`` "vertices" or "triangles", ``rows`` its ``(n, 3)``
    array (the rows of blocks not proven are garbage), ``unproven`` the ``(block, start byte, end byte)``
    of the blocks left to the exact path, ``counted`` the issues of blocks only counted (block ->
    issues: a flood's, past the ones ``mesh_wire`` lists)."""

    kind: str
    rows: np.ndarray
    unproven: list[tuple[int, int, int]]
    counted: dict[int, int]


class Split(NamedTuple):
    """``skeleton``: the body with each draft's array replaced by the JSON string ``marker + str(k)``;
    ``members``: the body's ``:`` bytes when the split travels without the body (``lean``), else -1."""

    skeleton: bytes
    marker: str
    drafts: list[Draft]
    members: int = -1

    def lean(self, raw: bytes) -> tuple[bytes, Split]:
        """What ``wire.decode_split`` needs of ``raw`` (its unproven blocks' bytes, one after the other,
        and its ``:`` count), and the split with its blocks' spans in those bytes: a vetting process
        gets these instead of the whole body (256 meshes of 234 vertices: 4.9 MB -> a few kB)."""
        pieces: list[bytes] = []
        at = 0
        drafts = []
        for draft in self.drafts:
            spans = []
            for block, start, end in draft.unproven:
                pieces.append(raw[start:end])
                spans.append((block, at, at + end - start))
                at += end - start
            drafts.append(draft._replace(unproven=spans))
        return b"".join(pieces), self._replace(drafts=drafts, members=raw.count(b":"))


class NotParsed(Exception):  # noqa: N818  # not an error of the request: a draft that cannot stand in
    """A ``MeshDraft``'s counted block was needed as items (its issues listed, or the whole list
    validated): ``wire.decode_split`` declines the draft and the body is decoded as usual. Not a
    ``ValueError``: pydantic lets it through instead of making it an issue."""


class MeshDraft:
    """A mesh list read from a body's bytes (``mesh_json``), standing in for the parsed JSON list:
    ``rows`` ``(n, 3)`` holds the blocks proven valid there; ``unproven`` the parsed items of the others,
    by block number, which ``MeshList`` validates as it would the list's (same issues, same places);
    ``counted`` the issues of blocks never parsed (a flood's, counted from the bytes), by block number,
    past the issues ``MeshList`` lists. ``kind``: ``MeshVertices`` or ``MeshFaces``, the lists it may
    stand for."""

    __slots__ = ("counted", "kind", "rows", "unproven")

    def __init__(
        self,
        kind: type[_MeshArray],
        rows: np.ndarray,
        unproven: dict[int, list[Any]],
        counted: dict[int, int] | None = None,
    ) -> None:
        self.kind = kind
        self.rows = rows
        self.unproven = unproven
        self.counted = counted or {}

    def __len__(self) -> int:
        return int(self.rows.shape[0])

    def parts(self) -> Iterator[tuple[int, np.ndarray | None, list[Any]]]:
        """(start, rows or ``None``, items) per block: a proven block's rows, an unproven one's items;
        raises ``NotParsed`` at a counted block (``rest_issues`` counts those)."""
        for start in range(0, len(self), BLOCK):
            block = start // BLOCK
            if block in self.counted:
                raise NotParsed(f"block {block} was counted, not parsed")
            items = self.unproven.get(block)
            if items is None:
                yield start, self.rows[start : start + BLOCK], []
            else:
                yield start, None, items

    def rest_issues(self, rest: int, count: Callable[[list[Any]], int]) -> int:
        """The issues of the blocks from item ``rest`` on: the counted ones' and ``count`` of each
        unproven one's items (proven blocks have none)."""
        issues = 0
        for start in range(rest - rest % BLOCK, len(self), BLOCK):
            block = start // BLOCK
            if block in self.counted:
                issues += self.counted[block]
            elif block in self.unproven:
                issues += count(self.unproven[block][max(0, rest - start) :])
        return issues

    def items(self) -> list[Any]:
        """The list it stands for, as parsed JSON (the proven rows as the items they were: valid)."""
        out: list[Any] = []
        for _start, proven, items in self.parts():
            if proven is None:
                out += items
            elif self.kind is MeshFaces:
                out += [{"vertex_indices": row} for row in proven.tolist()]
            else:
                out += [{"x": x, "y": y, "z": z} for x, y, z in proven.tolist()]
        return out


class MeshList:
    """``Annotated`` marker of a mesh list field: ``Annotated[MeshVertices, MeshList(list[Vector3], ...)]``.

    ``item_list`` (at least ``min_length`` items) is the list type whose schema states the JSON form
    (``openapi.yaml``) and validates what the vectorised pass cannot prove (``TypeAdapter``, strict);
    ``block`` proves a block of items valid and returns its rows; ``make`` builds the array type."""

    def __init__(
        self,
        item_list: Any,
        min_length: int,
        make: Callable[..., _MeshArray],
        block: Callable[[list[Any]], np.ndarray | None],
        kind: str,
    ) -> None:
        self.min_length = min_length
        self.item_list: Any = Annotated[item_list, Field(min_length=min_length)]
        self.block_list: Any = item_list  # a block may be shorter than min_length
        self.make = make
        self.block = block
        self.kind = kind
        self._adapters: dict[str, TypeAdapter[list[Any]]] = {}

    def adapter(self, kind: str = "whole") -> TypeAdapter[list[Any]]:
        """pydantic's validator of the whole list (``whole``, its length bound included) or of a block."""
        if kind not in self._adapters:
            listed = self.item_list if kind == "whole" else self.block_list
            self._adapters[kind] = TypeAdapter(listed, config=ConfigDict(strict=True))
        return self._adapters[kind]

    def __get_pydantic_core_schema__(
        self, source: Any, handler: GetCoreSchemaHandler
    ) -> core_schema.CoreSchema:
        listed = handler.generate_schema(self.item_list)
        return core_schema.no_info_plain_validator_function(
            self.validate,
            json_schema_input_schema=listed,
            # no return_schema: a triangle serialises as the dict a MeshTriangle dumps to, not a model
            serialization=core_schema.plain_serializer_function_ser_schema(operator.methodcaller("to_wire")),
            metadata={"pydantic_js_functions": [lambda _schema, handler: handler(listed)]},
        )

    def validate(self, value: Any) -> _MeshArray:
        """``value`` (parsed JSON, or a ``MeshVertices``/``MeshFaces`` already made) as the array type."""
        if isinstance(value, _MeshArray):
            if not isinstance(value, self.make):  # type: ignore[arg-type]  # make is the class
                raise PydanticCustomError("mesh_type", f"Input should be {self.kind}")
            return value
        if type(value) is MeshDraft:
            if value.kind != self.make:
                raise PydanticCustomError("mesh_type", f"Input should be {self.kind}")
            self._count_past_listed(value)
            return self._validated(value.parts(), value)
        if type(value) is list and len(value) >= self.min_length:
            self._count_past_listed(value)
        if type(value) is not list or len(value) < self.min_length:
            valid = self.adapter().validate_python(value)  # pydantic's own issues (list_type, too_short)
            exact: dict[int, list[int]] = {}
            return self._made(self._rows(valid, 0, exact), exact)  # (a list subclass pydantic takes)
        parts = ((start, None, value[start : start + BLOCK]) for start in range(0, len(value), BLOCK))
        return self._validated(parts, value)

    def _validated(
        self, parts: Iterable[tuple[int, np.ndarray | None, list[Any]]], value: list[Any] | MeshDraft
    ) -> _MeshArray:
        """The array of ``value``'s blocks (start, rows already proven or ``None``, items), or raise its
        issues: a block not proven is proven here, else validated by pydantic."""
        blocks: list[np.ndarray] = []
        refused: list[tuple[int, ValidationError]] = []
        exact: dict[int, list[int]] = {}
        issues = 0
        for start, proven, items in parts:
            rows = proven if proven is not None else self.block(items)
            if rows is not None:
                blocks.append(rows)
                continue
            try:
                valid = self.adapter("block").validate_python(items)
            except ValidationError as exc:
                refused.append((start, exc))
                issues += exc.error_count()
                if issues > MAX_RELOCATED:
                    self._flood(value, start + BLOCK)
                    break
                continue
            blocks.append(self._rows(valid, start, exact))
        if refused:
            error, left_out = _relocated(refused, MAX_RELOCATED)
            flood = _FLOOD.get()
            if flood is not None:  # (outside counting_floods, pydantic raised above if any were left out)
                flood.unlisted += left_out
                flood.listed += error.error_count()
            raise error
        return self._made(np.concatenate(blocks) if blocks else np.empty((0, 3)), exact)

    def _counter(self) -> Callable[[list[Any]], int]:
        """Items' issues as pydantic counts them (``count_vertex_issues`` / ``count_triangle_issues``)."""
        if self.make is MeshFaces:
            return functools.partial(count_triangle_issues, adapter=self.adapter("block"))
        return count_vertex_issues

    def _flood(self, value: list[Any] | MeshDraft, rest: int) -> None:
        """Over ``MAX_RELOCATED`` issues up to item ``rest``: within ``counting_floods`` the items from
        ``rest`` on are counted, not validated (the caller raises the issues so far; a draft's proven
        blocks have none); else pydantic raises every issue of the list."""
        flood = _FLOOD.get()
        if flood is None:
            whole = value.items() if type(value) is MeshDraft else value
            self.adapter().validate_python(whole)  # raises every issue, natively located
            return
        count = self._counter()
        rests = value.rest_issues(rest, count) if isinstance(value, MeshDraft) else count(value[rest:])
        flood.unlisted += rests

    def _count_past_listed(self, value: list[Any] | MeshDraft) -> None:
        """Within ``counting_floods``, once ``MAX_RELOCATED`` issues are listed: ``value``'s issues counted
        (none: it is validated as usual), and raised as one ``mesh_flood`` issue, the others added to
        ``unlisted`` (none of them is among the first ``MAX_RELOCATED`` of the request: they come after)."""
        flood = _FLOOD.get()
        if flood is None or flood.listed < MAX_RELOCATED:
            return
        count = self._counter()
        issues = value.rest_issues(0, count) if isinstance(value, MeshDraft) else count(value)
        if issues:
            flood.unlisted += issues - 1
            raise PydanticCustomError(
                "mesh_flood",
                "{issues} issues in these {kind}, past the ones listed before them",
                {"issues": issues, "kind": self.kind},
            )

    def _made(self, array: np.ndarray, exact: dict[int, list[int]]) -> _MeshArray:
        return self.make(array, exact) if exact else self.make(array)

    def _rows(self, valid: list[Any], start: int, exact: dict[int, list[int]]) -> np.ndarray:
        if self.make is MeshFaces:
            return _faces_of(valid, start, exact)
        return _vertices_of(valid)


#: The markers of ``schemas.MeshObstacle``'s fields (``schemas`` passes its item types).
def vertices_list(item_list: Any, min_length: int) -> MeshList:
    return MeshList(item_list, min_length, MeshVertices, _vertices_block, "mesh vertices")


def faces_list(item_list: Any, min_length: int) -> MeshList:
    return MeshList(item_list, min_length, MeshFaces, _faces_block, "mesh triangles")
