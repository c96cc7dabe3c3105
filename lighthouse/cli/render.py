"""``lighthouse render``: scenes to PNG or EXR files, all in one process, context and program cache."""

from __future__ import annotations

import re
import time
from pathlib import Path

import click

from lighthouse.cli.app import App, pass_app
from lighthouse.cli.options import glsl_option, progress, set_option
from lighthouse.errors import LighthouseError, RenderError, SceneError


def parse_size(text: str | None) -> str | None:
    """'640x480' -> the --set value '[640, 480]'."""
    if text is None:
        return None
    m = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", text)
    if not m:
        raise SceneError(f"--size {text}: expected WIDTHxHEIGHT, e.g. 512x512")
    return f"[{m.group(1)}, {m.group(2)}]"


def output_paths(scenes: list[Path], text: str | None, fmt: str | None) -> list[tuple[Path, str | None]]:
    """Where each scene is written, and its format when the command line decides it. ``text`` is -o
    as typed: a trailing slash (which a Path would drop) asks for a folder."""
    out = None if text is None else Path(text)
    folder = out is None or out.is_dir() or text.endswith(("/", "\\")) or len(scenes) > 1
    if not folder:
        suffix = out.suffix.lower().lstrip(".")
        if fmt and suffix and suffix != fmt:
            raise SceneError(f"-o {out}: the suffix .{suffix} contradicts --format {fmt}")
        return [(out, fmt or (suffix if suffix in ("png", "exr") else None))]
    base = out or Path(".")
    if base.exists() and not base.is_dir():
        raise SceneError(f"-o {out}: several scenes need a folder, and this is a file")
    if not base.exists() and base.suffix.lower() in (".png", ".exr"):
        # Made as a folder, this would hide every image inside something named like one image.
        raise SceneError(
            f"-o {out}: {len(scenes)} scenes need a folder, not an image file name "
            f"(e.g. -o {out.with_suffix('')}/)"
        )
    stems = [s.stem for s in scenes]
    dupes = {s for s in stems if stems.count(s) > 1}
    if dupes:
        raise SceneError(
            f"scenes share the name {', '.join(sorted(dupes))}: they would overwrite each other in {base}"
        )
    return [(base / s.stem, fmt) for s in scenes]  # suffix added once the scene's format is known


@click.command("render")
@click.argument("scenes", nargs=-1, required=True, type=click.Path(path_type=Path, dir_okay=False))
@click.option(
    "-o",
    "--output",
    "out",
    type=click.Path(),  # a str: a Path would drop the trailing slash that asks for a folder
    default=None,
    help="Output file for one scene, or folder for several (each <scene stem>.<format>). Default: .",
)
@click.option("--size", default=None, metavar="WxH", help="Override render.size, e.g. 1024x768.")
@click.option(
    "--format",
    "fmt",
    type=click.Choice(["png", "exr"]),
    default=None,
    help="Override render.format (default: the -o suffix, else the scene's).",
)
@set_option
@glsl_option
@click.option(
    "--explain",
    is_flag=True,
    help="Print each object's tessellation (and detail: auto's choice), the "
    "programs and passes, and what was not compiled.",
)
@click.option(
    "--strict",
    is_flag=True,
    help="Fail a scene (exit 1, nothing written) whose image shows nothing, instead of warning.",
)
@click.option(
    "-v", "--verbose", is_flag=True, help="Report the context, program cache and timings on stderr."
)
@pass_app
def command(
    app: App,
    scenes: tuple[Path, ...],
    out: str | None,
    size: str | None,
    fmt: str | None,
    sets: tuple[str, ...],
    glsl_dir: Path | None,
    explain: bool,
    strict: bool,
    verbose: bool,
) -> None:
    """Render SCENES (YAML) to PNG or EXR; a failing scene is reported and the others still render."""
    from lighthouse.output.scene_image import write_scene_image
    from lighthouse.render import Session
    from lighthouse.shaders import search_path

    overrides = list(sets) + ([f"render.size={parse_size(size)}"] if size else [])
    targets = output_paths(list(scenes), out, fmt)
    start = time.perf_counter()
    with Session(app.backend, search_path(glsl_dir) if glsl_dir else None) as session:
        items = list(zip(scenes, targets, strict=True))
        with progress(items, "rendering") as bar:
            for scene_path, (target, forced_fmt) in bar:
                try:
                    scene = session.load(scene_path, overrides)
                    for w in scene.warnings:
                        app.warn(w)
                    if explain:
                        from lighthouse.render.explain import explain as explain_lines

                        click.echo("\n".join(explain_lines(scene)))
                    image = session.render(scene)
                    empty = session.nothing_visible(scene)
                    if empty and strict:
                        raise RenderError(empty)
                    if empty:
                        app.warn(empty)
                    path, _ = write_scene_image(scene, image, target, forced_fmt)
                except LighthouseError as exc:
                    if app.traceback:
                        raise
                    app.error(str(exc))
                    app.fail(exc.exit_code)
                    continue
                click.echo(str(path))
        if verbose:
            s = session.stats
            backend = session._gpu.backend if session._gpu else "none"
            click.echo(
                f"{len(scenes)} scene(s) in {time.perf_counter() - start:.3f} s; 1 context ({backend}); "
                f"{s['programs_compiled']} program(s) compiled, {s['program_hits']} reused",
                err=True,
            )
