"""``time:`` and ``animate:``: which keys move, and each one's value at a time.

An animated key's value at a frame is applied to the scene's data as a --set override is (the
same paths, the same validation), so frame k is the still scene with those values given by --set.
Which keys can move is one table of the keys that cannot (FIXED) below; every other key can.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from lighthouse.errors import SceneError
from lighthouse.scene import colours, eases
from lighthouse.scene.convert import convert
from lighthouse.scene.model import Animate, Time
from lighthouse.scene.overrides import assign_value, resolve_key
from lighthouse.scene.source import KeyPath, Source, format_path

_MESH = "the mesh is built once for every frame"
_PROGRAM = "it is compiled into the programs, which every frame shares"
_TREE = "the hierarchy is the same in every frame (animate the parent's transform instead)"
_OUTPUT = "every frame of a sequence is the same kind of image"

# Keys (a list's items as [], a mapping's names as <name>) that cannot change between frames, and
# why; a key inside one, or one holding one, cannot be animated either. tests/scene/test_animation
# checks that each names a key of the model.
FIXED: dict[str, str] = {
    "name": "it names the scene",
    "time": "it is the clock the animation runs on",
    "animate": "it is the animation",
    "shaders": "the programs are compiled once",
    "camera.projection": _PROGRAM,
    "camera.parent": _TREE,
    "lights[].type": "the number of lights of each type is compiled into the programs",
    "lights[].parent": _TREE,
    "lights[].shadow": "a light's shadow maps (their views, size and filter) are compiled into the programs",
    "objects[].name": "names tie the hierarchy together",
    "objects[].parent": _TREE,
    "objects[].mesh": _MESH,
    "objects[].detail": _MESH,
    "objects[].auto_tolerance": _MESH,
    "objects[].normals": _MESH,
    "objects[].crease_angle": _MESH,
    "objects[].material.albedo_map": "the texture is read once",
    "objects[].material.albedo_wrap": "the texture is read once",
    "objects[].parts.<name>.material.albedo_map": "the texture is read once",
    "objects[].parts.<name>.material.albedo_wrap": "the texture is read once",
    "objects[].material.double_sided": _PROGRAM,
    "objects[].parts.<name>.material.double_sided": _PROGRAM,
    "shading.model": _PROGRAM,
    "shading.glsl": _PROGRAM,
    "shading.area_method": _PROGRAM,
    "shading.area_samples": _PROGRAM,
    "shading.precision": _PROGRAM,
    "shading.space": _PROGRAM,
    "shading.two_sided": _PROGRAM,
    "shading.renormalize": _PROGRAM,
    "shading.cel_method": _PROGRAM,
    "shading.ramp": "the cel ramp is baked once",
    "shading.gooch.reserialize": _PROGRAM,
    "outline.method": "each outline method is a pass of its own",
    "render.size": _OUTPUT,
    "render.samples": _OUTPUT,
    "render.format": _OUTPUT,
    "render.encoding": _OUTPUT,
    "render.png_compression": _OUTPUT,
    "render.gbuffer": _OUTPUT,
}
_PER_OBJECT = ("objects[].shading", "objects[].outline")  # the scene's keys, per object
# The scene is built at every time a key is written for, to check the values there: about 2 ms a
# time for a small scene (bench/sequence.py), so a hostile animation costs seconds at most.
MAX_KEY_TIMES = 1000


def pattern(path: KeyPath) -> str:
    """('objects', 2, 'parts', 'wheel', 'material') -> 'objects[].parts.<name>.material'."""
    out = ""
    for i, part in enumerate(path):
        if isinstance(part, int):
            out += "[]"
        else:
            name = "<name>" if i and path[i - 1] == "parts" else part
            out += f".{name}" if out else name
    return out


def _within(a: str, b: str) -> bool:
    return a == b or a.startswith((b + ".", b + "["))


def why_fixed(path: KeyPath) -> str | None:
    """Why the key at ``path`` (names resolved) cannot be animated, or None if it can."""
    text = pattern(path)
    candidates = [text] + [text[len("objects[].") :] for p in _PER_OBJECT if _within(text, p)]
    for key in candidates:
        for fixed, why in FIXED.items():
            if _within(key, fixed):
                return f"{fixed} cannot change between frames: {why}"
            if _within(fixed, key):
                return f"it holds {fixed}, which cannot change between frames ({why}): animate the keys in it"
    return None


@dataclass(frozen=True)
class Track:
    """One animate entry: its resolved key path and its keys."""

    index: int  # in animate:
    path: KeyPath
    keys: tuple[tuple[float, object], ...]
    ease: str

    def at(self, t: float):
        return eases.value_at(list(self.keys), self.ease, t)

    def marks(self, t: float) -> tuple[KeyPath, KeyPath]:
        """Where an error about its value at ``t`` points: the key written for exactly ``t``, else
        the entry's key (an eased value between two keys)."""
        entry = ("animate", self.index)
        for j, (tj, _) in enumerate(self.keys):
            if tj == t:
                return entry + ("keys", j, 1), entry + ("key",)
        return entry + ("key",), entry + ("key",)


@dataclass(frozen=True)
class Timeline:
    fps: float
    frames: int | None  # None: the scene gives no length (--frames needs an END then)
    tracks: tuple[Track, ...]

    def time_of(self, frame: int) -> float:
        return frame / self.fps

    def frame_of(self, time: float) -> int:
        # k / fps * fps may land a few ulps under k: a frame's own start names it, at any k up to
        # int32 (an absolute 1e-9 alone named frame k - 1 from k = 2.5e7 at 23.976 fps).
        x = time * self.fps
        return math.floor(x + max(1e-9, 8 * math.ulp(x)))

    def key_times(self) -> list[float]:
        """Every time some key is written for: where each written value is checked."""
        return sorted({t for track in self.tracks for t, _ in track.keys})

    def apply(self, data: dict, src: Source, t: float) -> None:
        """Every animated key's value at ``t`` set in ``data`` as --set sets it."""
        for track in self.tracks:
            value_at, key_at = track.marks(t)
            assign_value(data, src, track.path, track.at(t), _mark(src, value_at), _mark(src, key_at))


def _mark(src: Source, path: KeyPath):
    return src.values.get(path) or src.keys.get(path) or src.name


def read_timeline(data: dict, src: Source) -> Timeline | None:
    """The scene's time: and animate: checked (each entry at its key), or None without time:."""
    raw_time, raw_animate = data.get("time"), data.get("animate")
    if raw_time is None:
        if raw_animate:
            raise src.error(("animate",), "needs the scene's time: (e.g. time: {fps: 24, duration: 2})")
        return None
    time = convert(raw_time, Time, src, ("time",))
    if time.duration is not None and time.frames is not None:
        raise src.error(("time", "frames"), "give duration or frames, not both")
    count = time.frames if time.frames is not None else None
    if time.duration is not None:
        count = max(1, round(time.duration * time.fps))
    entries = convert(raw_animate, list[Animate], src, ("animate",)) if raw_animate is not None else []
    tracks = tuple(_track(data, src, i, entry) for i, entry in enumerate(entries))
    seen: dict[KeyPath, int] = {}
    for track in tracks:
        if track.path in seen:
            raise src.error(
                ("animate", track.index, "key"),
                f"{format_path(track.path)} is animated twice (also animate[{seen[track.path]}])",
            )
        seen[track.path] = track.index
    timeline = Timeline(time.fps, count, tracks)
    if len(timeline.key_times()) > MAX_KEY_TIMES:  # each is a scene built and checked once
        raise src.error(
            ("animate",), f"{len(timeline.key_times())} distinct key times, over the limit of {MAX_KEY_TIMES}"
        )
    return timeline


def _track(data: dict, src: Source, i: int, entry: Animate) -> Track:
    at = ("animate", i)
    try:
        path = resolve_key(data, entry.key, "key")
    except SceneError as exc:
        raise src.error(at + ("key",), str(exc).removeprefix("--set ").removeprefix("key: ")) from None
    why = why_fixed(path)
    if why is not None:
        raise src.error(at + ("key",), f"{format_path(path)}: {why}")
    keys = list(entry.keys)
    if path[-1] in colours.KEYS and "uniforms" not in path:  # '#rrggbb' keys, eased in linear RGB
        keys = [
            (t, colours.hex_colour(v, path[-1], src, at + ("keys", j, 1)) if isinstance(v, str) else v)
            for j, (t, v) in enumerate(keys)
        ]
    numeric = eases.TABLE[entry.ease].numeric
    first = keys[0][1]
    for j, (t, value) in enumerate(keys):
        if j and t < keys[j - 1][0]:
            raise src.error(at + ("keys", j, 0), f"t {t:g} comes before {keys[j - 1][0]:g}: keys ascend in t")
        if numeric:
            problem = _numeric_problem(value, first)
            if problem:
                raise src.error(at + ("keys", j, 1), f"{problem} (ease: step holds any value)")
    return Track(i, path, tuple((float(t), v) for t, v in keys), entry.ease)


def _number(v) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _numeric_problem(value, first) -> str | None:
    """Why ``value`` cannot be eased (from ``first``, the entry's first value), or None."""
    if _number(value):
        return None if _number(first) else f"a number where the first key has {_shape(first)}"
    if isinstance(value, list) and value and all(_number(v) for v in value):
        if isinstance(first, list) and len(first) == len(value):
            return None
        return f"{len(value)} numbers where the first key has {_shape(first)}"
    return f"eases interpolate numbers and lists of numbers, not {_shape(value)}"


def _shape(v) -> str:
    if _number(v):
        return "a number"
    if isinstance(v, list) and v and all(_number(x) for x in v):  # an empty list is not "0 numbers"
        return f"{len(v)} numbers"
    return "a mapping" if isinstance(v, dict) else f"{type(v).__name__} {v!r}"[:60]
