"""Reader of bpmwave's binary particle state (BPMSTATE, version 1).

Follows kernels/src/core/io.cpp exactly (layout in kernels/include/bpm/core/io.hpp), little-endian:
  header, 48 bytes: magic[8] "BPMSTATE", u32 version, u32 header_bytes (48),
                    u64 particles, u64 contacts, u64 payload_bytes, u64 FNV-1a 64 of the payload
  payload: u64 length + JSON metadata {groups, laws, pair_rules, model}, then the arrays
           x y theta vx vy omega radius mass inertia (f64 each), groups id (u32),
           contacts i j (u32), shear_force (f64), bonded (u8), law (u8), and for an
           x-periodic model (metadata "periodic_x") the contacts' x images (i8,
           docs/periodic_boundaries.md).
Every check the C++ loader makes is made here too, plus finite values, so that a file the
executables would refuse is refused here with the same reason. A failure raises StateError
with one line of text and an exit code (docs/vtk_export.md lists the codes).
"""
import json
import math
import struct

import numpy as np

MAGIC = b"BPMSTATE"
VERSION = 1
HEADER = struct.Struct("<8sIIQQQQ")  # 48 bytes, the C++ Header struct
BALL_F64 = ("x", "y", "theta", "vx", "vy", "omega", "radius", "mass", "inertia")
BALL_U32 = ("groups", "id")
CONTACT_ARRAYS = (("i", "<u4"), ("j", "<u4"), ("shear_force", "<f8"), ("bonded", "u1"),
                  ("law", "u1"))
LAW_KEYS = {"linear_bonded": ("kn_N_per_m", "ks_N_per_m", "friction", "bond_normal_strength_N",
                              "bond_shear_strength_N"),
            "joint_bilinear": ("kn_N_per_m", "ks_N_per_m", "d_ki", "d_kf", "d_radius",
                               "friction")}

EXIT_UNREADABLE = 3   # missing or unreadable file
EXIT_FORMAT = 4       # not a state file, wrong version, truncated, corrupt
EXIT_VALUE = 5        # a value out of its allowed range (non-finite, negative radius, ...)


class StateError(Exception):
    def __init__(self, code, message):
        super().__init__(message)
        self.code = code


def fnv1a64(data):
    """FNV-1a 64 as io.cpp computes it; a byte loop, about 10 MB/s."""
    h = 1469598103934665603
    for b in data:
        h = ((h ^ b) * 1099511628211) & 0xFFFFFFFFFFFFFFFF
    return h


def _header(path, data):
    if len(data) < HEADER.size:
        raise StateError(EXIT_FORMAT, f"{path}: truncated: {len(data)} bytes, shorter than the "
                                      f"{HEADER.size}-byte header")
    magic, version, header_bytes, n, nc, payload_bytes, checksum = HEADER.unpack_from(data)
    if magic != MAGIC:
        raise StateError(EXIT_FORMAT, f"{path}: magic = {magic!r}, allowed b'BPMSTATE' "
                                      "(not a bpmwave state file)")
    if version != VERSION:
        raise StateError(EXIT_FORMAT, f"{path}: version = {version}, allowed {VERSION}")
    if header_bytes != HEADER.size:
        raise StateError(EXIT_FORMAT, f"{path}: header_bytes = {header_bytes}, allowed "
                                      f"{HEADER.size}")
    if len(data) - HEADER.size != payload_bytes:
        raise StateError(EXIT_FORMAT, f"{path}: payload_bytes = {payload_bytes}, the file holds "
                                      f"{len(data) - HEADER.size} (truncated or padded)")
    return n, nc, checksum


class _Cursor:
    """Bounds-checked reads over the payload, like io.cpp's Reader."""

    def __init__(self, path, payload):
        self.path, self.payload, self.pos = path, payload, 0

    def take(self, nbytes, what):
        if nbytes > len(self.payload) - self.pos:
            raise StateError(EXIT_FORMAT, f"{self.path}: truncated: the payload ends inside "
                                          f"'{what}'")
        start = self.pos
        self.pos += nbytes
        return start

    def array(self, name, dtype, count):
        size = np.dtype(dtype).itemsize
        start = self.take(count * size, name)
        return np.frombuffer(self.payload, dtype, count, start).copy()


def _metadata(path, cursor):
    (length,) = struct.unpack_from("<Q", cursor.payload, cursor.take(8, "metadata length"))
    start = cursor.take(length, "metadata")
    try:
        meta = json.loads(cursor.payload[start:start + length].decode())
        for key in ("groups", "laws", "pair_rules", "model"):
            meta[key]  # noqa: B018 (presence check, as load_state does)
    except (UnicodeDecodeError, ValueError, KeyError, TypeError) as e:
        raise StateError(EXIT_FORMAT, f"{path}: unreadable metadata: {e}") from None
    if not meta["laws"]:
        raise StateError(EXIT_FORMAT, f"{path}: laws = [], allowed at least one contact law")
    for k, law in enumerate(meta["laws"]):
        _check_law(path, k, law)
    return meta


def _check_law(path, k, law):
    name = law.get("law") if isinstance(law, dict) else None
    if name not in LAW_KEYS:
        raise StateError(EXIT_FORMAT, f"{path}: laws[{k}].law = {name!r}, allowed "
                                      f"{', '.join(LAW_KEYS)}")
    for key in LAW_KEYS[name]:
        value = law.get(key)
        if not isinstance(value, (int, float)) or not math.isfinite(value) or value < 0:
            raise StateError(EXIT_VALUE, f"{path}: laws[{k}].{key} = {value!r}, allowed a "
                                         "finite number >= 0")


def _check_values(path, balls, contacts, n, n_laws):
    for name in BALL_F64 + ("shear_force",):
        values = balls.get(name, contacts.get(name))
        bad = np.flatnonzero(~np.isfinite(values))
        if bad.size:
            raise StateError(EXIT_VALUE, f"{path}: {name}[{bad[0]}] = {values[bad[0]]}, "
                                         "allowed a finite number")
    for name in ("radius", "mass", "inertia"):
        bad = np.flatnonzero(balls[name] <= 0)
        if bad.size:
            raise StateError(EXIT_VALUE, f"{path}: {name}[{bad[0]}] = {balls[name][bad[0]]}, "
                                         "allowed (0, inf)")
    i, j, law = contacts["i"], contacts["j"], contacts["law"]
    bad = np.flatnonzero((i >= n) | (j >= n) | (i >= j) | (law >= n_laws))
    if bad.size:
        k = bad[0]
        raise StateError(EXIT_FORMAT, f"{path}: contact {k} = (i {i[k]}, j {j[k]}, law "
                                      f"{law[k]}), allowed i < j < {n}, law < {n_laws}")


def read_state(path):
    """(meta, balls, contacts): the metadata dict and dicts of numpy arrays."""
    try:
        with open(path, "rb") as handle:
            data = handle.read()
    except OSError as e:
        raise StateError(EXIT_UNREADABLE, f"{path}: cannot read: {e.strerror}") from None
    n, nc, checksum = _header(path, data)
    payload = data[HEADER.size:]
    if fnv1a64(payload) != checksum:
        raise StateError(EXIT_FORMAT, f"{path}: checksum = {checksum:#018x} does not match the "
                                      "payload (corrupt file)")
    cursor = _Cursor(path, payload)
    meta = _metadata(path, cursor)
    balls = {name: cursor.array(name, "<f8", n) for name in BALL_F64}
    balls.update({name: cursor.array(name, "<u4", n) for name in BALL_U32})
    contacts = {name: cursor.array(name, dtype, nc) for name, dtype in CONTACT_ARRAYS}
    if "periodic_x" in meta:
        contacts["image"] = cursor.array("image", "i1", nc)
    if cursor.pos != len(payload):
        raise StateError(EXIT_FORMAT, f"{path}: {len(payload) - cursor.pos} trailing bytes, "
                                      "allowed 0")
    _check_values(path, balls, contacts, n, len(meta["laws"]))
    return meta, balls, contacts


def write_state(path, meta, balls, contacts):
    """The inverse of read_state (for tests and tools): the bytes io.cpp's save_state writes."""
    text = json.dumps(meta).encode()
    parts = [struct.pack("<Q", len(text)), text]
    parts += [np.asarray(balls[k], "<f8").tobytes() for k in BALL_F64]
    parts += [np.asarray(balls[k], "<u4").tobytes() for k in BALL_U32]
    parts += [np.asarray(contacts[k], dtype).tobytes() for k, dtype in CONTACT_ARRAYS]
    if "periodic_x" in meta:
        parts.append(np.asarray(contacts["image"], "i1").tobytes())
    payload = b"".join(parts)
    n, nc = len(balls["x"]), len(contacts["i"])
    header = HEADER.pack(MAGIC, VERSION, HEADER.size, n, nc, len(payload), fnv1a64(payload))
    with open(path, "wb") as handle:
        handle.write(header + payload)
