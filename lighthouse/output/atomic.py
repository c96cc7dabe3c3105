"""Write to a temporary file beside the target, then rename: never a truncated or half-written image.

The temporary file is created with mode 0666 less the umask, as ``open(path, "w")`` would create a
new file (0644 under umask 022), and the rename carries that mode to the target: ``tempfile.mkstemp``
would make every output 0600. A file being replaced gets the same mode as a fresh one, not the mode
the old file had: the output's mode depends only on the umask of the run that wrote it.
"""

from __future__ import annotations

import os
import secrets
from contextlib import contextmanager
from pathlib import Path

from lighthouse.signals import held


def _create_temporary(path: Path) -> Path:
    """A new empty file beside ``path`` whose mode the umask decides (O_EXCL: never an existing one)."""
    for _ in range(100):
        tmp = path.with_name(f".{path.stem}.{secrets.token_hex(4)}{path.suffix}")
        try:
            fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_EXCL, 0o666)
        except FileExistsError:
            continue
        os.close(fd)
        return tmp
    raise FileExistsError(f"no free temporary name beside {path}")


@contextmanager
def atomic_path(path: Path):
    """Yield a temporary path in ``path``'s folder; on success it replaces ``path`` in one rename.

    On any exception the temporary file is removed. SIGINT and SIGTERM are held off from its
    creation to the rename (lighthouse.signals), so a signal finds either no file or a complete one.
    """
    path.parent.mkdir(parents=True, exist_ok=True)
    with held():
        tmp = _create_temporary(path)
        try:
            yield tmp
            os.replace(tmp, path)
        except BaseException:
            tmp.unlink(missing_ok=True)
            raise


@contextmanager
def atomic_stream(path: Path):
    """``atomic_path`` for a file written over a long time (a video, frame by frame): signals are
    held only while the temporary file is created and while it is renamed, so a stopped run
    unwinds at once and removes it. A failure or a signal leaves no half-written file."""
    path.parent.mkdir(parents=True, exist_ok=True)
    with held():
        tmp = _create_temporary(path)
    try:
        yield tmp
        with held():
            os.replace(tmp, path)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise
