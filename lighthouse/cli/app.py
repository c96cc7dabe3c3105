"""The small app object every command receives: global options and the run's exit status."""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import click


@dataclass
class App:
    backend: str | None = None
    traceback: bool = False
    exit_code: int = 0

    current: ClassVar[App | None] = None

    def fail(self, code: int) -> None:
        """Record a failure of one item; the worst status wins, bad input (2) above a failed render (1)."""
        self.exit_code = max(self.exit_code, code)

    @staticmethod
    def warn(message: str) -> None:
        click.echo(f"warning: {message}", err=True)

    @staticmethod
    def error(message: str) -> None:
        click.echo(f"error: {message}", err=True)


pass_app = click.make_pass_decorator(App)
