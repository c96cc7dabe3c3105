"""``lighthouse render``: scenes to PNG or EXR files, all in one process, context and program cache."""

from __future__ import annotations

import re
import time
from collections import Counter
from pathlib import Path

import click

from lighthouse.cli.app import App, pass_app
from lighthouse.cli.options import glsl_option, progress, set_option
from lighthouse.errors import LighthouseError, RenderError, SceneError, internal_error, written_error
from lighthouse.output.formats import NAMES
from lighthouse.output.targets import Target, output_targets
from lighthouse.signals import held


def parse_size(text: str | None) -> str | None:
    """'640x480' -> the --set value '[640, 480]'."""
    if text is None:
        return None
    m = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", text)
    if not m:
        raise SceneError(f"--size {text}: expected WIDTHxHEIGHT, e.g. 512x512")
    return f"[{m.group(1)}, {m.group(2)}]"


def output_paths(
    scenes: list[Path], text: str | None, fmt: str | None, overrides=()
) -> list[tuple[Target, str | None]]:
    """Where each scene is written (lighthouse.output.targets), and its format where it is decided
    before rendering. ``text`` is -o as typed. Two scenes that would write the same file are an
    error here, before anything renders: in a folder only scenes of one stem can collide, so only
    those are loaded now, for their render.format, which then holds for their render."""
    targets = output_targets(text, [s.stem for s in scenes], fmt)
    stems = Counter(t.path for t in targets)
    targets = [
        t.decided(_scene_format(s, overrides)) if t.fmt is None and stems[t.path] > 1 else t
        for s, t in zip(scenes, targets, strict=True)
    ]
    writers: dict[Path, tuple[Path, list[Path]]] = {}  # resolved -> (as shown, scenes)
    for s, t in zip(scenes, targets, strict=True):
        if t.fmt is not None:  # undecided: a stem of its own, or a scene that fails to load
            path = t.final_path(t.fmt)  # whether a file can go there is each write's to say
            writers.setdefault(path.resolve(), (path, []))[1].append(s)
    clashes = [
        f"{', '.join(map(str, group[:-1]))} and {group[-1]} would {'both' if len(group) == 2 else 'all'} "
        f"write {path}"
        for path, group in writers.values()
        if len(group) > 1
    ]
    if clashes:
        raise SceneError(
            f"{'; '.join(clashes)}: nothing was rendered (rename one, or render them to separate folders)"
        )
    return [(t, t.fmt) for t in targets]


def _scene_format(path: Path, overrides) -> str | None:
    """The scene's render.format (after --set), or None when it does not load: the render loop
    loads it again and reports why, as for any scene."""
    from lighthouse.scene import load_scene

    try:
        return load_scene(path, overrides).scene.render.format
    except Exception:  # whatever it is, it is that scene's failure, reported in its turn
        return None


@click.command("render")
@click.argument("scenes", nargs=-1, required=True, type=click.Path(path_type=Path, dir_okay=False))
@click.option(
    "-o",
    "--output",
    "out",
    type=click.Path(),  # a str: a Path would drop the trailing slash that asks for a folder
    default=None,
    help="Output file for one scene (a .png or .exr suffix names the format; none: the format's is "
    "added), or folder for several (each <scene stem>.<format>; two scenes may not write one file). "
    "Default: .",
)
@click.option("--size", default=None, metavar="WxH", help="Override render.size, e.g. 1024x768.")
@click.option(
    "--format",
    "fmt",
    type=click.Choice(NAMES),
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
    targets = output_paths(list(scenes), out, fmt, overrides)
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
                    with held():  # the image and its line on stdout together: a signal waits for both
                        try:
                            path, _ = write_scene_image(scene, image, target, forced_fmt)
                        except OSError as exc:  # a read-only folder, a file where a folder must be, ...
                            why = written_error(exc)
                            raise RenderError(f"{scene_path}: cannot write the image: {why}") from None
                        click.echo(str(path))
                except LighthouseError as exc:
                    if app.traceback:
                        raise
                    app.error(str(exc))
                    app.fail(exc.exit_code)
                    continue
                except Exception as exc:  # a bug: this scene's, reported as such; the batch goes on
                    if app.traceback:
                        raise
                    click.echo(internal_error(exc, scene_path), err=True)
                    app.fail(1)
                    continue
        if verbose:
            s = session.stats
            backend = session.backend_name
            click.echo(
                f"{len(scenes)} scene(s) in {time.perf_counter() - start:.3f} s; 1 context ({backend}); "
                f"{s['programs_compiled']} program(s) compiled, {s['program_hits']} reused",
                err=True,
            )
