"""``lighthouse check``: consistency checks of a scene's renders; ``--spaces`` renders it with the
lighting in object, world, eye and screen space and reports how far they disagree (the work is
lighthouse/jobs/space_check.py; this module only prints)."""

from __future__ import annotations

from pathlib import Path

import click

from lighthouse.cli.app import App, pass_app
from lighthouse.cli.options import allow_read_option, set_option
from lighthouse.errors import RenderError, SceneError


@click.command("check")
@allow_read_option
@click.argument("scene", type=click.Path(path_type=Path, dir_okay=False))
@click.option(
    "--spaces",
    is_flag=True,
    help="Render in object, world, eye and screen space; fail where they disagree beyond 8-bit quantisation.",
)
@set_option
@pass_app
def command(app: App, scene: Path, spaces: bool, sets: tuple[str, ...]) -> None:
    """Check SCENE's renders for consistency (--spaces)."""
    from lighthouse.frame import Session
    from lighthouse.jobs.space_check import compare_spaces

    if not spaces:
        raise SceneError("check: choose a check (--spaces)")
    with Session(app.backend) as session:
        report = compare_spaces(session, scene, sets)
    for p in report.pairs:
        if p.largest < 0:
            click.echo(f"{p.a} vs {p.b}: {p.note}")
            continue
        click.echo(
            f"{p.a} vs {p.b}: largest difference {p.largest} steps (8-bit), "
            f"{p.beyond_one:.3%} of pixels beyond 1 step" + (f" ({p.note})" if p.note else "")
        )
    if report.worst > 1:
        reason = (
            f": object-space lighting is wrong under the non-uniform scale of {', '.join(report.skewed)} "
            "(the lights are moved into object space, the normals are not)"
            if report.skewed
            else ""
        )
        raise RenderError(f"{scene}: the lighting spaces disagree by up to {report.worst} steps{reason}")
    click.echo(f"the {report.spaces} lighting spaces agree within 8-bit quantisation")
