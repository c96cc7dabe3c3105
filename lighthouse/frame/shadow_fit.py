"""Where each shadowed light's map looks: its views (one for a directional or spot light, six cube
faces for a point light), each fitted to the objects' bounding boxes, and their tiles in the atlas.

Directional: an orthographic box along the light, fitted in light space to the receivers in view
(the objects' bounding boxes that meet the camera's frustum, cut to the frustum's own box) and to
every caster over them (any object whose box overlaps that region along the light, in view or
not), widened by the PCF kernel's reach so that a lookup at the edge stays inside. One map still
covers all the view holds: a huge floor seen out to the far plane spreads the texels thin
(tests/stability/test_shadow_huge_scene.py measures the texel size; cascades are the cure). Spot: a
perspective view over the cone (its outer angle, widened by the kernel's reach). Point: six 90
degree faces. The spot and point views keep the distance to the light (radial depth, shadow/
depth.frag), so near and far only clip: far reaches the farthest bounding box, near is a fixed
fraction of it (NEAR_FRACTION; tests/stability/test_shadow_cube_planes.py).
"""

from __future__ import annotations

import math
import weakref
from dataclasses import dataclass, replace

import numpy as np

from lighthouse import limits, maths
from lighthouse.frame import cascades
from lighthouse.scene import lights as light_types
from lighthouse.scene import shadow_cascades
from lighthouse.scene.lights import TABLE as LIGHT_TYPES
from lighthouse.scene.resolve import ResolvedScene
from lighthouse.scene.shadow_cascades import MAX_CASCADES
from lighthouse.scene.shadow_filters import kernel_width, resolution

NEAR_FRACTION = 1e-4  # of far: radial depth keeps precision, so near may be small (it only clips)
FAR_MARGIN = 1.01
# Cube faces +X, -X, +Y, -Y, +Z, -Z (glsl/lib/shadows.glsl shadow_cube picks them in this order).
CUBE_FACES = (
    ((1, 0, 0), (0, 1, 0)),
    ((-1, 0, 0), (0, 1, 0)),
    ((0, 1, 0), (0, 0, 1)),
    ((0, -1, 0), (0, 0, 1)),
    ((0, 0, 1), (0, 1, 0)),
    ((0, 0, -1), (0, 1, 0)),
)


@dataclass(frozen=True, eq=False)
class ShadowView:
    """One view of a light's map: the matrix from world to its clip space and what a lookup needs."""

    light: int  # index of the light in the scene's lights
    matrix: np.ndarray  # 4x4 world -> clip
    origin: tuple[float, float, float, float]  # shadows.glsl u_shadow_origin
    texel: float  # world units a texel (directional), per unit distance (radial)
    resolution: int
    kernel: int  # texels across the lookup (1: filter none)
    bias: tuple[float, float, float]  # (bias, slope bias, normal offset), texels
    corner: tuple[int, int] = (0, 0)  # its tile's corner in the atlas, texels
    depths: tuple[float, float] | None = None  # a cascade's slice of the view's depth (frame/cascades.py)


@dataclass(frozen=True, eq=False)
class ShadowLayout:
    views: tuple[ShadowView, ...]
    size: tuple[int, int]  # the atlas, texels
    slots: tuple[int, ...]  # per scene light: its first view + 1, 0 where unshadowed
    counts: tuple[int, ...] = ()  # per scene light: its views (a directional light's cascades)


def _boxes(scene: ResolvedScene) -> list[np.ndarray]:
    """(8, 3) world corners of each object's bounding box (its mesh's bounds, kept by the mesh)."""
    out = []
    for node in scene.nodes:
        if len(node.mesh.positions) == 0:
            continue
        lo, hi = node.mesh.bounds
        c = np.array([[x, y, z] for x in (lo[0], hi[0]) for y in (lo[1], hi[1]) for z in (lo[2], hi[2])])
        out.append(c @ node.matrix[:3, :3].T + node.matrix[:3, 3])
    return out


def _corners(boxes: list[np.ndarray]) -> np.ndarray:
    """(8 n, 3) every box's corners."""
    return np.concatenate(boxes) if boxes else np.zeros((1, 3))


def frustum(scene: ResolvedScene) -> np.ndarray:
    """(8, 3) world corners of the camera's view volume (its near and far planes)."""
    w, h = scene.render.size
    clip = scene.view.projection_matrix(w / h) @ scene.view.view_matrix()
    ndc = np.array([[x, y, z, 1.0] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)])
    world = ndc @ np.linalg.inv(clip).T
    return world[:, :3] / world[:, 3:]


def in_view(box: np.ndarray, clip: np.ndarray) -> bool:
    """Whether a bounding box may meet the view volume: not all its corners beyond one clip plane."""
    c = np.c_[box, np.ones(8)] @ clip.T
    w = c[:, 3]
    return not any((c[:, i] > w).all() or (c[:, i] < -w).all() for i in range(3))


def _up(axis: np.ndarray) -> np.ndarray:
    return np.array([1.0, 0.0, 0.0]) if abs(axis[1]) > 0.99 else np.array([0.0, 1.0, 0.0])


def _ortho(l: float, r: float, b: float, t: float, n: float, f: float) -> np.ndarray:  # noqa: E741
    m = np.eye(4)
    m[0, 0], m[1, 1], m[2, 2] = 2 / (r - l), 2 / (t - b), -2 / (f - n)
    m[:3, 3] = -(r + l) / (r - l), -(t + b) / (t - b), -(f + n) / (f - n)
    return m


def _pad(resolution: int, kernel: int) -> float:
    """The factor widening a map so that a kernel centred on its edge stays inside."""
    return 1.0 + 2.0 * (kernel // 2 + 1) / resolution


def _region(scene: ResolvedScene, view: np.ndarray, world: list[np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    """(lo, hi): light-space boxes of the map's region across the light (x, y) and of the objects
    over it along the light (z). Across: the receivers in view, cut to the frustum's box (all
    objects where none is in view). Along: every object whose box overlaps that region, whether in
    view or not, since any of them may cast into it."""
    w, h = scene.render.size
    clip = scene.view.projection_matrix(w / h) @ scene.view.view_matrix()
    boxes = [b @ view[:3, :3].T + view[:3, 3] for b in world]
    seen = [b for b, wb in zip(boxes, world, strict=True) if in_view(wb, clip)] or boxes
    f = frustum(scene) @ view[:3, :3].T + view[:3, 3]
    lo = np.maximum(np.min([b.min(axis=0) for b in seen], axis=0)[:2], f[:, :2].min(axis=0))
    hi = np.minimum(np.max([b.max(axis=0) for b in seen], axis=0)[:2], f[:, :2].max(axis=0))
    if (hi <= lo).any():  # the receivers' boxes meet the view only past its box's corners
        lo, hi = (
            np.min([b.min(axis=0) for b in seen], axis=0)[:2],
            np.max([b.max(axis=0) for b in seen], axis=0)[:2],
        )
    z_lo, z_hi = casters_over(boxes, lo, hi)
    return np.r_[lo, z_lo], np.r_[hi, z_hi]


def casters_over(boxes: list[np.ndarray], lo, hi) -> tuple[float, float]:
    """(lowest, highest) light-space z of the boxes over the square [lo, hi] across the light (of
    every box where none is over it): any of them may cast into it, in view or not."""
    over = [b for b in boxes if (b[:, :2].min(axis=0) <= hi).all() and (b[:, :2].max(axis=0) >= lo).all()]
    depth = np.concatenate(over or boxes)[:, 2]
    return float(depth.min()), float(depth.max())


def orthographic_view(
    k: int, d, view, lo, hi, z, texel: float, res: int, kernel: int, bias, depths=None
) -> ShadowView:
    """The directional view of light ``k`` over the light-space square [lo, hi] (``texel`` its
    side over res) and depths z (low, high), with a hundredth of their span's margin at both ends."""
    span = max(z[1] - z[0], 1e-6)
    near, far = -z[1] - 0.01 * span, -z[0] + 0.01 * span
    proj = _ortho(lo[0], hi[0], lo[1], hi[1], near, far)
    origin = (*map(float, d), -1.0 / (far - near))
    return ShadowView(k, proj @ view, origin, texel, res, kernel, bias, depths=depths)


def directional_view(
    k: int, direction, scene: ResolvedScene, boxes: list[np.ndarray], res: int, kernel: int, bias
) -> ShadowView:
    d = maths.normalize(np.asarray(direction, dtype=np.float64))
    corners = _corners(boxes)
    centre = 0.5 * (corners.min(axis=0) + corners.max(axis=0))
    view = maths.look_at(centre - d, centre, _up(d))
    lo, hi = _region(scene, view, boxes)
    half = 0.5 * (hi[:2] - lo[:2]).max() * _pad(res, kernel)  # square texels
    half = max(half, 1e-6)
    mid = 0.5 * (lo[:2] + hi[:2])
    z = (lo[2], hi[2])
    return orthographic_view(k, d, view, mid - half, mid + half, z, 2 * half / res, res, kernel, bias)


def _radial(k: int, position, axis, up, fov: float, far: float, res: int, kernel: int, bias) -> ShadowView:
    p = np.asarray(position, dtype=np.float64)
    view = maths.look_at(p, p + axis, up)
    proj = maths.perspective(fov, 1.0, far * NEAR_FRACTION, far)
    texel = 2.0 * math.tan(math.radians(fov) / 2.0) / res
    return ShadowView(k, proj @ view, (*map(float, p), 1.0 / far), texel, res, kernel, bias)


def _far(position, corners: np.ndarray) -> float:
    return max(float(np.linalg.norm(corners - position, axis=1).max()) * FAR_MARGIN, 1e-6)


def light_views(
    k: int, light, shadow, scene: ResolvedScene, boxes: list[np.ndarray], room: int = MAX_CASCADES
) -> list[ShadowView]:
    """The views of scene light ``k`` (a world light) with its shadow settings; ``room``: the most
    cascades auto may take (what the scene's other lights leave of the shaders' arrays)."""
    kernel = kernel_width(shadow.filter, shadow.kernel)
    fit = LIGHT_TYPES[light.type].shadow
    res, bias = resolution(shadow, fit.resolution), (shadow.bias, shadow.slope_bias, shadow.normal_offset)
    if fit.projection == "orthographic":
        n = shadow_cascades.count(shadow.cascades, *cascades.receiver_depths(scene, boxes))
        each = resolution(shadow, shadow_cascades.CASCADE_RESOLUTION)  # a cascade's texels a side
        if shadow.cascades == "auto":  # within the arrays, and a quarter of the atlas's budget
            n = min(n, room, max(1, limits.MAX_SHADOW_ATLAS_BYTES // 4 // (4 * each * each)))
        if n == 1:  # one map: fitted tight to the receivers in view (no cascade's sphere)
            return [directional_view(k, light.direction, scene, boxes, res, kernel, bias)]
        return cascades.cascade_views(
            k, light.direction, scene, boxes, each, kernel, bias, n, shadow.cascade_split
        )
    far = _far(light.position, _corners(boxes))
    if fit.projection == "cone":
        half = math.atan(math.tan(math.radians(light.outer)) * _pad(res, kernel))
        axis = maths.normalize(light.direction)
        return [_radial(k, light.position, axis, _up(axis), 2 * math.degrees(half), far, res, kernel, bias)]
    # 90 degrees, widened by the kernel's reach, so that a face's lookups stay in its tile.
    fov = 2 * math.degrees(math.atan(_pad(res, kernel)))
    return [
        _radial(k, light.position, np.array(a, float), np.array(u, float), fov, far, res, kernel, bias)
        for a, u in CUBE_FACES
    ]


def shadow_casters(scene: ResolvedScene) -> list[tuple[int, object]]:
    """(index in scene.lights, its Shadow settings) of every light that casts shadows."""
    return [(k, li.shadow) for k, li in enumerate(scene.lights) if li.shadow is not None]


_layouts: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def shadow_layout(scene: ResolvedScene) -> ShadowLayout | None:
    """The scene's shadow views and atlas (None without a shadowed light), computed once a scene."""
    if scene in _layouts:
        return _layouts[scene]
    casters = shadow_casters(scene)
    layout = None
    if casters:
        boxes = _boxes(scene)  # once a scene, for every light
        views: list[ShadowView] = []
        slots, counts = [0] * len(scene.lights), [0] * len(scene.lights)
        least = [light_types.shadow_views(scene.lights[k]) for k, _ in casters]
        for j, (k, shadow) in enumerate(casters):
            slots[k] = len(views) + 1
            room = limits.SHADOW_VIEWS - len(views) - sum(least[j + 1 :])  # validation kept it >= 1
            views += light_views(k, scene.lights[k], shadow, scene, boxes, room)
            counts[k] = len(views) + 1 - slots[k]
        cell = max(v.resolution for v in views)
        cols = math.ceil(math.sqrt(len(views)))
        rows = math.ceil(len(views) / cols)
        placed = tuple(
            replace(v, corner=((i % cols) * cell, (i // cols) * cell)) for i, v in enumerate(views)
        )
        layout = ShadowLayout(placed, (cols * cell, rows * cell), tuple(slots), tuple(counts))
    _layouts[scene] = layout
    return layout
