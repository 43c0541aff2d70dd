"""Every file the tools write goes through here: written whole or not at all."""
import json
import os
import tempfile
from pathlib import Path


def atomic_write(path, data):
    """Write data (bytes, or str as UTF-8) to path atomically: a temporary file beside it, then a
    rename, so that a reader never sees half a file and a failure leaves the old one. Creates the
    folder. Returns the path."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    if isinstance(data, str):
        data = data.encode("utf-8")
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise
    return path


def write_json(path, value):
    """value as indented JSON (NumPy scalars as floats), atomically."""
    return atomic_write(path, json.dumps(value, indent=1, default=float))


def log_write(path):
    print(f"wrote {path}")
