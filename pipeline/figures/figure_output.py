"""Writers of the figures' outputs: each goes to a temp file beside its target, then is renamed.

A figure rule that fails or is killed half-way through writing would otherwise leave a
truncated PNG (or numbers file) under the finished name, and neither Snakemake nor a reader
could tell it from a good one. os.replace within one folder is atomic, so the target is
either the previous file or the complete new one.
"""
import os
import sys

# The atomic writers live one folder up, in pipeline/stage_runner.py, shared with the stages.
# Appended rather than put first, so a figure script's own siblings keep priority
# (figures/speed_estimators.py has the same name as pipeline/speed_estimators.py).
_PIPELINE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
if _PIPELINE not in sys.path:
    sys.path.append(_PIPELINE)
from stage_runner import write_atomic, write_text_atomic  # noqa: E402

__all__ = ["save_png", "write_text_atomic"]


def save_png(fig, out, **savefig_kwargs):
    """fig.savefig(out, **savefig_kwargs) as a PNG, written atomically.

    The keywords (dpi, bbox_inches, metadata, ...) reach savefig unchanged, so the bytes
    are those a direct fig.savefig(out, ...) would write. format is forced to "png":
    savefig cannot guess it from a file handle's name.
    """
    write_atomic(out, lambda handle: fig.savefig(handle, **{**savefig_kwargs, "format": "png"}),
                 "wb")
