"""The watch loop: watchfiles on the folders of every dependency, debounced, relevant changes
handed to the renderer; the folders are re-derived after each change (an include may be new)."""

from __future__ import annotations

from pathlib import Path

from lighthouse.live.deps import watch_roots

STEP_MS = 20  # quiet time that ends a burst of events (an editor's temp file, rename, chmod)
DEBOUNCE_MS = 400  # longest a burst is grouped


def watch(live, report, stop_event=None, ready=None) -> None:
    """Call ``report(outcome)`` after every relevant change, until ``stop_event`` or Ctrl-C;
    ``ready()`` once the folders are being watched (edits from then on are seen)."""
    import watchfiles

    while True:
        roots = watch_roots(live.files(), live.glsl_dirs())
        # yield_on_timeout: an empty set now and then, the first one once the watcher is running.
        for changes in watchfiles.watch(
            *roots,
            step=STEP_MS,
            debounce=DEBOUNCE_MS,
            stop_event=stop_event,
            raise_interrupt=True,
            rust_timeout=100,
            yield_on_timeout=True,
        ):
            if not changes:
                if ready is not None:
                    ready()
                    ready = None
                continue
            changed = {Path(p).resolve() for _, p in changes}
            relevant = {p for p in changed if live.relevant(p)}
            if not relevant:
                continue
            report(live.update(relevant))
            if watch_roots(live.files(), live.glsl_dirs()) != roots:
                break  # watch the new set of folders
        else:
            return  # stopped
