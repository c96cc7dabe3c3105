"""The exact reference of a resolved scene: its spheres and planes handed to ``reference.py``.

The reference knows analytic spheres (``sphere``, ``icosphere``: both approximate the unit sphere)
and planes; any other mesh has no exact answer and is an error.
"""

from __future__ import annotations

from lighthouse.errors import SceneError
from lighthouse.reference import (
    RefCamera,
    RefImage,
    RefLight,
    RefMaterial,
    RefNPR,
    RefObject,
    render_reference,
)
from lighthouse.scene.resolve import ResolvedScene

ANALYTIC = {"sphere": "sphere", "icosphere": "sphere", "plane": "plane"}


def _npr(node) -> RefNPR:
    s, g = node.shading, node.shading.gooch
    return RefNPR(
        node.ramp, tuple(g.cool), tuple(g.warm), g.b, g.y, g.alpha, g.beta, g.reserialize, s.cel_specular
    )


def reference_inputs(scene: ResolvedScene) -> tuple[RefCamera, list[RefObject], list[RefLight]]:
    v = scene.view
    c = v.camera
    camera = RefCamera(
        tuple(v.position), tuple(v.target), tuple(v.up), c.fov, c.near, c.far, c.projection, v.height
    )
    objects = []
    for node in scene.nodes:
        mesh = scene.file.scene.objects[node.index].mesh
        if mesh not in ANALYTIC:
            raise SceneError(
                f"{node.name}: no exact reference for mesh '{mesh}' (only {', '.join(ANALYTIC)})"
            )
        m = node.material
        objects.append(
            RefObject(
                ANALYTIC[mesh],
                node.matrix,
                RefMaterial(tuple(m.color), m.ka, m.kd, m.ks, m.shininess),
                node.shading.model,
                node.shading.blinn_exponent,
                node.shading.two_sided,
                _npr(node),
            )
        )
    lights = [
        RefLight(
            li.type,
            tuple(li.radiance),
            1.0,
            tuple(li.position),
            tuple(li.direction),
            li.attenuation,
            li.inner,
            li.outer,
        )
        for li in scene.lights
    ]
    return camera, objects, lights


def reference_image(scene: ResolvedScene) -> RefImage:
    camera, objects, lights = reference_inputs(scene)
    return render_reference(camera, objects, lights, tuple(scene.render.size), scene.render.background_rgba())
