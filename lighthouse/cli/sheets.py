"""What compare and merge share: a scene's sheet (or one part of its cells) made by the Python API
with the command's options, and a sheet and its table written and their paths printed."""

from __future__ import annotations

from pathlib import Path

import click

import lighthouse
from lighthouse.cli.app import App
from lighthouse.cli.options import progress, size_sets
from lighthouse.signals import held


def _cells(items):
    """The cells, with a progress bar on a terminal."""
    with progress(items, "cells") as bar:
        yield from bar


def _keywords(app: App, sets, size, reference, diff, baseline, floats, jobs, flip=False) -> dict:
    """lighthouse.compare's and compare_part's keywords from the options."""
    return dict(
        reference=reference is not None, diff=diff, baseline=baseline, set=sets + size_sets(size), jobs=jobs,
        keep_floats=floats, progress=_cells, raise_errors=app.traceback, flip=flip,
    )  # fmt: skip


def compared(
    app: App, scene_path: Path, varies, sets, size, reference, diff, baseline, floats=False, jobs: int = 1,
    flip: bool = False,
) -> lighthouse.Sheet:
    """The sheet of lighthouse.compare with the options; its cells' warnings said."""
    keywords = _keywords(app, sets, size, reference, diff, baseline, floats, jobs, flip)
    with lighthouse.Session(app.backend) as session:
        sheet = lighthouse.compare(scene_path, varies, session=session, **keywords)
    for w in sheet.warnings:
        app.warn(w)
    return sheet


def scene_sheet(app: App, scene_path: Path, *options) -> tuple:
    """(the sheet's content, its table), as ``compared`` makes them: what the tests look into."""
    sheet = compared(app, scene_path, *options)
    return sheet.content, sheet.table


def scene_part(
    app: App, scene_path, varies, sets, size, reference, diff, baseline, floats, jobs, part, sheet_path,
    flip: bool = False,
) -> Path:
    """One part of an array job's comparison: its cells rendered, written for lighthouse merge."""
    keywords = _keywords(app, sets, size, reference, diff, baseline, floats, jobs, flip)
    with lighthouse.Session(app.backend) as session:
        return lighthouse.compare_part(
            scene_path, varies, (part.index, part.count), sheet_path, session=session, on_warning=app.warn,
            **keywords,
        )  # fmt: skip


def publish(app: App, sheet: lighthouse.Sheet, sheet_path: Path, chosen: str, json_path: Path | None) -> None:
    """The sheet and its table written (a signal once the sheet is written waits for its table),
    their paths printed, and each failed cell an error (exit 1: the sheet has its error tile)."""
    with held():
        click.echo(str(sheet.save(sheet_path, chosen)))
        if json_path is not None:
            click.echo(str(sheet.save_table(json_path)))
    failed = [c for c in sheet.table["cells"] if c.get("failed")]
    for c in failed:
        app.error(f"cell {c['label']}: {c['failed']}")
    if failed:
        app.fail(1)
