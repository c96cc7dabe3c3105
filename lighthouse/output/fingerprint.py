"""What made an image, as one hash (issue #13, ``render --skip-existing``): the validated scene (its
--set overrides included), the assembled GLSL of every program it compiles (a user's --glsl or
shaders: folder included), the files it read (mesh files, images: their size and modification
time) and the lighthouse version. Written into each image (a PNG text chunk, an EXR header
attribute); a batch resumed with --skip-existing does not render a scene whose output holds its
hash, so a crash or a preempted array task loses no finished work and redoes none.
"""

from __future__ import annotations

import hashlib
from pathlib import Path

KEY = "lighthouse:hash"
# (stage, defines, roots) -> (the files it was assembled from with their stamps, its source's digest):
# assembling every program again cost 6 ms a scene; a hit costs a stat of its files.
_SOURCES: dict[tuple, tuple[tuple, bytes]] = {}
_SOURCES_KEPT = 512


def _stamps(files) -> tuple:
    out = []
    for f in files:
        try:
            st = Path(f).stat()
            out.append((str(f), st.st_size, st.st_mtime_ns))
        except OSError:
            out.append((str(f), None, None))
    return tuple(out)


def _source_digest(stage: str, defines: dict, roots, model=None) -> bytes:
    from lighthouse.shaders import assemble
    from lighthouse.shaders.assemble import defines_key

    key = (stage, defines_key(defines), tuple(roots), model)
    hit = _SOURCES.get(key)
    if hit is not None and _stamps(f for f, _, _ in hit[0]) == hit[0]:
        return hit[1]
    assembled = assemble(stage, defines, roots, model)
    digest = hashlib.sha256(assembled.source.encode()).digest()
    if len(_SOURCES) >= _SOURCES_KEPT:
        _SOURCES.clear()
    _SOURCES[key] = (_stamps(assembled.files), digest)
    return digest


def scene_hash(scene, search=None) -> str:
    from lighthouse import __version__
    from lighthouse.shaders import builtin_glsl_dir, scene_programs

    h = hashlib.sha256()
    h.update(__version__.encode())
    h.update(scene.settings)
    roots = search if search is not None else (scene.glsl_roots or (builtin_glsl_dir(),))
    for _, stages, defines, _, model in scene_programs(scene):
        for stage in stages:
            h.update(_source_digest(stage, defines, roots, model))
    for path in sorted(str(p) for p in scene.files):
        try:
            st = Path(path).stat()
            h.update(f"{path}:{st.st_size}:{st.st_mtime_ns}".encode())
        except OSError:
            h.update(f"{path}:missing".encode())
    return h.hexdigest()


def written_hash(path: Path) -> str | None:
    """The hash an existing image holds, or None (no file, another kind of file, no hash)."""
    from lighthouse.output.formats import FORMATS, format_of_suffix

    fmt = format_of_suffix(path.suffix)
    try:
        value = FORMATS[fmt].read_text(path).get(KEY) if fmt is not None else None
        return value if isinstance(value, str) else None
    except Exception:  # a partial, foreign or unreadable file is one to render again
        return None
