"""What a light type is: one entry of the table (scene/lights/__init__.py) that validation, the
world lights, the light texture, the GLSL defines and chunks, the shadow maps, the tiles and
``--explain`` read (docs/contributing.md: adding a light type)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

# How a shadowed light's map is fitted (frame/shadow_fit.py): one orthographic view fitted to
# every object's bounds, one perspective view over a cone, or a cube of six 90-degree faces. The
# last two store the distance to the light (SHADOW_RADIAL).
PROJECTIONS = ("orthographic", "cone", "cube")


@dataclass(frozen=True)
class Shadowing:
    """A light type's shadow map: its views, their fit, where its slot sits in its record, and the
    map's default texels a side (README "Shadows": the measurements behind each default)."""

    views: int
    projection: str
    slot_field: int  # the record's field whose spare w holds the light's first view + 1
    resolution: int
    # The record's field whose spare w holds the light's views (a directional light's cascades:
    # frame/cascades.py), where their number varies; None where it is fixed (views).
    count_field: int | None = None

    @property
    def radial(self) -> bool:
        return self.projection != "orthographic"


@dataclass(frozen=True)
class LightType:
    """One light type: ``struct`` its scene keys (a keys.SceneLight tagged ``name``), ``world`` its
    world light (world.WorldLight: from_scene, TEXELS, texels), ``macro`` its GLSL names
    (NUM_<macro>_LIGHTS, <macro>_TEXELS, <macro>_BASE, <macro>_LIGHT), ``chunk`` the GLSL file
    defining ``<name>_light`` (found in the GLSL roots: glsl/lights/), ``check`` the problem a
    scene light of it has, as (key, why), or None."""

    name: str
    struct: type
    world: type
    macro: str
    chunk: str
    area: bool = False  # an AreaLight handed to RE_Direct_Area, else an Incident handed to RE_Direct
    tiled: bool = False  # ranged: screen space's tiles list it, and its incident may be NO_LIGHT
    shadow: Shadowing | None = None
    check: Callable[[object], tuple[str, str] | None] | None = None
    example: str = ""  # one light of the type, a YAML flow mapping (the benchmark's, the docs')

    @property
    def function(self) -> str:
        """Its GLSL function: ``Incident f(int i, vec3 position)``, an area type's ``AreaLight f(int i)``."""
        return f"{self.name}_light"
