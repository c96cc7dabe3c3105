"""GLSL sources assembled from ``glsl/``: ``#include`` resolved, ``#define``s prepended after
``#version``, and a ``#line`` at every file boundary so that driver messages map back to files.

An include resolves relative to the including file, then in each search directory in order (a
user directory first, then the built-in ``glsl/``). Each file is included once; a cycle is an
error naming its chain. The result lists every file used, for the watcher.

The search directories are a sandbox: an include that would leave them (an absolute path, a
``..`` that climbs out, a symlink pointing elsewhere) is an error naming the include, decided on
the resolved path before anything is read, so no file outside them reaches an error message.
"""

from __future__ import annotations

import errno
import os
import re
from dataclasses import dataclass
from pathlib import Path

from lighthouse import limits
from lighthouse.errors import SceneError, ShaderError

VERSION = "#version 330 core"
# Mesa ignores the source-string number of ``#line`` in its messages, so the file is encoded in
# the line number itself: file k's line n is reported as (k + 1) * LINE_BASE + n.
LINE_BASE = 100_000
_INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"\s*$')
# Where lib/custom.glsl takes a custom model's file (shading.glsl): a name no file can be found by,
# replaced by the file the program was assembled for, or by nothing.
MODEL_INCLUDE = "<shading.glsl>"
# Where lib/lights_pars.glsl takes the chunks of the light types a program lights (each type's
# chunk in glsl/lights/, named by its table entry: shaders/light_defines.py light_chunks).
LIGHTS_INCLUDE = "<lights>"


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
    model_dir: Path | None = None  # a custom model file's folder: its files are named from there

    def display_name(self, file_id: int, roots: tuple[Path, ...] = ()) -> str:
        if not 0 <= file_id < len(self.files):
            return "<generated #defines>"
        return display_path(self.files[file_id], (*roots, *([self.model_dir] if self.model_dir else [])))


def display_path(path: Path, roots: tuple[Path, ...] = ()) -> str:
    """``glsl/lib/phong.glsl`` for built-in files; a file of yours (in a root of yours) as a path you
    can open from where you are: relative to the working folder when it lies inside it, else
    absolute (a name relative to its root alone was neither: issue #25)."""
    builtin = builtin_glsl_dir()
    for root in (*roots, builtin):
        try:
            rel = path.relative_to(root)
        except ValueError:
            continue
        if root == builtin:
            return f"{root.name}/{rel.as_posix()}"
        return _from_here(path)
    return str(path)


def _from_here(path: Path) -> str:
    try:
        return path.relative_to(Path.cwd().resolve()).as_posix()
    except (ValueError, OSError):  # outside the working folder, or it is gone
        return str(path)


class EscapeError(ValueError):
    """An include naming a file outside the GLSL roots (the reason, in words)."""


def inside(path: Path, roots: tuple[Path, ...]) -> bool:
    """Whether ``path`` lies within one of ``roots`` (compared as given: resolve both first to
    follow symlinks, or normalise both to compare the names alone)."""
    return any(path == r or r in path.parents for r in roots)


def find_file(name: str, search: tuple[Path, ...], from_dir: str = "") -> tuple[Path, str] | None:
    """(file, logical name) of an include: relative to the including file's folder, then to each
    root; the roots are layered (a user folder over the built-in glsl/), so a chunk is overridden
    by name even when a built-in file includes it. Raises EscapeError for a name that would leave
    the roots, decided on the names and the resolved paths before any candidate is opened."""
    if Path(name).is_absolute() or Path(name).drive:
        raise EscapeError("an absolute path")
    if "\0" in name:
        return None  # no file has such a name (and the OS refuses to look one up)
    real_roots = tuple(r.resolve() for r in search)
    climbed = looked = False
    for rel in dict.fromkeys([f"{from_dir}/{name}" if from_dir else name, name]):
        for root in search:
            candidate = root / rel
            if not inside(Path(os.path.normpath(candidate)), (Path(os.path.normpath(root)),)):
                climbed = True  # '..' out of this root: never a candidate
                continue
            looked = True
            try:
                real = candidate.resolve()
                is_file = real.is_file()
            except RuntimeError:  # Python < 3.13 reports a symlink loop so
                raise EscapeError("a symlink loop") from None
            except OSError as exc:  # a name too long: no such file here
                if exc.errno == errno.ELOOP:
                    raise EscapeError("a symlink loop") from None
                continue
            if not inside(real, real_roots):
                raise EscapeError("a symlink to a file elsewhere")
            if is_file:
                return real, Path(rel).as_posix()
    if climbed and not looked:  # a '..' that some root holds is only missing
        raise EscapeError("its '..' climbs out of them")
    return None


def shown_name(name: str, limit: int = 80) -> str:
    """An include's name as a message quotes it: printable, and cut at ``limit`` characters."""
    name = name.encode("unicode_escape").decode("ascii") if not name.isprintable() else name
    return name if len(name) <= limit else f"{name[: limit - 1]}… ({len(name)} characters)"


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


def assemble(
    stage_file: str, defines: dict, search: tuple[Path, ...] | None = None, model_file: Path | None = None
) -> Assembled:
    """The complete source for ``stage_file`` (found in ``search``) specialised by ``defines``;
    ``model_file`` (a custom model's shading.glsl) goes where lib/custom.glsl includes MODEL_INCLUDE.
    That file's own includes resolve relative to it, then in ``search`` (its folder is one more root
    for the files of that folder alone, so it cannot override a built-in chunk by name)."""
    search = search or (builtin_glsl_dir(),)
    model_dir = model_file.resolve().parent if model_file is not None else None
    user_search = (model_dir, *search) if model_dir is not None else search
    shown_roots = (*search, *([model_dir] if model_dir else []))
    real_search = tuple(r.resolve() for r in search)
    try:
        found = find_file(stage_file, search)
    except EscapeError as exc:
        raise ShaderError(f"shader file {stage_file!r} is outside the GLSL folders: {exc}") from None
    if found is None:
        raise ShaderError(f"shader file not found: {stage_file} (searched {', '.join(map(str, search))})")
    files: list[Path] = []
    out: list[str] = [VERSION, *define_lines(defines)]

    def include(
        path: Path, logical: str, stack: tuple[Path, ...], where: str, roots: tuple[Path, ...]
    ) -> None:
        if path in stack:
            chain = " -> ".join(display_path(p, shown_roots) for p in (*stack, path))
            raise ShaderError(f"{where}: #include cycle: {chain}")
        if path in files:
            return  # each file once, like an include guard
        files.append(path)
        file_id = len(files) - 1
        try:  # a regular file within the GLSL bound, checked before it is opened (a FIFO blocks)
            limits.check_regular_file(path, "GLSL file", limits.MAX_GLSL_BYTES)
            lines = path.read_text(encoding="utf-8").splitlines()
        except SceneError as exc:
            raise ShaderError(
                f"{where}: {str(exc).replace(str(path), display_path(path, shown_roots))}"
            ) from None
        except (OSError, UnicodeDecodeError) as exc:
            raise ShaderError(f"{where}: cannot read {display_path(path, shown_roots)}: {exc}") from None
        out.append(line_directive(file_id, 1))
        for number, line in enumerate(lines, start=1):
            m = _INCLUDE.match(line)
            if not m:
                if line.lstrip().startswith("#version"):
                    raise ShaderError(
                        f"{display_path(path, shown_roots)}:{number}: #version is added by lighthouse"
                    )
                out.append(line)
                continue
            here = f"{display_path(path, shown_roots)}:{number}"
            if m.group(1) == MODEL_INCLUDE:
                if model_file is None:
                    out.append("")  # not a custom model's program: nothing here
                    continue
                include(model_file.resolve(), model_file.name, (*stack, path), here, user_search)
                out.append(line_directive(file_id, number + 1))
                continue
            if m.group(1) == LIGHTS_INCLUDE:
                from lighthouse.shaders.light_defines import light_chunks

                for chunk in light_chunks(defines):
                    found_chunk = find_file(chunk, roots)
                    if found_chunk is None:
                        raise ShaderError(f"{here}: the light chunk {chunk} is not in the GLSL folders")
                    include(*found_chunk, (*stack, path), here, roots)
                out.append(line_directive(file_id, number + 1))
                continue
            parent = Path(logical).parent.as_posix()
            try:
                target = find_file(m.group(1), roots, "" if parent == "." else parent)
            except EscapeError as exc:
                folders = ", ".join(f"{r.name}/" for r in roots)
                what = f'#include "{shown_name(m.group(1))}"'
                raise ShaderError(f"{here}: {what} is outside the GLSL folders ({folders}): {exc}") from None
            if target is None:
                raise ShaderError(f'{here}: #include "{shown_name(m.group(1))}" not found')
            # A built-in file the model's file includes searches as every built-in file does.
            ours = roots is user_search and not inside(target[0], real_search)
            include(*target, (*stack, path), here, user_search if ours else search)
            out.append(line_directive(file_id, number + 1))

    include(*found, (), stage_file, search)
    return Assembled(
        "\n".join(out) + "\n",
        tuple(files),
        tuple((k, "" if v is None else str(v)) for k, v in defines.items()),
        model_dir,
    )
