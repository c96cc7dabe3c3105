"""The bench over a user's scenes: for each, its own models at every precision and a range of
tessellations of its analytic primitives (with their error where the exact reference exists)."""

from __future__ import annotations

from pathlib import Path

from lighthouse.exact.scene import ANALYTIC
from lighthouse.scene import load_scene, resolve

DETAILS = {"sphere": (6, 12, 24, 48, 96), "icosphere": (1, 2, 3, 4, 5, 6)}


def scene_rows(session, measurer, paths: list[Path], progress) -> list[dict]:
    jobs = []
    for path in paths:
        scene = load_scene(path).scene
        meshes = [o.mesh for o in scene.objects if o.mesh is not None]
        analytic = all(m in ANALYTIC for m in meshes)
        varied = [i for i, o in enumerate(scene.objects) if o.mesh in DETAILS]
        levels = DETAILS[scene.objects[varied[0]].mesh] if varied else (None,)
        for precision in ("face", "vertex", "fragment"):
            for level in levels:
                sets = [
                    f"shading.precision={precision}",
                    *(f"objects[{i}].shading.precision={precision}" for i in range(len(scene.objects))),
                ]
                if level is not None:
                    sets += [f"objects[{i}].detail={level}" for i in varied]
                jobs.append((path, precision, level, sets, analytic))
    rows = []
    for path, precision, level, sets, analytic in progress(jobs):
        scene = resolve(load_scene(path, sets), session.resources)
        models = "+".join(sorted({n.shading.model for n in scene.nodes}))
        m = measurer.measure(scene, f"{path}/{level}/{precision}" if analytic else None)
        rows.append(
            {
                "scene": str(path),
                "model": models,
                "precision": precision,
                "detail": level,
                "size": scene.render.size[0],
                "light": "scene",
                "mesh": "scene",
                **vars(m),
            }
        )
    return rows
