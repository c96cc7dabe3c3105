"""``lighthouse examples``: the example scenes and their files written into a folder."""

from __future__ import annotations

from pathlib import Path

import click

import lighthouse


@click.command("examples")
@click.argument(
    "folder", required=False, default="examples", type=click.Path(path_type=Path, file_okay=False)
)
@click.option("--force", is_flag=True, help="Replace example files already in FOLDER.")
def command(folder: Path, force: bool) -> None:
    """Write the example scenes, with the meshes, textures, ramps and GLSL they use, into FOLDER
    (default: examples); then `lighthouse render FOLDER/*.yaml -o out/` renders them all."""
    written = lighthouse.write_examples(folder, overwrite=force)
    for path in written:
        click.echo(path)
    scenes = sum(p.suffix == ".yaml" for p in written)
    click.echo(f"{scenes} scenes, {len(written)} files in {folder}", err=True)
