"""``lighthouse info``: which headless context this machine gives, and its limits."""

from __future__ import annotations

import click

from lighthouse.cli.app import App, pass_app


@click.command("info")
@pass_app
def command(app: App) -> None:
    """Print the backend, GL_RENDERER, GL_VERSION, max texture size and MSAA samples."""
    from lighthouse.gpu.context import create_context

    with create_context(app.backend) as gpu:
        for key, value in gpu.info().items():
            click.echo(f"{key}: {value}")
