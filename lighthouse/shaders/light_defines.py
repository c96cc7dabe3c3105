"""The light types' GLSL, generated from their table (scene/lights/) so that Python and GLSL are
never kept equal by hand: the counts, record sizes and offsets of the light texture, each type's
light call (its shadow slot in it), the loop's statements, and the chunks ``#include <lights>``
stands for (lib/lights_pars.glsl).

Per type (its macro M): NUM_M_LIGHTS; for a type the scene has, M_TEXELS (its record), M_BASE (its
block's first texel: the types' blocks in the table's order) and, for a direct type, M_LIGHT(i, s),
light i's Incident at surface s, times its shadow's visibility where it casts one (its slot: the
spare w of its record's field shadow.slot_field, gpu/lights.py). Over all types: NUM_LIGHTS,
NUM_AREA_LIGHTS, NUM_TILED_LIGHTS, and the loop's three statements (lib/light_loop.glsl):
ADD_TILED_LIGHTS(s, r) every light of the tiled types, ADD_LISTED_LIGHT(k, s, r) light k of the
tile lists (the tiled types' lights numbered in turn, frame/light_tiles.py), ADD_OTHER_LIGHTS(s, r)
the others, area types by RE_Direct_Area."""

from __future__ import annotations

from lighthouse.scene.lights import TABLE

LOOP = ("ADD_TILED_LIGHTS(s, r)", "ADD_LISTED_LIGHT(k, s, r)", "ADD_OTHER_LIGHTS(s, r)")


def _incident(t, shadows: bool) -> str:
    call = f"{t.function}(i, s.position)"
    if not (shadows and t.shadow is not None):
        return call
    slot = f"{t.macro}_BASE + {t.shadow.slot_field} * NUM_{t.macro}_LIGHTS + (i)"
    if t.shadow.count_field is not None:  # its views vary: their number is in its record too
        views = f"{t.macro}_BASE + {t.shadow.count_field} * NUM_{t.macro}_LIGHTS + (i)"
        return f"shadowed_cascades({call}, {slot}, {views}, s)"
    cube = "true" if t.shadow.projection == "cube" else "false"
    return f"shadowed({call}, {slot}, {cube}, s)"


def _loop(t, count: str, statement: str) -> str:
    return f"for (int i = 0; i < {count}; ++i) {statement};"


def light_defines(counts: dict[str, int], shadows: bool) -> dict[str, str | None]:
    """The light types' defines of a program lighting ``counts`` lights of each type (names of the
    table); ``shadows``: the program has USE_SHADOWS."""
    d: dict[str, str | None] = {}
    base = 0
    present = [(t, counts.get(name, 0)) for name, t in TABLE.items()]
    for t, n in present:
        d[f"NUM_{t.macro}_LIGHTS"] = str(n)
        if n:
            d[f"{t.macro}_TEXELS"] = str(t.world.TEXELS)
            d[f"{t.macro}_BASE"] = str(base)
            if not t.area:
                d[f"{t.macro}_LIGHT(i, s)"] = _incident(t, shadows)
        base += n * t.world.TEXELS
    there = [(t, n) for t, n in present if n]
    tiled = [(t, n) for t, n in there if t.tiled]
    d["NUM_LIGHTS"] = str(sum(n for _, n in there))
    d["NUM_AREA_LIGHTS"] = str(sum(n for t, n in there if t.area))
    d["NUM_TILED_LIGHTS"] = str(sum(n for _, n in tiled))
    d[LOOP[0]] = " ".join(
        _loop(t, f"NUM_{t.macro}_LIGHTS", f"add_direct({t.macro}_LIGHT(i, s), s, r)") for t, _ in tiled
    )
    listed, start = [], 0
    for j, (t, n) in enumerate(tiled):
        call = (
            f"add_direct({t.macro}_LIGHT((k) - {start}, s), s, r);"
            if start
            else f"add_direct({t.macro}_LIGHT(k, s), s, r);"
        )
        listed.append(call if j == len(tiled) - 1 else f"if ((k) < {start + n}) {call} else")
        start += n
    d[LOOP[1]] = " ".join(listed)
    others = []
    for t, _ in there:
        if t.area:
            others.append(_loop(t, f"NUM_{t.macro}_LIGHTS", f"RE_Direct_Area({t.function}(i), s, r)"))
        elif not t.tiled:
            others.append(_loop(t, f"NUM_{t.macro}_LIGHTS", f"RE_Direct({t.macro}_LIGHT(i, s), s, r)"))
    d[LOOP[2]] = " ".join(others)
    return d


def light_chunks(defines: dict) -> list[str]:
    """The GLSL chunks ``#include <lights>`` stands for in a program of ``defines``: each type's
    that it has lights of, in the table's order."""
    return [t.chunk for t in TABLE.values() if int(defines.get(f"NUM_{t.macro}_LIGHTS") or 0) > 0]
