#!/usr/bin/python3
"""Write bpmwave's lattice dump (bench_step with BPM_BENCH_DUMP) as LAMMPS data files.

    bench/lattice_to_lammps.py DUMP OUT_DIR KN OVERLAP

Writes OUT_DIR/bonds.data (atom_style bond: point masses joined by harmonic
bonds) and OUT_DIR/granular.data (atom_style hybrid sphere bond: disks with
rotation, the same bonds). Same balls, same order, same bonded pairs as
bpmwave's; the ids are bpmwave's indices + 1.

Every bond's rest length r0 is its pair's distance in the lattice, so the
lattice starts at rest. The disks of granular.data have diameters larger by
the relative OVERLAP: every bonded pair then overlaps and LAMMPS computes the
full Hooke contact with its shear history for each, as bpmwave does for every
contact of its lattice (a pair just touching is skipped by LAMMPS's r < d test).
The bond stiffness is K = KN / 2, for LAMMPS's E = K (r - r0)^2.
Debian's python3 only: no numpy needed for 35k balls.
"""
import math
import sys


def read_dump(path):
    with open(path) as f:
        head = f.readline().split()
        n_balls, n_bonds = int(head[1]), int(head[3])
        balls = [tuple(map(float, f.readline().split())) for _ in range(n_balls)]
        bonds = [tuple(map(int, f.readline().split())) for _ in range(n_bonds)]
    return balls, bonds


def box(balls, margin):
    xs = [b[0] for b in balls]
    ys = [b[1] for b in balls]
    return min(xs) - margin, max(xs) + margin, min(ys) - margin, max(ys) + margin


def write(path, style, balls, bonds, kn, overlap):
    xlo, xhi, ylo, yhi = box(balls, 0.01)  # 1 cm: far beyond any motion of a run
    r_max = max(b[2] for b in balls)
    with open(path, "w") as f:
        f.write(f"bpmwave 90 x 600 mm hexagonal lattice, {style}\n\n")
        f.write(f"{len(balls)} atoms\n1 atom types\n{len(bonds)} bonds\n1 bond types\n\n")
        f.write(f"{xlo!r} {xhi!r} xlo xhi\n{ylo!r} {yhi!r} ylo yhi\n")
        f.write(f"{-r_max!r} {r_max!r} zlo zhi\n\n")
        # one mass for all, the lattice's balls are equal; atom_style hybrid
        # wants it too, though it uses the per-atom masses
        f.write(f"Masses\n\n1 {balls[0][3]!r}\n\n")
        if style == "bond":
            f.write("Atoms # bond\n\n")
            for k, (x, y, _r, _m) in enumerate(balls):
                f.write(f"{k + 1} 1 1 {x!r} {y!r} 0.0\n")
        else:
            # density of a sphere of that diameter giving the disk's mass; the
            # input sets the masses again (set ... mass), whatever LAMMPS does in 2d
            f.write("Atoms # hybrid\n\n")
            for k, (x, y, r, m) in enumerate(balls):
                d = 2.0 * r * (1.0 + overlap)
                rho = m / (math.pi / 6.0 * d**3)
                f.write(f"{k + 1} 1 {x!r} {y!r} 0.0 {d!r} {rho!r} 1\n")
        f.write("\nBond Coeffs\n\n")
        i, j = bonds[0]
        r0 = math.dist(balls[i][:2], balls[j][:2])
        f.write(f"1 {kn / 2.0!r} {r0!r}\n\nBonds\n\n")
        for k, (i, j) in enumerate(bonds):
            f.write(f"{k + 1} 1 {i + 1} {j + 1}\n")


def main():
    dump, out, kn, overlap = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4])
    balls, bonds = read_dump(dump)
    # one bond type needs one rest length: the lattice's bonds are all 2r
    lengths = [math.dist(balls[i][:2], balls[j][:2]) for i, j in bonds]
    if max(lengths) - min(lengths) > 1e-9 * max(lengths):
        sys.exit(f"{dump}: bond lengths differ ({min(lengths)} to {max(lengths)} m)")
    write(f"{out}/bonds.data", "bond", balls, bonds, kn, overlap)
    write(f"{out}/granular.data", "hybrid sphere bond", balls, bonds, kn, overlap)
    print(f"{len(balls)} atoms, {len(bonds)} bonds")


if __name__ == "__main__":
    main()
