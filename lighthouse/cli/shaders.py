"""``lighthouse shaders``: the assembled GLSL of every program a scene needs (no context needed)."""

from __future__ import annotations

from pathlib import Path

import click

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
    from lighthouse.scene import load_scene, resolve
    from lighthouse.shaders import assemble, scene_programs, search_path

    resolved = resolve(load_scene(scene, sets))
    for number, (name, stages, defines, users, model) in enumerate(scene_programs(resolved), start=1):
        click.echo(f"// program {number} ({name} pass): {', '.join(users)}")
        click.echo(f"// defines: {' '.join(k if v is None else f'{k}={v}' for k, v in defines.items())}")
        if only_list:
            continue
        for stage in stages:
            folder = glsl_dir or resolved.glsl_dir  # checked like a render's roots
            src = assemble(stage, defines, search_path(folder), model)
            click.echo(f"// ---- {stage} ({len(src.files)} files: {', '.join(p.name for p in src.files)})")
            click.echo(src.source)
