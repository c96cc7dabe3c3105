"""``lighthouse watch``: re-render on every save of the scene, a file it references or a shader it
includes; survive every error; optionally show the result live in a browser (--serve)."""

from __future__ import annotations

from pathlib import Path

import click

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
    from lighthouse.live.renderer import LiveRenderer
    from lighthouse.live.watch import watch
    from lighthouse.output.targets import file_target

    # -o as render reads it (its suffix names the format, or the scene's format adds one), checked
    # before the first render; LiveRenderer writes through the same rule.
    target = file_target(out, None).path if out else Path(f"{scene.stem}.png")
    live = LiveRenderer(scene, target, glsl_dir, app.backend, sets)
    live.traceback = app.traceback
    state = server = None
    if port is not None:
        from lighthouse.live.server import LiveState, serve

        state = LiveState()
        server = serve(state, port)
        live.keep_png = True
        click.echo(f"serving http://127.0.0.1:{server.server_address[1]}/", err=True)

    def report(outcome) -> None:
        if outcome.ok:
            click.echo(outcome.line)
        else:
            click.echo(f"error: {outcome.error}", err=True)
            click.echo(outcome.line, err=True)
        publish(outcome)

    def publish(outcome) -> None:
        if state is not None:
            clock = live.clock.message() if live.clock is not None else None
            state.publish(live.version, live.png if outcome.ok else None, outcome.error, outcome.line, clock)

    def idle() -> None:
        """An animated scene's playback in the page: the frame due, after what the page asked."""
        outcome = live.tick(*state.controls.take())
        if outcome is not None:
            publish(outcome)

    try:
        report(live.update())
        ready = lambda: click.echo("watching (Ctrl-C to stop)", err=True)  # noqa: E731
        watch(live, report, ready=ready, idle=idle if state is not None else None)
    except KeyboardInterrupt:
        pass
    finally:
        if state is not None:
            state.close()
            server.shutdown()
        live.close()
