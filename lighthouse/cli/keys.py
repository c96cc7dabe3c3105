"""``lighthouse keys``: every scene key with its type, default and meaning, from the model itself."""

from __future__ import annotations

import click


@click.command("keys")
def command() -> None:
    """Print the scene-key reference as a Markdown table (the README's table is this output)."""
    from lighthouse.scene.keys import key_table

    click.echo(key_table())
