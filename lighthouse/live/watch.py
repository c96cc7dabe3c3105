"""The watch loop: watchfiles on the folders of every dependency, each folder alone (never a
recursive tree: a scene's ``shaders:`` folder may hold anything), debounced, relevant changes
handed to the renderer; the folders are re-derived after each change (an include may be new, a
folder where an override will appear may have been made)."""

from __future__ import annotations

import time
from pathlib import Path

from lighthouse.live.deps import watch_folders

STEP_MS = 20  # quiet time that ends a burst of events (an editor's temp file, rename, chmod)
DEBOUNCE_MS = 400  # longest a burst is grouped
COARSE_NS = 1_000_000_000  # allowance for file systems whose timestamps are coarser than the clock


def _written_since(path: Path, ns: int) -> bool:
    try:
        return path.stat().st_mtime_ns >= ns - COARSE_NS
    except OSError:
        return False


def _unseen(live, folders: set[Path], since_ns: int) -> set[Path]:
    """Relevant files in newly watched ``folders`` written since ``since_ns``: they were read (or
    not yet there) before anything watched them."""
    found = {f for f in live.files() if f.parent in folders}
    for folder in folders:
        try:
            found |= {f.resolve() for f in folder.iterdir() if live.relevant(f.resolve())}
        except OSError:
            continue
    return {f for f in found if _written_since(f, since_ns)}


def watch(live, report, stop_event=None, ready=None, idle=None) -> None:
    """Call ``report(outcome)`` after every relevant change, until ``stop_event`` or Ctrl-C;
    ``ready()`` once the folders are being watched (edits from then on are seen); ``idle()`` each
    time the watcher waits without a change (every 100 ms: an animation's playback)."""
    import watchfiles

    def watcher(folders: set[Path]):
        # yield_on_timeout: an empty set now and then, the first one once the watcher is running.
        return watchfiles.watch(
            *sorted(folders),
            step=STEP_MS,
            debounce=DEBOUNCE_MS,
            stop_event=stop_event,
            raise_interrupt=True,
            rust_timeout=100,
            yield_on_timeout=True,
            recursive=False,
        )

    folders = watch_folders(live.files(), live.glsl_dirs())
    current = watcher(folders)
    try:
        changes = None
        while True:
            if changes is None:
                changes = next(current, None)
                if changes is None:
                    return  # stopped
            if not changes and ready is not None:
                ready()
                ready = None
            if not changes:
                if idle is not None:
                    idle()
                changes = None
                continue
            relevant = {p for p in (Path(c[1]).resolve() for c in changes) if live.relevant(p)}
            changes = None
            start = time.time_ns()
            if relevant:
                report(live.update(relevant))
            needed = watch_folders(live.files(), live.glsl_dirs())
            # Fewer folders (an error dropped programs) keep this watcher. A new folder needs a new
            # watcher: it runs once it first answers, and only then does the old one stop, after
            # handing over what it saw meanwhile, so that no edit in the old folders is lost. The
            # files of the new folders were read before anything watched them: those written since
            # the update began are taken as changed.
            if needed <= folders:
                continue
            new = watcher(needed)
            first = next(new, None)
            if first is None:
                return  # stopped
            old, current = current, new
            try:
                last = next(old, None) or set()
            finally:
                old.close()
            unseen = _unseen(live, needed - folders, start)
            changes, folders = first | last | {(None, str(f)) for f in unseen}, needed
    finally:
        current.close()
