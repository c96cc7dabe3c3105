"""A scene kept rendered while it is edited, from Python: ``watch`` re-renders on every save of the
scene, a file it references or a shader it includes, survives every error, and optionally shows
the result live in a browser. ``lighthouse watch`` is this call and its printing.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path


def watch(
    scene: str | Path,
    output: str | Path | None = None,
    *,
    glsl: str | Path | None = None,
    set: Sequence[str] = (),
    backend: str | None = None,
    serve: int | None = None,
    raise_errors: bool = False,
    on_result: Callable | None = None,
    on_ready: Callable[[], None] | None = None,
    on_serving: Callable[[str], None] | None = None,
) -> None:
    """Watch the scene file ``scene`` and everything it uses, writing ``output`` (a .png or .exr
    file, or a name the scene's format's suffix is added to; default <scene stem>.png here) after
    every change, until Ctrl-C. ``serve``: a port for a live page on 127.0.0.1 (0 picks a free one;
    its address goes to ``on_serving``). Each render's outcome (``ok``, ``line``, ``error``) goes to
    ``on_result``; ``on_ready`` is called once the watching starts."""
    from lighthouse.live.renderer import LiveRenderer
    from lighthouse.live.watch import watch as watch_files
    from lighthouse.output.targets import file_target

    scene = Path(scene)
    # -o as render reads it (its suffix names the format, or the scene's format adds one), checked
    # before the first render; LiveRenderer writes through the same rule.
    target = file_target(Path(output), None).path if output else Path(f"{scene.stem}.png")
    live = LiveRenderer(scene, target, glsl, backend, tuple(set))
    live.traceback = raise_errors
    state = server = None
    if serve is not None:
        from lighthouse.live.server import LiveState
        from lighthouse.live.server import serve as serve_page

        state = LiveState()
        server = serve_page(state, serve)
        live.keep_png = True
        (on_serving or (lambda _: None))(f"http://127.0.0.1:{server.server_address[1]}/")

    def report(outcome) -> None:
        (on_result or (lambda _: None))(outcome)
        publish(outcome)

    def publish(outcome) -> None:
        if state is not None:
            clock = live.clock.message() if live.clock is not None else None
            state.publish(live.version, live.png if outcome.ok else None, outcome.error, outcome.line, clock)

    def idle() -> None:
        """An animated scene's playback in the page: the frame due, after what the page asked."""
        outcome = live.tick(*state.controls.take())
        if outcome is not None:
            publish(outcome)

    try:
        report(live.update())
        watch_files(live, report, ready=on_ready or (lambda: None), idle=idle if state is not None else None)
    except KeyboardInterrupt:
        pass
    finally:
        if state is not None:
            state.close()
            server.shutdown()
        live.close()
