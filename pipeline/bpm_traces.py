"""Reader of bpmwave's probe records (BPMTRACE, version 1), shared by the analyses in Python.

Layout (kernels/src/core/io.cpp), little-endian: a 48-byte header (magic "BPMTRACE", u32 version,
u32 header bytes, u64 channels, u64 samples, u64 payload bytes, u64 checksum), then the
payload: u64 length + JSON metadata {names, t0_s, dt_s, meta}, then the channels, f64 each.
The checksum is not verified here: the executables that wrote the file verify it on reading.
"""
import json
import struct

import numpy as np

HEADER = struct.Struct("<8sIIQQQQ")  # magic, version, header bytes, channels, samples, payload, checksum
TRACE_VERSION = 1


def load_traces(path):
    """(metadata, channels x samples array) of a BPMTRACE file; ValueError names what is wrong."""
    with open(path, "rb") as handle:
        raw = handle.read()
    if len(raw) < HEADER.size:
        raise ValueError(f"{path}: not a version-{TRACE_VERSION} BPMTRACE file "
                         f"({len(raw)} bytes, shorter than the header)")
    magic, version, header_bytes, channels, samples, _, _ = HEADER.unpack_from(raw)
    if magic != b"BPMTRACE" or version != TRACE_VERSION:
        raise ValueError(f"{path}: not a version-{TRACE_VERSION} BPMTRACE file")
    (length,) = struct.unpack_from("<Q", raw, header_bytes)
    start = header_bytes + 8
    meta = json.loads(raw[start:start + length])
    expected = start + length + 8 * channels * samples
    if len(raw) != expected:
        raise ValueError(f"{path}: truncated or padded ({len(raw)} bytes, the header "
                         f"announces {expected}: {channels} channels of {samples} samples)")
    data = np.frombuffer(raw, dtype="<f8", offset=start + length).reshape(channels, samples)
    return meta, data


def probes(meta, data, section, component):
    """The probe records of one section and component ("vy" or "vx"): probes x samples."""
    names = meta["names"]
    n = len(meta["meta"]["sections"][section]["ball_ids"])
    return np.array([data[names.index(f"s{section}p{k}_{component}")] for k in range(n)])
