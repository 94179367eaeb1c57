import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(REPO / "pipeline"))

SNAKEMAKE = shutil.which("snakemake") or "/usr/bin/snakemake"
NOTHING_TO_DO = "Nothing to be done"


# as pipeline/reproduce.sh runs it: run blocks in threads, not one new Python process each
LOCAL_MODE = ("--scheduler", "greedy", "--force-use-threads")


def run_snakemake(workdir, *args, check=True, timeout=600):
    """Run the repository's Snakefile with its outputs (and .snakemake/) inside workdir."""
    command = [SNAKEMAKE, "-s", str(REPO / "Snakefile"), "-d", str(workdir), *LOCAL_MODE,
               *map(str, args)]
    result = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
    if check and result.returncode != 0:
        raise AssertionError(f"{' '.join(command)} failed:\n{result.stdout}\n{result.stderr}")
    return result


@pytest.fixture
def stub_bin(tmp_path):
    """A bin folder whose three executables are the Python stand-in."""
    folder = tmp_path / "stub_bin"
    folder.mkdir()
    source = Path(__file__).with_name("stub_executable.py")
    for name in ("packing", "dynamic-inject", "extract-waves"):
        target = folder / name
        shutil.copy(source, target)
        os.chmod(target, 0o755)
    return folder


@pytest.fixture
def write_yaml(tmp_path):
    """Write a config override (as JSON, which is valid YAML) and return its path."""
    def write(name, data):
        path = tmp_path / name
        path.write_text(json.dumps(data))
        return path
    return write
