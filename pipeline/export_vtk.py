#!/usr/bin/python3
"""Export bpmwave states to VTK XML for ParaView (docs/vtk_export.md).

  export_vtk.py --state S.bin [--reference R.bin] --out S.vtu
  export_vtk.py --state A.bin B.bin ... --time 5 25 ... [--reference R.bin] --series OUT.pvd
  export_vtk.py --snapshots snapshots.json --series OUT.pvd

One .vtu per state, written by meshio: the balls are points (one vertex cell each) with the
point data radius, velocity, displacement (against --reference, matched by ball id), id, the
group mask and one 0/1 array per group, and the resultant contact force; the contacts are
line cells with the cell data normal_force, shear_force, bonded and law. With --series, the
.vtu files go beside OUT.pvd as OUT_<state name>.vtu and OUT.pvd lists them at the --time
values (ParaView's time axis). --snapshots exports a joint wave run's velocity snapshots
(points only: radius, velocity) as OUT_<k>.vtu at their times in seconds (vtk_snapshots.py).
Every file is written to a temporary name and renamed.

A failure prints one line "export_vtk.py: error: FILE: key = value, allowed ..." and exits:
   2  bad command line
   3  a state file is missing or unreadable
   4  a state file is not a version-1 BPMSTATE file, or is truncated or corrupt
   5  a value is out of its allowed range (non-finite number, radius <= 0, ...)
   6  a ball of the state has no ball of the same id in the reference state
   7  the snapshots file is unreadable or malformed
   8  an output could not be written
   1  python3-meshio is not installed
"""
import argparse
import os
import sys
import tempfile
from xml.sax.saxutils import quoteattr

import numpy as np

try:
    import meshio
except ImportError:  # one line, not a traceback: the fix is an apt package
    sys.exit("export_vtk.py: error: python3-meshio is not installed (apt-get install "
             "python3-meshio, or pipeline/bootstrap.sh)")

import bpm_state
import contact_forces
import vtk_snapshots

PROG = "export_vtk.py"
EXIT_REFERENCE = 6
EXIT_WRITE = 8
NOT_A_CONTACT = {"normal_force": np.nan, "shear_force": np.nan, "bonded": -1, "law": -1}


class ExportError(Exception):
    def __init__(self, code, message):
        super().__init__(message)
        self.code = code


def displacement(path, balls, reference):
    """(n, 3) m: position minus the reference ball's of the same id (the cut removes balls,
    so indices differ between a packing and its jointed states; ids do not)."""
    ref_path, ref = reference
    order = np.argsort(ref["id"], kind="stable")
    sorted_ids = ref["id"][order]
    if len(sorted_ids) > 1 and (np.diff(sorted_ids) == 0).any():
        dup = sorted_ids[np.flatnonzero(np.diff(sorted_ids) == 0)[0]]
        raise ExportError(EXIT_REFERENCE, f"{ref_path}: id = {dup} appears twice, allowed "
                                          "unique ball ids")
    slot = np.minimum(np.searchsorted(sorted_ids, balls["id"]), len(sorted_ids) - 1)
    missing = np.flatnonzero(sorted_ids[slot] != balls["id"]) if len(sorted_ids) else \
        np.arange(len(balls["id"]))
    if missing.size:
        raise ExportError(EXIT_REFERENCE, f"{path}: id = {balls['id'][missing[0]]} of ball "
                                          f"{missing[0]}, allowed the ids of {ref_path}")
    k = order[slot]
    out = np.zeros((len(balls["x"]), 3))
    out[:, 0] = balls["x"] - ref["x"][k]
    out[:, 1] = balls["y"] - ref["y"][k]
    return out


def point_data(meta, balls, resultant, disp):
    n = len(balls["x"])
    zeros = np.zeros(n)
    data = {"radius": balls["radius"],
            "velocity": np.column_stack([balls["vx"], balls["vy"], zeros]),
            "angular_velocity": balls["omega"],
            "force": np.column_stack([resultant, zeros]),
            "id": balls["id"].astype(np.int64),
            "groups": balls["groups"].astype(np.int64)}
    for bit, name in enumerate(meta["groups"]):
        data[f"group_{name}"] = ((balls["groups"] >> np.uint32(bit)) & 1).astype(np.int8)
    if disp is not None:
        data["displacement"] = disp
    return data


def cell_data(contacts, fn, n_balls):
    """Each array in two blocks: the vertex cells (not contacts: NaN or -1), then the lines."""
    line = {"normal_force": fn, "shear_force": contacts["shear_force"],
            "bonded": contacts["bonded"].astype(np.int8), "law": contacts["law"].astype(np.int8)}
    return {name: [np.full(n_balls, NOT_A_CONTACT[name], dtype=values.dtype), values]
            for name, values in line.items()}


def build_mesh(path, reference):
    meta, balls, contacts = bpm_state.read_state(path)
    fn, resultant = contact_forces.contact_forces(meta, balls, contacts)
    disp = displacement(path, balls, reference) if reference else None
    n = len(balls["x"])
    points = np.column_stack([balls["x"], balls["y"], np.zeros(n)])
    cells = [("vertex", np.arange(n, dtype=np.int64).reshape(-1, 1)),
             ("line", np.column_stack([contacts["i"], contacts["j"]]).astype(np.int64))]
    return meshio.Mesh(points, cells, point_data=point_data(meta, balls, resultant, disp),
                       cell_data=cell_data(contacts, fn, n))


def replace_atomically(path, write):
    """write(tmp) then rename to path, so a reader never sees half a file."""
    folder = os.path.dirname(os.path.abspath(path))
    try:
        os.makedirs(folder, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=folder, prefix=".tmp-", suffix=os.path.splitext(path)[1])
        os.close(fd)
    except OSError as e:
        raise ExportError(EXIT_WRITE, f"{path}: cannot write: {e.strerror}") from None
    try:
        write(tmp)
        # mkstemp makes the file private (0600); give it the mode a plain open() would
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, path)
    except OSError as e:
        raise ExportError(EXIT_WRITE, f"{path}: cannot write: {e.strerror}") from None
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def write_vtu(state, out, reference):
    mesh = build_mesh(state, reference)
    replace_atomically(out, lambda tmp: meshio.write(tmp, mesh, file_format="vtu"))


def pvd_text(entries):
    """The ParaView collection: one DataSet per (time, file name relative to the .pvd)."""
    rows = "".join(f'    <DataSet timestep="{t!r}" group="" part="0" file={quoteattr(f)}/>\n'
                   for t, f in entries)
    return ('<?xml version="1.0"?>\n'
            '<VTKFile type="Collection" version="0.1" byte_order="LittleEndian">\n'
            f"  <Collection>\n{rows}  </Collection>\n</VTKFile>\n")


def series_name(pvd, state):
    stem = os.path.splitext(os.path.basename(pvd))[0]
    return f"{stem}_{os.path.splitext(os.path.basename(state))[0]}.vtu"


def write_pvd(pvd, entries):
    def write(tmp):
        with open(tmp, "w") as handle:
            handle.write(pvd_text(entries))
    replace_atomically(pvd, write)


def write_series(states, times, pvd, reference):
    entries = []
    for state, t in zip(states, times):
        name = series_name(pvd, state)
        write_vtu(state, os.path.join(os.path.dirname(os.path.abspath(pvd)), name), reference)
        entries.append((t, name))
    write_pvd(pvd, entries)


def write_snapshots(path, pvd):
    entries = []
    stem = os.path.splitext(os.path.basename(pvd))[0]
    for k, (t, arrays) in enumerate(vtk_snapshots.read_snapshots(path)):
        mesh = vtk_snapshots.snapshot_mesh(meshio, arrays)
        name = f"{stem}_{k:03d}.vtu"
        out = os.path.join(os.path.dirname(os.path.abspath(pvd)), name)
        replace_atomically(out, lambda tmp: meshio.write(tmp, mesh, file_format="vtu"))
        entries.append((t, name))
    write_pvd(pvd, entries)


class Parser(argparse.ArgumentParser):
    def error(self, message):
        self.exit(2, f"{PROG}: error: {message} (see {PROG} --help)\n")


def parse_args(argv):
    ap = Parser(prog=PROG, description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    source = ap.add_mutually_exclusive_group(required=True)
    source.add_argument("--state", nargs="+", help="BPMSTATE file(s)")
    source.add_argument("--snapshots", help="a joint wave run's snapshots.json (with --series)")
    ap.add_argument("--reference", help="state whose positions the displacement is taken from")
    out = ap.add_mutually_exclusive_group(required=True)
    out.add_argument("--out", help="the .vtu of one state")
    out.add_argument("--series", help="the .pvd of several states (with --time)")
    ap.add_argument("--time", nargs="+", type=float, help="one value per state (--series)")
    args = ap.parse_args(argv)
    if args.snapshots and (args.out or args.time or args.reference):
        ap.error("--snapshots takes only --series, allowed no --out, --time or --reference")
    if args.snapshots:
        return args
    if args.out and len(args.state) != 1:
        ap.error(f"--state has {len(args.state)} files, allowed 1 with --out (use --series)")
    if args.series and (args.time is None or len(args.time) != len(args.state)):
        got = 0 if args.time is None else len(args.time)
        ap.error(f"--time has {got} values, allowed one per --state ({len(args.state)})")
    if args.series and not all(np.isfinite(args.time)):
        ap.error(f"--time = {args.time}, allowed finite numbers")
    return args


def main(argv=None):
    args = parse_args(argv)
    try:
        reference = None
        if args.reference:
            reference = (args.reference, bpm_state.read_state(args.reference)[1])
        if args.snapshots:
            write_snapshots(args.snapshots, args.series)
        elif args.out:
            write_vtu(args.state[0], args.out, reference)
        else:
            write_series(args.state, args.time, args.series, reference)
    except (bpm_state.StateError, ExportError, vtk_snapshots.SnapshotError) as e:
        print(f"{PROG}: error: {e}", file=sys.stderr)
        return e.code
    except KeyboardInterrupt:
        return 130
    return 0


if __name__ == "__main__":
    sys.exit(main())
