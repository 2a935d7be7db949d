"""The one atomic file writer: every output file goes through :func:`write_atomic`.

A file appears complete or not at all (temporary file in the same folder, then
``os.replace``), with the mode an ordinary ``open()`` would give it under the process umask
(``mkstemp`` alone would leave 0600).
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path
from typing import Callable


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_atomic(path: str | Path, data: str | bytes | Callable[[str], None]) -> Path:
    """Write ``data`` to ``path`` atomically; return the path.

    Parameters
    ----------
    path : str or Path
        Destination; its folder must exist.
    data : str, bytes or callable
        Text (UTF-8), bytes, or a function that writes the file at the temporary path it is
        given (for writers that want a file name, such as safetensors or matplotlib).
    """
    path = Path(path)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        if callable(data):
            os.close(fd)
            data(tmp)
        else:
            with os.fdopen(fd, "wb") as fh:
                fh.write(data.encode("utf-8") if isinstance(data, str) else data)
        os.chmod(tmp, 0o666 & ~_umask())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path
