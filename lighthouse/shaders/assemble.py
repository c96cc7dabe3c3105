"""GLSL sources assembled from ``glsl/``: ``#include`` resolved, ``#define``s prepended after
``#version``, and a ``#line`` at every file boundary so that driver messages map back to files.

An include resolves relative to the including file, then in each search directory in order (a
user directory first, then the built-in ``glsl/``). Each file is included once; a cycle is an
error naming its chain. The result lists every file used, for the watcher.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path

from lighthouse.errors import ShaderError

VERSION = "#version 330 core"
# Mesa ignores the source-string number of ``#line`` in its messages, so the file is encoded in
# the line number itself: file k's line n is reported as (k + 1) * LINE_BASE + n.
LINE_BASE = 100_000
_INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"\s*$')


def builtin_glsl_dir() -> Path:
    """The shipped shaders: inside the package when installed, else the repository's glsl/."""
    here = Path(__file__).resolve().parent.parent
    packaged = here / "glsl"
    return packaged if packaged.is_dir() else here.parent / "glsl"


@dataclass(frozen=True)
class Assembled:
    """One stage's source, the files it was made from (id = index) and the defines used."""

    source: str
    files: tuple[Path, ...]
    defines: tuple[tuple[str, str], ...]

    def display_name(self, file_id: int, roots: tuple[Path, ...] = ()) -> str:
        if not 0 <= file_id < len(self.files):
            return "<generated #defines>"
        return display_path(self.files[file_id], roots)


def display_path(path: Path, roots: tuple[Path, ...] = ()) -> str:
    """``glsl/lib/phong.glsl`` for built-in files, the path relative to a root otherwise."""
    for root in (*roots, builtin_glsl_dir()):
        try:
            rel = path.relative_to(root)
        except ValueError:
            continue
        return f"{root.name}/{rel.as_posix()}"
    return str(path)


def find_file(name: str, search: tuple[Path, ...], from_dir: str = "") -> tuple[Path, str] | None:
    """(file, logical name) of an include: relative to the including file's folder, then to each
    root; the roots are layered (a user folder over the built-in glsl/), so a chunk is overridden
    by name even when a built-in file includes it."""
    logical = [f"{from_dir}/{name}" if from_dir else name, name]
    for rel in dict.fromkeys(logical):
        for root in search:
            candidate = root / rel
            if candidate.is_file():
                return candidate.resolve(), Path(rel).as_posix()
    return None


def line_directive(file_id: int, line: int) -> str:
    return f"#line {(file_id + 1) * LINE_BASE + line} {file_id}"


def decode_line(reported: int) -> tuple[int, int]:
    """(file id, line) of a line number a driver reported; file id -1 for the generated prefix."""
    return reported // LINE_BASE - 1, reported % LINE_BASE


def defines_key(defines: dict) -> tuple:
    """The cache key of a define block: its sorted items (None and "" alike, both a bare flag)."""
    return tuple(sorted((k, "" if v is None else str(v)) for k, v in defines.items()))


def define_lines(defines: dict[str, str | int | None]) -> list[str]:
    return [f"#define {k}" if v is None or v == "" else f"#define {k} {v}" for k, v in defines.items()]


def assemble(stage_file: str, defines: dict, search: tuple[Path, ...] | None = None) -> Assembled:
    """The complete source for ``stage_file`` (found in ``search``) specialised by ``defines``."""
    search = search or (builtin_glsl_dir(),)
    found = find_file(stage_file, search)
    if found is None:
        raise ShaderError(f"shader file not found: {stage_file} (searched {', '.join(map(str, search))})")
    files: list[Path] = []
    out: list[str] = [VERSION, *define_lines(defines)]

    def include(path: Path, logical: str, stack: tuple[Path, ...], where: str) -> None:
        if path in stack:
            chain = " -> ".join(display_path(p, search) for p in (*stack, path))
            raise ShaderError(f"{where}: #include cycle: {chain}")
        if path in files:
            return  # each file once, like an include guard
        files.append(path)
        file_id = len(files) - 1
        try:
            lines = path.read_text(encoding="utf-8").splitlines()
        except (OSError, UnicodeDecodeError) as exc:
            raise ShaderError(f"{where}: cannot read {display_path(path, search)}: {exc}") from None
        out.append(line_directive(file_id, 1))
        for number, line in enumerate(lines, start=1):
            m = _INCLUDE.match(line)
            if not m:
                if line.lstrip().startswith("#version"):
                    raise ShaderError(
                        f"{display_path(path, search)}:{number}: #version is added by lighthouse"
                    )
                out.append(line)
                continue
            here = f"{display_path(path, search)}:{number}"
            parent = Path(logical).parent.as_posix()
            target = find_file(m.group(1), search, "" if parent == "." else parent)
            if target is None:
                raise ShaderError(f'{here}: #include "{m.group(1)}" not found')
            include(*target, (*stack, path), here)
            out.append(line_directive(file_id, number + 1))

    include(*found, (), stage_file)
    return Assembled(
        "\n".join(out) + "\n",
        tuple(files),
        tuple((k, "" if v is None else str(v)) for k, v in defines.items()),
    )
