"""``lighthouse info``: which headless context this machine gives, and its limits."""

from __future__ import annotations

import click

import lighthouse
from lighthouse.cli.app import App, pass_app


@click.command("info")
@pass_app
def command(app: App) -> None:
    """Print the backend, GL_RENDERER, GL_VERSION, max texture size and MSAA samples."""
    for key, value in lighthouse.gpu_info(app.backend).items():
        click.echo(f"{key}: {value}")
