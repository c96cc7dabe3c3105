"""The one file-access policy: every path a scene names, and every file those files name, is read
only where it resolves (symlinks followed) inside the folders the scene may read.

A scene is often someone else's (a download, a render farm's submission, a cluster's batch), and an
error that quotes a file, a compile log that prints it or a size in a message would hand its
contents to whoever wrote the scene. So the check comes before the file is opened or even looked
at: a path outside the roots is refused in the same words whether or not anything is there.

The roots, by default: the scene file's folder and the working directory; then the folders the user
names (``--allow-read DIR``, the API's ``allow_read=``, ``LIGHTHOUSE_ALLOW_READ`` as a
``os.pathsep`` list for cluster workers). GLSL files may also come from the GLSL roots (the built-in
``glsl/``, a ``--glsl`` folder): they are source the user chose to compile.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

from lighthouse.errors import SceneError

ENV = "LIGHTHOUSE_ALLOW_READ"
OPTION = "--allow-read DIR"


class AccessError(SceneError):
    """A path outside the folders a scene may read; the message names the path as written."""


def _real(path: Path) -> Path | None:
    try:
        return Path(os.path.realpath(path))
    except (OSError, ValueError):  # a NUL, a name too long
        return None


def env_roots() -> tuple[Path, ...]:
    """The folders ``LIGHTHOUSE_ALLOW_READ`` names (a cluster worker's or a farm's setting)."""
    return tuple(Path(p) for p in os.environ.get(ENV, "").split(os.pathsep) if p.strip())


def inside(path: Path, roots: tuple[Path, ...]) -> bool:
    """Whether the resolved ``path`` is one of ``roots`` (resolved) or below one."""
    return any(path == r or r in path.parents for r in roots)


@dataclass(frozen=True)
class ReadAccess:
    """Where a scene may read: ``base`` is the folder its relative names start from (the scene's
    own), ``roots`` the resolved folders any file must resolve into, ``glsl_roots`` the further
    ones for GLSL source."""

    base: Path
    roots: tuple[Path, ...]
    glsl_roots: tuple[Path, ...] = ()

    @classmethod
    def for_scene(cls, scene_path: Path, allow=(), glsl=()) -> ReadAccess:
        """The policy of a scene file at ``scene_path`` (for a dict or a string: a name in the
        folder its paths are relative to), with the extra folders ``allow`` and the GLSL roots
        ``glsl``."""
        base = Path(scene_path).parent
        found = [_real(p) for p in (base, Path.cwd(), *(Path(a) for a in allow), *env_roots())]
        roots = tuple(dict.fromkeys(r for r in found if r is not None))
        extra = tuple(dict.fromkeys(r for r in (_real(Path(g)) for g in glsl) if r is not None))
        return cls(base, roots, extra)

    def at(self, base: Path) -> ReadAccess:
        """The same roots, relative names starting at ``base`` (a mesh file's own folder)."""
        return ReadAccess(base, self.roots, self.glsl_roots)

    def path(self, name: str | Path, what: str, *, glsl: bool = False) -> Path:
        """``name`` (as the scene or a file wrote it) resolved against ``base``; an AccessError
        naming it as written, and the option that would allow it, where it leads outside the
        roots. Nothing about the file itself is looked at, so nothing about it can be told."""
        written = str(name)
        real = _real(self.base / name)
        roots = self.roots + (self.glsl_roots if glsl else ())
        if real is None or not inside(real, roots):
            from lighthouse.limits import shown_path

            raise AccessError(
                f"{what} '{shown_path(written)}' is outside the folders this scene may read (its own folder "
                f"and the working directory); {OPTION} allows another"
            )
        return real
