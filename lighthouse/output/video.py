"""A sequence of frames straight into one video file, its kinds one table: MP4 (H.264) and WebM
(VP9) through PyAV (the FFmpeg libraries), GIF through Pillow. Written to a temporary file and
renamed once the last frame is in (lighthouse/output/atomic.py): a failure leaves no half video.
Importing it is cheap (numpy, PyAV and Pillow load when a video is written): the command line and
lighthouse/output/targets.py read the table to check ``-o`` before anything renders."""

from __future__ import annotations

import contextlib
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path
from typing import TYPE_CHECKING

from lighthouse.errors import SceneError
from lighthouse.output.atomic import atomic_stream

if TYPE_CHECKING:
    import numpy as np


@dataclass(frozen=True)
class VideoKind:
    name: str
    suffix: str
    codec: str | None  # PyAV's encoder; None: a GIF (Pillow)
    options: dict = field(default_factory=dict)
    even: bool = False  # yuv420p halves the chroma: width and height must be even


TABLE: dict[str, VideoKind] = {
    k.suffix: k
    for k in (
        # crf 18: visually lossless for H.264 and VP9 (their documentation's figures); the default
        # (23, 31) blurs a render's hard edges.
        VideoKind("mp4", ".mp4", "libx264", {"crf": "18"}, even=True),
        VideoKind("webm", ".webm", "libvpx-vp9", {"crf": "18", "b": "0"}, even=True),
        VideoKind("gif", ".gif", None),
    )
}
SUFFIXES = tuple(TABLE)
NAMES = tuple(k.name for k in TABLE.values())


def video_kind(path: Path) -> VideoKind | None:
    """The kind of video a file name asks for (by its suffix, any case), or None (images)."""
    return TABLE.get(path.suffix.lower())


def gif_delay_ms(fps: float) -> int:
    """A GIF frame's delay: whole hundredths of a second (the format's unit), at least 2 (browsers
    slow smaller delays to 10), so 24 fps plays at 25."""
    return max(2, round(100 / fps)) * 10


class VideoWriter:
    """Frames (H, W, 3) uint8, top row first, appended one by one; ``close`` finishes the file."""

    def __init__(self, tmp: Path, kind: VideoKind, fps: float, size: tuple[int, int]) -> None:
        self.kind, self.fps, self.size = kind, fps, size
        self.tmp, self.count = tmp, 0
        self._gif: list = []
        self._container = self._stream = None
        if kind.codec is not None:
            import av

            self._container = av.open(str(tmp), mode="w")
            rate = Fraction(fps).limit_denominator(100_000)
            self._stream = self._container.add_stream(kind.codec, rate=rate, options=kind.options)
            self._stream.width, self._stream.height = size
            self._stream.pix_fmt = "yuv420p"

    def add(self, pixels: np.ndarray) -> None:
        import numpy as np

        rgb = np.ascontiguousarray(pixels[..., :3])
        if self._container is None:
            from PIL import Image

            # An adaptive palette per frame: a render's gradients need more than a fixed one.
            self._gif.append(Image.fromarray(rgb, "RGB").quantize(256, dither=Image.Dither.NONE))
        else:
            import av

            frame = av.VideoFrame.from_ndarray(rgb, format="rgb24")
            for packet in self._stream.encode(frame):
                self._container.mux(packet)
        self.count += 1

    def close(self) -> None:
        if self._container is not None:
            for packet in self._stream.encode():  # the encoder's delayed frames
                self._container.mux(packet)
            self._container.close()
            self._container = None
        elif self._gif:
            first, *rest = self._gif
            first.save(
                self.tmp,
                format="GIF",
                save_all=True,
                append_images=rest,
                duration=gif_delay_ms(self.fps),
                loop=0,
            )

    def abort(self) -> None:
        if self._container is not None:
            with contextlib.suppress(Exception):  # the file is removed whatever state the muxer is in
                self._container.close()
            self._container = None


def check_size(kind: VideoKind, size: tuple[int, int], src, where: tuple) -> None:
    """A located error where the codec cannot take the frame size."""
    w, h = size
    if kind.even and (w % 2 or h % 2):
        raise src.error(where, f"{kind.name} video (yuv420p) needs an even width and height, got {w}x{h}")


def write_video(path: Path, fps: float, size: tuple[int, int], frames) -> int:
    """Every frame of the iterable ``frames`` into the video ``path``; returns how many."""
    kind = video_kind(path)
    if kind is None:
        raise SceneError(f"-o {path}: {path.suffix} is not a video format ({', '.join(NAMES)})")
    with atomic_stream(path) as tmp:
        writer = VideoWriter(tmp, kind, fps, size)
        try:
            for pixels in frames:
                writer.add(pixels)
            writer.close()
        except BaseException:
            writer.abort()
            raise
    return writer.count
