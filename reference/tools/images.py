"""PNG files: (h, w, 3|4) or (h, w) uint8 arrays, row 0 at the top."""
import io

import numpy as np

from .files import atomic_write


def png_bytes(array):
    """The PNG encoding of a uint8 array."""
    from PIL import Image
    buf = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(array)).save(buf, format="PNG")
    return buf.getvalue()


def write_png(path, array):
    """Write (h, w, 3|4) or (h, w) uint8 as PNG, atomically (files.atomic_write)."""
    return atomic_write(path, png_bytes(array))


def read_png(path):
    from PIL import Image
    with Image.open(path) as im:
        return np.asarray(im).copy()
