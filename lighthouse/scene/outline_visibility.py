"""Outlines that cannot show: one drawn in the colour of the background it is drawn against.

A hull or wireframe outline is the object's back faces, pushed out or drawn as lines, behind the
object: it shows only beyond the silhouette, over the background. A sobel or canny line straddles
the silhouette, so its outer half lies over the background. In the background's own colour (the
defaults: both black) that part is invisible. A background with alpha < 1 is not a colour the
outline is lost in (the PNG's alpha shows the outline), so only an opaque one is compared.
"""

from __future__ import annotations

from lighthouse.scene.model import POST_OUTLINES, Scene
from lighthouse.scene.source import Source, format_path


def _rgb(color) -> str:
    return "[" + ", ".join(f"{c:g}" for c in color) + "]"


def _where(src: Source, path: tuple) -> str:
    """The colour's own mark, else the outline's, else the first key written in it (a --set)."""
    if path in src.values or path[:-1] in src.values:
        return src.where(path)
    under = sorted((p for p in src.values if p[: len(path) - 1] == path[:-1]), key=len)
    return src.where(under[0] if under else path)


def invisible_outlines(scene: Scene, src: Source, nodes) -> list[str]:
    """A located warning for each place an outline is given the opaque background's colour."""
    bg = scene.render.background_rgba()
    if bg[3] < 1:
        return []
    background = tuple(bg[:3])
    # The outline's colour key (the object's own outline, or the scene's) -> (method, objects).
    places: dict[tuple, tuple[str, list[str]]] = {}
    for node in nodes:
        o = node.outline
        if o is None or tuple(o.color) != background:
            continue
        own = ("objects", node.index, "outline")
        path = (own if any(p[:3] == own for p in src.values) else ("outline",)) + ("color",)
        places.setdefault(path, (o.method, []))[1].append(node.name)
    post = scene.outline
    if post is not None and post.method in POST_OUTLINES and tuple(post.color) == background:
        places[("outline", "color")] = (post.method, [])
    out = []
    for path, (method, names) in places.items():
        if names:
            what = (
                f"a {method} outline lies beyond the silhouette, so where the background is behind it "
                f"the outline of {', '.join(names)} does not show"
            )
        else:
            what = f"the outer half of the {method} lines at a silhouette lies over it and does not show"
        out.append(
            f"{_where(src, path)}: {format_path(path)} {_rgb(background)} equals render.background: "
            f"{what}; change one of them"
        )
    return out
