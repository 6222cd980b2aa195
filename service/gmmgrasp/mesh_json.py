"""A large mesh's ``vertices`` and ``triangles`` read straight from the body's bytes into arrays.

The largest mesh a plan may carry (60,000 vertices, 20,000 triangles, 2.9 MB of JSON) cost ~36 ms of
``pydantic_core.from_json`` (80,000 dicts, 240,000 numbers) and ~24 ms more to validate those objects
(``mesh_wire``'s vectorised blocks), in a vetting process, then the pipe back: 110-133 ms to refuse it
at its last index (issue 13). ``split`` instead finds each ``"vertices": [`` / ``"triangles": [`` of the
body and parses the array in one compiled pass (no GIL held), element by element, into float64 /
int64 rows, in ``mesh_wire.BLOCK`` blocks:

- an element is *proven* only in the one form a valid item has, written plainly: ``{"x": n, "y": n,
  "z": n}`` (the three keys once each, any order) with finite numbers within ``mesh_wire``'s bound,
  or ``{"vertex_indices": [i, j, k]}`` with non-negative integer literals; a number's float64 is the
  correctly rounded one (Clinger's exact path, else Eisel-Lemire, else not proven), as the JSON parser
  gives it;
- any other element (a string, ``3.0`` as an index, ``"\\u0078"`` for ``x``, a nested value, more than
  19 digits, ...) is skipped as a JSON value and its block is left *unproven*: its bytes are parsed and
  validated later as the exact path would (``mesh_wire.MeshDraft``), so what is valid, every issue,
  its location, message and count stay pydantic's.

The body with each such array replaced by a unique placeholder (the *skeleton*, a few hundred bytes) is
then parsed as usual, and the placeholders are swapped for the arrays where they land (``wire``). A
replaced span is a valid JSON value whenever its blocks parse, so the skeleton is valid JSON exactly
when the body is; whatever the fast pass cannot account for (a placeholder not found where a mesh list
belongs, a block that does not parse, too many unproven blocks) falls back to the exact path on the
whole body.
"""

from __future__ import annotations

import math
import os
from typing import NamedTuple

import numpy as np
from numba import njit

from gmmgrasp.mesh_wire import BLOCK, COORDINATE_BOUND

_jit = njit(cache=True, nogil=True, error_model="numpy")

#: Arrays of fewer elements are left to the exact path (a small list costs little there).
MIN_ELEMENTS = BLOCK
#: Candidate keys looked at per body (outside the arrays read); past that the body takes the exact path
#: (a valid request has two per mesh, and a handful of meshes is what the fast pass is for).
MAX_CANDIDATES = 64

# kernel statuses
_OK = 0  # parsed to its closing "]" (some blocks may be unproven)
_TOO_LONG = 1  # more elements than the output holds (the exact path gives the 413)
_TOO_MANY_BAD = 2  # more unproven blocks than allowed: left to the exact path
_MALFORMED = 3  # not an array the skip could follow (the exact path says what is wrong)


def _powers_of_ten() -> np.ndarray:
    """``(696, 2)`` uint64: for 10^q, q in [-348, 347], the high and low words of its 128-bit mantissa,
    rounded down (10^q ~ mantissa * 2^(floor(q log2 10) - 127))."""
    rows = []
    for q in range(_Q_MIN, _Q_MAX + 1):
        e2 = (217706 * q) >> 16  # floor(q * log2(10)), exact over this range
        if q >= 0:
            shift = 127 - e2
            m = 10**q << shift if shift >= 0 else 10**q >> -shift
        else:
            m = (1 << (127 - e2)) // 10**-q
        assert (1 << 127) <= m < (1 << 128), q
        rows.append((m >> 64, m & ((1 << 64) - 1)))
    return np.array(rows, dtype=np.uint64)


_Q_MIN, _Q_MAX = -348, 347
POWERS = _powers_of_ten()
_EXACT_POWERS = np.array([10.0**k for k in range(23)])  # exact in float64 up to 10^22
_POWERS_OF_FIVE = np.array([5**k for k in range(28)], dtype=np.uint64)  # 5^27 < 2^64

_U32 = np.uint64(0xFFFFFFFF)
_S32 = np.uint64(32)
_LOW9 = np.uint64(0x1FF)
_ONE = np.uint64(1)
_ZERO = np.uint64(0)
_TWO53 = np.uint64(1 << 53)
_MAX19 = np.uint64(10**19 - 1)


@_jit
def _mul64(a: np.uint64, b: np.uint64) -> tuple[np.uint64, np.uint64]:
    """The 128-bit product of two uint64 as (high, low) words."""
    a_lo = a & _U32
    a_hi = a >> _S32
    b_lo = b & _U32
    b_hi = b >> _S32
    p0 = a_lo * b_lo
    p1 = a_lo * b_hi
    p2 = a_hi * b_lo
    p3 = a_hi * b_hi
    mid = (p0 >> _S32) + (p1 & _U32) + (p2 & _U32)
    lo = (p0 & _U32) | (mid << _S32)
    hi = p3 + (p1 >> _S32) + (p2 >> _S32) + (mid >> _S32)
    return hi, lo


@_jit
def _leading_zeros(x: np.uint64) -> int:
    n = 0
    for step in (32, 16, 8, 4, 2, 1):
        if x >> np.uint64(64 - step) == _ZERO:
            n += step
            x = x << np.uint64(step)
    return n


@_jit
def _decimal_to_float(w: np.uint64, q: int, powers: np.ndarray) -> tuple[bool, float]:
    """(ok, w * 10^q correctly rounded) for w > 0; not ok when it cannot be decided here (the
    Eisel-Lemire algorithm's rare undecided cases, subnormals, overflow): the caller does not prove it.

    Clinger's exact case first (w and 10^|q| exact in float64: one rounding), then a binary fraction
    written in decimal (w * 10^q = (w / 5^-q) * 2^q when 5^-q divides w: Eisel-Lemire cannot tell such
    exact values from half-way ones), then Eisel-Lemire, as Nigel Tao describes it
    (nigeltao.github.io/blog/2020/eisel-lemire.html) with a 128-bit table."""
    if w <= _TWO53 and -22 <= q <= 22:
        if q >= 0:
            return True, float(w) * _EXACT_POWERS[q]
        return True, float(w) / _EXACT_POWERS[-q]
    if -27 <= q < 0:  # exactly a binary fraction when 5^-q divides w (float32 values widened, 0.125, ...)
        five = _POWERS_OF_FIVE[-q]
        if w % five == _ZERO:
            return True, math.ldexp(float(w // five), q)  # one rounding at most (the float of w // five)
    if q < _Q_MIN or q > _Q_MAX:
        return False, 0.0
    clz = _leading_zeros(w)
    man = w << np.uint64(clz)
    exp2 = ((217706 * q) >> 16) + 64 + 1023 - clz
    row = q - _Q_MIN
    x_hi, x_lo = _mul64(man, powers[row, 0])
    if (x_hi & _LOW9) == _LOW9 and x_lo + man < man:  # the low word may carry: a wider product
        y_hi, y_lo = _mul64(man, powers[row, 1])
        merged_hi = x_hi
        merged_lo = x_lo + y_hi
        if merged_lo < x_lo:
            merged_hi += _ONE
        if (merged_hi & _LOW9) == _LOW9 and merged_lo + _ONE == _ZERO and y_lo + man < man:
            return False, 0.0
        x_hi = merged_hi
        x_lo = merged_lo
    msb = x_hi >> np.uint64(63)
    mantissa = x_hi >> (msb + np.uint64(9))
    exp2 -= 1 - int(msb)
    if x_lo == _ZERO and (x_hi & _LOW9) == _ZERO and (mantissa & np.uint64(3)) == _ONE:
        return False, 0.0  # half-way: undecided here
    mantissa += mantissa & _ONE
    mantissa = mantissa >> _ONE
    if mantissa >> np.uint64(53) > _ZERO:
        mantissa = mantissa >> _ONE
        exp2 += 1
    if exp2 < 1 or exp2 > 0x7FE:
        return False, 0.0  # subnormal or infinite
    return True, math.ldexp(float(mantissa), exp2 - 1075)


@_jit
def _ws(buf: np.ndarray, i: int) -> int:
    n = buf.shape[0]
    while i < n and (buf[i] == 32 or buf[i] == 10 or buf[i] == 13 or buf[i] == 9):
        i += 1
    return i


@_jit
def _number(buf: np.ndarray, i: int, powers: np.ndarray) -> tuple[int, float, bool]:  # noqa: C901, PLR0915  # JSON's number grammar, in one compiled pass
    """A JSON number at ``i``: (the index after it, or -1: not one this pass proves; its float64;
    whether it is an integer literal). At most 19 significant digits."""
    n = buf.shape[0]
    neg = False
    if i < n and buf[i] == 45:  # -
        neg = True
        i += 1
    if i >= n:
        return -1, 0.0, False
    w = _ZERO
    digits = 0
    q = 0
    if buf[i] == 48:  # 0: no digit may follow
        i += 1
        if i < n and 48 <= buf[i] <= 57:
            return -1, 0.0, False
    elif 49 <= buf[i] <= 57:
        while i < n and 48 <= buf[i] <= 57:
            if digits == 19:
                return -1, 0.0, False
            w = w * np.uint64(10) + np.uint64(buf[i] - 48)
            digits += 1
            i += 1
    else:
        return -1, 0.0, False
    integer = True
    if i < n and buf[i] == 46:  # .
        integer = False
        i += 1
        start = i
        while i < n and 48 <= buf[i] <= 57:
            if w == _ZERO and buf[i] == 48:
                q -= 1  # a leading zero of the fraction: no significant digit yet
            else:
                if digits == 19:
                    return -1, 0.0, False
                w = w * np.uint64(10) + np.uint64(buf[i] - 48)
                digits += 1
                q -= 1
            i += 1
        if i == start:
            return -1, 0.0, False
    if i < n and (buf[i] == 101 or buf[i] == 69):  # e E
        integer = False
        i += 1
        sign = 1
        if i < n and (buf[i] == 43 or buf[i] == 45):
            sign = -1 if buf[i] == 45 else 1
            i += 1
        start = i
        e = 0
        while i < n and 48 <= buf[i] <= 57:
            if e < 100_000:
                e = e * 10 + int(buf[i] - 48)
            i += 1
        if i == start:
            return -1, 0.0, False
        q += sign * e
    if integer:  # an int, as float64 takes it (rounded to nearest); "-0" is the int 0: +0.0
        value = float(w)
        return i, -value if neg and w != _ZERO else value, True
    if w == _ZERO:
        return i, -0.0 if neg else 0.0, False
    ok, value = _decimal_to_float(w, q, powers)
    if not ok:
        return -1, 0.0, False
    return i, -value if neg else value, False


@_jit
def _skip_value(buf: np.ndarray, i: int) -> int:  # noqa: C901  # a state machine, kept in one loop
    """The index after the JSON value at ``i`` (strings with escapes, nested containers), or -1: the
    bytes end first. Not a validation: the value's bytes are parsed later."""
    n = buf.shape[0]
    depth = 0
    in_string = False
    escaped = False
    started = False
    while i < n:
        b = buf[i]
        if in_string:
            if escaped:
                escaped = False
            elif b == 92:
                escaped = True
            elif b == 34:
                in_string = False
                if depth == 0:
                    return i + 1
            i += 1
            continue
        if b == 34:
            in_string = True
        elif b == 91 or b == 123:
            depth += 1
        elif b == 93 or b == 125:
            if depth == 0:
                return i if started else -1
            depth -= 1
            if depth == 0:
                return i + 1
        elif b == 44:
            if depth == 0:
                return i if started else -1
        elif depth == 0 and (b == 32 or b == 10 or b == 13 or b == 9):
            if started:
                return i
            i += 1
            continue
        started = True
        i += 1
    return -1


@_jit
def _vertex(buf: np.ndarray, i: int, out: np.ndarray, k: int, powers: np.ndarray) -> int:
    """A plainly written valid vertex at ``i`` into ``out[k]``: the index after its ``}``, else -1."""
    if buf[i] != 123:
        return -1
    seen = 0
    for member in range(3):
        i = _ws(buf, i + 1)
        if i + 3 > buf.shape[0] or buf[i] != 34 or buf[i + 2] != 34:
            return -1
        axis = int(buf[i + 1]) - 120  # x y z
        if axis < 0 or axis > 2 or seen & (1 << axis):
            return -1
        seen |= 1 << axis
        i = _ws(buf, i + 3)
        if i >= buf.shape[0] or buf[i] != 58:  # :
            return -1
        i = _ws(buf, i + 1)
        i, value, _ = _number(buf, i, powers)
        if i < 0 or not (-COORDINATE_BOUND <= value <= COORDINATE_BOUND):
            return -1
        out[k, axis] = value
        i = _ws(buf, i)
        if i >= buf.shape[0]:
            return -1
        if member < 2:
            if buf[i] != 44:  # ,
                return -1
        elif buf[i] != 125:  # }
            return -1
    return i + 1


_VERTEX_INDICES = np.frombuffer(b'"vertex_indices"', dtype=np.uint8).copy()


@_jit
def _triangle(buf: np.ndarray, i: int, out: np.ndarray, k: int) -> int:  # noqa: C901  # the one form, token by token
    """A plainly written valid triangle at ``i`` into ``out[k]``: the index after its ``}``, else -1."""
    n = buf.shape[0]
    if buf[i] != 123:
        return -1
    i = _ws(buf, i + 1)
    key = _VERTEX_INDICES.shape[0]
    if i + key > n:
        return -1
    for j in range(key):
        if buf[i + j] != _VERTEX_INDICES[j]:
            return -1
    i = _ws(buf, i + key)
    if i >= n or buf[i] != 58:
        return -1
    i = _ws(buf, i + 1)
    if i >= n or buf[i] != 91:  # [
        return -1
    for c in range(3):
        i = _ws(buf, i + 1)
        if i >= n or not (48 <= buf[i] <= 57) or (buf[i] == 48 and i + 1 < n and 48 <= buf[i + 1] <= 57):
            return -1
        v = 0
        digits = 0
        while i < n and 48 <= buf[i] <= 57:
            if digits == 18:
                return -1
            v = v * 10 + int(buf[i] - 48)
            digits += 1
            i += 1
        if i < n and (buf[i] == 46 or buf[i] == 101 or buf[i] == 69):  # 3.0, 3e0: the exact path's
            return -1
        out[k, c] = v
        i = _ws(buf, i)
        if i >= n:
            return -1
        if c < 2:
            if buf[i] != 44:
                return -1
        elif buf[i] != 93:  # ]
            return -1
    i = _ws(buf, i + 1)
    if i >= n or buf[i] != 125:
        return -1
    return i + 1


@_jit
def _parse_array(
    buf: np.ndarray,
    start: int,
    faces: bool,
    out_f: np.ndarray,
    out_i: np.ndarray,
    block_ok: np.ndarray,
    block_span: np.ndarray,
    max_bad: int,
    powers: np.ndarray,
) -> tuple[int, int, int]:
    """The array whose ``[`` is at ``start``: (status, elements, the index after its ``]``).

    Vertices go to ``out_f`` (``faces`` False), triangles to ``out_i``; per block of ``BLOCK``
    elements, ``block_ok`` (1: every element proven) and ``block_span`` (its first element's start,
    its last element's end)."""
    n = buf.shape[0]
    cap = out_i.shape[0] if faces else out_f.shape[0]
    i = _ws(buf, start + 1)
    if i < n and buf[i] == 93:
        return _OK, 0, i + 1
    k = 0
    bad = 0
    while True:
        if i >= n:
            return _MALFORMED, k, i
        if k == cap:
            return _TOO_LONG, k, i
        b = k // BLOCK
        if k % BLOCK == 0:
            block_ok[b] = 1
            block_span[b, 0] = i
        j = _triangle(buf, i, out_i, k) if faces else _vertex(buf, i, out_f, k, powers)
        if j < 0:
            if block_ok[b] == 1:
                block_ok[b] = 0
                bad += 1
                if bad > max_bad:
                    return _TOO_MANY_BAD, k, i
            j = _skip_value(buf, i)
            if j < 0:
                return _MALFORMED, k, i
        block_span[b, 1] = j
        k += 1
        i = _ws(buf, j)
        if i >= n:
            return _MALFORMED, k, i
        if buf[i] == 93:
            return _OK, k, i + 1
        if buf[i] != 44:
            return _MALFORMED, k, i
        i = _ws(buf, i + 1)


class Draft(NamedTuple):
    """One mesh list read by ``split``: ``kind`` "vertices" or "triangles", ``rows`` its ``(n, 3)``
    array (unproven blocks' rows are garbage), ``unproven`` the ``(block, start byte, end byte)`` of the
    blocks left to the exact path."""

    kind: str
    rows: np.ndarray
    unproven: list[tuple[int, int, int]]


class Split(NamedTuple):
    """``skeleton``: the body with each draft's array replaced by the JSON string ``marker + str(k)``."""

    skeleton: bytes
    marker: str
    drafts: list[Draft]


_KEYS = ((b'"vertices"', "vertices"), (b'"triangles"', "triangles"))
_WS = b" \t\r\n"


def _next_list(raw: bytes, pos: int) -> tuple[int, int, str]:
    """The next ``"vertices"`` or ``"triangles"`` key from ``pos`` on: (its index, or -1: none; the
    index of the ``[`` after its ``:``, or -1: not an array; which key)."""
    best, kind, needle = -1, "", b""
    for key, name in _KEYS:
        at = raw.find(key, pos) if best < 0 else raw.find(key, pos, best)  # only before the first found
        if at >= 0:
            best, kind, needle = at, name, key
    if best < 0:
        return -1, -1, ""
    i = best + len(needle)
    n = len(raw)
    while i < n and raw[i] in _WS:
        i += 1
    if i >= n or raw[i] != 58:  # :
        return best, -1, kind
    i += 1
    while i < n and raw[i] in _WS:
        i += 1
    return best, (i if i < n and raw[i] == 91 else -1), kind  # [


def split(raw: bytes, max_vertices: int, max_triangles: int, max_unproven: int) -> Split | None:
    """The skeleton of ``raw`` and its large mesh lists read (see the module docstring); ``None``: no
    list was worth it, or the fast pass cannot account for the body: more than ``max_unproven``
    unproven blocks in all (a flood: the pass stops there), a list longer than its bound
    (``max_vertices``, ``max_triangles``: the exact path gives the 413), one it cannot follow to its
    ``]``. The GIL is released while an array is parsed."""
    buf = np.frombuffer(raw, dtype=np.uint8)
    marker = "gmmgrasp-mesh-" + os.urandom(12).hex() + "-"
    pieces: list[bytes] = []
    drafts: list[Draft] = []
    done = 0  # bytes of raw up to here are in pieces
    bad_left = max_unproven
    pos = 0
    for _ in range(MAX_CANDIDATES):
        key, at, kind = _next_list(raw, pos)
        if key < 0:
            break
        pos = key + 1
        if at < 0:
            continue  # the key of something else than an array
        faces = kind == "triangles"
        cap = max_triangles if faces else max_vertices
        out = np.empty((cap, 3), dtype=np.int64 if faces else np.float64)
        blocks = -(-cap // BLOCK)
        block_ok = np.zeros(blocks, dtype=np.uint8)
        block_span = np.zeros((blocks, 2), dtype=np.int64)
        dummy_f = np.empty((0, 3), dtype=np.float64)
        dummy_i = np.empty((0, 3), dtype=np.int64)
        status, count, end = _parse_array(
            buf, at, faces, dummy_f if faces else out, out if faces else dummy_i,
            block_ok, block_span, bad_left, POWERS,
        )  # fmt: skip
        if status != _OK:
            return None  # a flood, an over-long list or broken JSON: the exact path, at once
        if count < MIN_ELEMENTS:
            continue  # left in the skeleton: parsed as usual
        used = -(-count // BLOCK)
        unproven = [(b, int(block_span[b, 0]), int(block_span[b, 1])) for b in range(used) if not block_ok[b]]
        bad_left -= len(unproven)
        pieces += [raw[done:at], f'"{marker}{len(drafts)}"'.encode()]
        drafts.append(Draft(kind, out[:count], unproven))
        done = pos = end
    else:
        if _next_list(raw, pos)[0] >= 0:
            return None  # more than MAX_CANDIDATES keys: the exact path
    if not drafts:
        return None
    pieces.append(raw[done:])
    return Split(b"".join(pieces), marker, drafts)


def warm_up() -> None:
    """Compile (or load from numba's cache) the kernels now, not on the first request."""
    vertices = ",".join(['{"x":0.5,"y":-1,"z":0.12345678901234567}'] * MIN_ELEMENTS)
    triangles = ",".join(['{"vertex_indices":[0,1,2]}'] * MIN_ELEMENTS)
    split(f'{{"vertices":[{vertices}],"triangles":[{triangles}]}}'.encode(), MIN_ELEMENTS, MIN_ELEMENTS, 1)
