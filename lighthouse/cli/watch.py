"""``lighthouse watch``: re-render on every save of the scene, a file it references or a shader it
includes; survive every error; optionally show the result live in a browser (--serve)."""

from __future__ import annotations

from pathlib import Path

import click

import lighthouse
from lighthouse.cli.app import App, pass_app
from lighthouse.cli.options import allow_read_option, glsl_option, set_option


@click.command("watch")
@allow_read_option
@click.argument("scene", type=click.Path(path_type=Path, dir_okay=False))
@click.option(
    "-o",
    "--output",
    "out",
    type=click.Path(path_type=Path, dir_okay=False),
    default=None,
    help="The image kept up to date: a .png or .exr file, or a name the scene's format's suffix is "
    "added to (default <scene stem>.png here).",
)
@glsl_option
@set_option
@click.option(
    "--serve",
    "port",
    type=int,
    is_flag=False,
    flag_value=8000,
    default=None,
    metavar="[PORT]",
    help="Serve a live page on 127.0.0.1:PORT (default 8000; 0 picks a free port).",
)
@pass_app
def command(
    app: App, scene: Path, out: Path | None, glsl_dir: Path | None, sets: tuple[str, ...], port: int | None
) -> None:
    """Watch SCENE and everything it uses; re-render on every change until Ctrl-C."""

    def report(outcome) -> None:
        if outcome.ok:
            click.echo(outcome.line)
        else:
            click.echo(f"error: {outcome.error}", err=True)
            click.echo(outcome.line, err=True)

    lighthouse.watch(
        scene, out, glsl=glsl_dir, set=sets, backend=app.backend, serve=port, raise_errors=app.traceback,
        on_result=report, on_ready=lambda: click.echo("watching (Ctrl-C to stop)", err=True),
        on_serving=lambda address: click.echo(f"serving {address}", err=True),
    )  # fmt: skip
