"""A PLY's header as trimesh 5.2.5 reads it (``trimesh/exchange/ply.py``), and the layout of a
binary body it implies. trimesh trusts the header: it allocates what the counts say, reads a binary
list's length from the first row only, and indexes vertices with whatever the faces hold; so every
count and type is checked here first, each failure one sentence about the file."""

from __future__ import annotations

from dataclasses import dataclass
from typing import BinaryIO

import numpy as np

from lighthouse import limits
from lighthouse.errors import SceneError

# trimesh's table (ply.py's _dtypes): the spec's names and the sized ones found in the wild.
TYPES = {
    "char": "i1", "uchar": "u1", "short": "i2", "ushort": "u2", "int": "i4", "uint": "u4",
    "float": "f4", "double": "f8", "int8": "i1", "uint8": "u1", "int16": "i2", "uint16": "u2",
    "int32": "i4", "uint32": "u4", "int64": "i8", "uint64": "u8", "float16": "f2", "float32": "f4",
    "float64": "f8",
}  # fmt: skip
FORMATS = ("ascii", "binary_little_endian", "binary_big_endian")
INDEX_NAMES = ("vertex_indices", "vertex_index")  # what exporters call a face's corners


@dataclass(frozen=True)
class Property:
    name: str
    type: str  # NumPy's code: f4, u1, ...
    count: str | None = None  # a list's count type; None for a single value


@dataclass(frozen=True)
class Element:
    name: str
    rows: int
    properties: tuple[Property, ...]

    def index(self) -> Property | None:
        """The face corners trimesh reads: the one property, or the first with a corner name."""
        if len(self.properties) == 1:
            return self.properties[0]
        return next((p for p in self.properties if p.name in INDEX_NAMES), None)


@dataclass(frozen=True)
class Header:
    format: str
    elements: tuple[Element, ...]
    size: int  # bytes of the header: the body starts here
    lines: int  # lines of the header: the body's first row is line ``lines + 1``

    def rows(self, name: str) -> int:
        return next((e.rows for e in self.elements if e.name == name), 0)

    def counts(self) -> str:
        """'3 vertices, 999999999 faces' (what a message says the header declares)."""
        plural = {"vertex": "vertices"}
        return ", ".join(
            f"{e.rows} {e.name if e.rows == 1 else plural.get(e.name, e.name + 's')}" for e in self.elements
        )


def _lines(f: BinaryIO, shown: str) -> tuple[list[str], int]:
    """The header's lines up to end_header (its first two checked as they come: a file that is not
    a PLY says so, not that it lacks an end), and its size in bytes."""
    data = f.read(limits.MAX_PLY_HEADER_BYTES + 1)
    out, at = [], 0
    while True:
        end = data.find(b"\n", at)
        if (len(data) if end < 0 else end + 1) > limits.MAX_PLY_HEADER_BYTES:
            raise SceneError(
                f"mesh file {shown}: its PLY header has no end_header in its first "
                f"{limits.MAX_PLY_HEADER_BYTES} bytes (the limit)"
            )
        try:
            out.append(data[at : len(data) if end < 0 else end].decode("ascii").strip())
        except UnicodeDecodeError:
            raise SceneError(
                f"mesh file {shown}: line {len(out) + 1} of its PLY header is not text"
            ) from None
        if len(out) == 1 and out[0] != "ply":
            raise SceneError(f"mesh file {shown} is not a PLY file (its first line is not 'ply')")
        words = out[-1].split()
        if len(out) == 2 and (len(words) != 3 or words[0] != "format" or words[1] not in FORMATS):
            raise SceneError(
                f"mesh file {shown}: its PLY header's second line is not 'format FORMAT 1.0' "
                f"(FORMAT: {', '.join(FORMATS)})"
            )
        if words == ["end_header"] and len(out) > 2:
            return out, len(data) if end < 0 else end + 1
        if end < 0:
            raise SceneError(f"mesh file {shown} is truncated: its PLY header has no end_header")
        at = end + 1


def _property(words: list[str], n: int, shown: str) -> Property:
    def kind(name: str) -> str:
        if name not in TYPES:
            raise SceneError(
                f"mesh file {shown}: line {n} of its PLY header: '{limits.cut(name)}' is not a PLY type "
                f"({', '.join(list(TYPES)[:8])}, ...)"
            )
        return TYPES[name]

    if len(words) == 3:
        return Property(words[2], kind(words[1]))
    if len(words) == 5 and words[1] == "list":
        count = kind(words[2])
        if count[0] == "f":
            raise SceneError(
                f"mesh file {shown}: line {n} of its PLY header: a list's count must be an integer type"
            )
        return Property(words[4], kind(words[3]), count)
    raise SceneError(
        f"mesh file {shown}: line {n} of its PLY header is not 'property TYPE NAME' or "
        "'property list COUNT_TYPE TYPE NAME'"
    )


def read_header(f: BinaryIO, shown: str) -> Header:
    """The header of the PLY open at its start in ``f``; raises SceneError where trimesh would
    misread it or fail on it."""
    text, size = _lines(f, shown)
    fmt = text[1].split()
    elements: list[tuple[str, int, list[Property]]] = []
    for n, line in enumerate(text[2:-1], start=3):
        words = line.split()
        if not words:
            raise SceneError(f"mesh file {shown}: line {n} of its PLY header is empty")
        if words[0] in ("comment", "obj_info"):
            continue
        if words[0] == "element":
            if len(words) != 3 or not words[2].isdigit():
                raise SceneError(f"mesh file {shown}: line {n} of its PLY header is not 'element NAME COUNT'")
            if any(e[0] == words[1] for e in elements):
                raise SceneError(f"mesh file {shown}: its PLY header declares element '{words[1]}' twice")
            elements.append((words[1], int(words[2]), []))
        elif words[0] == "property":
            if not elements:
                raise SceneError(
                    f"mesh file {shown}: line {n} of its PLY header is a property before any element"
                )
            prop, (name, _, props) = _property(words, n, shown), elements[-1]
            if any(p.name == prop.name for p in props):
                raise SceneError(f"mesh file {shown}: its PLY element '{name}' declares '{prop.name}' twice")
            props.append(prop)
        else:
            raise SceneError(
                f"mesh file {shown}: line {n} of its PLY header ('{limits.cut(line, 40)}') is not an "
                "element, a property or a comment"
            )
    header = Header(fmt[1], tuple(Element(n, r, tuple(p)) for n, r, p in elements), size, len(text))
    _check_elements(header, shown)
    return header


def _check_elements(header: Header, shown: str) -> None:
    """What trimesh needs of the elements: vertices with x, y, z; faces with a list of corners."""
    for e in header.elements:
        if e.rows and not e.properties:
            raise SceneError(f"mesh file {shown}: its PLY element '{e.name}' has no properties")
        if e.name == "vertex" and e.rows:
            have = {p.name for p in e.properties if p.count is None}
            for axis in ("x", "y", "z"):
                if axis not in have:
                    raise SceneError(f"mesh file {shown}: its PLY vertex element has no property '{axis}'")
        if e.name == "face" and e.rows:
            corners = e.index()
            if corners is None or corners.count is None:
                raise SceneError(
                    f"mesh file {shown}: its PLY face element has no list of corners "
                    f"({' or '.join(INDEX_NAMES)})"
                )
            if corners.type[0] == "f":
                raise SceneError(
                    f"mesh file {shown}: its PLY faces' corners ('{corners.name}') are not integers"
                )


def row_type(element: Element, endian: str, lengths: dict[str, int]) -> np.dtype:
    """A binary row's NumPy type, each list ``lengths[name]`` long (trimesh reads every row so)."""
    fields = []
    for p in element.properties:
        if p.count is None:
            fields.append((p.name, endian + p.type))
        else:
            fields.append((p.name, [("n", endian + p.count), ("i", endian + p.type, (lengths[p.name],))]))
    return np.dtype(fields)


def first_lengths(
    f: BinaryIO, element: Element, at: int, endian: str, end: int, shown: str
) -> dict[str, int] | None:
    """Each list's length in the element's first row at byte ``at`` (None where the file ends first)."""
    lengths: dict[str, int] = {}
    offset = at
    for p in element.properties:
        if p.count is not None:
            size = np.dtype(p.count).itemsize
            if offset + size > end:
                return None
            f.seek(offset)
            n = int(np.frombuffer(f.read(size), dtype=endian + p.count)[0])
            if n < 0:
                raise SceneError(
                    f"mesh file {shown}: its first PLY {element.name} lists {n} values in '{p.name}'"
                )
            lengths[p.name] = n
            offset += size + lengths[p.name] * np.dtype(p.type).itemsize
        else:
            offset += np.dtype(p.type).itemsize
    return lengths
