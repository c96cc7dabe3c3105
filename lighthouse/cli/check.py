"""``lighthouse check``: consistency checks of a scene's renders; ``--spaces`` renders it with the
lighting in object, world, eye and screen space and reports how far they disagree (the work is
lighthouse.check_spaces; this module only prints)."""

from __future__ import annotations

from pathlib import Path

import click

import lighthouse
from lighthouse.cli.app import App, pass_app
from lighthouse.cli.options import allow_read_option, set_option
from lighthouse.errors import RenderError, SceneError


@click.command("check")
@allow_read_option
@click.argument("scene", type=click.Path(path_type=Path, dir_okay=False))
@click.option(
    "--spaces",
    is_flag=True,
    help="Render in object, world, eye and screen space; fail where they disagree beyond 8-bit quantisation.",
)
@set_option
@pass_app
def command(app: App, scene: Path, spaces: bool, sets: tuple[str, ...]) -> None:
    """Check SCENE's renders for consistency (--spaces)."""
    if not spaces:
        raise SceneError("check: choose a check (--spaces)")
    result = lighthouse.check_spaces(scene, set=sets, backend=app.backend)
    for line in result.lines:
        click.echo(line)
    if result.failure is not None:
        raise RenderError(result.failure)
