"""The results-database tool, on a small database built from fixture run records."""
import csv
import json
import sqlite3
import subprocess
import sys

import pytest

import bpmwave_db
from conftest import REPO

TOOL = REPO / "pipeline" / "bpmwave_db.py"


def run_record(stage, case, metrics, params=None):
    params = params or {"frequency_Hz": 10000.0}
    return {"stage": stage, "case": case, "params": params, "param_hash": "h-" + case,
            "git_rev": "abc123", "wall_time_s": 1.5, "status": "ok",
            "metrics": [{"name": n, "value": v, "unit": u} for n, v, u in metrics]}


def write_runs(folder, records):
    folder.mkdir(parents=True, exist_ok=True)
    paths = []
    for i, record in enumerate(records):
        path = folder / f"run{i}.json"
        path.write_text(json.dumps(record))
        paths.append(str(path))
    return paths


def build_db(folder, c_p_hexa=6279.0):
    paths = write_runs(folder / "runs", [
        run_record("packing", "hexa_kn_ks", [("n_particles", 3000, "1")]),
        run_record("waves", "hexa_kn_ks/10kHz",
                   [("c_p_peak", c_p_hexa, "m/s"), ("amplitude_loss_1_5", 0.02, "1")]),
        run_record("waves", "rectangular/10kHz", [("c_p_peak", 4819.0, "m/s")]),
    ])
    db = folder / "results.sqlite"
    bpmwave_db.main(["ingest", "--db", str(db), *paths])
    return db


def cli(*args):
    """Run the tool as the pipeline and users do, as a separate process."""
    return subprocess.run([sys.executable, str(TOOL), *map(str, args)],
                          capture_output=True, text=True)


def rows(stdout):
    return list(csv.reader(stdout.splitlines(), delimiter="\t"))


def test_ingest_builds_both_tables(tmp_path):
    db = build_db(tmp_path)
    con = sqlite3.connect(db)
    assert con.execute("SELECT COUNT(*) FROM runs").fetchone() == (3,)
    assert con.execute("SELECT COUNT(*) FROM metrics").fetchone() == (4,)
    stage, params_json, git_rev = con.execute(
        "SELECT stage, params_json, git_rev FROM runs WHERE case_name = 'hexa_kn_ks/10kHz'"
    ).fetchone()
    assert (stage, json.loads(params_json), git_rev) == ("waves", {"frequency_Hz": 10000.0},
                                                         "abc123")


def test_ingest_rebuilds_instead_of_appending(tmp_path):
    db = build_db(tmp_path)
    paths = write_runs(tmp_path / "second", [run_record("packing", "only", [])])
    assert cli("ingest", "--db", db, *paths).returncode == 0
    assert sqlite3.connect(db).execute("SELECT case_name FROM runs").fetchall() == [("only",)]
    assert not list(tmp_path.glob(".tmp-*")), "temp file left behind"


def test_ingest_rejects_incomplete_record_and_keeps_old_db(tmp_path):
    db = build_db(tmp_path)
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps({"stage": "waves"}))
    result = cli("ingest", "--db", db, bad)
    assert result.returncode != 0 and "lacks" in result.stderr
    assert sqlite3.connect(db).execute("SELECT COUNT(*) FROM runs").fetchone() == (3,)


def test_runs_lists_every_run(tmp_path):
    result = cli("runs", "--db", build_db(tmp_path))
    assert result.returncode == 0
    table = rows(result.stdout)
    assert table[0][:3] == ["run_id", "stage", "case_name"]
    assert [r[2] for r in table[1:]] == ["hexa_kn_ks", "hexa_kn_ks/10kHz", "rectangular/10kHz"]


def test_metrics_filters_by_stage_and_case(tmp_path):
    db = build_db(tmp_path)
    table = rows(cli("metrics", "--db", db, "--stage", "waves").stdout)
    assert len(table) == 1 + 3
    table = rows(cli("metrics", "--db", db, "--stage", "waves",
                     "--case", "rectangular/10kHz").stdout)
    assert table[1:] == [["waves", "rectangular/10kHz", "c_p_peak", "4819.0", "m/s"]]


def test_compare_two_databases(tmp_path):
    db1 = build_db(tmp_path / "a")
    db2 = build_db(tmp_path / "b", c_p_hexa=6342.0)
    result = cli("compare", db1, db2, "--metric", "c_p_peak")
    assert result.returncode == 0, result.stderr
    by_case = {r[1]: r for r in rows(result.stdout)[1:]}
    assert float(by_case["hexa_kn_ks/10kHz"][4]) == pytest.approx(63.0 / 6279.0)
    assert float(by_case["rectangular/10kHz"][4]) == 0.0
    assert cli("compare", db1, db2, "--metric", "no_such").returncode != 0


def test_export_writes_csv(tmp_path):
    out = tmp_path / "speeds.csv"
    result = cli("export", "--db", build_db(tmp_path), "--metric", "c_p_peak", "--csv", out)
    assert result.returncode == 0, result.stderr
    table = list(csv.DictReader(out.open()))
    assert {r["case_name"]: float(r["value"]) for r in table} == {
        "hexa_kn_ks/10kHz": 6279.0, "rectangular/10kHz": 4819.0}
    assert all(r["unit"] == "m/s" for r in table)


def test_sql_runs_queries_read_only(tmp_path):
    db = build_db(tmp_path)
    result = cli("sql", "--db", db, "SELECT COUNT(*) AS n FROM metrics WHERE unit = 'm/s'")
    assert rows(result.stdout) == [["n"], ["2"]]
    result = cli("sql", "--db", db, "DELETE FROM runs")
    assert result.returncode != 0 and "readonly" in result.stderr
    assert sqlite3.connect(db).execute("SELECT COUNT(*) FROM runs").fetchone() == (3,)


def test_query_of_missing_db_fails_clearly(tmp_path):
    result = cli("runs", "--db", tmp_path / "absent.sqlite")
    assert result.returncode != 0 and "no database" in result.stderr
