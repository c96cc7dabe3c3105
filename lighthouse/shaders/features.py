"""The one function that turns (scene, object) into a program's features; the ``#define`` block
and the program cache key are both derived from the result, never written out twice."""

from __future__ import annotations

from dataclasses import dataclass

from lighthouse.scene.model import RAMP_MODELS
from lighthouse.scene.ramps import RAMP_SIZE, ramp_bands
from lighthouse.scene.resolve import Node, ResolvedScene
from lighthouse.shaders.assemble import defines_key

# Attribute locations shared by every program and every vertex buffer layout (gpu/meshes.py).
POSITION_LOC, NORMAL_LOC, UV_LOC = 0, 1, 2


def _macro(value: str) -> str:
    return value.upper().replace("-", "_")


@dataclass(frozen=True)
class Features:
    """What one object's forward program must be able to do; nothing more is compiled."""

    model: str
    precision: str
    space: str
    num_point_lights: int
    num_dir_lights: int
    num_spot_lights: int
    two_sided: bool
    orthographic: bool
    albedo_map: bool = False
    cel_method: str | None = None  # "ramp" or "branches" for the ramp models
    ramp_bands: int = 0  # bands of the ramp, for the branch method's chain
    cel_specular: bool = False
    gooch_reserialize: bool = False
    gbuffer: bool = False  # write normals and depth for a post-process outline
    skip_renormalize: bool = False  # debug: a failure mode measured by the stability suite

    def defines(self) -> dict[str, str | None]:
        d: dict[str, str | None] = {
            f"MODEL_{_macro(self.model)}": None,
            f"PRECISION_{_macro(self.precision)}": None,
            f"SPACE_{_macro(self.space)}": None,
            "NUM_POINT_LIGHTS": str(self.num_point_lights),
            "NUM_DIR_LIGHTS": str(self.num_dir_lights),
            "NUM_SPOT_LIGHTS": str(self.num_spot_lights),
            "POSITION_LOC": str(POSITION_LOC),
            "NORMAL_LOC": str(NORMAL_LOC),
            "UV_LOC": str(UV_LOC),
        }
        if self.cel_method == "ramp":
            d.update({"USE_RAMP_TEXTURE": None, "RAMP_SIZE": str(RAMP_SIZE)})
        elif self.cel_method == "branches":
            d.update({"USE_RAMP_BRANCHES": None, "NUM_RAMP_BANDS": str(self.ramp_bands)})
        flags = {
            "USE_TWO_SIDED": self.two_sided,
            "PROJECTION_ORTHOGRAPHIC": self.orthographic,
            "USE_ALBEDO_MAP": self.albedo_map,
            "USE_CEL_SPECULAR": self.cel_specular,
            "GOOCH_RESERIALIZE": self.gooch_reserialize,
            "USE_GBUFFER": self.gbuffer,
            "SKIP_RENORMALIZE": self.skip_renormalize,
        }
        d.update({k: None for k, on in flags.items() if on})
        return d

    @property
    def key(self) -> tuple:
        return defines_key(self.defines())


def program_features(scene: ResolvedScene, node: Node) -> Features:
    counts = {
        t: sum(1 for light in scene.lights if light.type == t) for t in ("point", "directional", "spot")
    }
    s = node.shading
    return Features(
        model=s.model,
        precision=s.precision,
        space=s.space,
        num_point_lights=counts["point"],
        num_dir_lights=counts["directional"],
        num_spot_lights=counts["spot"],
        # Back faces of a closed mesh never show: two-sided lighting there would be wasted work.
        two_sided=s.two_sided and not node.mesh.closed,
        orthographic=scene.view.camera.projection == "orthographic",
        albedo_map=node.albedo is not None,
        cel_method=s.cel_method if s.model in RAMP_MODELS else None,
        ramp_bands=len(ramp_bands(node.ramp)[0])
        if s.model in RAMP_MODELS and s.cel_method == "branches"
        else 0,
        cel_specular=s.model == "cel" and s.cel_specular is not None,
        gooch_reserialize=s.model in ("gooch", "cel-gooch") and s.gooch.reserialize,
        gbuffer=scene.post_outline is not None,
        skip_renormalize=not s.renormalize and s.precision == "fragment",
    )


def outline_features(node: Node) -> dict[str, str | None]:
    """Defines of a node's outline program (hull or wireframe)."""
    d: dict[str, str | None] = {"POSITION_LOC": str(POSITION_LOC), "NORMAL_LOC": str(NORMAL_LOC)}
    if node.outline is not None and node.outline.method == "hull" and node.outline.units == "world":
        d["HULL_UNITS_WORLD"] = None
    return d
