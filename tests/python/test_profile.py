"""The SLURM profile (pipeline/profiles/slurm): it loads, a dry run plans the study with it
without any SLURM command, and every rule that runs a job asks for memory and wall time."""
import os
import re

import pytest
import yaml

from conftest import REPO, run_snakemake
from test_pipeline import planned_jobs

PROFILE = REPO / "pipeline" / "profiles" / "slurm"
RULE_FILES = sorted((REPO / "pipeline" / "rules").glob("*.smk"))
# Directives that make a rule run something (a rule with none, like `all`, only gathers inputs).
ACTIONS = ("run", "shell", "script", "notebook", "wrapper", "cwl")
SLURM_COMMANDS = ("sbatch", "srun", "sinfo", "squeue", "sacct", "sacctmgr", "scancel")


def rule_blocks(text):
    """{rule: {directive: body}} of a Snakefile's top-level rules (4-space directives)."""
    rules = {}
    for block in re.finditer(r"^rule (\w+):\n((?:[ \t]+.*\n|[ \t]*\n)*)", text, re.M):
        directives, current = {}, None
        for line in block[2].splitlines():
            m = re.match(r"    (\w+):(.*)$", line)
            if m:
                current = m[1]
                directives[current] = m[2]
            elif current is not None:
                directives[current] += "\n" + line
        rules[block[1]] = directives
    return rules


def missing_resources(text):
    """Rules of text that run something without declaring both mem_mb and runtime."""
    problems = []
    for rule, directives in rule_blocks(text).items():
        if not any(action in directives for action in ACTIONS):
            continue
        body = directives.get("resources", "")
        for key in ("mem_mb", "runtime"):
            if not re.search(rf"^\s*{key}\s*=", body, re.M):
                problems.append(f"{rule}: no {key}")
    return problems


def job_resources(dry_run_output):
    """[(rule, {resource: value})] of every job a dry run prints."""
    jobs = []
    for block in re.split(r"\n(?=(?:local)?rule \w+:)", dry_run_output):
        name = re.match(r"(?:local)?rule (\w+):", block)
        line = re.search(r"^\s+resources: (.*)$", block, re.M)
        if name and line:
            jobs.append((name[1], dict(item.split("=", 1) for item in line[1].split(", "))))
    return jobs


@pytest.fixture
def dry_run_env(tmp_path, monkeypatch, write_yaml):
    """A config override whose bin_dir holds a placeholder for every executable the rules name,
    and SLURM commands on PATH that only leave a mark, so any call to them is seen."""
    names = set()
    for path in RULE_FILES:
        names.update(re.findall(r'os\.path\.join\(BIN, "([\w.-]+)"\)', path.read_text()))
    assert names, "found no executables in the rule files"
    bin_dir = tmp_path / "placeholder_bin"
    bin_dir.mkdir()
    for name in names:
        (bin_dir / name).write_text("#!/bin/sh\nexit 1\n")
        os.chmod(bin_dir / name, 0o755)

    fake = tmp_path / "fake_slurm"
    fake.mkdir()
    marks = tmp_path / "slurm_calls"
    for name in SLURM_COMMANDS:
        (fake / name).write_text(f'#!/bin/sh\necho "{name} $*" >> "{marks}"\nexit 1\n')
        os.chmod(fake / name, 0o755)
    monkeypatch.setenv("PATH", f"{fake}{os.pathsep}{os.environ.get('PATH', '')}")
    return write_yaml("placeholder_bin.yaml", {"bin_dir": str(bin_dir)}), marks


def test_profile_sets_the_cluster_options():
    profile = yaml.safe_load((PROFILE / "config.yaml").read_text())
    assert profile["slurm"] is True
    assert isinstance(profile["jobs"], int) and profile["jobs"] > 0
    assert profile["latency-wait"] > 0
    for flag in ("rerun-incomplete", "printshellcmds", "keep-going"):
        assert profile[flag] is True, flag
    defaults = dict(item.split("=", 1) for item in profile["default-resources"])
    assert int(defaults["mem_mb"]) > 0 and int(defaults["runtime"]) > 0


@pytest.mark.parametrize("config", ["quick", "paper"])
def test_dry_run_with_the_profile(tmp_path, dry_run_env, config):
    override, marks = dry_run_env
    result = run_snakemake(tmp_path, "--profile", PROFILE, "-n", "--cores", "2",
                           "--configfile", REPO / "configs" / f"{config}.yaml", override)
    output = result.stdout + result.stderr
    jobs = planned_jobs(result.stdout)
    assert {"packing", "inject", "extract", "database"} <= set(jobs), output
    assert sum(jobs.values()) > len(jobs)
    assert not marks.exists(), f"a dry run called SLURM: {marks.read_text()}"
    # printshellcmds from the profile: the shell commands are listed
    assert " ingest --db " in result.stdout

    # every job carries a wall time and memory, and a rule's own values are not overridden
    declared = {}
    for path in RULE_FILES:
        for rule, directives in rule_blocks(path.read_text()).items():
            body = directives.get("resources", "")
            declared[rule] = dict(re.findall(r"^\s*(mem_mb|runtime)\s*=\s*(\d+)\s*,?\s*$", body,
                                             re.M))
    printed = job_resources(result.stdout)
    assert len(printed) == sum(jobs.values())
    for rule, resources in printed:
        assert int(resources["mem_mb"]) > 0 and int(resources["runtime"]) > 0, rule
        for key, value in declared.get(rule, {}).items():
            assert resources[key] == value, (rule, key)


def test_every_rule_that_runs_a_job_declares_mem_mb_and_runtime(tmp_path):
    problems = [f"{path.name}: {p}" for path in RULE_FILES
                for p in missing_resources(path.read_text())]
    assert not problems, "rules without resources: " + "; ".join(problems)

    # the parser sees every rule Snakemake knows, so none escapes the check
    parsed = set(rule_blocks((REPO / "Snakefile").read_text()))
    for path in RULE_FILES:
        parsed |= set(rule_blocks(path.read_text()))
    listed = set(run_snakemake(tmp_path, "--list").stdout.split())
    assert listed and listed <= parsed, f"rules the parser missed: {sorted(listed - parsed)}"


def test_the_resource_check_catches_a_rule_without_them():
    text = (
        "rule gather:\n    input:\n        'a'\n\n"
        "rule good:\n    output:\n        'b'\n    threads: 1\n    resources:\n"
        "        mem_mb=1000,\n        runtime=10,\n    shell:\n        'touch {output}'\n\n"
        "rule bare:\n    output:\n        'c'\n    shell:\n        'touch {output}'\n\n"
        "rule no_runtime:\n    output:\n        'd'\n    resources:\n        mem_mb=1000,\n"
        "    run:\n        runtime = 3\n"
    )
    assert set(rule_blocks(text)) == {"gather", "good", "bare", "no_runtime"}
    assert missing_resources(text) == ["bare: no mem_mb", "bare: no runtime",
                                       "no_runtime: no runtime"]
