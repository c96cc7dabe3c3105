"""What lighthouse can say about scenes and this machine, from Python: the scene keys' table, the
scene file's JSON Schema, the GLSL a scene compiles, the headless context's description, and the
lighting-space check. ``lighthouse keys``, ``schema``, ``shaders``, ``info`` and ``check`` print
these calls' results.

    import lighthouse
    print(lighthouse.key_table("shading."))
    lighthouse.gpu_info()["GL_RENDERER"]
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

from lighthouse.errors import LighthouseError, SceneError


def key_table(prefix: str = "") -> str:
    """Every scene key starting with ``prefix`` (e.g. "shading." or "lights[]") with its type,
    default and meaning, as a Markdown table (the README's table is this); an error where none does."""
    from lighthouse.scene.keys import key_rows
    from lighthouse.scene.keys import key_table as table

    keys = [k for k, *_ in key_rows()]
    if not any(k.startswith(prefix) for k in keys):
        tops = ", ".join(k for k in keys if "." not in k and "[" not in k)
        raise SceneError(f"no scene key starts with '{prefix}' (each starts with one of {tops})")
    return table(prefix=prefix)


def scene_schema() -> str:
    """The JSON Schema (draft 2020-12) of scene files, generated from the scene model."""
    from lighthouse.scene.schema import schema_text

    return schema_text()


def write_schema(path: str | Path) -> Path:
    """The scene files' JSON Schema written to ``path`` atomically; returns the path."""
    from lighthouse.output.atomic import atomic_path

    path = Path(path)
    text = scene_schema()
    try:
        with atomic_path(path) as tmp:
            tmp.write_text(text, encoding="utf-8")
    except OSError as exc:
        raise LighthouseError(f"cannot write {path}: {exc.strerror or exc}") from exc
    return path


def shader_sources(
    scene: str | Path, *, set: Sequence[str] = (), glsl: str | Path | None = None, sources: bool = True
) -> Iterator[str]:
    """The lines of each distinct program the scene file ``scene`` compiles: a header naming its
    pass and users, its defines, then (``sources``) each stage's assembled GLSL, from ``glsl``'s
    folder over the built-in one. No context is needed; the lines come as each is assembled."""
    from lighthouse.scene import load_scene, resolve
    from lighthouse.shaders import assemble, scene_programs, search_path

    resolved = resolve(load_scene(Path(scene), list(set)))
    for number, (name, stages, defines, users, model) in enumerate(scene_programs(resolved), start=1):
        yield f"// program {number} ({name} pass): {', '.join(users)}"
        yield f"// defines: {' '.join(k if v is None else f'{k}={v}' for k, v in defines.items())}"
        if not sources:
            continue
        for stage in stages:
            folder = glsl or resolved.glsl_dir  # checked like a render's roots
            src = assemble(stage, defines, search_path(folder), model)
            yield f"// ---- {stage} ({len(src.files)} files: {', '.join(p.name for p in src.files)})"
            yield src.source


def gpu_info(backend: str | None = None) -> dict[str, object]:
    """The headless context this machine gives (``backend``: "egl", "osmesa" or None, auto): its
    backend, GL_RENDERER, GL_VERSION, max texture size and MSAA samples."""
    from lighthouse.gpu.context import create_context

    with create_context(backend) as gpu:
        return dict(gpu.info())


@dataclass(frozen=True)
class SpaceCheck:
    """``check_spaces``'s result: a line per pair of spaces compared (the last saying they agree),
    and ``failure``, why they disagree (None where they agree within 8-bit quantisation)."""

    lines: list[str]
    failure: str | None


def check_spaces(scene: str | Path, *, set: Sequence[str] = (), backend: str | None = None) -> SpaceCheck:
    """The scene file ``scene`` rendered with its lighting in object, world, eye and screen space,
    and how far each pair disagrees (in 8-bit steps)."""
    from lighthouse.frame import Renderer
    from lighthouse.jobs.space_check import compare_spaces

    with Renderer(backend) as session:
        report = compare_spaces(session, Path(scene), list(set))
    lines = []
    for p in report.pairs:
        if p.largest < 0:
            lines.append(f"{p.a} vs {p.b}: {p.note}")
            continue
        lines.append(
            f"{p.a} vs {p.b}: largest difference {p.largest} steps (8-bit), "
            f"{p.beyond_one:.3%} of pixels beyond 1 step" + (f" ({p.note})" if p.note else "")
        )
    if report.worst > 1:
        reason = (
            f": object-space lighting is wrong under the non-uniform scale of {', '.join(report.skewed)} "
            "(the lights are moved into object space, the normals are not)"
            if report.skewed
            else ""
        )
        return SpaceCheck(
            lines, f"{scene}: the lighting spaces disagree by up to {report.worst} steps{reason}"
        )
    lines.append(f"the {report.spaces} lighting spaces agree within 8-bit quantisation")
    return SpaceCheck(lines, None)
