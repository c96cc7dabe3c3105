"""``lighthouse schema``: the scene file's JSON Schema for editors (docs/scene.schema.json is its output)."""

from __future__ import annotations

from pathlib import Path

import click

from lighthouse.errors import LighthouseError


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
    from lighthouse.scene.schema import schema_text

    text = schema_text()
    if output is None:
        click.echo(text, nl=False)
        return
    from lighthouse.output.atomic import atomic_path

    try:
        with atomic_path(output) as tmp:
            tmp.write_text(text, encoding="utf-8")
    except OSError as exc:
        raise LighthouseError(f"cannot write {output}: {exc.strerror or exc}") from exc
    click.echo(str(output))
