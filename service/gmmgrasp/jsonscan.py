"""The shape of a JSON body without parsing it: its longest array, widest object, nesting depth, longest
string and longest number (or other scalar).

``wire.check_values`` bounds a body's JSON values by twice the largest valid request, but a plan may
carry 60,000 mesh vertices, so a body of a million one-byte obstacles passed that count and was
refused only after a full parse (25 ms of a core idle, 80-120 ms on this loaded 2-core machine, in a
vetting process; issue 13's slowest floods). No valid request has an array longer than its longest
bounded list or an object wider than its widest model, so ``scan`` reads the bytes once in a compiled
kernel (no GIL held: ``nogil``) and ``wire.check_shape`` refuses such a body before any parse.

The scan tracks strings (with escapes), ``[ ]`` and ``{ }``; it does not check the JSON is valid (the
parser does that later): a stray closer is ignored, an unclosed container is measured as far as it
went. Arrays count elements (commas + 1 when not empty), objects count members (colons).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit

#: Containers nested deeper than this are not measured; the parser refuses such a body anyway
#: (pydantic-core's JSON recursion limit is 200), and no valid request nests more than 8 deep.
MAX_DEPTH = 128


class Shape(NamedTuple):
    """What ``scan`` measured; ``key`` is the member name of the longest array when an object holds
    it, ``depth`` that array's nesting (an array member of the body's root object: 2)."""

    longest_array: int
    depth: int
    key: str | None
    widest_object: int
    too_deep: bool
    #: the longest string's bytes between its quotes (escapes as written), and the longest run of other
    #: bytes outside strings, whitespace and ``[]{},:`` (a number, a literal, or what is not JSON)
    longest_string: int = 0
    longest_scalar: int = 0


_jit = njit(cache=True, nogil=True, error_model="numpy")


@_jit
def _scan(buf: np.ndarray) -> tuple[int, int, int, int, int, int, int, int]:  # noqa: C901, PLR0915  # one compiled pass over the bytes: a state machine, kept in one loop
    """(too deep 0/1, longest array, its depth, its key's start and end offsets (-1: none), widest
    object, longest string, longest scalar: ``Shape``'s) of the JSON text ``buf`` (uint8)."""
    kind = np.zeros(MAX_DEPTH + 1, np.uint8)  # 1: array, 2: object
    count = np.zeros(MAX_DEPTH + 1, np.int64)  # commas of an array, colons of an object
    has = np.zeros(MAX_DEPTH + 1, np.uint8)  # an array holds at least one element
    key_start = np.full(MAX_DEPTH + 1, -1, np.int64)
    key_end = np.full(MAX_DEPTH + 1, -1, np.int64)
    depth = 0
    in_string = False
    string_start = last_start = last_end = -1
    member_start = member_end = -1
    longest = longest_depth = 0
    longest_start = longest_end = -1
    widest = 0
    too_deep = 0
    longest_string = longest_scalar = 0
    n = buf.shape[0]
    i = 0
    while i < n:
        b = buf[i]
        i += 1
        if in_string:  # to the closing quote in a tight loop (escapes skip a byte)
            i -= 1
            while i < n and buf[i] != 34:
                i += 2 if buf[i] == 92 else 1
            if i >= n:
                break
            i += 1
            in_string = False
            last_start, last_end = string_start, i - 1
            longest_string = max(longest_string, last_end - last_start)
            continue
        if b == 32 or b == 10 or b == 13 or b == 9:  # whitespace
            continue
        if not (b == 34 or b == 91 or b == 93 or b == 123 or b == 125 or b == 44 or b == 58):
            scalar_start = i - 1  # a scalar (a number, a literal): to its end in a tight loop
            while i < n and not (
                buf[i] == 44 or buf[i] == 93 or buf[i] == 125 or buf[i] == 58 or buf[i] == 32 or buf[i] == 10
                or buf[i] == 13 or buf[i] == 9 or buf[i] == 34 or buf[i] == 91 or buf[i] == 123
            ):
                i += 1
            longest_scalar = max(longest_scalar, i - scalar_start)
        if depth > 0 and kind[depth] == 1 and b != 93:
            has[depth] = 1  # anything but "]" at an array's own level starts an element
        if b == 34:
            in_string = True
            string_start = i
        elif b == 91 or b == 123:  # [ {
            if depth == MAX_DEPTH:
                too_deep = 1
                break
            in_object = depth > 0 and kind[depth] == 2
            depth += 1
            kind[depth] = 1 if b == 91 else 2
            count[depth] = 0
            has[depth] = 0
            key_start[depth] = member_start if in_object else -1
            key_end[depth] = member_end if in_object else -1
        elif b == 93 or b == 125:  # ] }
            if depth == 0:
                continue  # a stray closer: the parser will say so
            if kind[depth] == 1:
                elements = count[depth] + has[depth]
                if elements > longest:
                    longest, longest_depth = elements, depth
                    longest_start, longest_end = key_start[depth], key_end[depth]
            elif count[depth] > widest:
                widest = count[depth]
            depth -= 1
        elif b == 44:  # ,
            if depth > 0 and kind[depth] == 1:
                count[depth] += 1
        elif b == 58 and depth > 0 and kind[depth] == 2:  # : of an object member
            count[depth] += 1
            member_start, member_end = last_start, last_end
    if in_string:  # an unclosed string: measured as far as it went
        longest_string = max(longest_string, n - string_start)
    while depth > 0:  # unclosed containers (a truncated body): measured as far as they went
        if kind[depth] == 1:
            elements = count[depth] + has[depth]
            if elements > longest:
                longest, longest_depth = elements, depth
                longest_start, longest_end = key_start[depth], key_end[depth]
        elif count[depth] > widest:
            widest = count[depth]
        depth -= 1
    strings = longest_string, longest_scalar
    return too_deep, longest, longest_depth, longest_start, longest_end, widest, *strings


def scan(raw: bytes) -> Shape:
    """The shape of the JSON text ``raw`` (see the module docstring); linear in its bytes, GIL released."""
    too_deep, longest, depth, start, end, widest, string, scalar = _scan(np.frombuffer(raw, dtype=np.uint8))
    key = raw[start:end].decode("utf-8", errors="replace") if start >= 0 else None
    return Shape(int(longest), int(depth), key, int(widest), bool(too_deep), int(string), int(scalar))


def warm_up() -> None:
    """Compile (or load from numba's cache) the kernel now, not on the first request; and those that read
    a large mesh body's lists (``mesh_json``), which run after this scan."""
    scan(b'{"a": [1, {"b": "c"}]}')
    from gmmgrasp import mesh_json

    mesh_json.warm_up()
