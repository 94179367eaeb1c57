"""`snakemake --report`: the figures and tables marked report(...) with their captions."""
import ast
import re

import pytest

import report
from conftest import REPO, run_snakemake

QUICK = REPO / "configs" / "quick.yaml"
RULES = sorted((REPO / "pipeline" / "rules").glob("*.smk"))


def figure_captions():
    """{stem: text} of the dict in pipeline/report/figure.rst."""
    text = (REPO / "pipeline" / "report" / "figure.rst").read_text()
    body = text.split("{% set captions = ", 1)[1].split(" %}", 1)[0]
    return ast.literal_eval(body)


def test_figure_captions_are_the_reports():
    assert figure_captions() == dict(report.FIGURES)


def test_every_caption_file_exists_and_every_figure_is_marked():
    for rule_file in RULES:
        for caption in re.findall(r'caption="([^"]+)"', rule_file.read_text()):
            assert (rule_file.parent / caption).is_file(), (rule_file.name, caption)
    # every rule writing a figure marks it for the report
    for rule_file in RULES:
        for block in re.findall(r"output:\n(.*?)\n    \w+:", rule_file.read_text(), re.S):
            if "/figures/" in block and ".png" in block:
                assert "report(" in block, (rule_file.name, block)


@pytest.mark.slow
def test_report_of_a_small_stub_study(tmp_path, stub_bin, write_yaml):
    small = write_yaml("small.yaml", {
        "bin_dir": str(stub_bin), "joint": {"enabled": False},
        "verification": {"enabled": False},
        "packings": {"hexa_kn_ks": {"enabled": False}, "hexa_kn_2.5ks": {"enabled": False},
                     "bpm": {"enabled": False}},  # the stand-ins have no compress
        "waves": {"frequencies_Hz": [20000, 40000, 80000]}})
    run_snakemake(tmp_path, "--cores", "2", "--configfile", QUICK, small)
    html = tmp_path / "results" / "quick" / "snakemake-report.html"
    result = run_snakemake(tmp_path, "--report", html, "--configfile", QUICK, small,
                           check=False)
    log = result.stdout + result.stderr
    # every marked file was found and its caption rendered (both come before the download)
    for name in ("wave_speed_vs_frequency.png", "fig11_ricker.png", "fig02_ddt_curves.png",
                 "table1_packings.csv", "resolution.csv", "report.md"):
        assert f"Adding {name} (" in log, name
    if result.returncode != 0:
        # Snakemake 7.21 downloads the licences and the React, Vega and Tailwind scripts it
        # embeds in the page: offline that is the one step that fails (docs/snakemake_report.md)
        assert "Max retries exceeded" in log or "Failed to download resource" in log, log
        pytest.skip("no network: the report's page could not be assembled (its content was "
                    "checked up to the download)")
    text = html.read_text()
    for words in ("Fig. 11: the Ricker input velocity", "Table 1 of the paper",
                  "reproduction report of study", "Resende, Lamas, Lemos"):
        assert words in text, words
    assert "System Message" not in text  # the captions are valid reStructuredText


def test_captions_render_as_valid_restructuredtext():
    """Rendered as Snakemake renders them (Jinja, then docutils), offline."""
    from docutils.core import publish_parts
    from jinja2 import Environment

    class Job:
        config = {"name": "quick"}
        output = ["results/quick/figures/fig11_ricker.png"]

    for caption in sorted((REPO / "pipeline" / "report").glob("*.rst")):
        for stem in ("fig11_ricker", "table1_packings", "resolution"):
            Job.output = [f"results/quick/x/{stem}.png"]
            text = Environment().from_string(caption.read_text()).render(snakemake=Job)
            html = publish_parts(text, writer_name="html",
                                 settings_overrides={"report_level": 1})["body"]
            assert "system-message" not in html, (caption.name, html)
    html = publish_parts(Environment().from_string(
        (REPO / "pipeline" / "report" / "figure.rst").read_text()).render(snakemake=Job),
        writer_name="html")["body"]
    assert "resolution" in html  # an unknown stem falls back to the file name
