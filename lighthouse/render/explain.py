"""``render --explain``: what a scene's program set and geometry contain, and why: each object's
tessellation (with detail: auto's choice and the error it expects), each distinct program and
its defines, the passes, and what was left out."""

from __future__ import annotations

from lighthouse.scene.model import MODELS, POST_OUTLINES
from lighthouse.scene.resolve import ResolvedScene
from lighthouse.shaders import program_features

LIGHT_TYPES = ("point", "directional", "spot")


def explain(scene: ResolvedScene) -> list[str]:
    lines = [f"{scene.file.path}:", "  objects:"]
    for node in scene.nodes:
        obj = scene.file.scene.objects[node.index]
        s = node.shading
        text = f"    {node.name}: {obj.mesh}, {s.model}, {s.precision} precision, "
        text += f"{node.mesh.triangles} triangles"
        if obj.detail == "auto":
            a = node.auto
            if a is None:
                text += " (detail auto: no table for this mesh, its default detail)"
            else:
                text += (
                    f" (detail auto -> {a.detail}: {a.radius_px:.0f} px radius on screen, specular exponent "
                    f"{a.exponent:g}, expected RMSE {a.expected_rmse:.2f} steps <= {obj.auto_tolerance:g}"
                    + (f"; {a.note}" if a.note else "")
                    + ")"
                )
        else:
            text += f" (detail {obj.detail if obj.detail is not None else 'default'})"
        lines.append(text)
    programs: dict[tuple, tuple] = {}
    for node in scene.nodes:
        f = program_features(scene, node)
        programs.setdefault(f.key, (f, []))[1].append(node.name)
    lines.append(f"  programs ({len(programs)}):")
    for k, (f, users) in enumerate(programs.values(), 1):
        defines = " ".join(name if v is None else f"{name}={v}" for name, v in f.defines().items())
        lines.append(f"    {k}. {', '.join(users)}: {defines}")
    passes = ["forward"] + (["outline"] if any(n.outline for n in scene.nodes) else [])
    passes += [scene.post_outline.method] if scene.post_outline else []
    lines.append(f"  passes: {', '.join(passes)}")
    used_models = {n.shading.model for n in scene.nodes}
    used_lights = {light.type for light in scene.lights}
    absent = [
        f"models {', '.join(m for m in MODELS if m not in used_models)}",
        f"light types {', '.join(t for t in LIGHT_TYPES if t not in used_lights) or 'none'}",
        f"passes {', '.join(p for p in ('outline', *POST_OUTLINES) if p not in passes)}",
    ]
    lines.append(f"  not compiled: {'; '.join(absent)}")
    return lines
