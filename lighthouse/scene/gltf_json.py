"""A glTF's JSON, bounded in depth and size before it is parsed: Python's C parser recurses once a
bracket (a file of 100 000 ``[`` is a RecursionError) and holds 35-100 bytes a value, so both are
read from the text first, in linear time."""

from __future__ import annotations

import json
import re
import sys

import numpy as np

from lighthouse import limits
from lighthouse.errors import SceneError

# Escapes go first (``\"`` does not end a string; the pattern matches wherever it starts, so it is
# linear), then every byte but quotes, brackets and commas (no ASCII byte is part of another UTF-8
# character). Each quote left opens or closes a string, and a character is inside one after an odd
# number of them. No regex runs over strings: one that can fail is retried at each later quote
# (``"\"\"...``: quadratic), and matching many short strings one by one is slow.
_ESCAPE = re.compile(r"\\[\s\S]")
_OTHER = bytes(sorted(set(range(256)) - set(b'"[]{},')))
_CHUNK = 1 << 22


def _structure(text: str) -> tuple[int, int]:
    """(deepest nesting, values) of JSON text, read without parsing it: the C parser recurses once a
    bracket, so 100 000 ``[`` overflow it. Values are counted as commas and opening brackets."""
    marks = _ESCAPE.sub("", text).encode("utf-8", "replace").translate(None, _OTHER)
    deepest = level = values = inside = 0  # inside: 1 where a chunk starts within a string
    for at in range(0, len(marks), _CHUNK):
        b = np.frombuffer(marks, np.uint8, min(_CHUNK, len(marks) - at), at)
        quotes = np.cumsum(b == 0x22, dtype=np.int64) + inside
        out = quotes % 2 == 0  # a closing quote is outside, but it is no bracket or comma
        opens = out & ((b == 0x5B) | (b == 0x7B))
        step = opens.astype(np.int32) - (out & ((b == 0x5D) | (b == 0x7D)))
        run = np.cumsum(step, dtype=np.int64) + level
        deepest, level, inside = max(deepest, int(run.max())), int(run[-1]), int(quotes[-1] % 2)
        values += int(np.count_nonzero(opens)) + int(np.count_nonzero(out & (b == 0x2C)))
    return deepest, values


def parse_json(text: str, shown: str):
    """The JSON of a glTF, bounded in depth and size before it is parsed (a file of 100 000 ``[``
    is an error, not a RecursionError). Raises json.JSONDecodeError for the caller to word as before."""
    depth, values = _structure(text)
    if depth > limits.MAX_GLTF_JSON_DEPTH:
        raise SceneError(
            f"mesh file {shown}: its glTF JSON nests {depth} levels deep, over the limit of "
            f"{limits.MAX_GLTF_JSON_DEPTH}"
        )
    if values > limits.MAX_GLTF_JSON_VALUES:
        raise SceneError(
            f"mesh file {shown}: its glTF JSON holds about {values} values, over the limit of "
            f"{limits.MAX_GLTF_JSON_VALUES}"
        )
    try:
        return json.loads(text)
    except json.JSONDecodeError:
        raise
    except ValueError:  # an integer longer than Python converts (sys.get_int_max_str_digits)
        raise SceneError(
            f"mesh file {shown}: its glTF JSON has an integer of more than "
            f"{sys.get_int_max_str_digits()} digits"
        ) from None
