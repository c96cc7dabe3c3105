"""The default camera fitted to what it shows: framed with a margin, and clip planes fitted to the
scene's depth range, so a part 1e-4 or 1e6 units across renders whole with the depth buffer's
precision where the surfaces are.

Framing looks along -Z at the target (the centre of the bounding box). Every vertex must project
inside ``FILL`` of the half-frame on both axes: for a vertex at (x, y, z) relative to the target,
x / (d - z) <= FILL tan(fov_x / 2) gives d >= z + |x| / (FILL tan(fov_x / 2)), and the same for y.
The largest such d is the tightest camera distance (for a sphere this is exactly its tangent cone).
"""

from __future__ import annotations

import math

import numpy as np

FILL = 0.9  # the bounds fill at most 90% of the frame's width or height (the rest is margin)
NEAR_SHARE = 0.5  # near at half the nearest vertex's depth: a curved surface bulges past its vertices
FAR_SHARE = 2.0  # far at twice the farthest (hull outlines are pushed out past the mesh)
MAX_DEPTH_RATIO = 1e5  # fitted planes never ask more of a 24-bit buffer (resolve.py warns past it)


def world_points(nodes) -> np.ndarray:
    """Every vertex of every node in world space, (n, 3) float64."""
    if not nodes:
        return np.zeros((0, 3))
    return np.concatenate(
        [n.mesh.positions.astype(np.float64) @ n.matrix[:3, :3].T + n.matrix[:3, 3] for n in nodes]
    )


def bounds_centre(points: np.ndarray) -> np.ndarray:
    if len(points) == 0:
        return np.zeros(3)
    return (points.min(axis=0) + points.max(axis=0)) / 2


def _extent(points: np.ndarray, target: np.ndarray) -> np.ndarray:
    """Vertices relative to the target, with a floor so that an empty or point-like scene frames
    a unit radius (nothing to bound: the camera still looks at something)."""
    rel = points - target
    if len(rel) == 0 or float(np.abs(rel).max()) < 1e-6:
        return np.array([[1.0, 1.0, 1.0], [-1.0, -1.0, -1.0]]) * max(float(np.abs(rel).max(initial=0)), 1.0)
    return rel


def framed_distance(points: np.ndarray, target: np.ndarray, fov: float, aspect: float) -> float:
    """The distance along +Z from the target at which every vertex projects within FILL."""
    rel = _extent(points, target)
    ty = math.tan(math.radians(fov) / 2)
    tx = ty * aspect
    need = np.maximum(np.abs(rel[:, 0]) / (FILL * tx), np.abs(rel[:, 1]) / (FILL * ty))
    return float(np.max(rel[:, 2] + need))


def framed_height(points: np.ndarray, target: np.ndarray, aspect: float) -> float:
    """Orthographic view height at which every vertex lies within FILL of the frame."""
    rel = _extent(points, target)
    half = max(float(np.abs(rel[:, 1]).max()), float(np.abs(rel[:, 0]).max()) / aspect)
    return 2.0 * half / FILL


def _clip(poly: list[np.ndarray], planes: list[np.ndarray]) -> list[np.ndarray]:
    """Sutherland-Hodgman: the part of a convex polygon where plane . (x, y, d, 1) >= 0 for each."""
    for plane in planes:
        out: list[np.ndarray] = []
        for k, a in enumerate(poly):
            b = poly[(k + 1) % len(poly)]
            fa, fb = plane[:3] @ a + plane[3], plane[:3] @ b + plane[3]
            if fa >= 0:
                out.append(a)
            if (fa >= 0) != (fb >= 0):
                out.append(a + (b - a) * (fa / (fa - fb)))
        poly = out
        if not poly:
            break
    return poly


STRADDLE_LIMIT = 4096  # triangles crossing the eye's plane clipped one by one; past this, the floor


def nearest_visible_depth(tris: np.ndarray, half_x: float, half_y: float, orthographic: bool) -> float:
    """The smallest depth of any triangle's part inside the view frustum (side planes, d > 0), for
    triangles (n, 3, 3) of eye-space (x, y, d). A triangle wholly in front has its smallest depth at
    a vertex; one crossing the eye's plane (a floor under the camera) is clipped to the frustum, since
    its nearest visible point is at none of its vertices. inf where nothing is visible."""
    d = tris[..., 2]
    front = d.min(axis=1) > 0
    best = float(d[front].min()) if front.any() else np.inf
    crossing = tris[(d.max(axis=1) > 0) & ~front]
    if len(crossing) > STRADDLE_LIMIT:
        return 0.0
    if orthographic:  # |x| <= half_x, |y| <= half_y
        planes = [np.array([-1, 0, 0, half_x]), np.array([1, 0, 0, half_x])]
        planes += [np.array([0, -1, 0, half_y]), np.array([0, 1, 0, half_y])]
    else:  # |x| <= d tan(fov_x / 2)
        planes = [np.array([-1, 0, half_x, 0]), np.array([1, 0, half_x, 0])]
        planes += [np.array([0, -1, half_y, 0]), np.array([0, 1, half_y, 0])]
    planes.append(np.array([0.0, 0.0, 1.0, 0.0]))
    for tri in crossing:
        poly = _clip(list(tri), planes)
        if poly:
            best = min(best, min(float(v[2]) for v in poly))
    return best


def fit_planes(nodes, view, aspect: float) -> tuple[float, float]:
    """Clip planes around what the camera sees of the nodes; a plane the scene sets stays as set.

    far sits at FAR_SHARE of the farthest vertex in front of the eye; near at NEAR_SHARE of the
    nearest visible surface, and never closer than far / MAX_DEPTH_RATIO (a camera inside the bounds,
    or on a surface, sees depths down to zero).
    """
    cam = view.camera
    if cam.near is not None and cam.far is not None:
        return cam.near, cam.far
    m = view.view_matrix()
    eye = [
        n.mesh.positions.astype(np.float64) @ (m[:3, :3] @ n.matrix[:3, :3]).T
        + (m[:3, :3] @ n.matrix[:3, 3] + m[:3, 3])
        for n in nodes
    ]
    for e in eye:
        e[:, 2] *= -1  # depth d = -z_eye
    depths = np.concatenate([e[:, 2] for e in eye]) if eye else np.zeros(0)
    front = depths[depths > 0]
    if len(front) == 0:  # nothing in front of the eye: any planes (the empty-image warning says why)
        scale = float(np.abs(depths).max(initial=1.0)) or 1.0
        fit_near, fit_far = scale * 1e-3, scale * 1e3
    else:
        fit_far = float(front.max()) * FAR_SHARE
        ortho = cam.projection == "orthographic"
        half_y = view.height / 2 if ortho else math.tan(math.radians(cam.fov) / 2)
        nearest = min(
            nearest_visible_depth(e[n.mesh.faces], half_y * aspect, half_y, ortho)
            for e, n in zip(eye, nodes, strict=True)
        )
        fit_near = max(
            nearest * NEAR_SHARE if np.isfinite(nearest) else fit_far / FAR_SHARE / 2,
            fit_far / MAX_DEPTH_RATIO,
        )
    if cam.near is None and cam.far is None:
        return fit_near, fit_far
    if cam.near is None:  # far set: fit near below it
        return min(fit_near, cam.far / 10), cam.far
    return cam.near, max(fit_far, cam.near * 10)  # near set: far past it


def why_nothing_visible(nodes, view, aspect: float) -> str:
    """In words, why no object covers a pixel: the first of behind the camera, clipped by near or
    far, outside the frustum (which side) that holds for every vertex; else the objects are smaller
    than a pixel or fall between the frustum's edges."""
    if not nodes:
        return "the scene has no mesh to draw"
    m = view.view_matrix()
    p = world_points(nodes) @ m[:3, :3].T + m[:3, 3]
    d = -p[:, 2]
    cam = view.camera
    planes = f"camera.near {view.near:.3g}, far {view.far:.3g}"
    if np.all(d <= 0):
        return "every object is behind the camera"
    if np.all(d > view.far):
        return f"every object is beyond the far plane ({planes})"
    if np.all(d < view.near):
        return f"every object is nearer than the near plane ({planes})"
    if cam.projection == "orthographic":
        half_y = np.full_like(d, view.height / 2)
    else:
        half_y = np.maximum(d, 0) * math.tan(math.radians(cam.fov) / 2)
    half_x = half_y * aspect
    sides = [("to its left", p[:, 0] < -half_x), ("to its right", p[:, 0] > half_x)]
    sides += [("below it", p[:, 1] < -half_y), ("above it", p[:, 1] > half_y)]
    for side, outside in sides:
        if np.all(outside | (d <= 0)):
            return f"every object is outside the view, {side}"
    return "the objects are outside the view or smaller than a pixel"


__all__ = ["FILL", "fit_planes", "framed_distance", "framed_height", "why_nothing_visible", "world_points"]
