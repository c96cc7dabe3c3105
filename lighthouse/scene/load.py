"""A scene file (plus --set overrides) to a validated, frozen Scene, in stages: YAML with marks,
overrides, per-object shading merged over the scene's, typed conversion, cross-key checks."""

from __future__ import annotations

import copy
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from lighthouse.scene import colours
from lighthouse.scene.convert import convert
from lighthouse.scene.model import OUTLINE_TYPES, POST_OUTLINES, Outline, Scene, Shading, outline_keys
from lighthouse.scene.overrides import apply_overrides, assign_value, parse_key_path
from lighthouse.scene.source import Source, format_path, parse_yaml, read_yaml
from lighthouse.scene.uniform_values import check_uniform_data
from lighthouse.scene.validate import check_scene


@dataclass(frozen=True)
class SceneFile:
    """A validated scene and where it came from (for locating later errors and relative paths)."""

    scene: Scene
    source: Source
    path: Path
    time: float = 0.0  # seconds on the scene's clock (time:): the frame of the animation this is
    frame: int = 0
    # Warnings about the file as written that --strict makes errors (scene/colours.py: a colour in
    # 0-255 values), each located; every render of it shows them among its warnings.
    advice: tuple[str, ...] = ()
    notes: tuple[str, ...] = ()  # the file's keys an override made inapplicable, left out (overridden)

    @property
    def name(self) -> str:
        return self.scene.name or self.path.stem

    @property
    def base(self) -> Path:
        return self.path.parent


def _inherit(data: dict, src: Source, key: str, struct: type, inherits=lambda raw: True, merge=None) -> None:
    """Give each object the scene's ``key`` under its own overrides (after checking the scene's)."""
    scene_value = data.get(key)
    if scene_value is None:
        return
    convert(scene_value, struct, src, (key,))
    if not isinstance(scene_value, dict) or not inherits(scene_value):
        return
    objects = data.get("objects")
    for obj in objects if isinstance(objects, list) else ():  # a wrong type is the conversion's to report
        if not isinstance(obj, dict):
            continue  # the typed conversion reports it
        if key not in obj:
            obj[key] = dict(scene_value)
        elif isinstance(obj[key], dict):
            obj[key] = merge(scene_value, obj[key]) if merge else {**scene_value, **obj[key]}
        # otherwise (null, or a wrong type) the object's own value stands


def _outline_method(raw: dict) -> None:
    """A tagged union needs its tag: an outline without ``method`` is a hull (before conversion)."""
    raw.setdefault("method", OUTLINE_TYPES["hull"].tag_default)


def _merge_outline(scene_value: dict, own: dict) -> dict:
    """An object's outline over the scene's: of another method, only the keys that method has (the
    scene's others were written for the scene's method, and are no error of the object's)."""
    method = own["method"]
    # An unknown method (or a wrong type) is the conversion's to report.
    if isinstance(method, str) and method != scene_value["method"] and method in OUTLINE_TYPES:
        keys = outline_keys(method)
        scene_value = {k: v for k, v in scene_value.items() if k in keys}
    return {**scene_value, **own}


def _default_methods(data: dict) -> None:
    objects = data.get("objects")
    for holder in [data, *(objects if isinstance(objects, list) else ())]:
        if isinstance(holder, dict) and isinstance(holder.get("outline"), dict):
            _outline_method(holder["outline"])


_CAUSES = ("model", "method", "samples")


def overridden(data: Any, overrides, src: Source) -> tuple[Any, tuple[str, ...]]:
    """``data`` with ``overrides`` applied, and the one rule every way in shares (render, watch,
    compare, the API): a key of the file that an override makes inapplicable (``shading.ramp``
    once ``--set shading.model=blinn-phong``) is left out, with a note naming the override; a key
    the file itself holds where nothing reads it stays the file's error."""
    from lighthouse.scene import vary

    before = vary.inapplicable(data) if overrides else ()
    data = apply_overrides(data, overrides, src)
    if not overrides or before or not isinstance(data, dict):
        return data, ()
    given = [o if isinstance(o, tuple) else ("--set", o) for o in overrides]  # (option, key=value)
    # What can make a key inapplicable: a model, an outline method, a sample count; name those.
    causes = [g for g in given if g[1].partition("=")[0].strip().rsplit(".", 1)[-1] in _CAUSES] or given
    labels = ", ".join(f"{option} {text}" for option, text in causes)
    # A key an override itself sets is the override's to answer for (an error), never left out.
    set_paths = [format_path(parse_key_path(text.partition("=")[0].strip())) for _, text in given]
    probe = vary.inapplicable(data)
    if any(lo.path.startswith(p) or p.startswith(lo.path) for lo in probe for p in set_paths):
        return data, ()
    left = vary.leave_out(data, src)
    return data, tuple(f"{labels}: {lo.path} left out: {lo.reason}" for lo in left)


def _typed(data: dict, src: Source, path: Path, time: float, frame: int, notes=()) -> SceneFile:
    """Overridden data to the validated scene: shading and outlines inherited, converted, checked."""
    check_uniform_data(data, src)
    colours.read_hex(data, src)
    advice = tuple(colours.byte_colour_warnings(data, src))
    _inherit(data, src, "shading", Shading)
    # Post-process outlines belong to the frame; hull and wireframe are drawn per object.
    _default_methods(data)
    _inherit(data, src, "outline", Outline, lambda raw: raw["method"] not in POST_OUTLINES, _merge_outline)
    scene = convert(data, Scene, src)
    check_scene(scene, src)
    return SceneFile(scene, src, path, time, frame, advice, tuple(notes))


class Frames:
    """A scene's data, read once and overridden (--set): the scene at any time of its animation,
    each frame built as --set builds a scene, with the animated keys' values at that time (so frame
    k is the still scene given those values by --set), and no YAML read or parsed again.

    Every value written in ``animate:`` is checked here once, in the scene at the time it is
    written for (lighthouse/scene/animation.py)."""

    def __init__(self, data, src: Source, path: Path, notes: tuple[str, ...] = ()) -> None:
        from lighthouse.scene.animation import read_timeline

        if not isinstance(data, dict):
            raise src.error((), "expected a mapping of scene keys (camera, lights, objects, shading, render)")
        self.data, self.src, self.path, self.notes = data, src, path, notes
        self.timeline = read_timeline(data, src)
        for t in self.timeline.key_times() if self.timeline else ():
            self.at(t)

    @classmethod
    def read(cls, path: str | Path, overrides=()) -> Frames:
        path = Path(path)
        data, src = read_yaml(path)
        data, notes = overridden(data, overrides, src)
        return cls(data, src, path, notes)

    def need_time(self, asked: str) -> None:
        """An error, located at the file, when ``asked`` (an option) needs a clock the scene lacks."""
        if self.timeline is None:
            raise self.src.error(
                ("time",),
                f"{asked} needs the scene's time: (e.g. time: {{fps: 24, duration: 2}})",
                at_key=True,
            )

    def at(
        self,
        time: float = 0.0,
        frame: int | None = None,
        extra=(),
        copy_data: bool = True,
        asked: str = "time",
    ) -> SceneFile:
        """The scene at ``time`` seconds (``frame``: its number, default the one ``time`` falls in);
        ``extra``: more (path, value, label) overrides after the animation's (the turntable's camera).
        ``copy_data`` False: this object's data is built in place (its last use). ``asked``: what
        asked for the time, named in the error of a scene without a clock."""
        if self.timeline is None and (time or frame):
            self.need_time(asked)
        data, src = self.data, self.src
        if copy_data:  # the build edits the data (inherited keys, defaults): each frame its own copy
            data, src = copy.deepcopy(data), Source(src.name, dict(src.values), dict(src.keys))
        if self.timeline is not None:
            self.timeline.apply(data, src, time)
            frame = self.timeline.frame_of(time) if frame is None else frame
        for path, value, label in extra:
            assign_value(data, src, path, value, label, label)
        return _typed(data, src, self.path, float(time), frame or 0, self.notes)

    def frame(self, k: int, extra=()) -> SceneFile:
        """Frame ``k`` (at k / fps seconds)."""
        self.need_time("a frame number")
        return self.at(self.timeline.time_of(k), k, extra)


def build_scene(
    data: Any, src: Source, path: Path, overrides=(), time: float = 0.0, asked: str = "time"
) -> SceneFile:
    """The validated scene of ``data`` with ``overrides``, at ``time`` on its clock (a still: 0)."""
    data, notes = overridden(data, overrides, src)
    return Frames(data, src, path, notes).at(time, copy_data=False, asked=asked)


def load_scene(path: str | Path, overrides=()) -> SceneFile:
    path = Path(path)
    data, src = read_yaml(path)
    return build_scene(data, src, path, overrides)


def scene_from_text(text: str, name: str = "<scene>", overrides=()) -> SceneFile:
    """For tests and tools: a scene from YAML text, relative paths against the current directory."""
    data, src = parse_yaml(text, name)
    return build_scene(data, src, Path(name), overrides)
