"""lighthouse as a library (issue #13): render a scene from Python and get an image back.

    import lighthouse
    image = lighthouse.render("scenes/reference_sphere.yaml", size=(256, 256))
    image.array        # float32 (H, W, 4), linear, row 0 at the top
    image.save("out.png")

A scene is a path to a YAML file, a YAML string, or a dict of the same keys (no YAML round trip;
relative paths in a string or a dict resolve against ``base_dir``, default the working directory).
``lighthouse.render`` uses one warm session per process; ``lighthouse.Session()`` holds its own
(a context, the program and mesh caches), as a context manager. Errors are ``LighthouseError``s
with the CLI's texts; a ``SceneError`` also carries ``path``, ``line``, ``col`` and ``key``. A bad
argument value is an ``ArgumentError`` (a ``SceneError``, and a TypeError and ValueError) naming
the argument, raised before anything renders (lighthouse/api_arguments.py).
"""

from __future__ import annotations

import io
import json
import math
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from lighthouse import api_arguments as args
from lighthouse import limits
from lighthouse.errors import ArgumentError, LighthouseError, RenderError, SceneError

SceneLike = str | Path | Mapping[str, Any]


def _json(value) -> str:
    """Plain data as YAML text (JSON is YAML); non-ASCII kept as it is (YAML reads it as written)."""
    return json.dumps(value, ensure_ascii=False, allow_nan=False)


def _overrides(set: Mapping[str, Any] | Sequence[str] | None, size) -> list[str]:
    """``set`` as --set assignments: "key=value" strings, or a mapping of key paths to plain data
    (every value under one budget of values, as one file's); ``size`` as render.size's."""
    out: list[str] = []
    if isinstance(set, Mapping):
        values = args.PlainData("set")
        for key, value in args.items_of("set", set.items(), "a mapping"):
            out.append(f"{args.key_path('set', key)}={_json(values.copy(value, (key,)))}")
    elif set is not None:
        what = 'a mapping of key paths to values or a list of "key=value" strings'
        for item in args.items_of("set", set, what):
            if not isinstance(item, str):
                raise ArgumentError("set", f'each item is a "key=value" string, not {args.shown(item)}')
            out.append(item)
    pixels = args.size(size)
    if pixels is not None:
        out.append(f"render.size=[{pixels[0]}, {pixels[1]}]")
    return out


def _folders(allow_read) -> tuple[Path, ...]:
    """``allow_read=`` as folders: each an existing folder (an error names the one that is not)."""
    if isinstance(allow_read, (str, os.PathLike)):
        allow_read = [allow_read]
    given = args.items_of("allow_read", allow_read, "a folder or a list of folders")
    return tuple(args.folder("allow_read", folder) for folder in given)


def _names_a_file(text: str) -> bool:
    """A string is a path when it is one line naming a .yaml file or an existing file."""
    if "\n" in text or not text.strip():
        return False
    if text.endswith((".yaml", ".yml")):
        return True
    try:
        return Path(text).is_file()
    except (OSError, ValueError):
        return False


def _scene_data(scene: SceneLike, base: Path):
    """The scene's plain data, its marks and the path it is known by (a file's own, or ``base``
    joined to <dict> or <string>: what its relative paths resolve against)."""
    from lighthouse.scene.source import Source, parse_yaml, read_yaml

    if isinstance(scene, Mapping):
        src = Source("<dict>")
        return args.PlainData("scene", src).copy(scene), src, base / "<dict>"
    if isinstance(scene, Path) or (isinstance(scene, str) and _names_a_file(scene)):
        path = args.path_text("scene", scene)
        return (*read_yaml(path), path)
    if isinstance(scene, str):
        if len(scene) > limits.MAX_SCENE_BYTES:  # as a file's: the parser holds the text whole
            raise ArgumentError(
                "scene",
                f"a YAML string of {len(scene)} characters, over the limit of {limits.MAX_SCENE_BYTES}",
            )
        return (*parse_yaml(scene, "<string>"), base / "<string>")
    raise ArgumentError("scene", f"a path, a YAML string or a dict, not {type(scene).__name__}")


def load(scene: SceneLike, *, set=None, size=None, base_dir: str | Path | None = None, frame=None, time=None):
    """The validated scene file (lighthouse.scene.SceneFile) of a path, a YAML string or a dict;
    ``frame`` (a number at the scene's fps) or ``time`` (seconds): that frame of its animation
    (its time: and animate: keys), built as render --frames builds it (default: time 0)."""
    from lighthouse.scene.load import Frames, overridden

    if frame is not None and time is not None:
        raise ArgumentError("frame", "give frame= or time=, not both")
    number, seconds = args.frame(frame), args.seconds(time)
    overrides = _overrides(set, size)
    base = args.folder("base_dir", base_dir) if base_dir is not None else Path.cwd()
    data, src, path = _scene_data(scene, base)
    data, notes = overridden(data, overrides, src)
    frames = Frames(data, src, path, notes)
    if number is not None:
        return frames.frame(number)
    if seconds and frames.timeline is not None:
        _check_frame_of(seconds, frames.timeline.fps)
    return frames.at(seconds or 0.0, copy_data=False, asked="time=")


def _check_frame_of(seconds: float, fps: float) -> None:
    """``time=``'s frame must fit the shaders' u_frame (an int32), as --time's."""
    from lighthouse.jobs.sequence import MAX_FRAME_NUMBER

    at = seconds * fps
    if not (math.isfinite(at) and -MAX_FRAME_NUMBER - 1 <= math.floor(at + 1e-9) <= MAX_FRAME_NUMBER):
        raise ArgumentError(
            "time",
            f"{seconds:g}: its frame ({at:.0f} at {fps:g} fps) is outside the 32-bit frame numbers "
            f"({-MAX_FRAME_NUMBER - 1} to {MAX_FRAME_NUMBER})",
        )


class Image:
    """A render: ``array`` is float32 (H, W, 4), linear, row 0 at the top; ``settings`` the validated
    scene; ``coverage`` (H, W) in [0, 1], how much of each pixel the objects cover (drawn again
    when first asked for). ``rgba8()`` is what ``lighthouse render`` writes to the PNG, byte for byte:
    encoded by the same GPU pass (lighthouse/frame/encode.py)."""

    def __init__(self, array: np.ndarray, settings: dict | None = None, scene=None, session=None) -> None:
        # ``scene`` and ``session`` are the API's own (what encodes and saves it); made by hand,
        # an image is its array and settings alone.
        self.array = _rgba_array(array)
        if settings is not None and not isinstance(settings, Mapping):
            raise ArgumentError(
                "settings", f"a mapping (the validated scene's data), not {args.shown(settings)}"
            )
        self.settings = dict(settings or {})
        self._scene, self._session = scene, session
        self._coverage: np.ndarray | None = None
        self._pixels: np.ndarray | None = None

    def __repr__(self) -> str:
        w, h = self.size
        return f"<lighthouse.Image {w}x{h}>"

    @property
    def size(self) -> tuple[int, int]:
        return self.array.shape[1], self.array.shape[0]

    @property
    def coverage(self) -> np.ndarray | None:
        if self._coverage is None and self._scene is not None and self._session is not None:
            self._coverage = self._session._session.draw(self._scene, coverage=True).coverage
        return self._coverage

    def rgba8(self) -> np.ndarray:
        """The bytes the PNG holds: (H, W, 3), or (H, W, 4) with a transparent background, uint8,
        encoded as the scene asks (sRGB by default)."""
        if self._pixels is None:
            from lighthouse.output.encode import to_8bit
            from lighthouse.output.scene_image import has_alpha

            render = self._scene.render if self._scene is not None else None
            encoding = render.encoding if render is not None else "srgb"
            alpha = has_alpha(render) if render is not None else False
            if self._session is not None:
                self._pixels = self._session._encode(self.array, encoding, alpha)
            else:  # an image made by hand: the CPU's encoding (within a step of the GPU's)
                self._pixels = to_8bit(self.array, encoding, alpha)
        return self._pixels

    def to_pil(self):
        from PIL import Image as PILImage

        pixels = self.rgba8()
        return PILImage.fromarray(pixels, "RGBA" if pixels.shape[-1] == 4 else "RGB")

    def save(self, path: str | Path, format: str | None = None) -> Path:
        """Write the image as ``render`` does: the format from the suffix (or ``format``), atomically
        (a temporary file renamed over the target), PNG with the scene's settings; returns the path."""
        from lighthouse.errors import written_error
        from lighthouse.output.formats import NAMES, keeps_floats
        from lighthouse.output.scene_image import write_scene_output
        from lighthouse.output.targets import file_target

        path = args.path_text("path", path)
        if format is not None and (not isinstance(format, str) or format.lower() not in NAMES):
            raise ArgumentError(
                "format", f"{args.shown(format)} is not an output format ({', '.join(NAMES)})"
            )
        if self._scene is None:
            raise LighthouseError("this image has no scene to save with (made by hand)")
        try:
            target, chosen = file_target(path, format and format.lower(), option=None).final(
                self._scene.render.format
            )
            if keeps_floats(chosen):
                return write_scene_output(self._scene, target, chosen, self.array)
            return write_scene_output(self._scene, target, chosen, pixels=self.rgba8())
        except SceneError as exc:  # what is at the path cannot be replaced (a folder, a device)
            raise ArgumentError("path", str(exc)) from None
        except OSError as exc:  # a name too long, a read-only folder, a full disk
            raise RenderError(
                f"cannot write the image {args.shown(str(path))}: {written_error(exc)}"
            ) from None

    def _repr_png_(self) -> bytes:
        """What a notebook shows."""
        buffer = io.BytesIO()
        self.to_pil().save(buffer, format="PNG")
        return buffer.getvalue()


def _rgba_array(array) -> np.ndarray:
    """An image's array: numbers, (H, W, 4), at least one pixel; float32 as every render's."""
    try:
        out = np.asarray(array)
    except Exception:  # a ragged list, an object NumPy cannot hold
        out = None
    if out is None or out.dtype.kind not in "biuf" or out.ndim != 3 or out.shape[2] != 4 or 0 in out.shape:
        shape = getattr(out, "shape", None)
        raise ArgumentError(
            "array", f"an (H, W, 4) array of numbers, not {type(array).__name__} of shape {shape}"
        )
    return out if out.dtype == np.float32 else out.astype(np.float32)


def _warn(lines) -> None:
    """Each of a scene's warnings as a Python warning (errors.SceneWarning) at the caller's line,
    the first frame outside this package (lighthouse.render and Session.render sit at different
    depths): what the command line prints as ``warning: ...``."""
    import sys
    import warnings

    from lighthouse.errors import SceneWarning

    level, frame = 2, sys._getframe(1)  # 2: _warn's caller
    while frame is not None and frame.f_globals.get("__name__", "").startswith("lighthouse."):
        level, frame = level + 1, frame.f_back
    for line in lines:
        warnings.warn(line, SceneWarning, stacklevel=level)


def _settings(resolved) -> dict:
    """The validated scene as plain JSON data: what the PNG's text chunk holds."""
    import msgspec

    return msgspec.json.decode(resolved.settings)


class Session:
    """Renders many scenes warm: one context, one program cache and one mesh cache. Use it as a
    context manager (or call ``close``) to free the context. ``allow_read``: folders its scenes
    may read files from beyond their own folder and the working directory (every call's
    ``allow_read=`` adds to them; see the README's file-access policy)."""

    def __init__(self, backend: str | None = None, *, allow_read: Sequence[str | Path] = ()) -> None:
        from lighthouse.frame.renderer import Renderer

        args.backend(backend)
        self._session = Renderer(backend, allow_read=_folders(allow_read))

    def render(
        self,
        scene: SceneLike,
        *,
        set=None,
        size=None,
        base_dir: str | Path | None = None,
        frame=None,
        time=None,
        allow_read: Sequence[str | Path] = (),
    ) -> Image:
        """Render ``scene`` (a path, a YAML string or a dict) with ``set`` overrides (a mapping of key
        paths to values, or "key=value" strings) and ``size`` (width, height); ``frame`` or ``time``:
        that frame of its animation (``load``); ``allow_read``: more folders it may read."""
        resolved = self._resolve(scene, set, size, base_dir, frame, time, allow_read)
        image = self._session.render(resolved)  # as render's: the same floats the PNG encodes
        _warn(resolved.warnings)
        settings = _settings(resolved)
        return Image(np.ascontiguousarray(image), settings, resolved, self)

    def _resolve(self, scene: SceneLike, set, size, base_dir, frame=None, time=None, allow_read=()):
        from lighthouse.scene.resolve import resolve

        more = _folders(allow_read)  # checked first, as every argument: before the scene is read
        file = load(scene, set=set, size=size, base_dir=base_dir, frame=frame, time=time)
        res = self._session.resources
        kept = res.allow
        res.allow = kept + more  # this call's folders, for this call alone
        try:
            return resolve(file, res)
        finally:
            res.allow = kept

    def _encode(self, array: np.ndarray, encoding: str, alpha: bool) -> np.ndarray:
        """``array`` encoded to 8 bits by the GPU pass the PNG output uses: the same bytes."""
        frame = self._session.frame
        frame.gpu.use()
        h, w = array.shape[:2]
        rows = np.ascontiguousarray(array[::-1], np.float32)  # GL's first row is the bottom
        texture = frame.ctx.texture((w, h), 4, rows.tobytes(), dtype="f4")
        try:
            pixels, _ = frame.encoder.run(texture, (w, h), encoding, alpha)
        finally:
            texture.release()
        return pixels

    def reference(
        self,
        scene: SceneLike,
        *,
        set=None,
        size=None,
        base_dir: str | Path | None = None,
        frame=None,
        time=None,
        allow_read: Sequence[str | Path] = (),
    ) -> Image:
        """The exact NumPy reference of ``scene`` (lighthouse.reference) at ``frame`` or ``time``:
        what every render is measured against; ``coverage`` is its object mask."""
        from lighthouse.exact.scene import reference_image

        resolved = self._resolve(scene, set, size, base_dir, frame, time, allow_read)
        ref = reference_image(resolved)
        image = Image(
            np.ascontiguousarray(ref.rgba, np.float32),
            _settings(resolved),
            resolved,
            self,
        )
        image._coverage = ref.mask.astype(np.float32)
        return image

    def close(self) -> None:
        self._session.close()

    def __enter__(self) -> Session:
        return self

    def __exit__(self, *exc) -> None:
        self.close()


class Sheet:
    """A comparison sheet: ``image`` (H, W, 3) uint8 as ``lighthouse compare`` draws it, ``table`` the
    cells' settings, times and errors (its --json), ``warnings`` the cells' warnings (each once),
    ``content`` the sheet before drawing (lighthouse.output.sheet.Sheet: its grids of cells, each
    cell's tile, float image and difference map, the headers and the difference maps' scale);
    ``save(path)`` (PNG, or EXR where the cells' floats were kept), ``save_table(path)`` (the table
    as JSON), ``_repr_png_``."""

    def __init__(self, sheet, table: dict, warnings: Sequence[str] = (), floats: bool = True) -> None:
        self.content, self.table, self.warnings = sheet, table, list(warnings)
        self._floats = floats  # whether the cells' float images were kept (what an EXR sheet holds)
        self._image: np.ndarray | None = None

    def __repr__(self) -> str:
        """What a console shows (a notebook shows the sheet: _repr_png_)."""
        cells = len(self.table.get("cells", ()))  # the cells rendered (the reference's tiles apart)
        h, w = self.image.shape[:2]
        return f"<lighthouse.Sheet {w}x{h}, {cells} cell{'s' if cells != 1 else ''}>"

    @property
    def image(self) -> np.ndarray:
        if self._image is None:
            from lighthouse.output.sheet import draw

            self._image = draw(self.content)
        return self._image

    def save(self, path: str | Path, format: str | None = None) -> Path:
        """Write the sheet to ``path``: drawn with its labels (PNG), or its raw linear cells (EXR);
        the format is ``format``'s, else the suffix's (none: PNG). Returns the path."""
        from lighthouse.output.formats import DEFAULT, FORMATS, NAMES, format_of_suffix, keeps_floats
        from lighthouse.output.sheet_file import write_sheet

        path = args.path_text("path", path)
        if format is not None and format not in NAMES:
            raise ArgumentError(
                "format", f"{args.shown(format)} is not an output format ({', '.join(NAMES)})"
            )
        fmt = format or (format_of_suffix(path.suffix) if path.suffix else DEFAULT)
        if fmt is None:
            names = " or ".join(f.suffix for f in FORMATS.values())
            raise ArgumentError("path", f"a sheet is a {names} file, not {args.shown(path.suffix)}")
        if keeps_floats(fmt) and not self._floats:
            raise ArgumentError(
                "path", f"a sheet in {fmt.upper()} needs the cells' float images: compare(keep_floats=True)"
            )
        write_sheet(self.content, path, fmt)
        return path

    def save_table(self, path: str | Path) -> Path:
        """Write ``table`` as JSON (what compare --json writes), atomically; returns the path."""
        from lighthouse.output.atomic import atomic_path

        path = args.path_text("path", path)
        with atomic_path(path) as tmp:
            tmp.write_text(json.dumps(self.table, indent=2) + "\n")
        return path

    def _repr_png_(self) -> bytes:
        from PIL import Image as PILImage

        buffer = io.BytesIO()
        PILImage.fromarray(self.image).save(buffer, format="PNG")
        return buffer.getvalue()


def compare(
    scene: str | Path,
    vary: Mapping[str, Sequence[Any]] | Sequence[str],
    *,
    reference: bool = False,
    diff: bool = False,
    baseline: tuple[str, Any] | str | None = None,
    set=None,
    size=None,
    session: Session | None = None,
    jobs: int = 1,
    keep_floats: bool = True,
    progress=None,
    raise_errors: bool = False,
    flip: bool = False,
) -> Sheet:
    """The comparison sheet of the scene file ``scene`` at every combination of ``vary``'s values
    (key path -> values, or "key=v1,v2" strings as --vary), as ``lighthouse compare`` makes it:
    ``reference`` adds the exact reference and each cell's error, ``diff`` the difference maps (to
    the reference, or to the ``baseline`` = (key, value) or "key=value" cell). ``jobs`` > 1: the
    cells in that many worker processes; ``keep_floats=False`` keeps only what a PNG sheet draws
    (memory as the sheet's pixels); ``progress`` wraps the iteration over the cells (a progress
    bar); ``raise_errors``: a cell's exception propagates instead of becoming its error tile;
    ``flip`` (with ``reference``): each cell's NVIDIA FLIP beside its RMSE (the optional
    flip-evaluator package: ``pip install 'lighthouse-shader[flip]'``)."""
    from lighthouse.jobs.comparison import sweep_sheet

    options = dict(reference=reference, diff=diff, baseline=baseline, set=set, size=size, session=session)
    options.update(
        jobs=jobs, keep_floats=keep_floats, progress=progress, raise_errors=raise_errors, flip=flip
    )
    result, inner, meta = _swept(scene, vary, options)
    sheet, table = sweep_sheet(
        result, inner.gpu_info(), meta["scene"], "analytic" if meta["reference"] else None
    )
    warnings = dict.fromkeys(w for c in result.cells.values() for w in c.warnings)
    return Sheet(sheet, table, warnings, meta["floats"])


_COMPARE_OPTIONS = {
    "reference": False, "diff": False, "baseline": None, "set": None, "size": None, "session": None,
    "jobs": 1, "keep_floats": True, "progress": None, "raise_errors": False, "flip": False,
}  # fmt: skip


def _swept(scene, vary, options: dict, shard=None):
    """compare's arguments checked and its cells rendered (only those of ``shard``, a Shard, where
    given): (the Sweep, the session's inner Session, what the cells were made of)."""
    from lighthouse.jobs.sweep import sweep

    unknown = sorted(k for k in options if k not in _COMPARE_OPTIONS)
    if unknown:
        raise TypeError(
            f"unexpected keyword argument {unknown[0]!r} (compare's are {', '.join(_COMPARE_OPTIONS)})"
        )
    o = {**_COMPARE_OPTIONS, **options}
    path, varies, base = _compare_arguments(scene, vary, o["baseline"])
    reference, diff = args.flag("reference", o["reference"]), args.flag("diff", o["diff"])
    flip = args.flag("flip", o["flip"])
    floats, raises = args.flag("keep_floats", o["keep_floats"]), args.flag("raise_errors", o["raise_errors"])
    session, progress = o["session"], o["progress"]
    if session is not None and not isinstance(session, Session):
        raise ArgumentError("session", f"a lighthouse.Session, not {args.shown(session)}")
    jobs = args.whole("jobs", o["jobs"], "a number of worker processes", 1, 256)  # --jobs's range
    if progress is not None and not callable(progress):
        raise ArgumentError(
            "progress", f"a callable wrapping an iterable (a progress bar), not {args.shown(progress)}"
        )
    overrides = _overrides(o["set"], o["size"])
    inner = (session or _session())._session
    result = sweep(
        inner, path, varies, overrides, reference, diff, base, progress, raises, floats, jobs, shard, flip,
    )  # fmt: skip
    meta = {"scene": path, "varies": varies, "overrides": overrides, "reference": reference, "diff": diff}
    return result, inner, {**meta, "baseline": base, "floats": floats}


def _compare_arguments(scene, vary, baseline) -> tuple[Path, list[str], str | None]:
    """compare's scene path, its --vary strings and its --baseline string, each argument checked."""
    from lighthouse.scene.vary import _text as vary_text  # the text a --vary value is known by

    if not isinstance(scene, Path) and not (isinstance(scene, str) and _names_a_file(scene)):
        raise ArgumentError("scene", "compare takes a scene file's path (render takes strings and dicts)")
    path = args.path_text("scene", scene)
    values = args.PlainData("vary")
    if isinstance(vary, Mapping):
        varies = []
        for key, given in args.items_of("vary", vary.items(), "a mapping"):
            listed = args.items_of("vary", given, f"{args.key_path('vary', key)}: a list of values")
            texts = [_json(values.copy(v, (key, i))) for i, v in enumerate(listed)]
            varies.append(f"{key}={','.join(texts)}")
    else:
        varies = args.items_of(
            "vary", vary, 'a mapping of key paths to lists of values, or "key=v1,v2" strings'
        )
        if not all(isinstance(v, str) for v in varies):
            raise ArgumentError("vary", f'each item is a "key=v1,v2" string, not {args.shown(varies)}')
    if not varies:
        raise ArgumentError("vary", "give at least one key to vary")
    if baseline is not None and not isinstance(baseline, str):
        pair = args.items_of("baseline", baseline, 'a (key, value) pair or a "key=value" string')
        if len(pair) != 2:
            raise ArgumentError("baseline", f"a (key, value) pair, not {len(pair)} items")
        baseline = (
            f"{args.key_path('baseline', pair[0])}={vary_text(args.PlainData('baseline').copy(pair[1]))}"
        )
    return path, varies, baseline


_default: Session | None = None


def _session() -> Session:
    global _default
    if _default is None:
        import atexit

        _default = Session()
        atexit.register(_default.close)
    return _default


def render(
    scene: SceneLike,
    *,
    set=None,
    size=None,
    base_dir: str | Path | None = None,
    frame=None,
    time=None,
    allow_read: Sequence[str | Path] = (),
) -> Image:
    """Render ``scene`` (a path, a YAML string or a dict) in this process's warm session, at
    ``frame`` or ``time`` of its animation; see ``Session.render``."""
    return _session().render(
        scene, set=set, size=size, base_dir=base_dir, frame=frame, time=time, allow_read=allow_read
    )


def reference(
    scene: SceneLike,
    *,
    set=None,
    size=None,
    base_dir: str | Path | None = None,
    frame=None,
    time=None,
    allow_read: Sequence[str | Path] = (),
) -> Image:
    """The exact reference of ``scene``; see ``Session.reference``."""
    return _session().reference(
        scene, set=set, size=size, base_dir=base_dir, frame=frame, time=time, allow_read=allow_read
    )


__all__ = [
    "ArgumentError",
    "Image",
    "LighthouseError",
    "SceneError",
    "Session",
    "Sheet",
    "compare",
    "load",
    "reference",
    "render",
]
