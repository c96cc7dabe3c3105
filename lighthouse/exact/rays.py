"""Exact NumPy ray caster: the ground truth the OpenGL renderer is tested against.

One ray per pixel centre is intersected analytically with unit spheres and unit planes carried
by arbitrary invertible affine matrices, so hit positions are exact and normals come from the
analytic surface (not from a tessellated mesh or interpolated vertex normals). A mesh file's
triangles are exact as they are: exact/mesh.py casts rays at them and interpolates their
vertex normals and colours. Cameras, lights, lighting models and the two-sided rule follow
docs/conventions.md line by line.

The module imports only NumPy, the standard library, exact/mesh.py, exact/area.py (area
lights' closed form and quadrature) and exact/area_specular.py (their specular methods, in
NumPy); an adapter converts the app's scene
into the Ref* types below, so the reference shares no code with the renderer it checks.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import ArrayLike

from lighthouse.exact import area as reference_area
from lighthouse.exact import area_specular as reference_area_specular
from lighthouse.exact import physical as reference_physical
from lighthouse.exact.mesh import RefMesh, nearest_hits, surface, tangent_at, uv_at
from lighthouse.exact.textures import primitive_uv
from lighthouse.exact.textures import sample as sample_texture

Vec3 = tuple[float, float, float]
# N.L at or below this is the unlit side (glsl/lib/common.glsl: float rounding of a light in the
# surface's plane must not switch a specular term on).
TERMINATOR_EPS = 1e-5
# Points x lights shaded at once. Runs of lights spare small images the per-light overhead of NumPy
# calls; kept small so that a run's arrays stay in the cache (4096 lights on 96x72 pixels: 3.2 s
# one light at a time, 3.2 s at 2^14, 3.7 s at 2^16, 6.7 s at 2^21; the arithmetic is the cost).
RUN_VALUES = 2**14
MODELS = ("lambert", "half-lambert", "phong", "blinn-phong", "cel", "gooch", "cel-gooch", "physical")
AREA_LIGHTS = ("rect", "disk")
# The models whose diffuse is max(0, N.L): an area light is cut to their horizon (conventions.md).
HORIZON_CLIPPED = ("lambert", "phong", "blinn-phong", "physical")
# The models each area-light specular method serves (scene/area_methods.py's lobes); the others
# see the light along its vector irradiance.
AREA_METHOD_MODELS = {
    "representative": ("phong", "blinn-phong"),
    "sampled": ("phong", "blinn-phong"),
    "ltc": ("phong", "blinn-phong", "physical"),
}


@dataclass(frozen=True)
class RefCamera:
    position: Vec3
    target: Vec3
    up: Vec3
    fov: float = 45.0
    near: float = 0.1
    far: float = 100.0
    projection: str = "perspective"
    height: float = 2.0


@dataclass(frozen=True)
class RefMaterial:
    color: Vec3
    ka: float
    kd: float
    ks: float
    shininess: float
    metallic: float = 0.0  # physical
    roughness: float = 0.5
    emissive: Vec3 = (0.0, 0.0, 0.0)  # added after lighting, every model


@dataclass(frozen=True, eq=False)
class RefNPR:
    """The non-photorealistic models' parameters: a baked ramp table (entry i for I' in
    [i/n, (i+1)/n)), Gooch's colours and weights, and cel's specular threshold."""

    ramp: np.ndarray | None = None  # (n, 3)
    cool: Vec3 = (0.0, 0.0, 1.0)
    warm: Vec3 = (1.0, 1.0, 0.0)
    b: float = 0.4
    y: float = 0.4
    alpha: float = 0.2
    beta: float = 0.6
    reserialize: bool = True
    cel_specular: float | None = None


@dataclass(frozen=True, eq=False)
class RefObject:
    shape: str
    matrix: np.ndarray
    material: RefMaterial
    model: str
    blinn_exponent: float = 4.0
    two_sided: bool = True
    npr: RefNPR | None = None
    mesh: RefMesh | None = None  # shape "mesh": its triangles (exact/mesh.py)
    area: tuple[str, int] = ("representative", 16)  # shading.area_method and area_samples
    # An albedo map: (H, W, 3) linear texels (exact/textures.py), its wrap, and the primitive whose
    # analytic texture coordinates it reads (sphere, icosphere, plane; a mesh's are its own).
    albedo: np.ndarray | None = None
    albedo_sampler: object = "repeat"  # scene/samplers.py: a Sampler, or a wrap alone
    uv_shape: str | None = None
    # A cut-out (alpha_mode: mask): not there where alpha (times the map's alpha, (H, W, 1)) is
    # under the cutoff, for the eye's rays and the shadow rays alike; None: opaque.
    alpha_cutoff: float | None = None
    alpha: float = 1.0
    alpha_map: np.ndarray | None = None
    # Single-sided (material.double_sided false) and open: the eye's rays pass through its back
    # faces (the authored winding's back, as GL culls them); shadow rays do not, as the shadow pass
    # draws both faces.
    culled: bool = False
    # A mesh file's occlusion map ((H, W, 1) linear, with its strength) and emissive map ((H, W, 3)
    # linear), read at the mesh's texture coordinates each with its own wrap.
    occlusion: tuple[np.ndarray, str, float] | None = None
    emissive_map: tuple[np.ndarray, str] | None = None
    metal_rough: tuple[np.ndarray, str] | None = None  # (H, W, 4) linear: B metalness, G roughness
    # A mesh file's normal map ((H, W, 3) linear, its wrap and scale), in its mesh's tangent frame.
    normal_map: tuple[np.ndarray, str, float] | None = None
    # Transparent (alpha_mode: blend): alpha (times the albedo map's) composites it over what is
    # behind it along each ray; its culled back faces are the GPU's (culled above).
    blend: bool = False
    second_maps: tuple[str, ...] = ()  # the maps read at the mesh's second set (RefMesh.uvs2)


@dataclass(frozen=True)
class RefLight:
    type: str
    color: Vec3
    intensity: float = 1.0
    position: Vec3 = (0.0, 0.0, 0.0)
    direction: Vec3 = (0.0, -1.0, 0.0)
    attenuation: Vec3 = (1.0, 0.0, 0.0)
    inner: float = 15.0
    outer: float = 25.0
    range: float | None = None  # point and spot: the window's zero (docs/conventions.md); None: unbounded
    up: Vec3 = (0.0, 0.0, -1.0)  # rect and disk: the height edge's direction (direction: the normal)
    size: tuple[float, float] = (1.0, 1.0)  # rect: width, height
    radius: float = 0.5  # disk
    shadow: bool = False  # cast shadows: ray-cast from each surface point toward the light


@dataclass(frozen=True, eq=False)
class RefImage:
    rgba: np.ndarray
    mask: np.ndarray
    object_index: np.ndarray
    position: np.ndarray
    normal: np.ndarray


def _normalize(v: ArrayLike) -> np.ndarray:
    """Unit vectors along the last axis; zero-length vectors stay 0 instead of NaN."""
    v = np.asarray(v, dtype=np.float64)
    n = np.linalg.norm(v, axis=-1, keepdims=True)
    return np.divide(v, n, out=np.zeros(np.broadcast_shapes(v.shape, n.shape)), where=n > 0)


def _dot(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Dot product along the last axis, keeping it as length 1 for broadcasting."""
    return np.sum(a * b, axis=-1, keepdims=True)


def _basis(camera: RefCamera) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """gluLookAt's eye, side s, true up u and forward f (the eye looks along f, i.e. -z)."""
    eye = np.asarray(camera.position, dtype=np.float64)
    f = _normalize(np.asarray(camera.target, dtype=np.float64) - eye)
    s = _normalize(np.cross(f, np.asarray(camera.up, dtype=np.float64)))
    return eye, s, np.cross(s, f), f


def view_matrix(camera: RefCamera) -> np.ndarray:
    """gluLookAt(position, target, up) as a 4x4 float64 matrix for column vectors."""
    eye, s, u, f = _basis(camera)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    m[:3, 3] = -(m[:3, :3] @ eye)
    return m


def projection_matrix(camera: RefCamera, aspect: float) -> np.ndarray:
    """gluPerspective(fov, aspect, near, far), or glOrtho of the camera's height box."""
    n, f = float(camera.near), float(camera.far)
    m = np.zeros((4, 4))
    if camera.projection == "perspective":
        c = 1.0 / math.tan(math.radians(camera.fov) / 2.0)
        m[0, 0], m[1, 1] = c / aspect, c
        m[2, 2], m[2, 3] = (f + n) / (n - f), 2.0 * f * n / (n - f)
        m[3, 2] = -1.0
    elif camera.projection == "orthographic":
        top = camera.height / 2.0
        m[0, 0], m[1, 1] = 1.0 / (top * aspect), 1.0 / top
        m[2, 2], m[2, 3] = -2.0 / (f - n), -(f + n) / (f - n)
        m[3, 3] = 1.0
    else:
        raise ValueError(f"unknown projection {camera.projection!r}")
    return m


def _pixel_ndc(size: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
    """(H, W) NDC x and y of the pixel centres, row 0 at the top."""
    w, h = size
    x = (np.arange(w) + 0.5) / w * 2.0 - 1.0
    y = 1.0 - (np.arange(h) + 0.5) / h * 2.0
    return np.meshgrid(x, y)


def camera_rays(camera: RefCamera, size: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
    """World-space (H, W, 3) ray origins and unit directions through the pixel centres."""
    eye, s, u, f = _basis(camera)
    x, y = (a[..., None] for a in _pixel_ndc(size))
    aspect = size[0] / size[1]
    if camera.projection == "perspective":
        ty = math.tan(math.radians(camera.fov) / 2.0)
        d = _normalize(x * (ty * aspect) * s + y * ty * u + f)
        return np.broadcast_to(eye, d.shape).copy(), d
    if camera.projection == "orthographic":
        top = camera.height / 2.0
        # Origins lie on the eye plane (eye depth 0); a negative near makes t < 0 hits visible.
        o = eye + x * (top * aspect) * s + y * top * u
        return o, np.broadcast_to(f, o.shape).copy()
    raise ValueError(f"unknown projection {camera.projection!r}")


def _window(d: np.ndarray, light_range: np.ndarray) -> np.ndarray:
    """The range window clamp(1 - (d/range)^4, 0, 1)^2, 1 for an unbounded light (range inf)."""
    return np.clip(1.0 - (d / light_range) ** 4, 0.0, 1.0) ** 2


def _lights(lights: Sequence[RefLight], P: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Unit vectors L toward k lights of one type and the radiance arriving at P, both (k, ..., 3)."""
    lead = (len(lights),) + (1,) * (P.ndim - 1)

    def each(values) -> np.ndarray:  # one row per light, broadcasting against P
        a = np.asarray(values, dtype=np.float64)
        return a.reshape(lead + a.shape[1:])

    kind = lights[0].type
    color = each([np.asarray(li.color, dtype=np.float64) * li.intensity for li in lights])
    shape = (len(lights),) + P.shape
    if kind == "directional":
        L = -_normalize(each([li.direction for li in lights]))
        return np.broadcast_to(L, shape), np.broadcast_to(color, shape)
    if kind not in ("point", "spot"):
        raise ValueError(f"unknown light type {kind!r}")
    delta = each([li.position for li in lights]) - P
    d = np.linalg.norm(delta, axis=-1, keepdims=True)
    L = _normalize(delta)
    c, lin, q = (each([li.attenuation[j] for li in lights])[..., None] for j in range(3))
    radiance = color / np.maximum(c + lin * d + q * d * d, 1e-6)
    reach = each([math.inf if li.range is None else li.range for li in lights])[..., None]
    radiance = radiance * _window(d, reach)
    if kind == "spot":
        ci = each([math.cos(math.radians(li.inner)) for li in lights])[..., None]
        co = each([math.cos(math.radians(li.outer)) for li in lights])[..., None]
        x = _dot(-L, _normalize(each([li.direction for li in lights])))
        t = np.clip((x - co) / np.maximum(ci - co, 1e-6), 0.0, 1.0)
        radiance = radiance * (t * t * (3.0 - 2.0 * t))
    return L, radiance


def _area_lights(lights: Sequence[RefLight], P: np.ndarray, N: np.ndarray, clip: bool):
    """Each area light as conventions.md defines it for every model: one direction F/|F| and the
    radiance L |F|, F its vector irradiance per unit radiance at P (clipped to N's horizon for the
    models whose diffuse is max(0, N.L)); both (k, ..., 3)."""
    flat_p = P.reshape(-1, 3)
    flat_n = np.broadcast_to(N, P.shape).reshape(-1, 3) if clip else None
    L, radiance = [], []
    for li in lights:
        F = reference_area.vector_irradiance(flat_p, flat_n, li).reshape(P.shape)
        f = np.linalg.norm(F, axis=-1, keepdims=True)
        L.append(np.divide(F, f, out=np.zeros_like(F), where=f > 0))
        radiance.append(np.asarray(li.color, dtype=np.float64) * li.intensity * f)
    return np.array(L), np.array(radiance)


def _area_specular(model, P, N, V, lights, material: RefMaterial, albedo, blinn_exponent: float, area):
    """sum over area lights of L times the method's specular (conventions.md): the Phong family's
    ks times its lobe's; physical's F-weighted."""
    flat = [np.broadcast_to(x, P.shape).reshape(-1, 3) for x in (P, N, V)]
    method, samples = area
    a = max(float(material.shininess), 0.0)
    out = np.zeros(P.shape)
    for li in lights:
        if method == "ltc":
            rough = np.broadcast_to(material.roughness, P.shape[:-1] + (1,)).reshape(-1)
            width = reference_area_specular.ltc_width(model, a, blinn_exponent, rough)
            both = reference_area_specular.ltc(model, *flat, li, width).reshape(P.shape[:-1] + (2,))
            if model == "physical":
                f0 = reference_physical.DIELECTRIC_F0 * (1.0 - material.metallic) + albedo * material.metallic
                s = f0 * (both[..., :1] - both[..., 1:]) + both[..., 1:]
            else:
                s = material.ks * both[..., :1]
        elif method == "sampled":
            s = material.ks * reference_area_specular.sampled(model, *flat, li, a, blinn_exponent, samples)
        else:
            s = material.ks * reference_area_specular.representative(model, *flat, li, a, blinn_exponent)
        s = s.reshape(P.shape[:-1] + (-1,))
        out += s * (np.asarray(li.color, dtype=np.float64) * li.intensity)
    return out


def _batches(lights: Sequence[RefLight], points: int):
    """The lights in runs of one type, each at most as long as keeps a run's arrays near 2^21 values:
    thousands of lights are shaded a run at a time, not one by one."""
    most = max(1, RUN_VALUES // max(points, 1))
    run: list[RefLight] = []
    for light in lights:
        if run and (light.type != run[0].type or len(run) == most):
            yield run
            run = []
        run.append(light)
    if run:
        yield run


def shade(
    model: str,
    P: ArrayLike,
    N: ArrayLike,
    V: ArrayLike,
    material: RefMaterial,
    lights: Sequence[RefLight],
    blinn_exponent: float = 4.0,
    npr: RefNPR | None = None,
    area: tuple[str, int] = ("representative", 16),
) -> np.ndarray:
    """Linear rgb (..., 3) of a lighting model of conventions.md at points P, normals N, views V;
    ``area``: the Phong family's specular method under area lights (shading.area_method, samples)."""
    if model not in MODELS:
        raise ValueError(f"unknown lighting model {model!r}")
    P = np.asarray(P, dtype=np.float64)
    N, V = _normalize(N), _normalize(V)
    shape = np.broadcast_shapes(P.shape, N.shape, V.shape)
    P = np.broadcast_to(P, shape)
    albedo = np.asarray(material.color, dtype=np.float64)
    out = np.zeros(shape)
    if model in ("phong", "blinn-phong", "cel"):
        out += material.ka * albedo
    if model == "physical":
        out += reference_physical.ambient(albedo, material.metallic, material.ka)
    out += np.asarray(material.emissive, dtype=np.float64)
    npr = npr or RefNPR()
    # A negative exponent would make 0^a infinite; conventions only define a >= 0.
    a = max(float(material.shininess), 0.0)
    points = math.prod(shape[:-1])
    for run in _batches(lights, points):
        if run[0].type in AREA_LIGHTS:
            L, radiance = _area_lights(run, P, N, model in HORIZON_CLIPPED)
            if model in AREA_METHOD_MODELS[area[0]]:  # the diffuse exact, the specular by the method
                NL = _dot(N, L)
                if model == "physical":
                    out += (radiance * _physical(N, V, L, NL, albedo, material, specular=False)).sum(axis=0)
                else:
                    diffuse = replace(material, ks=0.0)
                    out += _direct(model, N, V, L, NL, radiance, albedo, diffuse, a, blinn_exponent, npr).sum(
                        axis=0
                    )
                out += _area_specular(model, P, N, V, run, material, albedo, blinn_exponent, area)
                continue
        else:
            L, radiance = _lights(run, P)  # (k, ..., 3): the sums below add over the run's axis 0
        NL = _dot(N, L)
        out += _direct(model, N, V, L, NL, radiance, albedo, material, a, blinn_exponent, npr).sum(axis=0)
    return out


def _physical(N, V, L, NL, albedo, material: RefMaterial, specular: bool = True):
    return reference_physical.reflected(
        N, V, L, NL, albedo, material.metallic, material.roughness, TERMINATOR_EPS, specular
    )


def _direct(model, N, V, L, NL, radiance, albedo, material: RefMaterial, a, blinn_exponent, npr: RefNPR):
    """Each light's reflection, (k, ..., 3), for the lights of a run."""
    if model == "lambert":
        return radiance * albedo * np.maximum(NL, 0.0)
    if model == "physical":
        return radiance * _physical(N, V, L, NL, albedo, material)
    if model == "half-lambert":
        return radiance * albedo * _serialized(NL, L)
    if model == "cel":
        return radiance * albedo * _ramp(npr.ramp, _serialized(NL, L)) + _cel_band(
            N, L, V, NL, radiance, material.ks, max(blinn_exponent, 0.0) * a, npr
        )
    if model in ("gooch", "cel-gooch"):
        t = _serialized(NL, L)
        if model == "cel-gooch":
            t = _ramp(npr.ramp, t)[..., :1]
        if npr.reserialize:
            t = 0.5 * t + 0.25
        k_cool = npr.b * np.asarray(npr.cool) + npr.alpha * albedo
        k_warm = npr.y * np.asarray(npr.warm) + npr.beta * albedo
        out = radiance * ((1.0 - t) * k_cool + t * k_warm)
        if model == "cel-gooch":  # Gooch's highlights over the blend: cel's band
            out = out + _cel_band(N, L, V, NL, radiance, material.ks, max(blinn_exponent, 0.0) * a, npr)
        return out
    if model == "phong":
        base, e = _dot(2.0 * NL * N - L, V), a
    else:
        base, e = _dot(N, _normalize(L + V)), max(float(blinn_exponent), 0.0) * a
    lit = NL > TERMINATOR_EPS
    s = np.where(lit, np.power(np.maximum(base, 0.0), e), 0.0)
    return radiance * np.where(lit, material.kd * albedo * NL + material.ks * s, 0.0)


def _cel_band(N, L, V, NL, radiance, ks: float, e: float, npr: RefNPR) -> np.ndarray | float:
    """cel's hard-edged specular band: k_s where (N.H)^e reaches the threshold, on the lit side."""
    if npr.cel_specular is None:
        return 0.0
    spec = np.power(np.clip(_dot(N, _normalize(L + V)), 0.0, 1.0), e)
    return radiance * ks * ((NL > TERMINATOR_EPS) & (spec >= npr.cel_specular))


def _serialized(NL: np.ndarray, L: np.ndarray) -> np.ndarray:
    """I' = 0.5 N.L + 0.5, and 0 where L = 0 (a light on the surface is no light)."""
    return np.where(_dot(L, L) > 0.0, np.clip(0.5 * NL + 0.5, 0.0, 1.0), 0.0)


def _ramp(table: np.ndarray | None, x: np.ndarray) -> np.ndarray:
    """The baked ramp's entry for I' = x: floor(x * n), clamped."""
    if table is None:
        raise ValueError("cel models need a ramp table")
    n = len(table)
    index = np.clip(np.floor(x[..., 0] * n).astype(np.int64), 0, n - 1)
    return np.asarray(table, dtype=np.float64)[index]


def _roots(obj: RefObject, o: np.ndarray, d: np.ndarray) -> list[np.ndarray]:
    """Ray parameters (N,) of the object-space hits, nan where a root does not exist."""
    if obj.shape == "sphere":
        a = np.sum(d * d, axis=-1)
        b = np.sum(o * d, axis=-1)
        c = np.sum(o * o, axis=-1) - 1.0
        disc = b * b - a * c
        hit = (disc >= 0.0) & (a > 0.0)
        # Stable quadratic: q = -(b + sign(b) sqrt(disc)); roots q/a and c/q.
        q = -(b + np.copysign(np.sqrt(np.where(hit, disc, 0.0)), b))
        t1 = np.divide(q, a, out=np.full_like(a, np.nan), where=hit)
        t2 = np.divide(c, q, out=t1.copy(), where=hit & (q != 0.0))
        return [t1, t2]
    if obj.shape == "plane":
        dy = d[:, 1]
        with np.errstate(over="ignore", invalid="ignore"):  # a ray all but parallel: t past float64, no hit
            t = np.divide(-o[:, 1], dy, out=np.full_like(dy, np.nan), where=dy != 0.0)
            p = o + np.nan_to_num(t)[:, None] * d
        inside = (np.abs(p[:, 0]) <= 1.0) & (np.abs(p[:, 2]) <= 1.0)
        return [np.where(inside, t, np.nan)]
    if obj.shape == "mesh":
        return [nearest_hits(obj.mesh, o, d)[0]]
    raise ValueError(f"unknown shape {obj.shape!r}")


# Cut-out layers a ray steps through on a mesh before it gives up (a hit past them is not seen).
MAX_CUT_LAYERS = 16


def _uv(obj: RefObject, o: np.ndarray, d: np.ndarray, t: np.ndarray) -> np.ndarray:
    return uv_at(obj.mesh, o, d) if obj.shape == "mesh" else primitive_uv(obj.uv_shape, o + t[:, None] * d)


def _kept(obj: RefObject, o: np.ndarray, d: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Whether the hits at t (object space rays; t finite) are drawn: alpha at or over the cutoff."""
    alpha = np.full(len(t), obj.alpha)
    if obj.alpha_map is not None:
        alpha = alpha * sample_texture(obj.alpha_map, _uv(obj, o, d, t), obj.albedo_sampler)[:, 0]
    return alpha >= obj.alpha_cutoff


def _front(obj: RefObject, d: np.ndarray, faces: np.ndarray | None) -> np.ndarray:
    """Whether each hit (a mesh's ``faces``, or the plane's) is on its front side: its authored
    winding's normal against the ray, as GL culls."""
    if obj.shape == "plane":
        return d[:, 1] <= 0.0  # the plane's front is +y, its object space's
    p = np.asarray(obj.mesh.positions, dtype=np.float64)[np.asarray(obj.mesh.faces, dtype=np.int64)[faces]]
    return np.sum(np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0]) * d, axis=1) <= 0.0


def _drawn_roots(obj: RefObject, o: np.ndarray, d: np.ndarray, eye: bool = False) -> list[np.ndarray]:
    """_roots less the points a cut-out leaves out and, for the eye's rays (``eye``), the back
    faces a single-sided object culls; on a mesh, the nearest drawn hit, found by stepping past each
    one left out (nearest_hits gives the nearest alone)."""
    roots = _roots(obj, o, d)
    cull = eye and obj.culled
    if obj.alpha_cutoff is None and not cull:
        return roots
    if obj.shape != "mesh":
        out = []
        for t in roots:
            t = t.copy()
            hit = np.isfinite(t)
            kept = np.ones(int(hit.sum()), dtype=bool)
            if obj.alpha_cutoff is not None:
                kept &= _kept(obj, o[hit], d[hit], t[hit])
            if cull:
                kept &= _front(obj, d[hit], None)
            t[np.flatnonzero(hit)[~kept]] = np.nan
            out.append(t)
        return out
    found = np.full(len(o), np.nan)
    base, origin = np.zeros(len(o)), o.copy()
    todo = np.arange(len(o))
    for _ in range(MAX_CUT_LAYERS):
        if not len(todo):
            break
        t, faces = nearest_hits(obj.mesh, origin[todo], d[todo])[:2]
        hit = np.isfinite(t)
        todo, t, faces = todo[hit], t[hit], faces[hit]
        kept = np.ones(len(t), dtype=bool)
        if obj.alpha_cutoff is not None:
            kept &= _kept(obj, origin[todo], d[todo], t)
        if cull:
            kept &= _front(obj, d[todo], faces)
        found[todo[kept]] = base[todo[kept]] + t[kept]
        todo, t = todo[~kept], t[~kept]
        step = t + 1e-7 * np.maximum(1.0, np.abs(t))  # just past the cut-out triangle
        base[todo] += step
        origin[todo] = origin[todo] + step[:, None] * d[todo]
    return [found]


# A shadow ray starts this far along (relative to the point's distance from the origin, at least
# 1e-6 world units): past the surface it leaves, whose own root is at t = 0 up to rounding.
SHADOW_T_MIN = 1e-6


def visible(objects: Sequence[RefObject], inverses, p: np.ndarray, light: RefLight) -> np.ndarray:
    """(n,) whether each point of ``p`` sees ``light``: no object's surface on the segment toward a
    point or spot light, or on the ray against a directional light's travel (exact: analytic roots)."""
    if light.type == "directional":
        d = np.broadcast_to(-_normalize(light.direction), p.shape)
        t_max = np.full(len(p), np.inf)
    else:
        delta = np.asarray(light.position, dtype=np.float64) - p
        t_max = np.linalg.norm(delta, axis=-1)
        d = _normalize(delta)
    return _clear(objects, inverses, p, d, t_max)


def sees(objects: Sequence[RefObject], inverses, p: np.ndarray, n: np.ndarray, light: RefLight) -> np.ndarray:
    """(n,) a shadowed light's visibility at points ``p`` of shading normals ``n``: visible(), on the
    side the normal faces. A surface's side facing away is in its own shadow, a closed object's (its
    far side lies on the ray anyway) and an open one's alike (a plane's unlit side is behind the
    plane, which the ray, leaving the plane at t = 0, cannot see)."""
    p = np.asarray(p, dtype=np.float64)
    if light.type == "directional":
        toward = np.broadcast_to(-np.asarray(light.direction, dtype=np.float64), p.shape)
    else:
        toward = np.asarray(light.position, dtype=np.float64) - p
    return visible(objects, inverses, p, light) & (np.sum(n * toward, axis=-1) > 0.0)


def _clear(objects: Sequence[RefObject], inverses, p: np.ndarray, d: np.ndarray, t_max) -> np.ndarray:
    """(n,) whether no object's surface lies on each ray p + t d, t in (t_min, t_max)."""
    t_min = SHADOW_T_MIN * np.maximum(1.0, np.linalg.norm(p, axis=-1))
    seen = np.ones(len(p), dtype=bool)
    for obj, inv in zip(objects, inverses, strict=True):
        o, dd = p @ inv[:3, :3].T + inv[:3, 3], d @ inv[:3, :3].T
        for t in _drawn_roots(obj, o, dd):
            with np.errstate(invalid="ignore"):
                seen &= ~((t > t_min) & (t < t_max))
    return seen


def area_visibility(
    objects: Sequence[RefObject], inverses, p: np.ndarray, n: np.ndarray, light: RefLight, cells: int = 8
) -> np.ndarray:
    """(m,) the share of a rect or disk light's irradiance at each point of ``p`` (normals ``n``)
    that reaches it unoccluded: the emitter sampled at cells x cells stratified points (the cells of
    reference_area.quadrature), each weighted by cos at the surface x cos at the light / d^2 and
    counted where its segment is clear. lighthouse draws area lights unshadowed; this measures
    what that leaves out (tests/stability/test_area_unshadowed.py)."""
    from lighthouse.exact.area import frame

    nrm, x, y = frame(light.direction, light.up)
    c = np.asarray(light.position, dtype=np.float64)
    s = (np.arange(cells) + 0.5) / cells
    a, b = (g.ravel() for g in np.meshgrid(s, s))
    if light.type == "rect":
        q = c + ((a - 0.5) * light.size[0])[:, None] * x + ((b - 0.5) * light.size[1])[:, None] * y
    else:  # equal-area polar cells
        r, t = light.radius * np.sqrt(a), 2.0 * np.pi * b
        q = c + (r * np.cos(t))[:, None] * x + (r * np.sin(t))[:, None] * y
    total, lit = np.zeros(len(p)), np.zeros(len(p))
    for point in q:
        delta = point - p
        dist = np.linalg.norm(delta, axis=-1)
        d = delta / dist[:, None]
        w = np.maximum(np.sum(d * n, axis=-1), 0.0) * np.maximum(-(d @ nrm), 0.0) / dist**2
        total += w
        lit += np.where(_clear(objects, inverses, p, d, dist), w, 0.0)
    return np.divide(lit, total, out=np.ones(len(p)), where=total > 0)


def mapped_normal(n: np.ndarray, tangent: np.ndarray, uv: np.ndarray, normal_map) -> np.ndarray:
    """glTF 3.9.3 in object space: the map's texel t, (2 t - 1) with x and y times the scale, as
    coordinates in the frame (T, B, N): N the unit shading normal, T the tangent's part across N
    (unit), B = sign(w) N x T (3.7.2.1). Returns the unit mapped normal, (N, 3)."""
    texels, wrap, scale = normal_map
    m = (2.0 * sample_texture(texels, uv, wrap) - 1.0) * np.array([scale, scale, 1.0])
    n = _normalize(n)
    t = _normalize(tangent[:, :3] - n * _dot(n, tangent[:, :3]))
    b = np.where(tangent[:, 3:] < 0.0, -1.0, 1.0) * np.cross(n, t)
    return _normalize(m[:, :1] * t + m[:, 1:2] * b + m[:, 2:] * n)


def render_reference(
    camera: RefCamera,
    objects: Sequence[RefObject],
    lights: Sequence[RefLight],
    size: tuple[int, int],
    background: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0),
) -> RefImage:
    """Ray-cast the scene at size (width, height): shaded rgba plus hit masks, positions, normals.
    A transparent object's surfaces (``blend``) are composited per ray over the nearest opaque one,
    in their own order along it (exact/see_through.py); the masks and normals are the opaque ones'."""
    w, h = size
    eye, _, _, f = _basis(camera)
    ortho = camera.projection == "orthographic"
    ro, rd = (a.reshape(-1, 3) for a in camera_rays(camera, size))
    depth0, depth_rate = (ro - eye) @ f, rd @ f
    best_t = np.full(w * h, np.inf)
    best_k = np.full(w * h, -1, dtype=np.int32)
    inverses = [np.linalg.inv(np.asarray(obj.matrix, dtype=np.float64)) for obj in objects]
    for k, (obj, inv) in enumerate(zip(objects, inverses, strict=True)):
        if obj.blend:
            continue  # composited over the opaque surfaces, below
        o, d = ro @ inv[:3, :3].T + inv[:3, 3], rd @ inv[:3, :3].T
        for t in _drawn_roots(obj, o, d, eye=True):
            depth = depth0 + t * depth_rate
            # Each root is clipped on its own, like GL: a near plane cutting a sphere shows its back.
            ok = (depth >= camera.near) & (depth <= camera.far) & (ortho | (t > 0.0))
            better = ok & (t < best_t)
            best_t[better], best_k[better] = t[better], k
    hit = best_k >= 0
    P = np.full((w * h, 3), np.nan)
    N = np.full((w * h, 3), np.nan)
    rgb = np.zeros((w * h, 3))
    scene = _Scene(objects, inverses, lights, eye, f, ortho)
    for k in range(len(objects)):
        sel = best_k == k
        if sel.any():
            rgb[sel], P[sel], N[sel] = shade_hits(scene, k, ro[sel], rd[sel], best_t[sel])
    rgba = np.empty((w * h, 4))
    rgba[:] = np.asarray(background, dtype=np.float64)
    rgba[hit, :3], rgba[hit, 3] = rgb[hit], 1.0
    if any(obj.blend for obj in objects):
        from lighthouse.exact.see_through import composite

        visible_depth = (camera.near, camera.far, depth0, depth_rate)
        rgba = composite(scene, rgba, ro, rd, best_t, visible_depth)
    return RefImage(
        rgba=rgba.reshape(h, w, 4).astype(np.float32),
        mask=hit.reshape(h, w),
        object_index=best_k.reshape(h, w),
        position=P.reshape(h, w, 3),
        normal=N.reshape(h, w, 3),
    )


@dataclass(frozen=True, eq=False)
class _Scene:
    """What shading a hit reads besides the hit: every object (for shadow rays), the lights, the eye."""

    objects: Sequence[RefObject]
    inverses: list[np.ndarray]
    lights: Sequence[RefLight]
    eye: np.ndarray
    forward: np.ndarray
    ortho: bool


def shade_hits(scene: _Scene, k: int, o: np.ndarray, d: np.ndarray, t: np.ndarray):
    """(rgb, position, normal) of object ``k``'s surface at world rays (o, d) hit at ``t`` (each
    finite): its normal, texture maps, lights and shadows."""
    obj, inv = scene.objects[k], scene.inverses[k]
    t = t[:, None]
    p = o + t * d
    material = obj.material
    o_obj, d_obj = o @ inv[:3, :3].T + inv[:3, 3], d @ inv[:3, :3].T
    if obj.shape == "mesh" and (obj.alpha_cutoff is not None or obj.culled or obj.blend):
        # The hit may lie behind cut-out, culled or other transparent layers: ask the mesh from
        # just before it.
        o_obj = o_obj + (t * (1 - 1e-6)) * d_obj
    if obj.shape == "sphere":
        n_obj = o_obj + t * d_obj
    elif obj.shape == "mesh":
        n_obj, back, colors = surface(obj.mesh, o_obj, d_obj)
        if colors is not None:  # a colour per point: shade broadcasts it like the uniform one
            material = replace(material, color=np.asarray(material.color) * colors)
    else:
        n_obj = np.broadcast_to([0.0, 1.0, 0.0], p.shape)
    maps = (obj.albedo, obj.occlusion, obj.emissive_map, obj.metal_rough, obj.normal_map)
    if any(m is not None for m in maps):  # the texture coordinates, found once for every map
        if obj.shape == "mesh":
            uv = uv_at(obj.mesh, o_obj, d_obj)
        else:
            uv = primitive_uv(obj.uv_shape, o_obj + t * d_obj)
    # The second set, where some of a file's maps read it.
    uv2 = uv_at(obj.mesh, o_obj, d_obj, second=True) if obj.second_maps else None
    at = lambda kind: uv2 if kind in obj.second_maps else uv  # noqa: E731
    if obj.albedo is not None:  # the map's texel at this point multiplies the colour
        texel = sample_texture(obj.albedo, uv, obj.albedo_sampler)
        material = replace(material, color=np.asarray(material.color, dtype=np.float64) * texel)
    if obj.occlusion is not None:  # glTF 3.9.4: the ambient term times 1 + strength (R - 1)
        texels, wrap, strength = obj.occlusion
        r = sample_texture(texels, at("occlusion"), wrap)[:, :1]
        material = replace(material, ka=material.ka * (1.0 + strength * (r - 1.0)))
    if obj.emissive_map is not None:  # the emissive factor times the map's (linear) colour
        texels, wrap = obj.emissive_map
        texel = sample_texture(texels, at("emissive"), wrap)
        material = replace(material, emissive=np.asarray(material.emissive, dtype=np.float64) * texel)
    if obj.metal_rough is not None:  # the physical model's factors times the map's B and G
        texels, wrap = obj.metal_rough
        texel = sample_texture(texels, at("metallic-roughness"), wrap)
        metallic, roughness = material.metallic * texel[:, 2:3], material.roughness * texel[:, 1:2]
        material = replace(material, metallic=metallic, roughness=roughness)
    if obj.normal_map is not None:  # the object-space normal the map gives, moved as any normal
        n_obj = mapped_normal(n_obj, tangent_at(obj.mesh, o_obj, d_obj), uv, obj.normal_map)
    n = _normalize(n_obj @ inv[:3, :3])  # row-vector form of inv(M3).T @ n
    if obj.shape == "plane" and obj.two_sided:
        n = np.where(_dot(n, d) > 0.0, -n, n)
    if obj.shape == "mesh" and obj.two_sided:  # GL's gl_FrontFacing: the winding, not the normal
        n = np.where(back[:, None], -n, n)
    v = np.broadcast_to(-scene.forward, p.shape) if scene.ortho else _normalize(scene.eye - p)
    lights = scene.lights
    plain = [li for li in lights if not li.shadow]
    rgb = shade(obj.model, p, n, v, material, plain, obj.blinn_exponent, obj.npr, obj.area)
    # A shadowed light's term alone (no ambient, no emission: added once, above) times its
    # visibility, 0 or 1, per point.
    alone = replace(material, ka=0.0, emissive=(0.0, 0.0, 0.0))
    for light in (li for li in lights if li.shadow):
        seen = sees(scene.objects, scene.inverses, p, n, light)
        term = shade(obj.model, p, n, v, alone, [light], obj.blinn_exponent, obj.npr, obj.area)
        rgb = rgb + np.where(seen[:, None], term, 0.0)
    return rgb, p, n
