"""A validated scene to what the renderer draws: meshes built, world matrices composed through the
parent hierarchy (forward kinematics), camera framed and lights placed in world space."""

from __future__ import annotations

import os
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path
from typing import Literal

import numpy as np

from lighthouse import maths
from lighthouse.errors import SceneError
from lighthouse.scene import framing
from lighthouse.scene import lights as light_types
from lighthouse.scene.access import ENV as ACCESS_ENV
from lighthouse.scene.access import ReadAccess
from lighthouse.scene.custom_model import ModelFile, model_file, shaders_folder
from lighthouse.scene.geometry import MeshData
from lighthouse.scene.images import ImageCache
from lighthouse.scene.lights.world import WorldLight
from lighthouse.scene.load import SceneFile
from lighthouse.scene.meshes import MeshCache, is_file_mesh
from lighthouse.scene.model import (
    POST_OUTLINES,
    RAMP_MODELS,
    Camera,
    CannyOutline,
    HullOutline,
    Material,
    Render,
    Shading,
    SobelOutline,
    WireframeOutline,
)
from lighthouse.scene.outline_visibility import invisible_outlines
from lighthouse.scene.parts import file_parts
from lighthouse.scene.ramps import ramp_table
from lighthouse.scene.samplers import Sampler, sampler
from lighthouse.scene.uniform_values import GivenUniform, given_uniforms


@dataclass(frozen=True, eq=False)
class Node:
    """One drawable object: its mesh, world matrix, material, effective shading and outline, and
    what the scene wrote for its mesh (explain and the reference read them here, not the file)."""

    index: int
    name: str
    mesh_name: str  # the object's mesh: as written, a primitive's name or a mesh file's path
    detail: int | Literal["auto"] | None  # as written; None: the primitive's default
    auto_tolerance: float  # detail: auto's error bound, in 8-bit steps
    mesh: MeshData
    matrix: np.ndarray
    material: Material
    shading: Shading
    ramp: np.ndarray | None = None  # (RAMP_SIZE, 3) baked cel ramp, for the ramp models
    albedo: np.ndarray | None = None  # (H, W, 4) uint8 sRGB albedo map, row 0 at the top
    albedo_filters: tuple[str, str] | None = None  # its (mag, min) from a file; None: trilinear
    # A mesh file's other maps (scene/material_maps.py): (kind, (H, W, 4) uint8 image, sampler),
    # and the occlusion map's strength and the normal map's scale.
    maps: tuple[tuple[str, np.ndarray, Sampler], ...] = ()
    occlusion_strength: float = 1.0
    normal_scale: float = 1.0
    second_maps: tuple[str, ...] = ()  # those of maps that read the mesh's second set (MeshData.uvs2)
    outline: HullOutline | WireframeOutline | None = None
    auto: object | None = None  # the AutoChoice behind detail: auto
    part: str | None = None  # the mesh file's part this node draws (index stays the scene object's)
    material_from: str | None = None  # a file part's material source: scene, file, default or a mix
    unused: tuple[str, ...] = ()  # the file material's features the lighting models cannot use
    model_file: ModelFile | None = None  # shading.model: custom's GLSL file
    uniforms: tuple[GivenUniform, ...] = ()  # uniforms: the object's over the scene's

    @property
    def albedo_sampler(self) -> Sampler:
        """The albedo map's sampler: material.albedo_wrap (the scene's, or the file's) and filters."""
        return sampler(self.material.albedo_wrap, self.albedo_filters)


class Resources:
    """The CPU-side caches of a run: meshes and images, each read once. ``read`` is what the last
    resolve asked them for (mesh files and what they bring in, images; missing ones too): what
    the caches read is what a scene depends on, so watch watches exactly that."""

    def __init__(self, allow=(), glsl=()) -> None:
        self.read: set[Path] = set()
        self.advice: list[str] = []  # the last resolve's warnings that --strict fails (a missing .mtl)
        self.meshes = MeshCache(self.read)
        self.images = ImageCache(self.read)
        self.allow = tuple(allow)  # folders a scene may read beyond its own and the working directory
        self.glsl = tuple(glsl)  # GLSL roots (a --glsl folder, the built-in glsl/): GLSL may come from them
        self._access: tuple[tuple, ReadAccess] | None = None

    def access(self, file: SceneFile) -> ReadAccess:
        """Where ``file`` may read (lighthouse/scene/access.py): its folder, the working directory
        and the allowed folders, worked out once per scene and directory."""
        key = (str(file.path), os.getcwd(), self.allow, self.glsl, os.environ.get(ACCESS_ENV))
        if self._access is None or self._access[0] != key:
            self._access = (key, ReadAccess.for_scene(file.path, self.allow, self.glsl))
        return self._access[1]


@dataclass(frozen=True, eq=False)
class View:
    position: np.ndarray
    target: np.ndarray
    up: np.ndarray
    camera: Camera
    height: float  # orthographic height (framed when not given)
    near: float = 0.1  # clip planes: the camera's, or fitted to the scene (framing.fitted_planes)
    far: float = 100.0

    def view_matrix(self) -> np.ndarray:
        return maths.look_at(self.position, self.target, self.up)

    def projection_matrix(self, aspect: float) -> np.ndarray:
        c = self.camera
        if c.projection == "orthographic":
            return maths.orthographic(self.height, aspect, self.near, self.far)
        return maths.perspective(c.fov, aspect, self.near, self.far)

    @property
    def planes_fitted(self) -> tuple[bool, bool]:
        """(near, far): whether each plane was fitted rather than set by the scene."""
        return self.camera.near is None, self.camera.far is None


@dataclass(frozen=True, eq=False)
class ResolvedScene:
    file: SceneFile
    nodes: tuple[Node, ...]
    view: View
    lights: tuple[WorldLight, ...]
    warnings: tuple[str, ...]
    advice: tuple[str, ...] = ()  # those of its warnings that --strict makes errors
    # The scene's own uniforms: (each object's, over these, are its node's).
    uniforms: tuple[GivenUniform, ...] = ()
    post_outline: SobelOutline | CannyOutline | None = None  # over the whole frame
    files: frozenset = frozenset()  # every file resolving it read (Resources.read)
    time: float = 0.0
    frame: int = 0
    glsl_dir: Path | None = None  # the scene's shaders: folder, resolved (lighthouse/scene/custom_model.py)

    @property
    def render(self) -> Render:
        return self.file.scene.render

    @cached_property
    def glsl_roots(self) -> tuple[Path, ...] | None:
        """The GLSL folders the scene's programs are assembled from: its shaders: folder over the
        built-in glsl/, or None where it names none (the built-in alone, as every session has)."""
        if self.glsl_dir is None:
            return None
        from lighthouse.shaders.assemble import builtin_glsl_dir

        return (self.glsl_dir, builtin_glsl_dir())

    @cached_property
    def settings(self) -> bytes:
        """The validated scene as JSON, keys sorted: what an output carries (a PNG's settings text)
        and what a hash of the scene reads, encoded once."""
        import msgspec

        return msgspec.json.encode(self.file.scene, order="sorted")

    @property
    def name(self) -> str:
        return self.file.name

    @cached_property
    def light_counts(self) -> dict[str, int]:
        """Lights of each type (every program's NUM_*_LIGHTS), counted once per scene."""
        counts = dict.fromkeys(light_types.TABLE, 0)
        for light in self.lights:
            counts[light.type] += 1
        return counts

    @cached_property
    def screen_lit(self) -> tuple[Node, ...]:
        """The objects lit in screen space (shading.space: screen), drawn by the deferred passes."""
        return tuple(n for n in self.nodes if n.shading.space == "screen")


def _world_matrices(scene, names: dict[str, int], src) -> list[np.ndarray]:
    """Each object's world matrix through its parents, iteratively (a chain may be 100 000 long),
    checked to be invertible and finite in float32, where the GPU will use it."""
    objs = scene.objects
    scales = [o.scale if isinstance(o.scale, tuple) else (o.scale,) * 3 for o in objs]
    local = list(maths.local_matrices([o.translate for o in objs], [o.rotate for o in objs], scales))
    world: list[np.ndarray | None] = [None] * len(local)
    for i in range(len(local)):
        chain, j = [], i
        while world[j] is None:  # up to a resolved ancestor (validation refused cycles)
            chain.append(j)
            parent = scene.objects[j].parent
            if parent is None:
                break
            j = names[parent]
        for k in reversed(chain):
            parent = scene.objects[k].parent
            world[k] = local[k] if parent is None else world[names[parent]] @ local[k]
    if world:
        _check_matrices(np.stack(world), scene, names, src)
    return world


def _check_matrices(m: np.ndarray, scene, names: dict[str, int], src) -> None:
    """(N, 4, 4) world matrices: the first that float32 cannot hold (whose parent can: the cause)."""
    from lighthouse import limits

    with np.errstate(all="ignore"):
        huge = ~np.all(np.abs(m) <= limits.FLOAT32_MAX, axis=(1, 2))  # NaN counts as huge
        axes = np.abs(m[:, :3, :3]).max(axis=1)  # each axis's largest component
        tiny = ~np.all(axes >= limits.MIN_WORLD_AXIS, axis=1) & ~huge
    bad = huge | tiny
    if not bad.any():
        return
    parent = [names.get(o.parent) for o in scene.objects]
    i = next(int(k) for k in np.flatnonzero(bad) if parent[k] is None or not bad[parent[k]])
    obj = scene.objects[i]
    name = obj.name or f"objects[{i}]"
    through = " through its parents" if obj.parent is not None else ""
    scaled = f" (its axes scaled by {axes[i].min():.3g})" if tiny[i] else ""
    raise src.error(
        ("objects", i, "scale" if tiny[i] else "translate"),
        f"{name}'s world matrix{through} is beyond float32{scaled}: it cannot be drawn or inverted; "
        "use scales and offsets nearer 1",
    )


def _check_part_matrices(matrix: np.ndarray, parts: list[np.ndarray], src, i: int, name: str) -> None:
    """The object's world matrix times each part's place in its file, held as _check_matrices holds
    the object's alone (a scale of 1e20 on both rendered nothing, with overflow warnings)."""
    from lighthouse import limits

    with np.errstate(all="ignore"):
        m = matrix @ np.asarray(parts)
        huge = ~np.all(np.abs(m) <= limits.FLOAT32_MAX, axis=(1, 2))
        tiny = ~np.all(np.abs(m[:, :3, :3]).max(axis=1) >= limits.MIN_WORLD_AXIS, axis=1)
    if huge.any() or tiny.any():
        raise src.error(
            ("objects", i, "scale"),
            f"{name}'s world matrix times its mesh file's own transforms is beyond float32: it cannot "
            "be drawn or inverted; use scales and offsets nearer 1",
        )


def _view(cam: Camera, nodes: list[Node], aspect: float, parent: np.ndarray | None) -> View:
    """The camera in world space; where the scene leaves them out, position, orthographic height
    and clip planes are fitted to the nodes (lighthouse/scene/framing.py says how)."""
    points = framing.world_points(nodes)
    target = framing.bounds_centre(points) if cam.target is None else np.array(cam.target, dtype=np.float64)
    if cam.position is not None:
        position = np.array(cam.position, dtype=np.float64)
    else:
        position = target + np.array([0.0, 0.0, framing.framed_distance(points, target, cam.fov, aspect)])
    height = cam.height if cam.height is not None else framing.framed_height(points, target, aspect)
    up = np.array(cam.up, dtype=np.float64)
    if parent is not None:
        position, target = maths.transform_point(parent, position), maths.transform_point(parent, target)
        up = maths.transform_direction(parent, up)
    view = View(position, target, up, cam, height)
    near, far = framing.fit_planes(nodes, view, aspect)
    return View(position, target, up, cam, height, near, far)


def _default_light(view: View) -> WorldLight:
    forward = view.target - view.position
    distance = float(np.linalg.norm(forward))
    right = maths.normalize(np.cross(forward, view.up))
    up = maths.normalize(np.cross(right, forward))
    position = view.position + 0.5 * distance * (up - right)  # above and to the left of the eye
    return light_types.default_light(position)


DEPTH_RATIO_WARNING = 1e5
DEPTH_BITS = 24


def view_depth_resolution(view: View) -> float:
    """The smallest depth step a 24-bit buffer tells apart at the camera's target distance."""
    z = float(np.linalg.norm(view.target - view.position))
    return z * z / (view.near * 2**DEPTH_BITS) * (1 - view.near / view.far)


def _own_or_scene(src, obj_path: tuple, scene_path: tuple) -> tuple:
    """Where a key the object may have inherited from the scene was written."""
    return obj_path if obj_path in src.values else scene_path


def _node(file: SceneFile, i: int, matrix: np.ndarray, res: Resources) -> list[Node]:
    """The nodes of object ``i``: one for a primitive, one per part for a mesh file."""
    obj, src = file.scene.objects[i], file.source
    name = obj.name or f"objects[{i}]"
    ramp = None
    if obj.shading.model in RAMP_MODELS:
        strip = None
        if obj.shading.ramp.image is not None:
            where = _own_or_scene(
                src, ("objects", i, "shading", "ramp", "image"), ("shading", "ramp", "image")
            )
            try:
                strip = res.images.get(obj.shading.ramp.image, res.access(file))
            except SceneError as exc:
                raise src.error(where, str(exc)) from None
        ramp = ramp_table(obj.shading.ramp, strip)
    outline = (
        obj.outline
        if obj.outline is not None and obj.outline.method not in ("none", *POST_OUTLINES)
        else None
    )
    written = {"index": i, "mesh_name": obj.mesh, "detail": obj.detail, "auto_tolerance": obj.auto_tolerance}
    drawn = {
        "shading": obj.shading,
        "ramp": ramp,
        "outline": outline,
        "model_file": model_file(file, i, res),
        "uniforms": given_uniforms(file, i, res),
    }
    if is_file_mesh(obj.mesh):
        parts = file_parts(file, i, res, name)
        _check_part_matrices(matrix, [p.matrix for p, _, _ in parts], src, i, name)
        return [
            Node(
                **written,
                **drawn,
                name=name if len(parts) == 1 else f"{name}/{part.name}",
                mesh=part.mesh,
                matrix=matrix @ part.matrix,
                material=pm.material,
                albedo=image,
                albedo_filters=pm.albedo_filters if image is pm.image else None,
                maps=pm.maps,
                occlusion_strength=pm.occlusion_strength,
                normal_scale=pm.normal_scale,
                second_maps=pm.second_maps,
                part=part.name,
                material_from=pm.source,
                unused=pm.unused,
            )
            for part, pm, image in parts
        ]
    try:
        # detail: auto needs the view, which needs the meshes' bounds: the default detail stands in
        # (a primitive's bounds do not depend on its detail) until _auto_details picks.
        detail = None if obj.detail == "auto" else obj.detail
        mesh = res.meshes.get(obj.mesh, detail, res.access(file), obj.normals)
    except SceneError as exc:
        raise src.error(("objects", i, "mesh" if "detail" not in str(exc) else "detail"), str(exc)) from None
    albedo = None
    if obj.material.albedo_map is not None:
        where = ("objects", i, "material", "albedo_map")
        if mesh.uvs is None:
            raise src.error(where, f"{name}: its mesh '{obj.mesh}' has no UVs to sample an albedo map with")
        try:
            albedo = res.images.get(obj.material.albedo_map, res.access(file))
        except SceneError as exc:
            raise src.error(where, str(exc)) from None
    return [
        Node(**written, **drawn, name=name, mesh=mesh, matrix=matrix, material=obj.material, albedo=albedo)
    ]


def _see_through(node: Node) -> Node:
    """A transparent node (alpha_mode: blend) as the passes can draw it. Asked to be lit in screen
    space, it is lit in eye space, by the forward pass after the screen-space passes: the geometry
    buffer holds one surface a pixel, and a transparent one shows another through it (the two
    spaces give the same image). Its hull outline is not drawn: the hull is a dark shell behind
    the object, which an opaque object hides and a transparent one shows whole (resolve warns)."""
    if node.material.alpha_mode != "blend":
        return node
    from dataclasses import replace

    import msgspec

    if node.shading.space == "screen":
        node = replace(node, shading=msgspec.structs.replace(node.shading, space="eye"))
    if isinstance(node.outline, HullOutline):
        node = replace(node, outline=None)
    return node


def _auto_detail(file: SceneFile, node: Node, view: View, res: Resources) -> Node:
    from dataclasses import replace

    from lighthouse.scene.auto_detail import choose, effective_exponent, projected_radius

    obj = file.scene.objects[node.index]
    radius = projected_radius(node.matrix, view, file.scene.render.size)
    exponent = effective_exponent(obj.shading, obj.material)
    choice = choose(obj.mesh, obj.shading.precision, exponent, radius, obj.auto_tolerance)
    if choice is None:
        return replace(node, auto=None)  # no table for this mesh: its default detail, and explain says so
    return replace(
        node, mesh=res.meshes.get(obj.mesh, choice.detail, res.access(file), obj.normals), auto=choice
    )


def resolve(file: SceneFile, resources: Resources | None = None) -> ResolvedScene:
    scene, src = file.scene, file.source
    res = resources or Resources()
    res.read.clear()  # this resolve's files only (a failed one leaves what it tried, for watch)
    res.advice.clear()
    names = {o.name: i for i, o in enumerate(scene.objects) if o.name is not None}
    matrices = _world_matrices(scene, names, src)
    nodes, warnings = [], [*file.advice, *file.notes]
    for i, obj in enumerate(scene.objects):
        if obj.mesh is None:
            continue
        parts = _node(file, i, matrices[i], res)
        if any(n.material.alpha_mode == "blend" and isinstance(n.outline, HullOutline) for n in parts):
            warnings.append(
                f"{src.where(('objects', i))}: {obj.name or f'objects[{i}]'}: a hull outline is not drawn on "
                "a transparent object (alpha_mode: blend): its shell would show through it; use "
                "outline method wireframe, or a post-process outline (sobel, canny)"
            )
        parts = [_see_through(n) for n in parts]
        if obj.shading.space == "object" and not all(maths.is_uniform_scale(n.matrix) for n in parts):
            warnings.append(
                f"{src.where(('objects', i))}: {obj.name or f'objects[{i}]'}: object-space lighting under "
                "non-uniform scale distorts normals and angles (lights are moved in, the normals are not); "
                "use shading.space: world or eye"
            )
        nodes.extend(parts)
    warnings += res.advice
    w, h = scene.render.size
    cam_parent = matrices[names[scene.camera.parent]] if scene.camera.parent else None
    view = _view(scene.camera, nodes, w / h, cam_parent)
    nodes = [_auto_detail(file, n, view, res) if n.detail == "auto" else n for n in nodes]
    if scene.lights is None:
        lights = (_default_light(view),)
    else:
        lights = tuple(
            light_types.world_light(light, matrices[names[light.parent]] if light.parent else None)
            for light in scene.lights
        )
        light_types.check_limits(scene.lights, lights, src)  # a parent's scale may take them past float32
    ratio = view.far / view.near
    if ratio > DEPTH_RATIO_WARNING and not all(view.planes_fitted):
        # 24-bit depth: resolution at distance z is about z^2 / (near * 2^24); measured in
        # tests/stability/test_depth_precision.py. Fitted planes stay within the ratio.
        key = "near" if scene.camera.near is not None else "far"
        warnings.append(
            f"{src.where(('camera', key))}: camera.far / camera.near = {ratio:.0e}: "
            f"the depth buffer resolves about {view_depth_resolution(view):.2g} world units at the "
            "target, so surfaces closer than that fight; raise near or lower far"
        )
    warnings += invisible_outlines(scene, src, nodes)
    post = scene.outline if scene.outline is not None and scene.outline.method in POST_OUTLINES else None
    scene_uniforms = given_uniforms(file, None, res)
    glsl_dir = shaders_folder(file, res)
    return ResolvedScene(
        file,
        tuple(nodes),
        view,
        lights,
        tuple(warnings),
        advice=(*file.advice, *res.advice),
        uniforms=scene_uniforms,
        post_outline=post,
        files=frozenset(res.read),
        time=file.time,
        frame=file.frame,
        glsl_dir=glsl_dir,
    )


__all__ = ["Node", "ResolvedScene", "Resources", "View", "WorldLight", "resolve"]
