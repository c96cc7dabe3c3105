"""``lighthouse shaders``: the assembled GLSL of every program a scene needs (no context needed)."""

from __future__ import annotations

from pathlib import Path

import click

import lighthouse
from lighthouse.cli.app import App, pass_app
from lighthouse.cli.options import allow_read_option, glsl_option, set_option


@click.command("shaders")
@allow_read_option
@click.argument("scene", type=click.Path(path_type=Path, dir_okay=False))
@set_option
@glsl_option
@click.option(
    "--list", "only_list", is_flag=True, help="List the programs and their defines, not the sources."
)
@pass_app
def command(app: App, scene: Path, sets: tuple[str, ...], glsl_dir: Path | None, only_list: bool) -> None:
    """Print the assembled vertex and fragment sources of each distinct program SCENE compiles."""
    for line in lighthouse.shader_sources(scene, set=sets, glsl=glsl_dir, sources=not only_list):
        click.echo(line)
