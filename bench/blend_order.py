"""``make bench``: transparent objects (alpha_mode: blend) drawn back to front by object, against
the reference's per-pixel composite, where that order fails (issue #26).

The renderer sorts whole objects by the eye depth of their bounding boxes' centres and draws each
object's triangles in their order; the reference composites every surface along each ray in its
own order (exact/see_through.py). Two failure cases, measured at 128 x 128 pixels:

- crossing: two transparent quads crossing at the view's centre, each leaning ``lean`` degrees
  the other way, one a hair nearer by its centre: on one side of the crossing their order is wrong;
- torus: a transparent torus (closed: its back faces culled) seen from ``elevation`` degrees above
  its plane: where its front faces overlap on screen (the far side of the ring behind the near
  side) they are composited in triangle order, not depth order.

Each case's RMSE against the reference in 8-bit steps (over the pixels either draws), the share of
those pixels off by more than one step, and the frame time beside the same scene drawn opaque.
Writes bench/results/blend_order.json and docs/images/chart_blend.png.
"""

from __future__ import annotations

import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
CHART = ROOT / "docs" / "images" / "chart_blend.png"
SIZE = 128
LEANS = (5, 10, 20, 30, 45, 60, 75)
ELEVATIONS = (0, 10, 20, 35, 50, 70, 90)


def _obj(path: Path, positions, normals, faces) -> None:
    lines = [f"v {x:.9g} {y:.9g} {z:.9g}" for x, y, z in positions]
    lines += [f"vn {x:.9g} {y:.9g} {z:.9g}" for x, y, z in normals]
    lines += [f"f {a + 1}//{a + 1} {b + 1}//{b + 1} {c + 1}//{c + 1}" for a, b, c in faces]
    path.write_text("\n".join(lines) + "\n")


def crossing(folder: Path, lean: float) -> str:
    t, s, c = np.tan(np.radians(lean)), np.sin(np.radians(lean)), np.cos(np.radians(lean))
    for name, sign, lift in (("red", 1.0, 0.01), ("blue", -1.0, 0.0)):
        z = [sign * x * t + lift for x in (-1, 1, 1, -1)]
        p = [[-1, -1, z[0]], [1, -1, z[1]], [1, 1, z[2]], [-1, 1, z[3]]]
        _obj(folder / f"{name}.obj", p, [[-sign * s, 0, c]] * 4, [[0, 1, 2], [0, 2, 3]])
    return (
        "camera: {position: [0, 0, 4], target: [0, 0, 0], projection: orthographic, height: 2.2}\n"
        "lights: [{type: directional, direction: [-0.3, -0.2, -1]}]\n"
        "objects:\n"
        "  - {mesh: plane, rotate: [90, 0, 0], translate: [0, 0, -2], scale: 2,\n"
        "     material: {color: [0.2, 0.8, 0.2]}}\n"
        "  - {mesh: red.obj, material: {color: [1, 0, 0], alpha: 0.5, alpha_mode: blend}}\n"
        "  - {mesh: blue.obj, material: {color: [0, 0, 1], alpha: 0.5, alpha_mode: blend}}\n"
        f"shading: {{model: lambert}}\nrender: {{size: [{SIZE}, {SIZE}]}}\n"
    )


def torus(folder: Path, elevation: float) -> str:
    from lighthouse.scene.primitives import torus as make

    m = make(24)
    _obj(folder / "torus.obj", m.positions, m.normals, m.faces)
    e = np.radians(elevation)
    eye = [0.0, 3.2 * np.sin(e), 3.2 * np.cos(e) + (1e-3 if elevation == 90 else 0.0)]
    return (
        f"camera: {{position: [{eye[0]:.6f}, {eye[1]:.6f}, {eye[2]:.6f}], target: [0, 0, 0], "
        "projection: orthographic, height: 3}\n"
        "lights: [{type: directional, direction: [-0.3, -1, -0.5]}]\n"
        "objects:\n"
        "  - {mesh: torus.obj, material: {color: [0.9, 0.5, 0.1], alpha: 0.4, alpha_mode: blend}}\n"
        f"shading: {{model: lambert}}\nrender: {{size: [{SIZE}, {SIZE}], background: [0.1, 0.1, 0.3]}}\n"
    )


def measure(session, folder: Path, text: str) -> dict:
    from lighthouse.exact.scene import reference_image
    from lighthouse.scene import resolve, scene_from_text

    scene = resolve(scene_from_text(text, str(folder / "s.yaml")))
    img = session.draw(scene).image[..., :3]
    ref = reference_image(scene).rgba[..., :3]
    bg = np.asarray(scene.render.background_rgba()[:3])
    drawn = np.any(np.abs(img - bg) > 1e-6, axis=-1) | np.any(np.abs(ref - bg) > 1e-6, axis=-1)
    steps = np.abs(img - ref)[drawn] * 255
    solid = text.replace("alpha_mode: blend", "alpha_mode: opaque")
    opaque = resolve(scene_from_text(solid, str(folder / "o.yaml")))
    return {
        "rmse_steps": float(np.sqrt(np.mean(steps**2))),
        "share_off": float(np.mean(np.max(steps, axis=-1) > 1.0)),
        "ms": _ms(session, scene),
        "ms_opaque": _ms(session, opaque),
    }


def _ms(session, scene, repeats: int = 7) -> float:
    session.draw(scene)
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        session.draw(scene)
        times.append(time.perf_counter() - t0)
    return 1000 * float(np.median(times))


def chart(result: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(10.5, 4.2))
    for ax, (case, rows), label in zip(
        axes, result["cases"].items(), ("lean of each quad, degrees", "eye's elevation, degrees"), strict=True
    ):
        xs = [float(k) for k in rows]
        ax.plot(xs, [r["rmse_steps"] for r in rows.values()], "o-", label="RMSE, 8-bit steps")
        ax.plot(xs, [100 * r["share_off"] for r in rows.values()], "s--", label="% of pixels off by > 1 step")
        ax.axhline(1.0, color="grey", ls=":", label="one 8-bit step")
        ax.set_xlabel(label)
        ax.set_title(f"{case}: sorted by object vs the per-pixel composite")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(f"transparent objects (alpha_mode: blend), {SIZE}x{SIZE}, llvmpipe", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def main() -> int:
    out = ROOT / "bench" / "results" / "blend_order.json"
    if "--chart-only" in sys.argv:  # redraw from the last run's figures
        chart(json.loads(out.read_text()), CHART)
        return 0
    sys.path.insert(0, str(ROOT))
    from lighthouse.frame import Renderer

    session = Renderer()
    cases: dict[str, dict] = {"crossing": {}, "torus": {}}
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        for lean in LEANS:
            cases["crossing"][str(lean)] = measure(session, folder, crossing(folder, lean))
            print("crossing", lean, cases["crossing"][str(lean)], file=sys.stderr)
        for elevation in ELEVATIONS:
            cases["torus"][str(elevation)] = measure(session, folder, torus(folder, elevation))
            print("torus", elevation, cases["torus"][str(elevation)], file=sys.stderr)
    session.close()
    out.parent.mkdir(parents=True, exist_ok=True)
    result = {"size": SIZE, "cases": cases}
    out.write_text(json.dumps(result, indent=2))
    chart(result, CHART)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
