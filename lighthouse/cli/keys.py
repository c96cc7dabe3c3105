"""``lighthouse keys``: every scene key with its type, default and meaning, from the model itself."""

from __future__ import annotations

import click

import lighthouse


@click.command("keys")
@click.argument("prefix", required=False, default="")
def command(prefix: str) -> None:
    """Print the scene-key reference as a Markdown table (the README's table is this output).

    PREFIX keeps the keys that start with it, e.g. `lighthouse keys shading.` or `lighthouse keys lights[]`.
    """
    click.echo(lighthouse.key_table(prefix))
