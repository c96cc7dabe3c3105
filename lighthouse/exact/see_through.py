"""Transparent surfaces in the reference (alpha_mode: blend; glTF's BLEND): along each eye ray,
every surface of every transparent object in front of the nearest opaque one, composited in its
true order along that ray, farthest first, by "over": c = a c_s + (1 - a) c, alpha = a + (1 - a)
alpha, a the surface's alpha (the material's times the albedo map's).

That is the per-pixel answer; the renderer sorts whole objects by their centres' depth and draws
each object's triangles in their order (frame/forward.py), which is the same only where the
objects do not interpenetrate and none overlaps itself on screen: bench/blend_order.py measures
the difference where they do. A surface's back faces are drawn where the GPU draws them (an open,
double-sided mesh), culled where it culls them (``culled``: a closed object, or a single-sided one).
"""

from __future__ import annotations

import numpy as np

from lighthouse.exact.mesh import nearest_hits, uv_at
from lighthouse.exact.rays import RefObject, _front, _roots, shade_hits
from lighthouse.exact.textures import primitive_uv
from lighthouse.exact.textures import sample as sample_texture

MAX_LAYERS = 16  # a transparent mesh's surfaces along one ray (past them, nothing is composited)


def _sphere_front(o: np.ndarray, d: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Whether each hit on the unit sphere faces the ray: its outward normal (the point) against it."""
    return np.sum((o + t[:, None] * d) * d, axis=1) < 0.0


def layers(obj: RefObject, o: np.ndarray, d: np.ndarray) -> list[np.ndarray]:
    """Ray parameters (N,) of each of a transparent object's drawn surfaces along the object-space
    rays (nan where there is none): every root, less the back faces the GPU culls."""
    if obj.shape != "mesh":  # a sphere's two roots, a plane's one: rays._roots, culled as GL does
        roots = _roots(obj, o, d)
        if not obj.culled:
            return roots
        front = lambda t: _sphere_front(o, d, t) if obj.shape == "sphere" else _front(obj, d, None)  # noqa: E731
        return [np.where(front(np.nan_to_num(t)), t, np.nan) for t in roots]
    out = []
    base, origin, todo = np.zeros(len(o)), o.copy(), np.arange(len(o))
    for _ in range(MAX_LAYERS):
        if not len(todo):
            break
        t, faces = nearest_hits(obj.mesh, origin[todo], d[todo])[:2]
        hit = np.isfinite(t)
        todo, t, faces = todo[hit], t[hit], faces[hit]
        layer = np.full(len(o), np.nan)
        kept = _front(obj, d[todo], faces) if obj.culled else np.ones(len(t), dtype=bool)
        layer[todo[kept]] = base[todo[kept]] + t[kept]
        out.append(layer)
        step = t + 1e-7 * np.maximum(1.0, np.abs(t))  # just past this surface
        base[todo] += step
        origin[todo] = origin[todo] + step[:, None] * d[todo]
    return out


def _alpha(obj: RefObject, o: np.ndarray, d: np.ndarray, t: np.ndarray) -> np.ndarray:
    """(n,) the alpha at each hit: the material's times the albedo map's (its 4th channel)."""
    alpha = np.full(len(t), float(obj.alpha))
    if obj.alpha_map is not None:
        if obj.shape == "mesh":  # this layer's texture coordinates: asked from just before it
            uv = uv_at(obj.mesh, o + (t * (1 - 1e-6))[:, None] * d, d)
        else:
            uv = primitive_uv(obj.uv_shape, o + t[:, None] * d)
        alpha = alpha * sample_texture(obj.alpha_map, uv, obj.albedo_sampler)[:, 0]
    return alpha


def composite(scene, rgba: np.ndarray, ro: np.ndarray, rd: np.ndarray, opaque_t: np.ndarray, visible_depth):
    """``rgba`` (N, 4), the opaque surfaces' (or the background), with every transparent surface
    before them composited over it in its order along each ray."""
    near, far, depth0, depth_rate = visible_depth
    ts, colours, alphas = [], [], []
    for k, obj in enumerate(scene.objects):
        if not obj.blend:
            continue
        inv = scene.inverses[k]
        o, d = ro @ inv[:3, :3].T + inv[:3, 3], rd @ inv[:3, :3].T
        for t in layers(obj, o, d):
            depth = depth0 + t * depth_rate
            with np.errstate(invalid="ignore"):
                ok = np.isfinite(t) & (depth >= near) & (depth <= far) & (t < opaque_t)
                ok &= scene.ortho | (t > 0.0)
            layer_t = np.where(ok, t, np.nan)
            colour = np.zeros((len(t), 3))
            alpha = np.zeros(len(t))
            if ok.any():
                colour[ok] = shade_hits(scene, k, ro[ok], rd[ok], t[ok])[0]
                alpha[ok] = _alpha(obj, o[ok], d[ok], t[ok])
            ts.append(layer_t)
            colours.append(colour)
            alphas.append(alpha)
    if not ts:
        return rgba
    T = np.stack(ts)  # (L, N)
    order = np.argsort(np.where(np.isfinite(T), -T, np.inf), axis=0, kind="stable")  # farthest first
    C, A = np.stack(colours), np.stack(alphas)
    out = rgba.copy()
    cols = np.arange(T.shape[1])
    for j in range(len(T)):
        pick = order[j]
        valid = np.isfinite(T[pick, cols])
        a = np.where(valid, A[pick, cols], 0.0)[:, None]
        out[:, :3] = a * C[pick, cols] + (1.0 - a) * out[:, :3]
        out[:, 3:] = a + (1.0 - a) * out[:, 3:]
    return out
