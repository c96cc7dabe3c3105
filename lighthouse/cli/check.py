"""``lighthouse check``: consistency checks of a scene's renders; ``--spaces`` renders it with the
lighting in object, world and eye space and reports how far they disagree."""

from __future__ import annotations

from pathlib import Path

import click

from lighthouse.cli.app import App, pass_app
from lighthouse.cli.options import set_option
from lighthouse.errors import RenderError, SceneError

SPACES = ("object", "world", "eye")


def space_overrides(count: int, space: str) -> list[str]:
    """Force one lighting space on the scene and on every object (an object's own space would win)."""
    return [f"shading.space={space}", *(f"objects[{i}].shading.space={space}" for i in range(count))]


@click.command("check")
@click.argument("scene", type=click.Path(path_type=Path, dir_okay=False))
@click.option(
    "--spaces",
    is_flag=True,
    help="Render in object, world and eye space; fail where they disagree beyond 8-bit quantisation.",
)
@set_option
@pass_app
def command(app: App, scene: Path, spaces: bool, sets: tuple[str, ...]) -> None:
    """Check SCENE's renders for consistency (--spaces)."""
    import numpy as np

    from lighthouse.output.encode import to_8bit
    from lighthouse.render import Session
    from lighthouse.scene import load_scene

    if not spaces:
        raise SceneError("check: choose a check (--spaces)")
    count = len(load_scene(scene, sets).scene.objects)
    with Session(app.backend) as session:
        loaded = {s: session.load(scene, [*sets, *space_overrides(count, s)]) for s in SPACES}
        codes = {s: to_8bit(session.render(loaded[s])).astype(int) for s in SPACES}
    worst = 0
    for a, b in (("object", "world"), ("eye", "world"), ("object", "eye")):
        d = int(np.abs(codes[a] - codes[b]).max())
        changed = float((np.abs(codes[a] - codes[b]).max(axis=-1) > 1).mean())
        click.echo(f"{a} vs {b}: largest difference {d} steps (8-bit), {changed:.3%} of pixels beyond 1 step")
        worst = max(worst, d)
    if worst > 1:
        from lighthouse import maths

        skewed = [n.name for n in loaded["object"].nodes if not maths.is_uniform_scale(n.matrix)]
        reason = (
            (
                f": object-space lighting is wrong under the non-uniform scale of {', '.join(skewed)} "
                "(the lights are moved into object space, the normals are not)"
            )
            if skewed
            else ""
        )
        raise RenderError(f"{scene}: the lighting spaces disagree by up to {worst} steps{reason}")
    click.echo("the three lighting spaces agree within 8-bit quantisation")
