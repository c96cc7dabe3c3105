"""``lighthouse keys``: every scene key with its type, default and meaning, from the model itself."""

from __future__ import annotations

import click

from lighthouse.errors import SceneError


@click.command("keys")
@click.argument("prefix", required=False, default="")
def command(prefix: str) -> None:
    """Print the scene-key reference as a Markdown table (the README's table is this output).

    PREFIX keeps the keys that start with it, e.g. `lighthouse keys shading.` or `lighthouse keys lights[]`.
    """
    from lighthouse.scene.keys import key_rows, key_table

    keys = [k for k, *_ in key_rows()]
    if not any(k.startswith(prefix) for k in keys):
        tops = ", ".join(k for k in keys if "." not in k and "[" not in k)
        raise SceneError(f"no scene key starts with '{prefix}' (each starts with one of {tops})")
    click.echo(key_table(prefix=prefix))
