"""The frame's passes, one list and one interface: their order, and which a scene needs.

Render (frame/frame.py) and ``--explain`` (frame/explain.py) both read this list, so what is
explained is what runs. Every pass is built from the frame's one ``PassResources`` and has the
``Pass`` interface below; what one pass makes for a later one (the shadow atlas the lighting reads,
the post-process's image that the frame reads instead of its target) is published in the draw's
``outputs``, a mapping made fresh for each draw, not wired between passes by the frame. Adding a
pass is one class and one entry in ``pass_types``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, ClassVar, Protocol, runtime_checkable

from lighthouse.scene.resolve import ResolvedScene

# What a pass publishes in a draw's outputs for the passes after it and for the frame.
SHADOW_ATLAS = "shadow_atlas"  # the shadow pass's depth atlas (lib/shadows.glsl reads it)
IMAGE = "image"  # a framebuffer holding the frame's image in place of its target's colour


@dataclass(frozen=True)
class PassResources:
    """What every pass is built from: the context and the frame's shared caches."""

    ctx: Any
    programs: Any  # gpu/programs.ProgramCache
    meshes: Any  # gpu/meshes.MeshBuffers
    textures: Any  # gpu/textures.TextureCache


@runtime_checkable
class Pass(Protocol):
    name: ClassVar[str]  # as --explain and FrameResult.passes say it (the post-process: its method)
    covers: ClassVar[bool]  # it draws objects: the frame's nothing-visible query counts its samples

    def __init__(self, res: PassResources) -> None: ...

    @staticmethod
    def wanted(scene: ResolvedScene) -> bool: ...

    def plan(self, scene: ResolvedScene) -> Any:
        """Compile and upload what ``scene`` needs, once per scene (kept until ``forget``)."""

    def run(self, scene: ResolvedScene, target, outputs: dict[str, Any]) -> None:
        """Draw ``scene`` into ``target`` (gpu/targets.py), reading and publishing ``outputs``."""

    def forget(self, keep: ResolvedScene | None = None) -> None: ...

    def drop_program(self, program) -> None: ...

    def release(self) -> None: ...


def pass_types() -> tuple:
    from lighthouse.frame.deferred import GeometryPass, LightingPass
    from lighthouse.frame.forward import ForwardPass
    from lighthouse.frame.outlines import OutlinePass
    from lighthouse.frame.post import PostPass
    from lighthouse.frame.shadows import ShadowPass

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
