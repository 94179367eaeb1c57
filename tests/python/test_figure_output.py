"""Figures are written atomically (pipeline/figures/figure_output.py): a failed write leaves
neither a half-written PNG nor its temp file, a good one gives the bytes a direct savefig
gives, and no figure script writes around it."""
import re
import sys

import matplotlib
import pytest

from conftest import REPO

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, str(REPO / "pipeline" / "figures"))
import figure_output  # noqa: E402


def small_figure():
    fig, ax = plt.subplots(figsize=(2, 2))
    ax.plot([0, 1], [0, 1])
    return fig


def test_same_bytes_as_a_direct_savefig(tmp_path):
    fig = small_figure()
    fig.savefig(tmp_path / "direct.png", dpi=80, metadata={"Software": None})
    figure_output.save_png(fig, tmp_path / "atomic.png", dpi=80, metadata={"Software": None})
    assert (tmp_path / "atomic.png").read_bytes() == (tmp_path / "direct.png").read_bytes()


def test_a_failed_write_leaves_nothing(tmp_path):
    fig = small_figure()
    (tmp_path / "old.png").write_bytes(b"the previous figure")
    with pytest.raises(ValueError):
        figure_output.save_png(fig, tmp_path / "old.png", dpi=-1)  # savefig refuses the dpi
    assert [p.name for p in tmp_path.iterdir()] == ["old.png"]
    assert (tmp_path / "old.png").read_bytes() == b"the previous figure"


def test_no_figure_script_writes_around_it():
    for script in sorted((REPO / "pipeline" / "figures").glob("*.py")):
        if script.name == "figure_output.py":
            continue
        text = script.read_text()
        assert "savefig(" not in text, f"{script.name} calls savefig itself"
        assert not re.search(r"open\([^)]*,\s*[\"'][wax]b?\+?[\"']", text), f"{script.name} writes a file in place"
