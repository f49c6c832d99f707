# The figure scripts of examples/python run with this interpreter and draw
# non-trivial figures (files of real size, with many non-white pixels).
import os
import subprocess
import sys

import pytest

EXAMPLES = os.environ.get("BRISTLEBOT_EXAMPLES_DIR", os.path.join(os.path.dirname(__file__), "..", "..", "examples", "python"))


def check_figure(path):
    import matplotlib.image

    assert os.path.getsize(path) > 20000, path
    img = matplotlib.image.imread(path)
    assert img.shape[0] > 300 and img.shape[1] > 500
    rgb = img[:, :, :3]
    ink = (rgb < 0.9).any(axis=2).mean()
    assert 0.02 < ink < 0.6, (path, ink)  # drawn, but not a filled rectangle
    colored = (rgb.max(axis=2) - rgb.min(axis=2) > 0.3).mean()
    assert colored > 0.002, (path, colored)  # coloured curves, not only axes and text


@pytest.mark.parametrize("script,figures", [
    ("mean_velocity.py", ["mean_velocity_eta.png", "mean_velocity_frequency.png"]),
    ("series_vs_integration.py", ["series_vs_integration.png", "orbit.png"]),
])
def test_example(tmp_path, script, figures):
    p = subprocess.run([sys.executable, os.path.join(EXAMPLES, script), str(tmp_path)], capture_output=True, text=True,
                       timeout=900)
    assert p.returncode == 0, p.stderr
    assert p.stderr == ""
    for name in figures:
        check_figure(tmp_path / name)
