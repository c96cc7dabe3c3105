"""The table behind ``detail: auto``: the error of each tessellation of the analytic primitives,
by precision, specular exponent and projected radius, measured here against the exact reference.
``lighthouse bench --detail-table`` writes it into the package (lighthouse/data/)."""

from __future__ import annotations

import math

from lighthouse.scene.auto_detail import EXPONENTS, MESH_DETAILS, RADII, TABLE_PATH

SCENE = """
camera: {{position: [0, 0, 5], projection: orthographic, height: 2.2}}
lights: [{{type: point, position: {light}}}]
objects:
  - {{mesh: {mesh}, detail: {detail}, material: {{color: [0.8, 0.3, 0.2], ks: 0.5, shininess: {shininess}}}}}
shading: {{model: {model}, precision: {precision}}}
render: {{size: [{size}, {size}], background: [0, 0, 0, 0]}}
"""


def size_for(radius_px: int) -> int:
    """Image size at which the unit sphere's silhouette has this radius (orthographic height 2.2)."""
    return math.ceil(2.2 * radius_px)


# Where a sharp highlight falls on the tessellation changes its error several times over (near an
# icosahedron's five-valent vertices it is worst): each entry is the worst over these lights.
LIGHTS = ("[2, 2, 3]", "[-3, 1, 2.5]", "[0.5, -2.5, 3]", "[2.5, 0.3, 1]", "[-0.8, 3, 1.5]", "[0, 0, 4]")


def generate(measurer, progress=None) -> dict:
    from lighthouse.scene.auto_detail import sagitta
    from lighthouse.scene.model import PRECISIONS

    jobs = [
        (mesh, p, e, r, d)
        for mesh, details in MESH_DETAILS.items()
        for p in PRECISIONS
        for e in EXPONENTS
        for r in RADII
        for d in details
    ]
    entries: dict = {}
    for mesh, p, e, r, d in progress(jobs) if progress else jobs:
        model, shininess = ("lambert", 32) if e == 0 else ("blinn-phong", e / 4)
        worst = 0.0
        for k, light in enumerate(LIGHTS):
            text = SCENE.format(
                mesh=mesh,
                detail=d,
                shininess=shininess,
                model=model,
                precision=p,
                size=size_for(r),
                light=light,
            )
            worst = max(worst, measurer.measure_text(text, f"{e}/{r}/{k}").rmse_steps)
        cell = entries.setdefault(mesh, {}).setdefault(p, {}).setdefault(str(e), {}).setdefault(str(r), {})
        cell[str(d)] = round(worst, 4)
    sag = {
        mesh: {str(d): round(sagitta(mesh, d), 7) for d in details} for mesh, details in MESH_DETAILS.items()
    }
    return {
        "unit": "RMSE in 8-bit steps against the exact reference, the worst of the lights",
        "radii_px": list(RADII),
        "exponents": list(EXPONENTS),
        "lights": list(LIGHTS),
        "entries": entries,
        "sagitta": sag,
    }


def write(table: dict, meta: dict) -> str:
    import json

    from lighthouse.output.atomic import atomic_path

    with atomic_path(TABLE_PATH) as tmp:  # creates the folder; the umask's mode, like every output
        tmp.write_text(json.dumps({**table, "measured_on": meta}, indent=1) + "\n")
    return str(TABLE_PATH)
