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

A flood of invalid items (every vertex ``{}``, or three strings: 180,000 issues) is counted here too,
not parsed: ``_count_vertex`` / ``_count_triangle`` give an item's issues as pydantic counts them
(``mesh_wire.count_vertex_issues``, ``count_triangle_issues``) for the forms they know (objects whose
keys and values are scalars or nested values, their text decoded as the parser decodes it (UTF-8, escapes);
scalars), from its bytes, and a block whose items all are counted is left
unparsed once the array's earlier blocks hold more than the ``mesh_wire.MAX_RELOCATED`` issues that
``MeshList`` lists: its issues only add to the count. The largest such flood was 77 ms p50, 105 ms at
worst to refuse over HTTP, in a vetting process; counted, ~15 ms in the service process (issue 13).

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

import numpy as np
from numba import njit

from gmmgrasp.mesh_wire import BLOCK, COORDINATE_BOUND, MAX_RELOCATED, Draft, Split

_jit = njit(cache=True, nogil=True, error_model="numpy")

#: Arrays of fewer elements are left in the skeleton (parsed as usual: a short list costs little there).
MIN_ELEMENTS = 16
#: Candidate keys looked at per body (outside the arrays read); past that the body takes the exact path.
#: A valid request has two per mesh: 256 obstacles and a target (256 meshes of 234 vertices, 4.9 MB,
#: were 108 ms to refuse at their last index by the exact path; read here, ~20 ms).
MAX_CANDIDATES = 2 * 257 + 64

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
    whether it is an integer literal). Past 19 significant digits the rest are dropped, and the number
    is proven only when the 19 digits and the 19 digits plus one unit in the last round to the same
    float64 (fast_float's test: the true value lies between them)."""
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
    truncated = False  # significant digits past the 19th were dropped
    if buf[i] == 48:  # 0: no digit may follow
        i += 1
        if i < n and 48 <= buf[i] <= 57:
            return -1, 0.0, False
    elif 49 <= buf[i] <= 57:
        while i < n and 48 <= buf[i] <= 57:
            if digits == 19:
                truncated = True
                q += 1  # a dropped digit before the point: one power of ten
            else:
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
            elif digits == 19:
                truncated = True  # a dropped digit after the point
            else:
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
    if integer and not truncated:  # an int, as float64 takes it (rounded to nearest); "-0" is +0.0
        value = float(w)
        return i, -value if neg and w != _ZERO else value, True
    if w == _ZERO:
        return i, -0.0 if neg else 0.0, False
    ok, value = _decimal_to_float(w, q, powers)
    if ok and truncated:
        ok, upper = _decimal_to_float(w + _ONE, q, powers)
        ok = ok and upper == value
    if not ok:
        return -1, 0.0, False
    return i, -value if neg else value, integer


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


# ---------------------------------------------------------------- counting a flood's issues

#: Distinct keys other than the model's that an item may have and still be counted (pairwise compared).
_MAX_EXTRA_KEYS = 8
# what ``_scalar`` found
_NOT_PLAIN = -1  # not a scalar in the plain form counted here (the caller does not count the item)
_A_NUMBER = 0
_OTHER = 1  # a string, a literal, a nested value: never a valid number
#: The longest key (decoded) that ``_key`` records and compares.
_KEY_BYTES = 64
_EXACT_INDEX = 2.0**53  # whole floats below it are exact (``mesh_wire._EXACT_FLOAT``)


#: A JSON escape's character after the backslash -> the byte it stands for (``u``: four hex digits).
_ESCAPES = np.full(128, -1, dtype=np.int64)
for _c, _b in zip(b'"\\/bfnrt', b'"\\/\b\f\n\r\t', strict=True):
    _ESCAPES[_c] = _b


@_jit
def _hex4(buf: np.ndarray, i: int) -> int:
    """The value of four hex digits at ``i``, or -1."""
    if i + 4 > buf.shape[0]:
        return -1
    v = 0
    for j in range(4):
        b = int(buf[i + j])
        if 48 <= b <= 57:
            d = b - 48
        elif 97 <= b <= 102:
            d = b - 87
        elif 65 <= b <= 70:
            d = b - 55
        else:
            return -1
        v = v * 16 + d
    return v


@_jit
def _utf8_length(buf: np.ndarray, i: int) -> int:
    """The bytes of the well-formed UTF-8 sequence of a non-ASCII character at ``i``, or -1 (the
    Unicode table: no overlong form, no surrogate, nothing past U+10FFFF)."""
    n = buf.shape[0]
    b = int(buf[i])
    if 0xC2 <= b <= 0xDF:
        size, lo, hi = 2, 0x80, 0xBF
    elif 0xE0 <= b <= 0xEF:
        size = 3
        lo = 0xA0 if b == 0xE0 else 0x80
        hi = 0x9F if b == 0xED else 0xBF
    elif 0xF0 <= b <= 0xF4:
        size = 4
        lo = 0x90 if b == 0xF0 else 0x80
        hi = 0x8F if b == 0xF4 else 0xBF
    else:
        return -1
    if i + size > n or not (lo <= buf[i + 1] <= hi):
        return -1
    for j in range(2, size):
        if not (0x80 <= buf[i + j] <= 0xBF):
            return -1
    return size


@_jit
def _put_utf8(out: np.ndarray, row: int, k: int, cp: int) -> int:
    """Code point ``cp`` as UTF-8 into ``out[row, 1 + k:]`` (what fits in ``_KEY_BYTES``); the bytes now."""
    if cp < 0x80:
        units = (cp, -1, -1, -1)
    elif cp < 0x800:
        units = (0xC0 | (cp >> 6), 0x80 | (cp & 0x3F), -1, -1)
    elif cp < 0x10000:
        units = (0xE0 | (cp >> 12), 0x80 | ((cp >> 6) & 0x3F), 0x80 | (cp & 0x3F), -1)
    else:
        units = (0xF0 | (cp >> 18), 0x80 | ((cp >> 12) & 0x3F), 0x80 | ((cp >> 6) & 0x3F), 0x80 | (cp & 0x3F))
    for u in units:
        if u >= 0:
            if k < _KEY_BYTES:
                out[row, 1 + k] = u
            k += 1
    return k


@_jit
def _string(buf: np.ndarray, i: int, out: np.ndarray, row: int, decode: bool) -> int:  # noqa: C901  # JSON's string grammar, in one loop
    """The index after a JSON string at ``i`` that the parser takes (escapes, well-formed UTF-8, a
    surrogate pair written as two escapes), else -1 (a control character, a lone surrogate, a bad
    escape or byte: not counted). ``decode``: its text as UTF-8 into ``out[row, 1:]`` and its bytes'
    count into ``out[row, 0]`` (-1 past ``_KEY_BYTES``)."""
    n = buf.shape[0]
    if i >= n or buf[i] != 34:
        return -1
    i += 1
    k = 0
    while i < n:
        b = int(buf[i])
        if b == 34:
            if decode:
                out[row, 0] = k if k <= _KEY_BYTES else -1
            return i + 1
        if b < 32:
            return -1
        if b >= 128:
            size = _utf8_length(buf, i)
            if size < 0:
                return -1
            if decode:
                for j in range(size):
                    if k < _KEY_BYTES:
                        out[row, 1 + k] = buf[i + j]
                    k += 1
            i += size
            continue
        cp = b
        if b == 92:
            if i + 1 >= n or buf[i + 1] > 127:
                return -1
            cp = int(_ESCAPES[buf[i + 1]])
            if buf[i + 1] == 117:  # u
                cp = _hex4(buf, i + 2)
                i += 6
                if 0xD800 <= cp <= 0xDBFF:  # a high surrogate: its low one must follow
                    low = _hex4(buf, i + 2) if i + 1 < n and buf[i] == 92 and buf[i + 1] == 117 else -1
                    if not (0xDC00 <= low <= 0xDFFF):
                        return -1
                    cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00)
                    i += 6
                elif 0xDC00 <= cp <= 0xDFFF:
                    return -1
            else:
                i += 2
            if cp < 0:
                return -1
        else:
            i += 1
        if decode:
            k = _put_utf8(out, row, k, cp)
        else:
            k += 1
    return -1


#: The literals a scalar may be: JSON's, and the non-finite numbers the parser takes (never valid here).
_LITERALS = tuple(
    np.frombuffer(w, dtype=np.uint8).copy() for w in (b"true", b"false", b"null", b"NaN", b"Infinity")
)


@_jit
def _literal(buf: np.ndarray, i: int, word: np.ndarray) -> int:
    if i + word.shape[0] > buf.shape[0]:
        return -1
    for j in range(word.shape[0]):
        if buf[i + j] != word[j]:
            return -1
    return i + int(word.shape[0])


@_jit
def _leaf(buf: np.ndarray, i: int, powers: np.ndarray, keys: np.ndarray) -> tuple[int, int, float, bool]:
    """A scalar at ``i`` in a form ``_number`` proves, a string ``_string`` takes or a literal: (the
    index after it, what it is, a number's float64, whether an integer literal); (-1, ``_NOT_PLAIN``,
    ...) for anything else (a lone surrogate, a number not proven, ...). ``keys``: ``_key``'s scratch."""
    b = buf[i]
    if b == 34:
        end = _string(buf, i, keys, 0, False)
        return end, (_OTHER if end >= 0 else _NOT_PLAIN), 0.0, False
    if b == 116 or b == 102 or b == 110 or b == 78 or b == 73:  # t f n N I
        end = _literal(buf, i, _LITERALS[(116, 102, 110, 78, 73).index(b)])
        return end, (_OTHER if end >= 0 else _NOT_PLAIN), 0.0, False
    if b == 45 and i + 1 < buf.shape[0] and buf[i + 1] == 73:  # -Infinity
        end = _literal(buf, i + 1, _LITERALS[4])
        return end, (_OTHER if end >= 0 else _NOT_PLAIN), 0.0, False
    end, value, integer = _number(buf, i, powers)
    return end, (_A_NUMBER if end >= 0 else _NOT_PLAIN), value, integer


#: Containers open at once that ``_nested`` follows (one bit each of its stack).
_MAX_NESTING = 62


@_jit
def _member(buf: np.ndarray, i: int, keys: np.ndarray) -> int:
    """A key ``_string`` takes at ``i`` and its ``:``: the index of the member's value, or -1."""
    end = _string(buf, i, keys, 0, False)
    if end < 0:
        return -1
    end = _ws(buf, end)
    if end >= buf.shape[0] or buf[end] != 58:
        return -1
    return _ws(buf, end + 1)


@_jit
def _nested(buf: np.ndarray, i: int, powers: np.ndarray, keys: np.ndarray) -> int:  # noqa: C901  # JSON's containers, one loop
    """The index after the array or object at ``i``, or -1: not one of ``_string`` keys and ``_leaf`` scalars
    nested at most ``_MAX_NESTING`` deep (validated as the parser would, not read: a value that is
    never valid where it stands, whatever it holds)."""
    n = buf.shape[0]
    stack = 0  # a bit per open container: 1 an object, 0 an array
    depth = 0
    at_value = True
    while True:
        if at_value:
            if i >= n:
                return -1
            b = buf[i]
            if b == 91 or b == 123:
                if depth == _MAX_NESTING:
                    return -1
                obj = b == 123
                stack = (stack << 1) | (1 if obj else 0)
                depth += 1
                i = _ws(buf, i + 1)
                if i < n and buf[i] == (125 if obj else 93):
                    at_value = False  # empty: at its end
                elif obj:
                    i = _member(buf, i, keys)
                    if i < 0:
                        return -1
                continue
            end, kind, _, _ = _leaf(buf, i, powers, keys)
            if kind == _NOT_PLAIN:
                return -1
            if depth == 0:
                return end
            i = _ws(buf, end)
            at_value = False
            continue
        if i >= n:
            return -1
        obj = (stack & 1) == 1
        if buf[i] == (125 if obj else 93):
            depth -= 1
            stack >>= 1
            if depth == 0:
                return i + 1
            i = _ws(buf, i + 1)
        elif buf[i] == 44:
            i = _ws(buf, i + 1)
            if obj:
                i = _member(buf, i, keys)
                if i < 0:
                    return -1
            at_value = True
        else:
            return -1


@_jit
def _scalar(buf: np.ndarray, i: int, powers: np.ndarray, keys: np.ndarray) -> tuple[int, int, float, bool]:
    """``_leaf``'s answer, or for an array or object (``_nested``) ``_OTHER``: never a valid number."""
    if buf[i] == 91 or buf[i] == 123:
        end = _nested(buf, i, powers, keys)
        return end, (_OTHER if end >= 0 else _NOT_PLAIN), 0.0, False
    return _leaf(buf, i, powers, keys)


@_jit
def _after_value(buf: np.ndarray, i: int) -> int:
    """After an object member's value: the index of the next key (after ``,``), -2 after the closing
    ``}``-1 for anything else."""
    i = _ws(buf, i)
    if i >= buf.shape[0]:
        return -1
    if buf[i] == 125:
        return -2
    if buf[i] != 44:
        return -1
    return _ws(buf, i + 1)


@_jit
def _new_extra(keys: np.ndarray, count: int) -> bool:
    """Whether the key in ``keys``' last row differs from its first ``count`` rows (``_string``'s)."""
    last = keys.shape[0] - 1
    n = keys[last, 0]
    for e in range(count):
        if keys[e, 0] == n:
            same = True
            for j in range(1, n + 1):
                if keys[e, j] != keys[last, j]:
                    same = False
                    break
            if same:
                return False
    return True


_EXTRA = 3  # ``_key``'s slot for a key the model does not have
_INDICES_KEY = _VERTEX_INDICES[1:-1].copy()  # vertex_indices, without its quotes


@_jit
def _key(buf: np.ndarray, i: int, faces: bool, keys: np.ndarray, n_extra: int) -> tuple[int, int, int]:
    """An object key at ``i`` and its ``:``: (the index of its value, or -1: not counted; the key's
    slot; extra keys now). The slot: 0-2 for a vertex's ``x`` / ``y`` / ``z``, 0 for a triangle's
    ``vertex_indices``, ``_EXTRA`` for another key, recorded in ``keys`` (``_MAX_EXTRA_KEYS`` rows
    of decoded keys, then one for the key read); a repeated extra key (the parser keeps one), more
    than ``_MAX_EXTRA_KEYS`` of them or one longer than ``_KEY_BYTES``: not counted. Keys compare as
    the parser decodes them (``"\u0078"`` is ``x``)."""
    last = keys.shape[0] - 1
    end = _string(buf, i, keys, last, True)
    length = keys[last, 0]
    if end < 0 or length < 0:
        return -1, -1, n_extra
    slot = _EXTRA
    if faces:
        if length == _INDICES_KEY.shape[0]:
            slot = 0
            for j in range(length):
                if keys[last, 1 + j] != _INDICES_KEY[j]:
                    slot = _EXTRA
                    break
    elif length == 1 and 120 <= keys[last, 1] <= 122:
        slot = int(keys[last, 1]) - 120
    if slot == _EXTRA:
        if n_extra == _MAX_EXTRA_KEYS or not _new_extra(keys, n_extra):
            return -1, -1, n_extra
        keys[n_extra, :] = keys[last, :]
        n_extra += 1
    j = _ws(buf, end)
    if j >= buf.shape[0] or buf[j] != 58:
        return -1, -1, n_extra
    return _ws(buf, j + 1), slot, n_extra


@_jit
def _one_issue(buf: np.ndarray, i: int, powers: np.ndarray, keys: np.ndarray) -> tuple[int, int]:
    """A value at ``i`` that is one issue wherever it stands (not the object or list expected there,
    ``_scalar``'s forms): (the index after it, 1), or (-1, 0): not counted here."""
    end, kind, _, _ = _scalar(buf, i, powers, keys)
    return (end, 1) if kind != _NOT_PLAIN else (-1, 0)


@_jit
def _count_vertex(buf: np.ndarray, i: int, powers: np.ndarray, extras: np.ndarray) -> tuple[int, int]:
    """The issues pydantic gives the item at ``i`` as a ``Vector3`` (``mesh_wire.count_vertex_issues``,
    from the bytes): (the index after it, or -1: not counted here; issues). One for an item that is not
    an object; per missing key, per value not a number within the bound, per extra key."""
    n = buf.shape[0]
    if buf[i] != 123:
        return _one_issue(buf, i, powers, extras)
    i = _ws(buf, i + 1)
    if i < n and buf[i] == 125:
        return i + 1, 3
    seen = 0
    issues = 0
    n_extra = 0
    while 0 <= i < n:
        i, slot, n_extra = _key(buf, i, False, extras, n_extra)
        if i < 0 or i >= n or (slot != _EXTRA and seen & (1 << slot)):
            return -1, 0  # (a repeated key: the parser keeps the last one; not counted here)
        end, kind, value, _ = _scalar(buf, i, powers, extras)
        if kind == _NOT_PLAIN:
            return -1, 0
        if slot == _EXTRA:
            issues += 1  # extra_forbidden, whatever the value
        else:
            seen |= 1 << slot
            if kind != _A_NUMBER or not (-COORDINATE_BOUND <= value <= COORDINATE_BOUND):
                issues += 1
        i = _after_value(buf, end)
        if i == -2:
            missing = 3 - ((seen & 1) + ((seen >> 1) & 1) + ((seen >> 2) & 1))
            return _ws(buf, end) + 1, issues + missing
    return -1, 0


@_jit
def _valid_index(kind: int, value: float, integer: bool) -> bool:
    """A triangle's index as ``mesh_wire._valid_index`` decides it (integer literals: ``_number`` gives
    their float, exact in sign; a number with a fraction or an exponent is valid when whole)."""
    if kind != _A_NUMBER or value < 0.0:
        return False
    return integer or value == math.floor(value)


@_jit
def _count_indices(buf: np.ndarray, i: int, powers: np.ndarray, extras: np.ndarray) -> tuple[int, int]:
    """The ``vertex_indices`` value at ``i``: (the index after it, or -1: not counted here; its issues
    as pydantic gives them: three items, one per bad index; fewer, one per bad index or one
    ``too_short``; more, one ``too_long``; not an array, one ``list_type``)."""
    n = buf.shape[0]
    if buf[i] != 91:
        return _one_issue(buf, i, powers, extras)
    i = _ws(buf, i + 1)
    if i < n and buf[i] == 93:
        return i + 1, 1  # too_short
    items = 0
    bad = 0
    while i < n:
        end, kind, value, integer = _scalar(buf, i, powers, extras)
        if kind == _NOT_PLAIN or (kind == _A_NUMBER and not integer and value >= _EXACT_INDEX):
            return -1, 0  # (a whole float past 2^53: left to pydantic)
        items += 1
        if not _valid_index(kind, value, integer):
            bad += 1
        i = _ws(buf, end)
        if i >= n:
            return -1, 0
        if buf[i] == 93:
            if items > 3:
                return i + 1, 1
            return i + 1, (bad if bad > 0 or items == 3 else 1)
        if buf[i] != 44:
            return -1, 0
        i = _ws(buf, i + 1)
    return -1, 0


@_jit
def _count_triangle(buf: np.ndarray, i: int, powers: np.ndarray, extras: np.ndarray) -> tuple[int, int]:
    """The issues pydantic gives the item at ``i`` as a ``MeshTriangle`` (``count_triangle_issues``, from
    the bytes): (the index after it, or -1: not counted here; issues). One for an item that is not an
    object; for an object, per extra key, and one for a missing ``vertex_indices`` or its value's
    (``_count_indices``)."""
    n = buf.shape[0]
    if buf[i] != 123:
        return _one_issue(buf, i, powers, extras)  # model_type
    i = _ws(buf, i + 1)
    if i < n and buf[i] == 125:
        return i + 1, 1
    has_indices = False
    issues = 0
    n_extra = 0
    while 0 <= i < n:
        i, slot, n_extra = _key(buf, i, True, extras, n_extra)
        if i < 0 or i >= n or (slot == 0 and has_indices):
            return -1, 0
        if slot == 0:
            has_indices = True
            end, bad = _count_indices(buf, i, powers, extras)
            issues += bad
        else:
            end, kind, _, _ = _scalar(buf, i, powers, extras)
            if kind == _NOT_PLAIN:
                return -1, 0
            issues += 1
        if end < 0:
            return -1, 0
        i = _after_value(buf, end)
        if i == -2:
            return _ws(buf, end) + 1, issues + (0 if has_indices else 1)
    return -1, 0


@_jit
def _not_proven(
    buf: np.ndarray,
    i: int,
    faces: bool,
    powers: np.ndarray,
    extras: np.ndarray,
    block_issues: np.ndarray,
    b: int,
) -> int:
    """An element at ``i`` not proven: its issues added to its block's (``block_issues[b]`` -1 once one
    is not counted); the index after it, or -1 (the bytes end first)."""
    j, c = _count_triangle(buf, i, powers, extras) if faces else _count_vertex(buf, i, powers, extras)
    if j < 0:
        block_issues[b] = -1
        return _skip_value(buf, i)
    if block_issues[b] >= 0:
        block_issues[b] += c
    return j


# block states in ``_parse_array``'s ``block_ok``
_UNPROVEN = 0  # its bytes are parsed and validated later (the exact path)
_PROVEN = 1  # every element plain and valid: its rows are read
_COUNTED = 2  # not valid, and its issues counted here (``block_issues``): never parsed, only counted


@_jit
def _close_block(
    block_ok: np.ndarray, block_issues: np.ndarray, b: int, before: int, listed: int
) -> tuple[int, bool]:
    """Block ``b`` done: a block whose items all were counted is left ``_COUNTED`` once the array's
    earlier blocks hold more than ``listed`` issues (so none of its issues is listed: ``mesh_wire``
    lists the first ones and counts the rest); (the issues now, whether it is left to be parsed)."""
    if block_ok[b] == _PROVEN:
        return before, False
    counted = block_issues[b] >= 0
    if counted and before > listed:
        block_ok[b] = _COUNTED
        return before + block_issues[b], False
    block_ok[b] = _UNPROVEN
    return before + max(block_issues[b], 0), True


@_jit
def _parse_array(
    buf: np.ndarray,
    start: int,
    faces: bool,
    out_f: np.ndarray,
    out_i: np.ndarray,
    block_ok: np.ndarray,
    block_span: np.ndarray,
    block_issues: np.ndarray,
    max_bad: int,
    listed: int,
    powers: np.ndarray,
) -> tuple[int, int, int]:
    """The array whose ``[`` is at ``start``: (status, elements, the index after its ``]``).

    Vertices go to ``out_f`` (``faces`` False), triangles to ``out_i``; per block of ``BLOCK``
    elements, ``block_ok`` (``_PROVEN``, ``_UNPROVEN`` or ``_COUNTED``: see ``_close_block``),
    ``block_issues`` (the issues of its elements not proven, -1 when one is not counted here) and
    ``block_span`` (its first element's start, its last element's end). More than ``max_bad`` blocks
    left unproven: ``_TOO_MANY_BAD``."""
    n = buf.shape[0]
    cap = out_i.shape[0] if faces else out_f.shape[0]
    extras = np.zeros((_MAX_EXTRA_KEYS + 1, _KEY_BYTES + 1), dtype=np.int64)  # ``_key``'s
    i = _ws(buf, start + 1)
    if i < n and buf[i] == 93:
        return _OK, 0, i + 1
    k = 0
    bad = 0
    issues = 0
    while True:
        if i >= n:
            return _MALFORMED, k, i
        if k == cap:
            return _TOO_LONG, k, i
        b = k // BLOCK
        if k % BLOCK == 0:
            block_ok[b] = _PROVEN
            block_issues[b] = 0
            block_span[b, 0] = i
        j = _triangle(buf, i, out_i, k) if faces else _vertex(buf, i, out_f, k, powers)
        if j < 0:
            block_ok[b] = _UNPROVEN
            j = _not_proven(buf, i, faces, powers, extras, block_issues, b)
            if j < 0:
                return _MALFORMED, k, i
        block_span[b, 1] = j
        k += 1
        i = _ws(buf, j)
        if i >= n:
            return _MALFORMED, k, i
        last = buf[i] == 93
        if last or k % BLOCK == 0:
            issues, parse = _close_block(block_ok, block_issues, b, issues, listed)
            if parse:
                bad += 1
                if bad > max_bad:
                    return _TOO_MANY_BAD, k, i
        if last:
            return _OK, k, i + 1
        if buf[i] != 44:
            return _MALFORMED, k, i
        i = _ws(buf, i + 1)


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
    blocks in all left to parse (unproven, not counted: the pass stops there), more items than the
    bound of all meshes together (``max_vertices``, ``max_triangles``: the exact path gives the 413),
    a list it cannot follow to its ``]``. The GIL is released while an array is parsed."""
    buf = np.frombuffer(raw, dtype=np.uint8)
    marker = "gmmgrasp-mesh-" + os.urandom(12).hex() + "-"
    pieces: list[bytes] = []
    drafts: list[Draft] = []
    done = 0  # bytes of raw up to here are in pieces
    bad_left = max_unproven
    pos = 0
    # one array per kind, the bound of all meshes together; each list read after the ones before it
    rows = {False: np.empty((max_vertices, 3)), True: np.empty((max_triangles, 3), dtype=np.int64)}
    used = {False: 0, True: 0}
    blocks = -(-max(max_vertices, max_triangles) // BLOCK)
    block_ok = np.zeros(blocks, dtype=np.uint8)
    block_span = np.zeros((blocks, 2), dtype=np.int64)
    block_issues = np.zeros(blocks, dtype=np.int64)
    for _ in range(MAX_CANDIDATES):
        key, at, kind = _next_list(raw, pos)
        if key < 0:
            break
        pos = key + 1
        if at < 0:
            continue  # the key of something else than an array
        faces = kind == "triangles"
        out = rows[faces][used[faces] :]
        status, count, end = _parse_array(
            buf, at, faces, rows[False][:0] if faces else out, out if faces else rows[True][:0],
            block_ok, block_span, block_issues, bad_left, MAX_RELOCATED, POWERS,
        )  # fmt: skip
        if status != _OK:
            return None  # a flood, an over-long list or broken JSON: the exact path, at once
        if count < MIN_ELEMENTS:
            continue  # left in the skeleton: parsed as usual
        n_blocks = -(-count // BLOCK)
        states = block_ok[:n_blocks].tolist()
        spans = block_span[:n_blocks].tolist()
        unproven = [(b, spans[b][0], spans[b][1]) for b in range(n_blocks) if states[b] == _UNPROVEN]
        counted = {b: int(block_issues[b]) for b in range(n_blocks) if states[b] == _COUNTED}
        bad_left -= len(unproven)
        pieces += [raw[done:at], f'"{marker}{len(drafts)}"'.encode()]
        drafts.append(Draft(kind, out[:count], unproven, counted))
        used[faces] += count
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
