"""The lines of a mesh file's text (an OBJ, an OFF, an ascii PLY's body), read in pieces and measured
with NumPy: each line's offset, its number of whitespace-separated words and its first bytes. A
piece ends at a line's end, so memory is bounded by the piece, not the file (a 1 GiB file is read
in 16 MiB steps), and nothing is split into Python strings, which cost 50-100 bytes a line."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from typing import BinaryIO

import numpy as np

from lighthouse import limits
from lighthouse.errors import SceneError

PIECE_BYTES = 2**24
HEAD = 8  # first bytes of each line kept (a keyword: v, vt, f, usemtl)
NEWLINE = 10


@dataclass(frozen=True)
class Lines:
    """The lines of one piece: ``starts`` (byte offsets in the file), ``words`` (each line's count of
    words, text after ``comment`` left out), ``heads`` ((n, HEAD) first bytes, padded with newlines)."""

    starts: np.ndarray
    words: np.ndarray
    heads: np.ndarray
    data: bytes  # the piece, for the few lines whose text is wanted (usemtl names)
    offset: int  # the piece's place in the file

    def text(self, k: int, skip: int = 0) -> bytes:
        """Line ``k``'s bytes after its first ``skip``, without its line break."""
        at = int(self.starts[k]) - self.offset
        end = self.data.find(b"\n", at)
        return self.data[at + skip : end if end >= 0 else len(self.data)].strip()


def pieces(f: BinaryIO, start: int, end: int) -> Iterator[tuple[int, bytes]]:
    """(file offset, bytes) of [start, end) in pieces that each end at a line's end (or at ``end``);
    a line is never held longer than limits.MAX_MESH_LINE_BYTES (``lines`` refuses it)."""
    f.seek(start)
    carry, pos = b"", start  # pos: the file offset of the next byte to read
    while pos < end:
        chunk = f.read(min(PIECE_BYTES, end - pos))
        if not chunk:
            break
        pos += len(chunk)
        data = carry + chunk
        cut = data.rfind(b"\n") + 1 if pos < end else len(data)
        if cut == 0 and len(data) <= limits.MAX_MESH_LINE_BYTES:
            carry = data  # one line so far: read on to its end
            continue
        cut = cut or len(data)  # a line past the limit: ``lines`` refuses the piece
        yield pos - len(data), data[:cut]
        carry = data[cut:]
    if carry:
        yield pos - len(carry), carry


def lines(offset: int, data: bytes, shown: str, comment: bytes | None = None) -> Lines:
    """Measure the lines of one piece from ``pieces``."""
    if not data.endswith(b"\n"):
        data += b"\n"  # the file's last line, without its break
    a = np.frombuffer(data, dtype=np.uint8)
    ends = np.flatnonzero(a == NEWLINE)
    starts = np.empty(len(ends), dtype=np.int64)
    starts[0], starts[1:] = 0, ends[:-1] + 1
    longest = int(np.argmax(ends - starts))
    if ends[longest] - starts[longest] > limits.MAX_MESH_LINE_BYTES:
        raise SceneError(
            f"mesh file {shown}: its line at byte {offset + starts[longest]} is over the limit of "
            f"{limits.MAX_MESH_LINE_BYTES} bytes (1 MiB)"
        )
    space = (a == 32) | (a == 9) | (a == 13) | (a == NEWLINE)
    if comment is not None and comment in data:
        hashes = np.cumsum(a == comment[0], dtype=np.int32)
        before = hashes[starts] - (a[starts] == comment[0])  # the marks before each line
        space |= hashes > np.repeat(before, ends - starts + 1)  # from a line's first mark to its end
    first = ~space
    first[1:] &= space[:-1]  # a word starts where a space (or the piece) ends
    words = np.add.reduceat(first, starts, dtype=np.int64)
    at = np.minimum(starts[:, None] + np.arange(HEAD), len(a) - 1)
    heads = np.where(at <= ends[:, None], a[at], NEWLINE).astype(np.uint8)
    return Lines(starts + offset, words, heads, data, offset)


def keyword(heads: np.ndarray, word: bytes) -> np.ndarray:
    """Which lines begin with ``word`` followed by a space or a tab."""
    hit = np.ones(len(heads), dtype=bool)
    for k, byte in enumerate(word):
        hit &= heads[:, k] == byte
    after = heads[:, len(word)]
    return hit & ((after == 32) | (after == 9))
