"""The render side of hot reload: one session kept across changes, re-doing only what a change
needs, keeping the last good image when anything fails."""

from __future__ import annotations

import io
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from lighthouse.errors import LighthouseError, internal_error, written_error
from lighthouse.frame import Renderer
from lighthouse.live.playback import Clock
from lighthouse.scene.load import Frames
from lighthouse.scene.resolve import resolve
from lighthouse.shaders import search_path

GLSL_SUFFIXES = (".glsl", ".vert", ".frag")


@dataclass(frozen=True)
class Outcome:
    ok: bool
    line: str  # what changed, compile and render time (or the error)
    error: str | None = None


class LiveRenderer:
    def __init__(
        self, scene: Path, out: Path, glsl_dir: Path | None = None, backend: str | None = None, overrides=()
    ) -> None:
        self.scene_arg = scene  # as given: errors name it so
        self.scene_path = scene.resolve()
        self.out = out
        self.glsl_dir = glsl_dir.resolve() if glsl_dir else None
        self.overrides = list(overrides)
        self.session = Renderer(backend, search_path(glsl_dir) if glsl_dir else None)
        self.scene = None  # the last scene that loaded
        self.png: bytes | None = None  # the last good image, encoded, for the browser
        self.version = 0
        self.error: str | None = None
        self.last_line = ""
        self.keep_png = False  # the browser page wants the image too
        self.frames = None  # the last scene read (lighthouse.scene.load.Frames): any time of it
        self.clock = None  # an animated scene's (lighthouse/live/playback.Clock), else None
        self.traceback = False  # --traceback: an unexpected failure raises instead of being shown

    # -- what to watch
    def files(self) -> set[Path]:
        # What the last resolve asked the caches for, found or not: after a failed one, the file it
        # missed is watched, so creating it renders.
        files = {self.scene_path} | set(self.session.resources.read)
        if self.scene is not None:
            files |= self.session.frame.programs.files()
        return files

    def user_glsl(self) -> Path | None:
        """--glsl, else the scene's shaders: folder."""
        if self.glsl_dir is not None:
            return self.glsl_dir
        if self.scene is None:
            return None
        return self.scene.glsl_dir  # resolved by the one rule, as a render uses it

    def glsl_dirs(self) -> set[Path]:
        user = self.user_glsl()
        return {user} if user else set()

    def relevant(self, path: Path) -> bool:
        user = self.user_glsl()
        return path in self.files() or (
            user is not None and user in path.parents and path.suffix in GLSL_SUFFIXES
        )

    # -- a change
    def update(self, changed: set[Path] | None = None) -> Outcome:
        """Re-render after ``changed`` (None: the first render)."""
        changed = changed or set()
        glsl = {p for p in changed if p.suffix in GLSL_SUFFIXES}
        data = changed - glsl
        what = (", ".join(sorted(self._shown(p) for p in changed)) + " changed") if changed else "start"
        start = time.perf_counter()
        frame = self.session.frame
        stats = frame.programs.stats
        try:
            if glsl:
                frame.shaders_changed(self._shadowed(glsl))
            # A GLSL-only change keeps the scene as it was: nothing to parse.
            if self.scene is None or data:
                frames = Frames.read(self.scene_arg, self.overrides)
                clock = self._clock(frames)
                scene = resolve(frames.at(clock.time if clock else 0.0), self.session.resources)
                self.frames, self.clock = frames, clock
            else:
                scene = self.scene
            frame.retain(scene)
            before = stats["programs_compiled"]
            t0 = time.perf_counter()
            frame.prepare(scene)
            t_compile = time.perf_counter() - t0
            t1 = time.perf_counter()
            image = frame.render(scene)
            t_render = time.perf_counter() - t1
            self._write(scene, image)
        except Exception as exc:  # any failure keeps the last good image and watching goes on
            if not isinstance(exc, LighthouseError) and self.traceback:
                raise
            if isinstance(exc, OSError):
                exc = LighthouseError(f"{self.out}: cannot write the image: {written_error(exc)}")
            self.error = str(exc) if isinstance(exc, LighthouseError) else internal_error(exc, self.scene_arg)
            self.version += 1
            self.last_line = f"{what}: error, keeping the last good image"
            return Outcome(False, self.last_line, self.error)
        self.scene, self.error = scene, None
        compiled = stats["programs_compiled"] - before
        self.version += 1
        total = time.perf_counter() - start
        self.last_line = (
            f"{what}: {compiled} program(s) compiled in {t_compile * 1000:.0f} ms, "
            f"render {t_render * 1000:.0f} ms, total {total * 1000:.0f} ms -> {self.out}"
        )
        for w in scene.warnings:
            self.last_line += f"\nwarning: {w}"
        return Outcome(True, self.last_line)

    def _clock(self, frames: Frames) -> Clock | None:
        """The clock of an animated scene: the one running, kept across edits (the same fps and
        length: the time shown stays), else a new one at 0."""
        timeline = frames.timeline
        if timeline is None:
            return None
        duration = timeline.frames / timeline.fps if timeline.frames else None
        old = self.clock
        if old is not None and (old.fps, old.duration) == (timeline.fps, duration):
            return old
        return Clock(timeline.fps, duration)

    def tick(self, play: bool | None = None, seek: float | None = None) -> Outcome | None:
        """The page's play, pause or scrub, and a playing clock moved on: the frame now due, shown
        in the page (not written to -o); None when the frame shown is still the one due."""
        if self.clock is None or self.scene is None:
            return None
        changed = self.clock.apply(play, seek)
        if not (self.clock.advance() or changed):
            return None
        frame = self.session.frame
        try:
            scene = resolve(self.frames.at(self.clock.time), self.session.resources)
            frame.retain(scene)
            frame.prepare(scene)
            t0 = time.perf_counter()
            image = frame.render(scene)
            t_render = time.perf_counter() - t0
            if self.keep_png:
                self.png = _png(scene, image)
        except Exception as exc:  # a frame the animation cannot build: shown, the clock paused
            if not isinstance(exc, LighthouseError) and self.traceback:
                raise
            self.clock.playing = False
            self.error = str(exc) if isinstance(exc, LighthouseError) else internal_error(exc, self.scene_arg)
            self.version += 1
            self.last_line = f"t = {self.clock.time:.3f} s: error, paused"
            return Outcome(False, self.last_line, self.error)
        self.error = None
        self.version += 1
        self.last_line = (
            f"t = {self.clock.time:.3f} s (frame {self.clock.frame}): render {t_render * 1000:.0f} ms"
        )
        return Outcome(True, self.last_line)

    def _shadowed(self, glsl: set[Path]) -> set[Path]:
        """The changed files, and the built-in files that a user file of the same name overrides
        (a new override must recompile the programs that included the built-in one)."""
        out = set(glsl)
        user = self.user_glsl()
        if user is not None:
            builtin = search_path()[-1]
            out |= {builtin / p.relative_to(user) for p in glsl if user in p.parents}
        return out

    def _write(self, scene, image: np.ndarray) -> None:
        from lighthouse.output.formats import FORMATS, format_of_suffix
        from lighthouse.output.scene_image import write_scene_image

        path, fmt = write_scene_image(scene, image, self.out, format_of_suffix(self.out.suffix))
        if not self.keep_png:
            return
        if FORMATS[fmt].web:  # a browser shows the file's bytes as they are
            self.png = path.read_bytes()
        else:  # an EXR, say: the browser shows it as PNG output would look
            self.png = _png(scene, image)

    def _shown(self, path: Path) -> str:
        for root in (self.scene_path.parent, *(self.glsl_dirs())):
            try:
                return str(path.relative_to(root))
            except ValueError:
                continue
        return str(path)

    def close(self) -> None:
        self.session.close()


def _png(scene, image: np.ndarray) -> bytes:
    """``image`` as the PNG output would look, in memory (fast zlib level: the page's copy)."""
    from PIL import Image

    from lighthouse.output.encode import to_8bit
    from lighthouse.output.scene_image import has_alpha

    buf = io.BytesIO()
    Image.fromarray(to_8bit(image, scene.render.encoding, has_alpha(scene.render))).save(
        buf, format="PNG", compress_level=1
    )
    return buf.getvalue()
