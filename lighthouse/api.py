"""lighthouse as a library (issue #13): render a scene from Python and get an image back.

    import lighthouse
    image = lighthouse.render("scenes/reference_sphere.yaml", size=(256, 256))
    image.array        # float32 (H, W, 4), linear, row 0 at the top
    image.save("out.png")

A scene is a path to a YAML file, a YAML string, or a dict of the same keys (no YAML round trip;
relative paths in a string or a dict resolve against ``base_dir``, default the working directory).
``lighthouse.render`` uses one warm session per process; ``lighthouse.Session()`` holds its own
(a context, the program and mesh caches), as a context manager. Errors are ``LighthouseError``s
with the CLI's texts; a ``SceneError`` also carries ``path``, ``line``, ``col`` and ``key``.
"""

from __future__ import annotations

import io
import json
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from lighthouse.errors import LighthouseError, SceneError

SceneLike = str | Path | Mapping[str, Any]


def _overrides(set: Mapping[str, Any] | Sequence[str] | None, size) -> list[str]:
    """``set`` as --set assignments: "key=value" strings, or a mapping of key paths to values."""
    out: list[str] = []
    if isinstance(set, Mapping):
        out += [f"{key}={json.dumps(value)}" for key, value in set.items()]  # JSON is YAML
    elif set is not None:
        if isinstance(set, str):
            raise TypeError('set= takes a mapping or a list of "key=value" strings, not one string')
        out += list(set)
    if size is not None:
        w, h = size
        out.append(f"render.size=[{int(w)}, {int(h)}]")
    return out


def _folders(allow_read) -> tuple[Path, ...]:
    """``allow_read=`` as folders: each an existing folder (an error names the one that is not)."""
    if isinstance(allow_read, (str, Path)):
        allow_read = [allow_read]
    out = []
    for folder in allow_read:
        try:
            ok = Path(folder).is_dir()
        except (OSError, TypeError, ValueError):
            ok = False
        if not ok:
            raise SceneError(f"allow_read: {str(folder)[:80]!r} is not an existing folder")
        out.append(Path(folder))
    return tuple(out)


def _mark_written(data, src, path: tuple) -> None:
    """Every key a dict gives marked as written (as a file's marks do, without a line): the rules
    that ask what a scene wrote (a mesh file's material under the object's) read them."""
    src.values[path] = "<dict>"
    if isinstance(data, Mapping):
        for key, value in data.items():
            src.keys[path + (key,)] = "<dict>"
            _mark_written(value, src, path + (key,))
    elif isinstance(data, list):
        for i, value in enumerate(data):
            _mark_written(value, src, path + (i,))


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


def load(scene: SceneLike, *, set=None, size=None, base_dir: str | Path | None = None, frame=None, time=None):
    """The validated scene file (lighthouse.scene.SceneFile) of a path, a YAML string or a dict;
    ``frame`` (a number at the scene's fps) or ``time`` (seconds): that frame of its animation
    (its time: and animate: keys), built as render --frames builds it (default: time 0)."""
    from lighthouse.scene.load import Frames
    from lighthouse.scene.overrides import apply_overrides
    from lighthouse.scene.source import Source, parse_yaml, read_yaml

    overrides = _overrides(set, size)
    base = Path(base_dir) if base_dir is not None else Path.cwd()
    if isinstance(scene, Mapping):
        import copy

        data = copy.deepcopy(dict(scene))
        src = Source("<dict>")
        _mark_written(data, src, ())
        path = base / "<dict>"
    elif isinstance(scene, Path) or (isinstance(scene, str) and _names_a_file(scene)):
        path = Path(scene)
        data, src = read_yaml(path)
    elif isinstance(scene, str):
        data, src = parse_yaml(scene, "<string>")
        path = base / "<string>"
    else:
        raise TypeError(f"a scene is a path, a YAML string or a dict, not {type(scene).__name__}")
    if frame is not None and time is not None:
        raise TypeError("give frame= or time=, not both")
    frames = Frames(apply_overrides(data, overrides, src), src, path)
    if frame is not None:
        return frames.frame(int(frame))
    return frames.at(float(time or 0.0), copy_data=False, asked="time=")


class Image:
    """A render: ``array`` is float32 (H, W, 4), linear, row 0 at the top; ``settings`` the validated
    scene; ``coverage`` (H, W) in [0, 1], how much of each pixel the objects cover (drawn again
    when first asked for). ``rgba8()`` is what ``lighthouse render`` writes to the PNG, byte for byte:
    encoded by the same GPU pass (lighthouse/render/encode.py)."""

    def __init__(self, array: np.ndarray, settings: dict | None = None, scene=None, session=None) -> None:
        self.array = array
        self.settings = settings or {}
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
        from lighthouse.output.scene_image import write_scene_image, write_scene_pixels
        from lighthouse.output.targets import file_target

        if self._scene is None:
            raise LighthouseError("this image has no scene to save with (made by hand)")
        target, chosen = file_target(Path(path), format, option=None).final(self._scene.render.format)
        if chosen == "png":
            write_scene_pixels(self._scene, self.rgba8(), target)
            return target
        return write_scene_image(self._scene, self.array, target, chosen)[0]

    def _repr_png_(self) -> bytes:
        """What a notebook shows."""
        buffer = io.BytesIO()
        self.to_pil().save(buffer, format="PNG")
        return buffer.getvalue()


def _settings(resolved) -> dict:
    """The validated scene as plain JSON data: what the PNG's text chunk holds."""
    import msgspec

    return msgspec.json.decode(msgspec.json.encode(resolved.file.scene))


class Session:
    """Renders many scenes warm: one context, one program cache and one mesh cache. Use it as a
    context manager (or call ``close``) to free the context. ``allow_read``: folders its scenes
    may read files from beyond their own folder and the working directory (every call's
    ``allow_read=`` adds to them; see the README's file-access policy)."""

    def __init__(self, backend: str | None = None, *, allow_read: Sequence[str | Path] = ()) -> None:
        from lighthouse.render.session import Session as _Session

        self._session = _Session(backend, allow_read=_folders(allow_read))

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
        settings = _settings(resolved)
        return Image(np.ascontiguousarray(image), settings, resolved, self)

    def _resolve(self, scene: SceneLike, set, size, base_dir, frame=None, time=None, allow_read=()):
        from lighthouse.scene.resolve import resolve

        file = load(scene, set=set, size=size, base_dir=base_dir, frame=frame, time=time)
        res = self._session.resources
        kept = res.allow
        res.allow = kept + _folders(allow_read)  # this call's folders, for this call alone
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
        from lighthouse.reference_scene import reference_image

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
    ``save(path)`` (PNG, or EXR where the cells' floats were kept), ``_repr_png_``."""

    def __init__(self, sheet, table: dict, warnings: Sequence[str] = ()) -> None:
        self._sheet, self.table, self.warnings = sheet, table, list(warnings)
        self._image: np.ndarray | None = None

    @property
    def image(self) -> np.ndarray:
        if self._image is None:
            from lighthouse.output.sheet import draw

            self._image = draw(self._sheet)
        return self._image

    def save(self, path: str | Path) -> Path:
        from lighthouse.output.sheet_file import write_sheet

        path = Path(path)
        write_sheet(self._sheet, path, "exr" if path.suffix.lower() == ".exr" else "png")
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
) -> Sheet:
    """The comparison sheet of the scene file ``scene`` at every combination of ``vary``'s values
    (key path -> values, or "key=v1,v2" strings as --vary), as ``lighthouse compare`` makes it:
    ``reference`` adds the exact reference and each cell's error, ``diff`` the difference maps (to
    the reference, or to the ``baseline`` = (key, value) or "key=value" cell). ``jobs`` > 1: the
    cells in that many worker processes; ``keep_floats=False`` keeps only what a PNG sheet draws
    (memory as the sheet's pixels); ``progress`` wraps the iteration over the cells (a progress
    bar); ``raise_errors``: a cell's exception propagates instead of becoming its error tile."""
    from lighthouse.render.comparison import sweep_sheet
    from lighthouse.render.sweep import sweep

    if not isinstance(scene, Path) and not (isinstance(scene, str) and _names_a_file(scene)):
        raise TypeError("compare takes a scene file's path (render takes strings and dicts)")
    if isinstance(vary, Mapping):
        varies = [f"{key}={','.join(json.dumps(v) for v in values)}" for key, values in vary.items()]
    else:
        varies = list(vary)
    base = (
        baseline
        if baseline is None or isinstance(baseline, str)
        else f"{baseline[0]}={json.dumps(baseline[1])}"
    )
    inner = (session or _session())._session
    result = sweep(
        inner, Path(scene), varies, _overrides(set, size), reference, diff, base, progress, raise_errors,
        keep_floats, jobs,
    )  # fmt: skip
    sheet, table = sweep_sheet(result, inner.gpu_info(), Path(scene), "analytic" if reference else None)
    warnings = dict.fromkeys(w for c in result.cells.values() for w in c.warnings)
    return Sheet(sheet, table, warnings)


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
