#!/usr/bin/python3
"""Results database of a bpmwave study: build it from run.json files and query it.

  bpmwave_db.py ingest  --db results/paper/results.sqlite results/paper/*/*/run.json ...
  bpmwave_db.py runs    --db DB
  bpmwave_db.py metrics --db DB --stage waves [--case hexa_kn_ks/10kHz]
  bpmwave_db.py compare DB1 DB2 --metric c_p_peak
  bpmwave_db.py export  --db DB --metric c_p_peak --csv speeds.csv
  bpmwave_db.py sql     --db DB "SELECT ..."
"""
import argparse
import csv
import json
import os
import sqlite3
import sys
import tempfile

SCHEMA = """
CREATE TABLE runs (
    run_id      INTEGER PRIMARY KEY,
    stage       TEXT NOT NULL,
    case_name   TEXT NOT NULL,
    params_json TEXT NOT NULL,
    param_hash  TEXT NOT NULL,
    git_rev     TEXT,
    wall_time_s REAL,
    status      TEXT NOT NULL,
    UNIQUE (stage, case_name)
);
CREATE TABLE metrics (
    run_id INTEGER NOT NULL REFERENCES runs(run_id),
    name   TEXT NOT NULL,
    value  REAL,
    unit   TEXT,
    UNIQUE (run_id, name)
);
CREATE INDEX metrics_by_name ON metrics(name);
"""

REQUIRED_RUN_KEYS = ("stage", "case", "params", "param_hash", "status", "metrics")


def load_run(path):
    with open(path) as handle:
        run = json.load(handle)
    missing = [key for key in REQUIRED_RUN_KEYS if key not in run]
    if missing:
        raise ValueError(f"{path}: run record lacks {', '.join(missing)}")
    return run


def ingest(db_path, run_paths):
    """Rebuild the database from scratch in a temp file, then rename it over the old one.

    A reader therefore sees either the previous database or the complete new one.
    """
    runs = [load_run(path) for path in run_paths]
    folder = os.path.dirname(os.path.abspath(db_path))
    os.makedirs(folder, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=".tmp-", suffix=".sqlite")
    os.close(fd)
    try:
        with sqlite3.connect(tmp) as con:
            con.executescript(SCHEMA)
            for run in runs:
                cur = con.execute(
                    "INSERT INTO runs (stage, case_name, params_json, param_hash, git_rev,"
                    " wall_time_s, status) VALUES (?, ?, ?, ?, ?, ?, ?)",
                    (run["stage"], run["case"], json.dumps(run["params"], sort_keys=True),
                     run["param_hash"], run.get("git_rev"), run.get("wall_time_s"),
                     run["status"]))
                con.executemany(
                    "INSERT INTO metrics (run_id, name, value, unit) VALUES (?, ?, ?, ?)",
                    [(cur.lastrowid, m["name"], m["value"], m.get("unit", ""))
                     for m in run["metrics"]])
        con.close()
        os.replace(tmp, db_path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
    return len(runs)


def connect_existing(db_path):
    if not os.path.exists(db_path):
        raise SystemExit(f"error: no database at {db_path}")
    # Read-only: query subcommands must never alter a study's results.
    return sqlite3.connect(f"file:{os.path.abspath(db_path)}?mode=ro", uri=True)


def print_table(header, rows, out=sys.stdout):
    """Tab-separated with a header line: readable, and easy to pipe into other tools."""
    writer = csv.writer(out, delimiter="\t", lineterminator="\n")
    writer.writerow(header)
    writer.writerows(rows)


def query(con, sql, args=()):
    cur = con.execute(sql, args)
    return [d[0] for d in cur.description or []], cur.fetchall()


def cmd_ingest(a):
    count = ingest(a.db, a.runs)
    print(f"ingested {count} runs into {a.db}", file=sys.stderr)


def cmd_runs(a):
    header, rows = query(connect_existing(a.db),
                         "SELECT run_id, stage, case_name, status, wall_time_s, git_rev,"
                         " param_hash FROM runs ORDER BY run_id")
    print_table(header, rows)


def cmd_metrics(a):
    sql = ("SELECT r.stage, r.case_name, m.name, m.value, m.unit FROM metrics m"
           " JOIN runs r USING (run_id) WHERE r.stage = ?")
    args = [a.stage]
    if a.case:
        sql += " AND r.case_name = ?"
        args.append(a.case)
    header, rows = query(connect_existing(a.db), sql + " ORDER BY r.case_name, m.name", args)
    print_table(header, rows)


def compare_rows(db1, db2, metric):
    """One metric side by side for the (stage, case) pairs present in both databases."""
    con = connect_existing(db1)
    if not os.path.exists(db2):
        raise SystemExit(f"error: no database at {db2}")
    con.execute("ATTACH DATABASE ? AS other", (f"file:{os.path.abspath(db2)}?mode=ro",))
    return query(con, """
        SELECT a.stage, a.case_name, ma.value AS value_1, mb.value AS value_2,
               CASE WHEN ma.value != 0 THEN (mb.value - ma.value) / ma.value END
                   AS relative_change, ma.unit
        FROM runs a JOIN metrics ma ON ma.run_id = a.run_id AND ma.name = ?
        JOIN other.runs b ON b.stage = a.stage AND b.case_name = a.case_name
        JOIN other.metrics mb ON mb.run_id = b.run_id AND mb.name = ?
        ORDER BY a.stage, a.case_name""", (metric, metric))


def cmd_compare(a):
    header, rows = compare_rows(a.db1, a.db2, a.metric)
    if not rows:
        raise SystemExit(f"error: metric {a.metric!r} is in no run common to both databases")
    print_table(header, rows)


def cmd_export(a):
    header, rows = query(connect_existing(a.db), """
        SELECT r.stage, r.case_name, m.name, m.value, m.unit, r.param_hash, r.params_json
        FROM metrics m JOIN runs r USING (run_id) WHERE m.name = ?
        ORDER BY r.stage, r.case_name""", (a.metric,))
    if not rows:
        raise SystemExit(f"error: no metric named {a.metric!r} in {a.db}")
    with open(a.csv, "w", newline="") as handle:
        csv.writer(handle).writerows([header, *rows])
    print(f"wrote {len(rows)} rows to {a.csv}", file=sys.stderr)


def cmd_sql(a):
    try:
        header, rows = query(connect_existing(a.db), a.statement)
    except sqlite3.Error as err:
        raise SystemExit(f"error: {err}")
    print_table(header, rows)


def build_parser():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest="command", required=True)

    p = sub.add_parser("ingest", help="rebuild the database from run.json files")
    p.add_argument("--db", required=True)
    p.add_argument("runs", nargs="+", metavar="run.json")
    p.set_defaults(func=cmd_ingest)

    p = sub.add_parser("runs", help="list every run")
    p.add_argument("--db", required=True)
    p.set_defaults(func=cmd_runs)

    p = sub.add_parser("metrics", help="metrics of one stage, optionally one case")
    p.add_argument("--db", required=True)
    p.add_argument("--stage", required=True, help="packing, inject or waves")
    p.add_argument("--case", help="case name as stored, e.g. hexa_kn_ks/10kHz")
    p.set_defaults(func=cmd_metrics)

    p = sub.add_parser("compare", help="one metric in two databases, run by run")
    p.add_argument("db1")
    p.add_argument("db2")
    p.add_argument("--metric", required=True)
    p.set_defaults(func=cmd_compare)

    p = sub.add_parser("export", help="write one metric of every run to CSV")
    p.add_argument("--db", required=True)
    p.add_argument("--metric", required=True)
    p.add_argument("--csv", required=True, metavar="FILE")
    p.set_defaults(func=cmd_export)

    p = sub.add_parser("sql", help="run a read-only SQL query")
    p.add_argument("--db", required=True)
    p.add_argument("statement")
    p.set_defaults(func=cmd_sql)
    return parser


def main(argv=None):
    args = build_parser().parse_args(argv)
    args.func(args)


if __name__ == "__main__":
    main()
