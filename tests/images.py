"""Checks that a PNG the code wrote shows something: its size and how much of it is drawn."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def ink(png: str | Path) -> tuple[tuple[int, int], int, float]:
    """((height, width), distinct colours, fraction of pixels that are not near-white)."""
    import matplotlib.image as mpimg

    img = mpimg.imread(png)[..., :3]
    colors = np.unique((img.reshape(-1, 3) * 255).astype(np.uint8), axis=0).shape[0]
    return img.shape[:2], colors, float(np.mean(np.any(img < 0.95, axis=-1)))


def assert_drawn(png: str | Path, *, size=None, min_colors: int = 20, min_ink: float = 0.02) -> None:
    """The PNG has the expected (height, width) and is not blank (colours and drawn area)."""
    shape, colors, drawn = ink(png)
    if size is not None:
        assert shape == tuple(size), (png, shape)
    assert colors >= min_colors and drawn >= min_ink, (png, colors, drawn)


def pixel_change(a: str | Path, b: str | Path) -> float:
    """Fraction of pixels that differ by more than 10 % in some channel between two same-size PNGs."""
    import matplotlib.image as mpimg

    x, y = mpimg.imread(a)[..., :3], mpimg.imread(b)[..., :3]
    assert x.shape == y.shape
    return float(np.mean(np.any(np.abs(x - y) > 0.1, axis=-1)))
