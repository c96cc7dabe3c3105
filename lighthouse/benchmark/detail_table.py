"""The table behind ``detail: auto``: the error of each tessellation of the analytic primitives,
by precision, specular exponent and projected radius, measured here against the exact reference.
``lighthouse bench --detail-table`` writes it into the package (lighthouse/data/)."""

from __future__ import annotations

import math

from lighthouse.scene.auto_detail import EXPONENTS, MESH_DETAILS, RADII, TABLE_PATH

SCENE = """
camera: {{position: [0, 0, 5], projection: orthographic, height: 2.2}}
lights: [{{type: point, position: [2, 2, 3]}}]
objects:
  - {{mesh: {mesh}, detail: {detail}, material: {{color: [0.8, 0.3, 0.2], ks: 0.5, shininess: {shininess}}}}}
shading: {{model: {model}, precision: {precision}}}
render: {{size: [{size}, {size}], background: [0, 0, 0, 0]}}
"""


def size_for(radius_px: int) -> int:
    """Image size at which the unit sphere's silhouette has this radius (orthographic height 2.2)."""
    return math.ceil(2.2 * radius_px)


def generate(measurer, progress=None) -> dict:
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
        text = SCENE.format(
            mesh=mesh, detail=d, shininess=shininess, model=model, precision=p, size=size_for(r)
        )
        m = measurer.measure_text(text, f"{e}/{r}")
        entries.setdefault(mesh, {}).setdefault(p, {}).setdefault(str(e), {}).setdefault(str(r), {})[
            str(d)
        ] = round(m.rmse_steps, 4)
    return {
        "unit": "RMSE in 8-bit steps against the exact reference",
        "radii_px": list(RADII),
        "exponents": list(EXPONENTS),
        "entries": entries,
    }


def write(table: dict, meta: dict) -> str:
    import json

    TABLE_PATH.parent.mkdir(parents=True, exist_ok=True)
    TABLE_PATH.write_text(json.dumps({**table, "measured_on": meta}, indent=1) + "\n")
    return str(TABLE_PATH)
