"""The exact reference of a resolved scene: its spheres and planes handed to ``exact/rays.py``.

The reference knows analytic spheres (``sphere``, ``icosphere``: both approximate the unit sphere)
and planes, and a mesh file's parts as their own triangles (with their vertex colours, materials
and matrices); any other primitive has no exact answer and is an error, and so is a custom
model: the reference has a formula for each built-in model, none for your own GLSL. Both are
refused here, before a ray is cast.
"""

from __future__ import annotations

from dataclasses import fields

import numpy as np

from lighthouse.errors import SceneError
from lighthouse.exact.mesh import RefMesh
from lighthouse.exact.rays import (
    MODELS,
    RefCamera,
    RefImage,
    RefLight,
    RefMaterial,
    RefNPR,
    RefObject,
    render_reference,
)
from lighthouse.exact.textures import alpha_texels, linear_texels
from lighthouse.scene.meshes import is_file_mesh
from lighthouse.scene.resolve import ResolvedScene

ANALYTIC = {"sphere": "sphere", "icosphere": "sphere", "plane": "plane"}


def _npr(node) -> RefNPR:
    s, g = node.shading, node.shading.gooch
    return RefNPR(
        node.ramp, tuple(g.cool), tuple(g.warm), g.b, g.y, g.alpha, g.beta, g.reserialize, s.cel_specular
    )


def _triangles(node) -> RefMesh:
    """A mesh file's triangles as they are: they are its exact surface (per face: flat normals)."""
    flat = node.shading.precision == "face"
    mesh = node.mesh
    return RefMesh(
        mesh.positions, mesh.faces, None if flat else mesh.normals, mesh.colors, mesh.uvs, mesh.tangents,
        mesh.uvs2,
    )  # fmt: skip


def _ref_light(li) -> RefLight:
    """A world light as the reference's record: the fields its type has, by name; RefLight's defaults
    stand for the rest (a directional light's position, a point light's cone), which the
    reference's formula for that type never reads."""
    given = {f.name: getattr(li, f.name) for f in fields(li) if f.name not in ("radiance", "shadow")}
    given = {k: tuple(map(float, v)) if isinstance(v, np.ndarray) else v for k, v in given.items()}
    return RefLight(li.type, tuple(li.radiance), 1.0, **given, shadow=li.shadow is not None)


def reference_inputs(scene: ResolvedScene) -> tuple[RefCamera, list[RefObject], list[RefLight]]:
    v = scene.view
    c = v.camera
    camera = RefCamera(
        tuple(v.position), tuple(v.target), tuple(v.up), c.fov, v.near, v.far, c.projection, v.height
    )
    objects = []
    for node in scene.nodes:
        mesh = node.mesh_name
        if mesh not in ANALYTIC and not is_file_mesh(mesh):
            raise SceneError(
                f"{node.name}: no exact reference for mesh '{mesh}' (only {', '.join(ANALYTIC)} "
                "and mesh files)"
            )
        model = node.shading.model  # the object's own, else the scene's
        if model not in MODELS:  # custom: a GLSL file of yours, which no NumPy formula mirrors
            mine = f" ({node.model_file.path.name}), your own GLSL" if node.model_file else ""
            raise SceneError(
                f"{node.name}: no exact reference for shading.model {model}{mine}: the reference has "
                f"formulas for the built-in models alone ({', '.join(MODELS)})"
            )
        m = node.material
        objects.append(
            RefObject(
                ANALYTIC.get(mesh, "mesh"),
                node.matrix,
                RefMaterial(
                    tuple(m.color), m.ka, m.kd, m.ks, m.shininess, m.metallic, m.roughness, tuple(m.emissive)
                ),
                node.shading.model,
                node.shading.blinn_exponent,
                node.shading.two_sided and not node.mesh.closed,
                _npr(node),
                None if mesh in ANALYTIC else _triangles(node),
                (node.shading.area_method, node.shading.area_samples),
                None if node.albedo is None else linear_texels(node.albedo),
                node.albedo_sampler,
                mesh if mesh in ANALYTIC else None,
                node.material.alpha_cutoff if node.material.alpha_mode == "mask" else None,
                node.material.alpha,
                None if node.albedo is None else alpha_texels(node.albedo),
                _culled(node),
                *_maps(node),
                blend=node.material.alpha_mode == "blend",
                second_maps=node.second_maps,
            )
        )
    return camera, objects, [_ref_light(li) for li in scene.lights]


def _culled(node) -> bool:
    """Whether the eye's rays pass through the node's back faces, as the GPU culls them. An opaque
    closed mesh's never show (culled or not, the same); a transparent one's would, through its
    front, where the GPU culls them as it culls every closed mesh's (frame/forward.py)."""
    single_sided = not node.material.double_sided
    if node.material.alpha_mode == "blend":
        return node.mesh.closed or single_sided
    return single_sided and not node.mesh.closed


def _maps(node) -> tuple:
    """(occlusion, emissive map, metallic-roughness map, normal map) of RefObject: a mesh file's
    other maps, as its program draws them (an emissive map only where the emissive factor is not
    black: features.py's rule; parts.py already left out what a precision or space does not draw)."""
    maps = {kind: (image, wrap) for kind, image, wrap in node.maps}
    occlusion = emissive = None
    if "occlusion" in maps:
        image, wrap = maps["occlusion"]
        occlusion = (np.asarray(image, dtype=np.float64)[..., :1] / 255.0, wrap, node.occlusion_strength)
    if "emissive" in maps:
        emissive = (linear_texels(maps["emissive"][0]), maps["emissive"][1])
    metal_rough = None
    if "metallic-roughness" in maps:  # data: linear as stored, B and G read
        image, wrap = maps["metallic-roughness"]
        metal_rough = (np.asarray(image, dtype=np.float64)[..., :3] / 255.0, wrap)
    normal = None
    if "normal" in maps:  # data: linear as stored, RGB read
        image, wrap = maps["normal"]
        normal = (np.asarray(image, dtype=np.float64)[..., :3] / 255.0, wrap, node.normal_scale)
    return occlusion, emissive, metal_rough, normal


def reference_image(scene: ResolvedScene) -> RefImage:
    from lighthouse.limits import reference_problem

    problem = reference_problem(*scene.render.size)  # before a ray is cast
    if problem:
        raise scene.file.source.error(("render", "size"), problem)
    camera, objects, lights = reference_inputs(scene)
    return render_reference(camera, objects, lights, tuple(scene.render.size), scene.render.background_rgba())
