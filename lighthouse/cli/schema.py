"""``lighthouse schema``: the scene file's JSON Schema for editors (docs/scene.schema.json is its output)."""

from __future__ import annotations

from pathlib import Path

import click

import lighthouse


@click.command("schema")
@click.option(
    "-o",
    "--output",
    type=click.Path(dir_okay=False, path_type=Path),
    default=None,
    help="Write the schema to FILE (atomically) and print its path, instead of printing the schema.",
)
def command(output: Path | None) -> None:
    """Print the JSON Schema (draft 2020-12) of scene files, generated from the scene model.

    Point an editor at it with a first line `# yaml-language-server: $schema=PATH` in a scene.
    """
    if output is None:
        click.echo(lighthouse.scene_schema(), nl=False)
        return
    click.echo(str(lighthouse.write_schema(output)))
