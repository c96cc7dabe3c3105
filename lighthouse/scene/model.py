"""The typed, frozen scene model: every key, its type, default and meaning.

msgspec validates the YAML data against these structs (unknown keys are errors); the checks that
span several keys live in ``validate.py``. The README's key table is generated from the
descriptions here (``lighthouse keys``), so they are the one place a key is documented.
"""

from __future__ import annotations

from typing import Annotated, Any, ClassVar, Literal, Union

import msgspec
from msgspec import Meta

from lighthouse.output.formats import FORMATS
from lighthouse.scene.area_methods import NAMES as AREA_METHODS
from lighthouse.scene.eases import NAMES as EASES
from lighthouse.scene.fields import Color, NonNeg, Pos, Struct, Unit, Vec3, doc
from lighthouse.scene.gbuffer_layouts import NAMES as GBUFFER_LAYOUTS
from lighthouse.scene.lights import TABLE as LIGHTS
from lighthouse.scene.lights.keys import Shadow, shadow_of  # noqa: F401 (the model's names)
from lighthouse.scene.samplers import NAMES as WRAPS
from lighthouse.scene.shading_models import TABLE as SHADING_MODELS

_Struct = Struct


class Camera(_Struct):
    position: doc(Vec3 | None, "eye position; default: framed to fit every object") = None
    target: doc(Vec3 | None, "point looked at; default: the centre of the objects") = None
    up: doc(Vec3, "up direction") = (0.0, 1.0, 0.0)
    fov: doc(Annotated[float, Meta(gt=0, lt=180)], "vertical field of view, degrees, in (0, 180)") = 45.0
    near: doc(
        Pos | None,
        "near clip distance, > 0; default: fitted to the scene (half the nearest vertex's depth)",
    ) = None
    far: doc(
        Pos | None, "far clip distance, > near; default: fitted to the scene (twice the farthest depth)"
    ) = None
    projection: doc(Literal["perspective", "orthographic"], "perspective or orthographic") = "perspective"
    height: doc(Pos | None, "orthographic view height in world units; default: framed") = None
    parent: doc(str | None, "object whose world matrix carries the camera") = None


# The light types' keys: each type's module in scene/lights/, the one table.
Light = Union[tuple(t.struct for t in LIGHTS.values())]  # a runtime union: the table's structs
LIGHT_TYPES = {name: t.struct for name, t in LIGHTS.items()}


class Material(_Struct):
    color: doc(Color, "surface (albedo) colour, linear RGB, each 0 to 1 (or '#rrggbb', sRGB)") = (
        0.8,
        0.8,
        0.8,
    )
    ka: doc(NonNeg, "ambient coefficient (read by phong, blinn-phong, cel, physical, custom)") = 0.1
    kd: doc(NonNeg, "diffuse coefficient (read by phong, blinn-phong, custom)") = 0.7
    ks: doc(
        NonNeg,
        "specular coefficient (read by phong, blinn-phong, cel, cel-gooch, custom; cel: the band's height)",
    ) = 0.5
    shininess: doc(NonNeg, "specular exponent alpha") = 32.0
    metallic: doc(
        Unit, "physical: 0 a dielectric (F0 0.04), 1 a metal (F0 the colour); a glTF file's metallicFactor"
    ) = 0.0
    emissive: doc(
        Color,
        "light the surface gives off, linear RGB added after lighting (every model); a glTF's "
        "emissiveFactor (times KHR_materials_emissive_strength)",
    ) = (0.0, 0.0, 0.0)
    roughness: doc(
        Unit, "physical: perceptual roughness r, GGX alpha = r^2 (at least 0.001); a glTF's roughnessFactor"
    ) = 0.5
    alpha: doc(Unit, "the base colour's alpha (a glTF's baseColorFactor[3]), times the albedo map's") = 1.0
    alpha_mode: doc(
        Literal["opaque", "mask", "blend"],
        "opaque; mask: a cut-out where alpha (times the map's) is under alpha_cutoff, in every pass "
        "(shadows too; glTF's alphaMode MASK); blend: see-through by alpha, drawn after the opaque "
        "objects, back to front by object (glTF's BLEND; its shadow is cast whole)",
    ) = "opaque"
    alpha_cutoff: doc(Unit, "alpha_mode: mask's threshold (glTF's alphaCutoff)") = 0.5
    double_sided: doc(
        bool,
        "draw an open mesh's back faces (lit as shading.two_sided says); false culls them, as a glTF "
        "material's doubleSided: false does (its shadows are cast by both faces)",
    ) = True
    albedo_map: doc(
        str | None,
        "an image (sRGB, mipmapped) multiplying the colour, sampled with the mesh's "
        "UVs; relative to the scene",
    ) = None
    albedo_wrap: doc(
        Literal[WRAPS] | tuple[Literal[WRAPS], Literal[WRAPS]],
        "how UVs outside [0, 1] sample the albedo map: repeat, clamp or mirror (mirrored repeat), "
        "or [u's, v's]; a glTF file's sampler wrapS and wrapT",
    ) = "repeat"


# The shading models and what each reads: lighthouse/scene/shading_models.py, the one table.
MODELS = tuple(SHADING_MODELS)
RAMP_MODELS = tuple(name for name, m in SHADING_MODELS.items() if m.ramp)
# The models lighthouse defines itself (the exact reference knows them; custom needs a file).
BUILTIN_MODELS = tuple(name for name, m in SHADING_MODELS.items() if not m.custom)
PRECISIONS = ("face", "vertex", "fragment")
SPACES = ("object", "world", "eye", "screen")


class Ramp(_Struct):
    """How cel shading re-maps the serialized coefficient I' = 0.5 N.L + 0.5 (give one of the three)."""

    steps: doc(
        Annotated[int, Meta(ge=1, le=256)] | None,
        "N equal bands of I', valued 0, 1/(N-1), ..., 1; the default (4) when no key is given",
    ) = None
    stops: doc(
        Annotated[list[tuple[Unit, Unit]], Meta(min_length=1)] | None,
        "[[x, value], ...]: from each x (ascending) up, the value",
    ) = None
    image: doc(str | None, "a 1D strip image (its middle row, sRGB), read with nearest filtering") = None


class Gooch(_Struct):
    """Cool-to-warm shading after Gooch et al. 1998: mix(k_cool, k_warm, t)."""

    cool: doc(Color, "the cool colour (the paper's blue)") = (0.0, 0.0, 1.0)
    warm: doc(Color, "the warm colour (the paper's yellow)") = (1.0, 1.0, 0.0)
    b: doc(Unit, "k_cool = b * cool + alpha * albedo") = 0.4
    y: doc(Unit, "k_warm = y * warm + beta * albedo") = 0.4
    alpha: doc(Unit, "share of the surface colour in k_cool") = 0.2
    beta: doc(Unit, "share of the surface colour in k_warm") = 0.6
    reserialize: doc(bool, "the lecture's t = 0.5 I' + 0.25 (a portion of the gradient), else t = I'") = True


class Shading(_Struct):
    model: doc(
        Literal[MODELS],
        "lambert, half-lambert, phong, blinn-phong, cel, gooch, cel-gooch, or custom (your own GLSL: "
        "shading.glsl)",
    ) = "blinn-phong"
    precision: doc(Literal[PRECISIONS], "face, vertex (Gouraud) or fragment") = "fragment"
    space: doc(
        Literal[SPACES],
        "space the lighting is computed in: object, world, eye, or screen (deferred: a geometry "
        "buffer, then the light loop per pixel)",
    ) = "world"
    blinn_exponent: doc(Pos, "Blinn-Phong specular exponent is blinn_exponent * shininess") = 4.0
    two_sided: doc(bool, "light the back of open meshes (planes) with the flipped normal") = True
    renormalize: doc(
        bool,
        "debug: false skips renormalising the interpolated normal per fragment (to see "
        "what that costs in accuracy)",
    ) = True
    ramp: doc(Ramp, "cel and cel-gooch: the ramp over I'") = Ramp()
    cel_method: doc(
        Literal["ramp", "branches"],
        "cel lookup: a ramp texture, or the lecture's if/else chain (the same image)",
    ) = "ramp"
    cel_specular: doc(
        Annotated[float, Meta(gt=0, lt=1)] | None,
        "cel and cel-gooch: a hard-edged specular band where (N.H)^(b alpha) exceeds this; none by default",
    ) = None
    gooch: doc(Gooch, "gooch and cel-gooch parameters") = Gooch()
    area_method: doc(
        Literal[AREA_METHODS],
        "the specular under rect and disk lights: representative (Karis's representative point) or "
        "sampled (area_samples point lights), for phong and blinn-phong; ltc (linearly transformed "
        "cosines from a fitted table) for those and physical; the diffuse is exact whatever the method",
    ) = "representative"
    area_samples: doc(
        Annotated[int, Meta(ge=1, le=1024)],
        "area_method: sampled: point lights per area light, a square (4, 16, 64, ...): an n x n grid",
    ) = 16
    glsl: doc(
        str | None,
        "custom: the GLSL file defining custom_direct(N, L, V, radiance, albedo) and "
        "custom_ambient(N, V, albedo), relative to the scene",
    ) = None


OutlineColor = doc(Color, "outline colour, linear RGB (or '#rrggbb', sRGB)")


class _Outline(_Struct, tag_field="method"):
    """Toon outlines, one struct per ``method`` (each with only its keys): a second geometry pass
    (hull, wireframe) per object, or post-processing edges of the whole frame (sobel, canny)."""

    # The method a YAML outline without ``method`` gets (load.py inserts it before conversion: a
    # msgspec tagged union needs its tag); keys.py and schema.py read it from here.
    tag_default: ClassVar[str] = "hull"

    @property
    def method(self) -> str:
        """The tag (msgspec keeps it on the class, not as a field)."""
        return self.__struct_config__.tag


class HullOutline(_Outline, tag="hull"):
    color: OutlineColor = (0.0, 0.0, 0.0)
    width: doc(
        Annotated[float, Meta(gt=0, le=64)],
        "rim width: pixels (constant on screen), or world units with units: world",
    ) = 2.0
    units: doc(Literal["pixels", "world"], "width constant on screen (pixels) or in the scene") = "pixels"


class WireframeOutline(_Outline, tag="wireframe"):
    color: OutlineColor = (0.0, 0.0, 0.0)
    width: doc(Annotated[float, Meta(gt=0, le=64)], "line width, pixels") = 2.0


PostWidth = doc(Annotated[float, Meta(gt=0, le=64)], "line width, pixels (the edges are dilated to it)")


class SobelOutline(_Outline, tag="sobel"):
    color: OutlineColor = (0.0, 0.0, 0.0)
    width: PostWidth = 2.0
    depth_threshold: doc(Pos, "a depth step, relative to the depth, that is an edge") = 0.1
    normal_threshold: doc(Pos, "a Sobel magnitude of the normals that is an edge") = 2.0


class CannyOutline(_Outline, tag="canny"):
    color: OutlineColor = (0.0, 0.0, 0.0)
    width: PostWidth = 2.0
    source: doc(Literal["depth", "normal", "color", "luminance"], "the image edges are found in") = (
        "luminance"
    )
    sigma: doc(Annotated[float, Meta(gt=0, le=8)], "standard deviation of the Gaussian blur, pixels") = 1.0
    low: doc(NonNeg, "weak-edge threshold on the gradient magnitude (<= high)") = 0.05
    high: doc(Pos, "strong-edge threshold (>= low)") = 0.15
    iterations: doc(
        Annotated[int, Meta(ge=1, le=4096)], "hysteresis passes at most (it stops when stable)"
    ) = 256


class NoOutline(_Outline, tag="none"):
    """No outline (over an inherited one: ``outline: {method: none}`` on an object)."""


OUTLINE_TYPES: dict[str, type[_Outline]] = {
    "hull": HullOutline,
    "wireframe": WireframeOutline,
    "sobel": SobelOutline,
    "canny": CannyOutline,
    "none": NoOutline,
}
Outline = Union[HullOutline, WireframeOutline, SobelOutline, CannyOutline, NoOutline]
OUTLINE_METHODS = tuple(OUTLINE_TYPES)  # one table: hull (the default) first
POST_OUTLINES = ("sobel", "canny")


def outline_keys(method: str) -> tuple[str, ...]:
    """The keys an outline of ``method`` has (besides ``method``), in the model's order."""
    return OUTLINE_TYPES[method].__struct_fields__


NORMALS = ("auto", "smooth", "flat", "file")


class Part(_Struct):
    """One part of a mesh file, addressed by its name in the file (``objects[i].parts.<name>``)."""

    material: doc(Material, "this part's material keys, over the object's and the file's") = Material()


# A uniform's value (uniforms:): its GLSL type, from the program, decides which shape is right.
UniformValue = Union[bool, int, float, Annotated[list[float], Meta(min_length=2, max_length=4)], str]
Uniforms = dict[str, UniformValue] | None
UNIFORMS_DOC = (
    "your GLSL's uniforms by name: a number (float, int), true/false (bool), a list of 2 to 4 numbers "
    "(vec2 to vec4) or an image path relative to the scene (sampler2D)"
)

# Positivity is checked in validate.py: msgspec 0.23 corrupts memory on a union of constrained floats
# with a tuple of them.
Scale = Union[float, tuple[float, float, float]]


class Object(_Struct):
    name: doc(str | None, "unique name, for parent references; default objects[i]") = None
    mesh: doc(
        str | None,
        "primitive (sphere, icosphere, cube, plane, torus, cylinder, cone), a mesh file "
        "(obj, ply, stl, off, glb, gltf) relative to the scene, drawn part by part in the file's own "
        "materials, or null for a transform-only node",
    ) = "sphere"
    detail: doc(
        Annotated[int, Meta(ge=0, le=512)] | Literal["auto"] | None,
        "tessellation of a primitive; default per primitive; auto: the lowest whose error at this object's "
        "size on screen stays under auto_tolerance (sphere, icosphere)",
    ) = None
    auto_tolerance: doc(
        Pos, "detail: auto's error bound, in 8-bit steps (RMSE against the exact reference)"
    ) = 1.0
    parent: doc(str | None, "name of the object whose world matrix this one's is relative to") = None
    translate: doc(Vec3, "translation") = (0.0, 0.0, 0.0)
    rotate: doc(Vec3, "rotation about X, then Y, then Z, degrees") = (0.0, 0.0, 0.0)
    scale: doc(Scale, "uniform scale or [x, y, z], each > 0") = 1.0
    material: doc(
        Material,
        "surface material; for a mesh file, each key written here wins over the file's own material",
    ) = Material()
    shading: doc(Shading, "any key of the scene's shading, overridden for this object") = Shading()
    outline: doc(
        Outline | None, "hull or wireframe outline of this object, over the scene's; null for none"
    ) = None
    normals: doc(
        Literal[NORMALS],
        "shading normals: auto (a file's own, else smooth within crease_angle; a primitive's own), "
        "smooth, flat, or file (the file's, an error if it has none)",
    ) = "auto"
    crease_angle: doc(
        Annotated[float, Meta(ge=0, le=180)],
        "normals: auto on a file without normals: faces meeting at more than this many degrees "
        "keep a hard edge (0 to 180)",
    ) = 30.0
    uniforms: doc(Uniforms, UNIFORMS_DOC + "; over the scene's uniforms") = None
    parts: doc(
        dict[str, Part] | None,
        "a mesh file's parts by name (glTF node, OBJ group): {name: {material: {...}}}, over the object's",
    ) = None


Background = (
    Annotated[list[Annotated[float, Meta(ge=0, le=1)]], Meta(min_length=3, max_length=4)]
    | Annotated[str, Meta(pattern=r"^#[0-9a-fA-F]{6}([0-9a-fA-F]{2})?$")]  # scene/colours.py reads it
)


class Render(_Struct):
    size: doc(tuple[Annotated[int, Meta(ge=1)], Annotated[int, Meta(ge=1)]], "[width, height] in pixels") = (
        512,
        512,
    )
    samples: doc(Annotated[int, Meta(ge=1, le=64)], "MSAA samples per pixel (1 = off)") = 1
    background: doc(
        Background,
        "[r, g, b] or [r, g, b, a], linear, each 0 to 1 (or '#rrggbb', '#rrggbbaa': sRGB); "
        "alpha < 1 writes an RGBA PNG",
    ) = msgspec.field(default_factory=lambda: [0.0, 0.0, 0.0])
    format: doc(Literal[tuple(FORMATS)], " or ".join(f"{f.name} ({f.short})" for f in FORMATS.values())) = (
        "png"
    )
    encoding: doc(Literal["srgb", "linear"], "PNG encoding of the linear render") = "srgb"
    png_compression: doc(
        Annotated[int, Meta(ge=0, le=9)],
        "PNG zlib level, 0 (none) to 9 (smallest, slowest); 1: measured fastest within 1.6x "
        "the bytes of level 6",
    ) = 1
    gbuffer: doc(
        Literal[GBUFFER_LAYOUTS],
        "screen space's geometry buffer: auto (the measured cheapest within a step), f32, f16, "
        "f16-depth or oct16-depth",
    ) = "auto"

    def background_rgba(self) -> tuple[float, float, float, float]:
        """The background with its alpha (1 where only [r, g, b] is given)."""
        bg = tuple(float(c) for c in self.background)
        return bg + (1.0,) if len(bg) == 3 else bg


class Time(_Struct):
    """The scene's clock: frame k is at time k / fps seconds (give duration or frames, not both)."""

    fps: doc(Annotated[float, Meta(gt=0, le=1000)], "frames per second") = 24.0
    duration: doc(Pos | None, "length in seconds: round(duration * fps) frames") = None
    frames: doc(Annotated[int, Meta(ge=1)] | None, "number of frames, instead of duration") = None


class Animate(_Struct):
    """One animated key: its value at each frame eased between the keys, as if given by --set."""

    key: doc(str, "a --set key path: objects.arm.rotate, lights[0].color, camera.position")
    keys: doc(
        Annotated[list[tuple[float, Any]], Meta(min_length=1)],
        "[[t, value], ...]: the value at t seconds (t ascending); held before the first and after the last",
    )
    ease: doc(
        Literal[EASES],
        "linear, smooth (smoothstep) or step (held to the next key); vectors component-wise",
    ) = "linear"


class Scene(_Struct, kw_only=True):
    name: doc(str | None, "title of the scene; default: the file's stem") = None
    camera: doc(Camera, "the viewer") = Camera()
    lights: doc(list[Light] | None, "lights; default: one white point light above the camera") = None
    objects: doc(Annotated[list[Object], Meta(min_length=1)], "the objects drawn (at least one)")
    shading: doc(Shading, "shading for every object") = Shading()
    outline: doc(
        Outline | None, "outline of every object (hull, wireframe) or of the frame (sobel, canny)"
    ) = None
    render: doc(Render, "output settings") = Render()
    time: doc(Time | None, "the clock of an animation (render --frames); none: a still") = None
    animate: doc(list[Animate] | None, "animated keys, each eased between its keys over time") = None
    shaders: doc(
        str | None,
        "a folder of GLSL files over the built-in glsl/, by name (relative to the scene; --glsl wins)",
    ) = None
    uniforms: doc(Uniforms, UNIFORMS_DOC + ", for every object (an object's own win)") = None
