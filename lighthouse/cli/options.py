"""Options several commands share, defined once so their names and help stay the same."""

from __future__ import annotations

import sys
from contextlib import contextmanager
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


@contextmanager
def progress(items, label: str, show=None):
    """Iterate ``items`` with a progress bar on stderr when it is a terminal and there is more than
    one item; ``show`` names the item in flight."""
    items = list(items)
    if len(items) > 1 and sys.stderr.isatty():
        with click.progressbar(items, label=label, file=sys.stderr, item_show_func=show) as bar:
            yield bar
    else:
        yield iter(items)


def jobs_option(what: str):
    """``-j/--jobs N`` of compare and bench: worker processes, each with its own context, sharing
    ``what`` (render's own default differs: lighthouse/cli/render.py)."""
    return click.option(
        "-j",
        "--jobs",
        type=click.IntRange(1, 256),
        default=1,
        help=f"Worker processes sharing {what}, each with its own context; the results are those of "
        "--jobs 1, the times then measured with the workers sharing the cores (default 1: times alone).",
    )
