"""The file-access policy of this process, from Python: ``allow_reading`` adds folders every
scene may read (lighthouse/scene/access.py), for this process and the workers it starts."""

from __future__ import annotations

import os
from pathlib import Path


def allow_reading(*folders: str | Path) -> None:
    """Let every scene of this process read files in ``folders`` (each an existing folder), beyond
    its own folder and the working directory: they are added to LIGHTHOUSE_ALLOW_READ, the one
    setting every Session reads, so worker processes (jobs=) inherit it and a Dask batch sends it
    with each task. ``lighthouse --allow-read DIR`` is this call."""
    from lighthouse.errors import ArgumentError
    from lighthouse.scene.access import ENV

    given = []
    for f in folders:  # checked here, not by api_arguments (numpy): the CLI calls this as it parses
        path = Path(f) if isinstance(f, (str, os.PathLike)) else None
        if path is None or not path.is_dir():
            raise ArgumentError("folders", f"{f!r} is not an existing folder")
        given.append(path)
    if given:
        kept = [p for p in os.environ.get(ENV, "").split(os.pathsep) if p]
        os.environ[ENV] = os.pathsep.join([*kept, *(str(f.resolve()) for f in given)])
