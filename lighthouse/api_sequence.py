"""One scene's animation from Python, as ``lighthouse render --frames / --time / --turntable``:
``render_sequence`` draws its frames in one warm session into a folder of images or one video.

    import lighthouse
    lighthouse.render_sequence("scenes/orbit.yaml", "frames/", frames="0:48")
    lighthouse.render_sequence("scenes/orbit.yaml", "orbit.mp4", frames=":")
    lighthouse.render_sequence("scenes/teapot.yaml", "turn.webm", turntable=60)

Every argument and the target are checked before the session starts: a refused run renders nothing.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from contextlib import nullcontext
from pathlib import Path

from lighthouse import api_arguments as args
from lighthouse.errors import ArgumentError, SceneError


def render_sequence(
    scene: str | Path,
    output: str | Path | None = None,
    *,
    frames: str | None = None,
    time: float | None = None,
    turntable: int | None = None,
    format: str | None = None,
    set: Sequence[str] = (),
    glsl: str | Path | None = None,
    shard: str | None = None,
    explain: bool = False,
    strict: bool = False,
    skip_existing: bool = False,
    backend: str | None = None,
    on_written: Callable[[Path], None] | None = None,
    on_warning: Callable[[str], None] | None = None,
    on_explain: Callable[[str], None] | None = None,
    progress: Callable | None = None,
) -> None:
    """Render the scene file ``scene``'s ``frames`` ("START:END[:STEP]", a Python slice at the
    scene's time.fps), the one frame at ``time`` (seconds) or a ``turntable`` of that many frames
    (the camera orbiting the scene's centre): into ``output``'s folder as <stem>.<frame:04d>.<format>,
    a video where ``output`` ends in a video suffix (.mp4, ...), or the one file of ``time``.

    ``set``: "key=value" overrides; ``glsl``: a folder of GLSL over the built-in one; ``shard``:
    "K/N", "auto/N" or "auto", the frames of one array task (as --shard; with none, a Slurm array
    task renders its own part); ``explain``, ``strict``, ``skip_existing`` as render's. Each file
    written goes to ``on_written``, each warning once to ``on_warning``, the explanation to
    ``on_explain``; ``progress(items, label)`` is a context manager iterating them (a bar)."""
    from lighthouse.frame import Renderer
    from lighthouse.jobs import sequence as seq
    from lighthouse.output.targets import output_targets, sequence_target
    from lighthouse.output.video import SUFFIXES
    from lighthouse.scene.load import Frames
    from lighthouse.shaders import search_path
    from lighthouse.shards import parse_shard, select

    scene_path = Path(scene)
    out = None if output is None else str(output)  # as written: a trailing slash is a folder
    if sum(v is not None for v in (frames, time, turntable)) != 1:
        raise ArgumentError("frames", "give one of frames=, time= and turntable=")
    search = search_path(args.folder("glsl", glsl)) if glsl is not None else None
    # -o before the scene: a video's target is otherwise met only once its last frame is drawn.
    where = sequence_target(out) if time is None else None
    video = where.video if where is not None else None
    named_video = out is not None and Path(out).suffix.lower() in SUFFIXES
    if (time is not None and named_video) or (video is not None and format is not None):
        raise SceneError(f"-o {out}: a video takes --frames or --turntable, without --format")
    part = parse_shard(shard)
    if part is not None and (where is None or video is not None):
        raise SceneError(
            f"--shard {part.index}/{part.count}: a video or one frame is one file; --shard splits "
            "the frames written to a folder"
        )
    animation = Frames.read(scene_path, list(set))
    if time is not None:
        shots = [seq.time_shot(animation, time)]
        targets = output_targets(out, [scene_path.stem], format)
    elif frames is not None:
        shots = seq.frame_shots(animation, frames)
    nothing = lambda *_: None  # noqa: E731
    report = seq.Reporter(
        on_warning or nothing, on_written or nothing, on_explain or nothing, progress or _no_bar
    )
    with Renderer(backend, search) as session:
        if turntable is not None:  # its centre is the resolved scene's, through the session's caches
            shots = seq.turntable_shots(animation, turntable, session.resources)
        if video is not None:
            seq.render_video(session, shots, video, seq.fps_of(animation), report, strict)
            return
        if where is not None:
            names = [f"{scene_path.stem}.{s.number:04d}" for s in shots]
            targets = output_targets(where.folder, names, format)
            if part is not None:  # an array task's frames: rank mod N of the frames' names
                chosen = select(names, part)
                if explain:
                    report.echo(part.describe(len(chosen), len(names)))
                shots, targets = [shots[i] for i in chosen], [targets[i] for i in chosen]
        seq.render_images(session, shots, targets, report, explain, strict, skip_existing)


def _no_bar(items, label: str):
    return nullcontext(iter(items))
