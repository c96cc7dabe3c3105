"""``lighthouse <command>``: a click group with one module per command, and the one error boundary.

Expected failures (LighthouseError) print one line on stderr and exit with their status (2 bad
input, 1 failed render); anything else is a bug, shown with its traceback under --traceback.
"""

from __future__ import annotations

import sys

import click

from lighthouse import __version__
from lighthouse.cli.app import App
from lighthouse.errors import LighthouseError

# Each command's module, imported only when that command is chosen (or listed: --help): a render
# does not pay for bench's, compare's and watch's imports at start-up (issue #29).
COMMANDS = {
    name: f"lighthouse.cli.{module}"
    for name, module in (
        ("render", "render"), ("compare", "compare"), ("merge", "merge"), ("check", "check"),
        ("watch", "watch"), ("bench", "bench"), ("info", "info"), ("shaders", "shaders"),
        ("keys", "keys"), ("schema", "schema"), ("examples", "examples"),
    )
}  # fmt: skip


class _LazyGroup(click.Group):
    """A click group whose commands are COMMANDS' modules' ``command``, imported on first use."""

    def list_commands(self, ctx: click.Context) -> list[str]:
        return list(COMMANDS)

    def get_command(self, ctx: click.Context, name: str) -> click.Command | None:
        if name not in self.commands and name in COMMANDS:
            import importlib

            self.add_command(importlib.import_module(COMMANDS[name]).command, name)
        return self.commands.get(name)


@click.group(cls=_LazyGroup, context_settings={"help_option_names": ["-h", "--help"]})
@click.option(
    "--backend",
    type=click.Choice(["auto", "egl", "osmesa"]),
    default=None,
    envvar="LIGHTHOUSE_BACKEND",
    help="Headless OpenGL backend (default auto: EGL, then OSMesa). Env: LIGHTHOUSE_BACKEND.",
)
@click.option("--traceback", is_flag=True, help="Show the Python traceback of a failure (for debugging).")
@click.version_option(__version__, prog_name="lighthouse")
@click.pass_context
def cli(ctx: click.Context, backend: str | None, traceback: bool) -> None:
    """A command-line shader playground: YAML scenes rendered headless with the classic lighting models."""
    ctx.obj = App(backend=backend, traceback=traceback)
    App.current = ctx.obj




def main(argv: list[str] | None = None) -> None:
    """Run one command. SIGTERM and SIGINT stop it through every cleanup (no temporary or partial
    file is left: lighthouse.signals) and exit 128 + the signal's number: 143 and 130."""
    import signal

    from lighthouse.signals import Terminated, raised

    with raised():
        try:
            _run(argv)
        except Terminated:
            click.echo("terminated", err=True)
            sys.exit(128 + signal.SIGTERM)
        except KeyboardInterrupt:  # one click did not see (inside it, click makes it Abort: _run)
            click.echo("interrupted", err=True)
            sys.exit(128 + signal.SIGINT)


def _run(argv: list[str] | None) -> None:
    try:
        cli.main(args=argv, prog_name="lighthouse", standalone_mode=False)
    except click.exceptions.Abort:
        click.echo("interrupted", err=True)
        sys.exit(130)
    except click.ClickException as exc:
        exc.show()
        sys.exit(exc.exit_code)
    except click.exceptions.Exit as exc:
        sys.exit(exc.exit_code)
    except LighthouseError as exc:
        if App.current and App.current.traceback:
            raise
        click.echo(f"error: {exc}", err=True)
        sys.exit(exc.exit_code)
    except Exception as exc:
        if App.current and App.current.traceback:
            raise
        from lighthouse.errors import internal_error

        click.echo(internal_error(exc), err=True)
        sys.exit(1)
    sys.exit(App.current.exit_code if App.current else 0)
