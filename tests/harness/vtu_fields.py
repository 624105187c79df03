#!/usr/bin/env python3
"""Compares the point fields of two VTU outputs of one scene.

usage: vtu_fields.py A B TOL

A and B are .vtu files or .pvtu records (whose pieces are read and
joined). For every point field of A (u_h, error, displacement, ...) the
number of values must equal B's, the sorted values must agree one by one
(to TOL of the largest magnitude), and their sum, their sum of squares,
their minimum and their maximum must agree with B's to the relative tolerance TOL (relative to the
sum of magnitudes, the sum of squares and the largest magnitude; figures
below 1e-12 in both agree by definition). A serial run and a
parallel one write the same cells, in pieces, so these agree whatever the
partition (the points are not paired with their coordinates: a value
moved to another point of the same field is not seen). Reads deal.II's inline base64 data (zlib-compressed) and
ASCII data (the particle files). deal.II writes Float32 values: compare
those to 1e-6, not to round-off.
"""
import base64
import math
import os
import struct
import sys
import xml.etree.ElementTree as ET
import zlib

TYPES = {"Float32": "f", "Float64": "d", "Int32": "i", "UInt8": "B",
         "Int64": "q", "UInt32": "I"}


def decode(array, compressed):
    if array.get("format") == "ascii":
        return [float(v) for v in (array.text or "").split()]
    text = "".join((array.text or "").split())
    if not text:
        return []
    kind = TYPES[array.get("type")]
    size = struct.calcsize(kind)
    if not compressed:
        raw = base64.b64decode(text)
        (n_bytes,) = struct.unpack("<I", raw[:4])
        data = raw[4:4 + n_bytes]
    else:
        # Header: blocks, block size, last block size, compressed sizes;
        # base64-encoded on its own, then the blocks.
        head = base64.b64decode(text[:16])
        n_blocks = struct.unpack("<I", head[:4])[0]
        header_chars = 4 * math.ceil(4 * (3 + n_blocks) / 3)
        header = struct.unpack("<%dI" % (3 + n_blocks),
                               base64.b64decode(text[:header_chars])[
                                   :4 * (3 + n_blocks)])
        body = base64.b64decode(text[header_chars:])
        data, offset = b"", 0
        for length in header[3:]:
            data += zlib.decompress(body[offset:offset + length])
            offset += length
    return struct.unpack("<%d%s" % (len(data) // size, kind), data)


def fields(path):
    if path.endswith(".pvtu"):
        root = ET.parse(path).getroot()
        folder = os.path.dirname(path)
        joined = {}
        for piece in root.iter("Piece"):
            for name, values in fields(
                    os.path.join(folder, piece.get("Source"))).items():
                joined.setdefault(name, []).extend(values)
        return joined
    root = ET.parse(path).getroot()
    compressed = root.get("compressor") is not None
    result = {}
    for data in root.iter("PointData"):
        for array in data.iter("DataArray"):
            result.setdefault(array.get("Name"), []).extend(
                decode(array, compressed))
    return result


def summary(values):
    """The compared figures, each with the magnitude it is relative to."""
    if not values:
        return [(0, 0)] * 5
    total = sum(abs(v) for v in values)
    squares = sum(v * v for v in values)
    extreme = max(abs(v) for v in values)
    return [(sum(values), total), (squares, squares), (min(values), extreme),
            (max(values), extreme)]


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    a, b, tolerance = fields(sys.argv[1]), fields(sys.argv[2]), float(
        sys.argv[3])
    if not a:
        sys.exit("vtu_fields: %s has no point fields" % sys.argv[1])
    failed = False
    for name in sorted(a):
        if name not in b:
            print("vtu_fields: %s lacks the field %s" % (sys.argv[2], name))
            failed = True
            continue
        if len(a[name]) != len(b[name]):
            print("vtu_fields: %s has %d values against %d" %
                  (name, len(a[name]), len(b[name])))
            failed = True
            continue
        # The values sorted: the same multiset, whatever the pieces' order.
        x_sorted, y_sorted = sorted(a[name]), sorted(b[name])
        extreme = max([abs(v) for v in x_sorted + y_sorted] + [0.])
        worst = max([abs(x - y) for x, y in zip(x_sorted, y_sorted)] + [0.])
        if extreme > 1e-12 and worst > tolerance * extreme:
            print("vtu_fields: %s sorted values differ by %.3g (largest %.3g)"
                  % (name, worst, extreme))
            failed = True
        for what, (x, sx), (y, sy) in zip(
                ["sum", "sum of squares", "min", "max"],
                summary(a[name]), summary(b[name])):
            scale = max(sx, sy)
            if scale > 1e-12 and abs(x - y) > tolerance * scale:
                print("vtu_fields: %s %s differs: %.15g against %.15g"
                      % (name, what, x, y))
                failed = True
    if failed:
        sys.exit(1)
    print("vtu_fields: %d fields agree" % len(a))


main()
