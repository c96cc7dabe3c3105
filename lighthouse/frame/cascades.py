"""Cascaded shadow maps for a directional light (shadow.cascades): the view's depth over the
receivers split into slices, one map a slice, finest first; a fragment reads the first map that
holds it with its kernel (lib/shadows.glsl shadow_cascades).

  splits   the practical scheme (Zhang et al. 2006): each split depth lambda of the way from the
           uniform split to the logarithmic one, d_i = lambda d0 (d1/d0)^(i/n) + (1 - lambda)
           (d0 + (d1 - d0) i/n), over [d0, d1], the depths of the receivers in view
  fit      a slice's map is the square around its bounding sphere, so it keeps its size as the
           camera turns; the sphere's radius is rounded up to a step of RADIUS_STEP, so a small
           move of the camera (which moves d0 and d1 a little) keeps it too
  snapping the square's centre is a whole number of texels in a light space fixed to the world,
           so a moving camera moves the map by whole texels: every texel keeps its place and
           shadow edges stand still (tests/stability/test_shadow_cascades.py measures the shimmer)
  along    each map's depth range reaches every caster over its square, in view or not

How many, and lambda: scene/shadow_cascades.py (the keys' defaults and the auto rule).
"""

from __future__ import annotations

import itertools
import math

import numpy as np

from lighthouse import maths
from lighthouse.scene.shadow_cascades import split_depths

RADIUS_STEP = 1.02  # a slice's sphere radius rounded up to a power of this


def receiver_depths(scene, boxes: list[np.ndarray]) -> tuple[float, float]:
    """(d0, d1): the view-space depths the receivers in view span, within the clip planes."""
    w, h = scene.render.size
    view = scene.view.view_matrix()
    clip = scene.view.projection_matrix(w / h) @ view
    from lighthouse.frame.shadow_fit import in_view  # it imports this module

    seen = [b for b in boxes if in_view(b, clip)] or boxes
    depth = -(np.concatenate(seen) @ view[:3, :3].T + view[:3, 3])[:, 2]
    near, far = scene.view.near, scene.view.far
    return max(float(depth.min()), near), min(float(depth.max()), far)


def slice_corners(frustum: np.ndarray, near: float, far: float, a: float, b: float) -> np.ndarray:
    """(8, 3) world corners of the view volume between view depths a and b: along each of its
    edges from the near plane's corner to the far plane's (frustum: shadow_fit.frustum's corners,
    z the fastest index), where view depth runs linearly with the distance."""
    near_c, far_c = frustum[0::2], frustum[1::2]
    out = []
    for d in (a, b):
        t = (d - near) / (far - near)
        out.append(near_c + t * (far_c - near_c))
    return np.concatenate(out)


def sphere(points: np.ndarray) -> tuple[np.ndarray, float]:
    """A bounding sphere of a slice: its corners' mean (on the view's axis), the farthest corner."""
    c = points.mean(axis=0)
    r = float(np.linalg.norm(points - c, axis=1).max())
    return c, RADIUS_STEP ** math.ceil(math.log(max(r, 1e-9)) / math.log(RADIUS_STEP))


def cascade_views(
    k: int, direction, scene, boxes: list[np.ndarray], res: int, kernel: int, bias, n: int, lam: float
):
    """The n views of directional light ``k``'s cascades, finest (nearest the eye) first."""
    from lighthouse.frame.shadow_fit import _pad, _up, casters_over, frustum, orthographic_view

    d = maths.normalize(np.asarray(direction, dtype=np.float64))
    light = maths.look_at(-d, np.zeros(3), _up(d))  # fixed to the world: the snapping's grid
    d0, d1 = receiver_depths(scene, boxes)
    cuts = split_depths(d0, d1, n, lam)
    corners = frustum(scene)
    casters = [b @ light[:3, :3].T + light[:3, 3] for b in boxes]
    views = []
    for a, b in itertools.pairwise(cuts):
        c, r = sphere(slice_corners(corners, scene.view.near, scene.view.far, a, b))
        half = r * _pad(res, kernel)
        texel = 2.0 * half / res
        mid = (light[:3, :3] @ c + light[:3, 3])[:2]
        mid = np.round(mid / texel) * texel  # whole texels: the map moves as its texels do
        lo, hi = mid - half, mid + half
        z = casters_over(casters, lo, hi)
        views.append(orthographic_view(k, d, light, lo, hi, z, texel, res, kernel, bias, depths=(a, b)))
    return views
