"""Minimal reader for the VTK XML unstructured-grid files deal.II writes (binary, zlib).

Only what the report needs: point coordinates and point-data arrays. deal.II writes each
DataArray as base64(header) + base64(zlib blocks), header = UInt32 [nblocks, block size,
last block size, compressed sizes...] (header_type UInt32, the VTK default).
"""
import base64
import re
import zlib

import numpy as np

_DTYPES = {"Float32": np.float32, "Float64": np.float64, "Int32": np.int32,
           "Int64": np.int64, "UInt8": np.uint8, "UInt32": np.uint32, "UInt64": np.uint64}


def _decode(text, dtype, compressed):
    text = text.strip()
    if not compressed:
        raw = base64.b64decode(text)
        n = np.frombuffer(raw[:4], np.uint32)[0]
        return np.frombuffer(raw[4:4 + n], dtype)
    # The header is base64-encoded on its own; its length follows from nblocks.
    first = base64.b64decode(text[:8])
    nblocks = int(np.frombuffer(first[:4], np.uint32)[0])
    header_bytes = 4 * (3 + nblocks)
    header_chars = 4 * ((header_bytes + 2) // 3)
    header = np.frombuffer(base64.b64decode(text[:header_chars]), np.uint32)
    sizes = header[3:3 + nblocks]
    body = base64.b64decode(text[header_chars:])
    out, pos = [], 0
    for s in sizes:
        out.append(zlib.decompress(body[pos:pos + int(s)]))
        pos += int(s)
    return np.frombuffer(b"".join(out), dtype)


def read_vtu(path):
    """Returns (points (N, 3), {name: array}) of the point data; the number of cells in
    arrays["__cells__"]."""
    with open(path, "r", encoding="utf-8", errors="replace") as f:
        xml = f.read()
    compressed = "vtkZLibDataCompressor" in xml[:2000]
    arrays = {}
    points = None
    pat = re.compile(r"<DataArray([^>]*)>(.*?)</DataArray>", re.S)
    pos_points = xml.find("<Points>")
    pos_pd = xml.find("<PointData")
    pos_pd_end = xml.find("</PointData>")
    for m in pat.finditer(xml):
        attrs = dict(re.findall(r'(\w+)="([^"]*)"', m.group(1)))
        if attrs.get("format", "ascii") == "ascii":
            data = np.array(m.group(2).split(), dtype=_DTYPES[attrs["type"]])
        else:
            data = _decode(m.group(2), _DTYPES[attrs["type"]], compressed)
        ncomp = int(attrs.get("NumberOfComponents", "1"))
        if ncomp > 1:
            data = data.reshape(-1, ncomp)
        if points is None and m.start() > pos_points >= 0 and (pos_pd < 0 or m.start() < pos_pd):
            points = data.astype(float)
        elif pos_pd >= 0 and pos_pd < m.start() < pos_pd_end and "Name" in attrs:
            arrays[attrs["Name"]] = data.astype(float)
    if points is None:
        raise ValueError(f"{path}: no points")
    m = re.search(r'NumberOfCells="(\d+)"', xml)
    arrays["__cells__"] = int(m.group(1)) if m else 0
    return points, arrays
