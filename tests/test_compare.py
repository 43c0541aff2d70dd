"""The golden comparison itself: its figures, and the images a failure leaves for a person."""
import numpy as np

from reference.tools.compare import compare, describe, write_failure
from reference.tools.images import read_png


def test_a_size_mismatch_fails_with_its_own_message_and_still_writes_the_images(tmp_path):
    actual = np.zeros((4, 6, 4), np.uint8)
    golden = np.zeros((5, 5, 3), np.uint8)
    mask = np.full((5, 5), 255, np.uint8)
    fig = compare(actual, golden, mask)
    assert not fig["ok"]
    assert describe(fig) == "size 6x4 against 5x5"
    base = write_failure("scene", "app", actual, golden, mask, fig, folder=tmp_path)
    assert read_png(f"{base}.actual.png").shape == (4, 6, 3)
    assert read_png(f"{base}.expected.png").shape == (5, 5, 3)
    assert read_png(f"{base}.mask.png").shape == (5, 5)


def test_figures_of_a_near_match(tmp_path):
    golden = np.full((8, 8, 3), 100, np.uint8)
    mask = np.full((8, 8), 255, np.uint8)
    actual = np.concatenate([golden, np.full((8, 8, 1), 255, np.uint8)], -1)
    actual[0, 0, 0] += 3                                   # one pixel 3/255 off: over the limit
    fig = compare(actual, golden, mask)
    assert not fig["ok"] and fig["max_error"] == 3 and fig["share_within"] == 63 / 64 and fig["iou"] == 1.0
    base = write_failure("scene", "app", actual, golden, mask, fig, folder=tmp_path)
    diff = read_png(f"{base}.difference.png")
    assert (diff[0, 0] == [255, 40, 40]).all() and (diff[1:, 1:] == 0).all()
