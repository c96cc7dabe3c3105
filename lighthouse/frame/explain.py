"""``render --explain``: what a scene's program set and geometry contain, and why: each object's
tessellation (with detail: auto's choice and the error it expects), each distinct program and
its defines, the passes, and what was left out."""

from __future__ import annotations

from lighthouse.frame.light_tiles import TILE_SIZE
from lighthouse.frame.passes import all_pass_names, passes_for
from lighthouse.scene.lights import TABLE as LIGHT_TYPES
from lighthouse.scene.resolve import ResolvedScene
from lighthouse.scene.shading_models import TABLE as SHADING_MODELS
from lighthouse.shaders import scene_programs
from lighthouse.shaders.features import drawn_maps, frame_gbuffer


def _camera_line(scene: ResolvedScene) -> str:
    v, c = scene.view, scene.view.camera
    fitted_near, fitted_far = v.planes_fitted
    near = f"near {v.near:.4g}" + (" (fitted: half the nearest visible depth)" if fitted_near else "")
    far = f"far {v.far:.4g}" + (" (fitted: twice the farthest depth)" if fitted_far else "")
    shape = f"fov {c.fov:g}" if c.projection == "perspective" else f"height {v.height:.4g}"
    framed = " framed to fit the objects in 90% of the frame," if c.position is None else ""
    return f"  camera: {c.projection}, {shape},{framed} {near}, {far}"


def _unused_file_features(scene: ResolvedScene) -> list[str]:
    """Once for the scene: what mesh files' materials have that the lighting models cannot use,
    so that it is said rather than dropped silently."""
    unused: dict[str, list[str]] = {}
    for node in scene.nodes:
        for feature in node.unused:
            unused.setdefault(feature, []).append(node.name)
    if not unused:
        return []
    who = {f: ", ".join(names) if len(names) <= 3 else f"{len(names)} parts" for f, names in unused.items()}
    said = "; ".join(f"{f} ({names})" for f, names in who.items())
    return [f"  not drawn from mesh files (their parts' lighting models do not use them): {said}"]


# How each shadow projection (scene/lights/entry.py PROJECTIONS) is described.
SHADOW_SHAPES = {
    "orthographic": "orthographic, fitted to every object's bounds",
    "cone": "perspective over the cone",
    "cube": "a cube of six 90-degree faces",
}


def shadow_lines(scene: ResolvedScene) -> list[str]:
    """Each shadowed light's map: its views, texels, filter and what a texel is in the scene."""
    from lighthouse.frame.shadow_fit import shadow_casters, shadow_layout

    layout = shadow_layout(scene)
    if layout is None:
        return []
    lines = [f"  shadow maps: one {layout.size[0]}x{layout.size[1]} depth atlas"]
    for k, shadow in shadow_casters(scene):
        light = scene.lights[k]
        views = [v for v in layout.views if v.light == k]
        v = views[0]
        projection = LIGHT_TYPES[light.type].shadow.projection
        texel = f"{v.texel:.3g} world units a texel" + (
            "" if projection == "orthographic" else " per unit of distance"
        )
        shape = SHADOW_SHAPES[projection]
        filt = "none" if v.kernel == 1 else f"pcf {v.kernel}x{v.kernel}"
        if projection == "orthographic" and len(views) > 1:  # cascades: each its own texel
            ends = ", ".join(f"{w.depths[1]:.3g}" for w in views)
            shape = f"{len(views)} cascades to view depths {ends} (split {shadow.cascade_split:g})"
            texel = "texels " + ", ".join(f"{w.texel:.3g}" for w in views) + " world units"
        lines.append(
            f"    lights[{k}] ({light.type}): {len(views)} view{'s' if len(views) > 1 else ''} of "
            f"{v.resolution}^2, {shape}; {filt}; bias {shadow.bias:g}, slope {shadow.slope_bias:g}, "
            f"normal offset {shadow.normal_offset:g} texels; {texel}"
        )
    return lines


def explain(scene: ResolvedScene) -> list[str]:
    lines = [f"{scene.file.path}:", _camera_line(scene), "  objects:"]
    for node in scene.nodes:
        s = node.shading
        m = SHADING_MODELS[s.model]
        e = m.exponent(s, node.material)
        lobe = "no specular" if e is None else f"specular exponent {e:g}"
        if m.physical:  # its lobe is GGX's: say its parameters, and the width as an exponent
            mat = node.material
            lobe = f"metallic {mat.metallic:g}, roughness {mat.roughness:g}: a GGX lobe"
            lobe += f" as wide as exponent {e:.3g}"
        if node.model_file is not None:  # yours: what it computes is in the file
            lobe = f"your GLSL: {s.glsl}"
            if node.uniforms:
                lobe += "; uniforms " + ", ".join(g.name for g in node.uniforms)
        if e is not None and m.specular == "band":
            lobe += f", a band where it reaches {s.cel_specular:g}"
        text = f"    {node.name}: {node.mesh_name}, {s.model} ({lobe}), {s.precision} precision, "
        text += f"{node.mesh.triangles} triangles"
        if node.detail == "auto":
            a = node.auto
            if a is None:
                text += " (detail auto: no table for this mesh, its default detail)"
            else:
                text += (
                    f" (detail auto -> {a.detail}: {a.radius_px:.0f} px radius on screen, specular exponent "
                    f"{a.exponent:g}, expected RMSE {a.expected_rmse:.2f} steps <= {node.auto_tolerance:g}"
                    + (f"; {a.note}" if a.note else "")
                    + ")"
                )
        else:
            text += f" (detail {node.detail if node.detail is not None else 'default'})"
        if node.material_from is not None:  # a mesh file's part: whose material it wears
            text += f"; material from {node.material_from}"
        if maps := drawn_maps(node):  # the file's other maps it draws (those it does not: below)
            text += f"; maps: {', '.join(maps)}"
        if not node.material.double_sided and not node.mesh.closed:
            text += "; single-sided: back faces culled"
        if node.material.alpha_mode == "blend":
            text += f"; transparent (alpha {node.material.alpha:g}): drawn after the opaque, farthest first"
        lines.append(text)
    lines += _unused_file_features(scene)
    programs = scene_programs(scene)
    lines.append(f"  programs ({len(programs)}):")
    for k, (stage, _, defines, users, _model) in enumerate(programs, 1):
        shown = " ".join(name if v is None else f"{name}={v}" for name, v in defines.items())
        lines.append(f"    {k}. {stage}: {', '.join(users)}: {shown}")
    passes = passes_for(scene)
    lines.append(f"  passes: {', '.join(passes)}")
    lines += shadow_lines(scene)
    layout = frame_gbuffer(scene)
    if scene.screen_lit:
        lines.append(
            f"  geometry buffer: {layout.name} ({layout.bytes_per_pixel} bytes a pixel: {layout.meaning}); "
            f"point and spot lights culled per {TILE_SIZE}x{TILE_SIZE}-pixel tile"
        )
    used_models = {n.shading.model for n in scene.nodes}
    used_lights = {light.type for light in scene.lights}
    absent = [
        f"models {', '.join(m for m in SHADING_MODELS if m not in used_models)}",
        f"light types {', '.join(t for t in LIGHT_TYPES if t not in used_lights) or 'none'}",
        f"passes {', '.join(p for p in all_pass_names() if p not in passes)}",
    ]
    lines.append(f"  not compiled: {'; '.join(absent)}")
    return lines
