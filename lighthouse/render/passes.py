"""The frame's passes, one list: their order, and which a scene needs (``wanted``).

Render (render/frame.py) and ``--explain`` (render/explain.py) both read this list, so what is
explained is what runs. A pass is a class with ``name``, ``covers`` (it draws objects: the frame's
nothing-visible query counts its samples), a static ``wanted(scene)``, and ``plan(scene)``,
``run(ctx, scene, target)`` (returning a framebuffer to read, or None), ``forget(keep)``,
``drop_program(program)`` and ``release()``; adding a pass is one class and one entry here.
"""

from __future__ import annotations

from lighthouse.scene.resolve import ResolvedScene


def pass_types() -> tuple:
    from lighthouse.render.deferred import GeometryPass, LightingPass
    from lighthouse.render.forward import ForwardPass
    from lighthouse.render.outlines import OutlinePass
    from lighthouse.render.post import PostPass
    from lighthouse.render.shadows import ShadowPass

    # The shadow maps before anything is lit (the lighting passes read them); screen space next,
    # so that objects lit in other spaces and the outlines test against its depth; the
    # post-process last, over everything.
    return (ShadowPass, GeometryPass, LightingPass, ForwardPass, OutlinePass, PostPass)


def pass_label(p, scene: ResolvedScene) -> str:
    """A pass's name as --explain and FrameResult.passes say it: the post-process by its method."""
    return scene.post_outline.method if p.name == "post" else p.name


def passes_for(scene: ResolvedScene) -> list[str]:
    """The names of the passes ``scene`` runs, in order."""
    return [pass_label(t, scene) for t in pass_types() if t.wanted(scene)]


def all_pass_names() -> list[str]:
    from lighthouse.scene.model import POST_OUTLINES

    names = [t.name for t in pass_types() if t.name != "post"]
    return names + list(POST_OUTLINES)
