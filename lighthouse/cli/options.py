"""Options several commands share, defined once so their names and help stay the same."""

from __future__ import annotations

import re
import sys
from contextlib import contextmanager
from pathlib import Path

import click

import lighthouse
from lighthouse.errors import SceneError

set_option = click.option(
    "--set",
    "sets",
    multiple=True,
    metavar="KEY.PATH=VALUE",
    help="Override any scene key, e.g. --set shading.model=phong (repeatable).",
)


def _folder(ctx: click.Context, param: click.Parameter, value):
    """An existing folder: click's ``file_okay=False`` lets a device (/dev/null) through."""
    for folder in value if isinstance(value, tuple) else (value,) * (value is not None):
        if not folder.is_dir():
            raise click.BadParameter(f"'{folder}' is not a folder", ctx, param)
    return value


glsl_option = click.option(
    "--glsl",
    "glsl_dir",
    type=click.Path(path_type=Path, file_okay=False, exists=True),
    callback=_folder,
    default=None,
    help="A folder of GLSL files that override or add to the built-in glsl/ by name.",
)


def _allow_read(ctx: click.Context, param: click.Parameter, folders: tuple[Path, ...]) -> None:
    """Each folder added to LIGHTHOUSE_ALLOW_READ of this process: the one setting every Session
    reads (lighthouse/scene/access.py), so worker processes (--jobs) inherit it and a Dask batch
    sends it with each task, without each command handing it down."""
    _folder(ctx, param, folders)
    lighthouse.allow_reading(*folders)


allow_read_option = click.option(
    "--allow-read",
    type=click.Path(path_type=Path, file_okay=False, exists=True),
    multiple=True,
    expose_value=False,
    callback=_allow_read,
    metavar="DIR",
    help="A folder the scene may read files from beyond its own folder and the working directory "
    "(repeatable; env LIGHTHOUSE_ALLOW_READ, a path list). Scenes read nothing else.",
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


def flip_option(what: str):
    """``--flip`` of compare and bench: NVIDIA's FLIP beside RMSE (lighthouse/metrics.py flip_mean)."""
    return click.option(
        "--flip",
        is_flag=True,
        help=f"{what}'s NVIDIA FLIP (perceptual, 0 to 1) beside its RMSE; needs the optional "
        "flip-evaluator package (pip install 'lighthouse-shader[flip]').",
    )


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


def size_sets(text: str | None) -> list[str]:
    """--size WxH as the --set of render.size: '640x480' -> ['render.size=[640, 480]']; none: []."""
    if not text:
        return []
    m = re.fullmatch(r"\s*(\d+)\s*[xX]\s*(\d+)\s*", text)
    if not m:
        raise SceneError(f"--size {text}: expected WIDTHxHEIGHT, e.g. 512x512")
    return [f"render.size=[{m.group(1)}, {m.group(2)}]"]
