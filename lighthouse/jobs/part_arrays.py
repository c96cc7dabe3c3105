"""A compare part's ``.npz`` read without trusting it (issue #22): the zip's directory bounded before
zipfile lists it, each member an ``.npy`` array whose header is parsed here (shape, dtype, the bytes
it claims, checked against the member's own size), and an array's memory allocated only after the
caller has checked that header against what the part's cells may hold.

Only what ``np.savez`` writes is read: stored or deflated members, no encryption, the plain dtypes a
part holds (no Python objects: a pickle runs code), C order, format 1.0 or 2.0.
"""

from __future__ import annotations

import ast
import math
import re
import struct
import zipfile
import zlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from lighthouse.limits import MAX_SHEET_BYTES
from lighthouse.part_schema import MAX_PART_JSON_BYTES, Where, check_part_file, describe

# The zip's central directory, which zipfile reads and lists whole before anything else: about 57
# bytes a member (measured), 3 members a cell, so 32 MiB lists some 190 000 cells, more than a part's
# JSON can describe; past it a directory of millions of members would cost gigabytes as ZipInfos.
MAX_PART_DIRECTORY_BYTES = 32 * 2**20
# A part file: its cells' arrays take fewer bytes a pixel than the sheet keeps of them (8-bit tiles 8
# against 11, floats 34 against 50), so a part past the sheet's budget could not be merged anyway.
MAX_PART_BYTES = MAX_SHEET_BYTES + MAX_PART_JSON_BYTES + MAX_PART_DIRECTORY_BYTES
MAX_NPY_HEADER = 10_000  # numpy's own bound on an .npy header (np.lib.format's max_header_size)
DTYPES = {"|u1": np.dtype(np.uint8), "<f2": np.dtype(np.float16), "<f4": np.dtype(np.float32)}
_CHUNK = 16 * 2**20  # read into the array in pieces: never a second copy of a large array
_HEADER = re.compile(r"\{[^{}]*\}\s*")  # one flat dict literal, padded: what numpy writes
# What zipfile and zlib raise on a broken or hostile archive (a CRC mismatch, a truncated member).
# What zipfile and zlib raise for a damaged archive; NotImplementedError for a feature no part uses
# (strong encryption or patched data in a member's own header, which the directory may not show).
_BROKEN = (
    zipfile.BadZipFile, zipfile.LargeZipFile, zlib.error, EOFError, OSError, struct.error, ValueError,
    NotImplementedError,
)  # fmt: skip


@dataclass(frozen=True)
class Header:
    shape: tuple[int, ...]
    dtype: np.dtype
    offset: int  # where the data starts in the member

    def nbytes(self) -> int:
        return math.prod(self.shape) * self.dtype.itemsize


def _header_dict(raw: bytes, where: Where) -> dict:
    """The .npy header's dict, parsed as a literal (no names, calls or nesting), its keys checked."""
    try:
        text = raw.decode("latin1")
        if not _HEADER.fullmatch(text):
            raise ValueError("not one flat dict literal")
        header = ast.literal_eval(text)
    except (ValueError, SyntaxError, TypeError) as exc:
        raise where.error(f"not an .npy array: its header cannot be read ({exc})") from None
    if not isinstance(header, dict) or set(header) != {"descr", "fortran_order", "shape"}:
        raise where.error("not an .npy array: its header is not numpy's {descr, fortran_order, shape}")
    shape = header["shape"]
    if not isinstance(shape, tuple) or not all(type(n) is int and n >= 0 for n in shape):
        raise where.expected(
            "an array shape of whole numbers", list(shape) if isinstance(shape, tuple) else shape
        )
    if header["fortran_order"] is not False:
        raise where.error("a Fortran-ordered array, which a part never writes")
    return header


class Archive:
    """An open part file: its members listed and checked; each array's header read on asking, its
    data only when asked for with the header the caller has checked."""

    def __init__(self, path: Path, what: str = "compare part") -> None:
        self.where = Where(path)
        self.what = what
        check_part_file(path, what, MAX_PART_BYTES)  # a FIFO, /dev/zero: refused before opening
        self._file = open(path, "rb")  # noqa: SIM115 - closed by close() or the with block
        try:
            self._zip = self._open()
            self.members = self._members()
        except BaseException:
            self.close()
            raise

    def _not(self, why: str):
        return self.where.error(f"not a {self.what} file: {why}")

    def _open(self) -> zipfile.ZipFile:
        # zipfile's own reader of the end record (private, but the very numbers ZipFile then trusts).
        try:
            end = zipfile._EndRecData(self._file)
        except _BROKEN as exc:
            raise self._not(f"not a zip archive ({exc})") from None
        if end is None:
            raise self._not("not a zip archive (no end of central directory)")
        size = end[zipfile._ECD_SIZE]
        if size > MAX_PART_DIRECTORY_BYTES:
            raise self._not(
                f"its zip directory claims {size} bytes, over the limit of {MAX_PART_DIRECTORY_BYTES} "
                f"({MAX_PART_DIRECTORY_BYTES >> 20} MiB)"
            )
        try:
            return zipfile.ZipFile(self._file)
        except _BROKEN as exc:
            raise self._not(f"not a zip archive ({type(exc).__name__}: {exc})") from None

    def _members(self) -> dict[str, zipfile.ZipInfo]:
        """Array name -> member: each a distinct ``NAME.npy``, stored or deflated, not encrypted."""
        members: dict[str, zipfile.ZipInfo] = {}
        for info in self._zip.infolist():
            at = self.where.at(info.filename)
            if not info.filename.endswith(".npy") or info.is_dir():
                raise self._not(f"the member {describe(info.filename)} is not an .npy array")
            if info.flag_bits & 0x41:  # encrypted, or strongly encrypted
                raise at.error("an encrypted member, which a part never writes")
            if info.compress_type not in (zipfile.ZIP_STORED, zipfile.ZIP_DEFLATED):
                raise at.error(f"compressed with method {info.compress_type}, not stored or deflated")
            name = info.filename.removesuffix(".npy")
            if name in members:
                raise self._not(f"the member {describe(info.filename)} is there twice")
            members[name] = info
        return members

    def header(self, name: str) -> Header:
        """The member's header: parsed, and the bytes it claims checked against the member's size."""
        info, where = self.members[name], self.where.at(name)
        try:
            with self._zip.open(info) as m:
                head = m.read(12)
                if len(head) < 10 or head[:6] != b"\x93NUMPY" or head[6:8] not in (b"\x01\x00", b"\x02\x00"):
                    raise where.error("not an .npy array of format 1.0 or 2.0")
                start = 10 if head[6] == 1 else 12
                (length,) = struct.unpack("<H" if head[6] == 1 else "<I", head[8:start])
                if length > MAX_NPY_HEADER:
                    raise where.error(
                        f"an .npy header of {length} bytes, over numpy's limit of {MAX_NPY_HEADER}"
                    )
                need = start + length
                raw = (head + m.read(max(0, need - len(head))))[start:need]
        except _BROKEN as exc:
            raise where.error(f"cannot be read ({type(exc).__name__}: {exc})") from None
        if len(raw) != length:
            raise where.error("not an .npy array: its header is cut short")
        header = _header_dict(raw, where)
        descr = header["descr"]
        if descr == "|O" or (isinstance(descr, str) and "O" in descr):
            raise self._not(
                f"{info.filename} holds Python objects (a pickle, which could run code): not read"
            )
        if not isinstance(descr, str) or descr not in DTYPES:
            raise where.error(f"dtype {describe(str(descr))}, not one a part holds (uint8, float16, float32)")
        found = Header(header["shape"], DTYPES[descr], start + length)
        if found.offset + found.nbytes() != info.file_size:
            raise where.error(
                f"its header claims {found.nbytes()} bytes of data ({found.shape} "
                f"{found.dtype}), but the member holds {info.file_size - found.offset}"
            )
        return found

    def read(self, name: str, checked: Header) -> np.ndarray:
        """The member's array, whose header the caller checked. Only the bytes that header claims
        are read, into an array of its shape; the member must still hold exactly them, so that the
        last read reaches its end and checks its CRC (a part rewritten since is refused)."""
        where = self.where.at(name)
        info = self.members.get(name)
        if info is None or info.file_size != checked.offset + checked.nbytes():
            raise where.error("changed while the parts were merged")
        out = np.empty(checked.shape, checked.dtype)
        view = memoryview(out.reshape(-1).view(np.uint8))  # its bytes, whatever its shape
        try:
            with self._zip.open(self.members[name]) as m:
                if m.read(checked.offset)[:6] != b"\x93NUMPY":
                    raise where.error("changed while the parts were merged")
                done = 0
                while done < len(view):  # the last read checks the member's CRC
                    got = m.readinto(view[done : done + _CHUNK])
                    if not got:
                        raise where.error("cut short")
                    done += got
        except _BROKEN as exc:
            raise where.error(f"cannot be read ({type(exc).__name__}: {exc})") from None
        return out

    def read_bytes(self, name: str, limit: int) -> bytes:
        """A 1-D uint8 member (a compare part's JSON) of at most ``limit`` bytes."""
        header = self.header(name)
        if header.dtype != np.uint8 or len(header.shape) != 1:
            raise self.where.at(name).error(
                f"expected bytes (a 1-D uint8 array), got {header.shape} {header.dtype}"
            )
        if header.shape[0] > limit:
            raise self.where.at(name).error(
                f"{header.shape[0]} bytes, over the limit of {limit} ({limit >> 20} MiB)"
            )
        return self.read(name, header).tobytes()

    def close(self) -> None:
        if getattr(self, "_zip", None) is not None:
            self._zip.close()
        self._file.close()

    def __enter__(self) -> Archive:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
