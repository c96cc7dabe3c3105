"""Options several commands share, defined once so their names and help stay the same."""

from __future__ import annotations

from pathlib import Path

import click

set_option = click.option(
    "--set",
    "sets",
    multiple=True,
    metavar="KEY.PATH=VALUE",
    help="Override any scene key, e.g. --set shading.model=phong (repeatable).",
)

glsl_option = click.option(
    "--glsl",
    "glsl_dir",
    type=click.Path(path_type=Path, file_okay=False, exists=True),
    default=None,
    help="A folder of GLSL files that override or add to the built-in glsl/ by name.",
)
