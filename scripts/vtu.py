"""A reader of the ParaView files delfin writes (`.vtu`, raw appended binary), independent of
delfin's writer: every `DataArray` by name, as numpy arrays (one row per point for vectors).
Shared by the surface-load scripts beside it."""
import re

import numpy as np


def read_vtu(path):
    data = open(path, "rb").read()
    start = data.index(b"<AppendedData")
    base = data.index(b"_", start) + 1
    head = data[:start].decode()
    arrays = {}
    pattern = (r'<DataArray type="(\w+)" Name="(\w+)"(?: NumberOfComponents="(\d+)")?'
               r' format="appended" offset="(\d+)"')
    for kind, name, comps, offset in re.findall(pattern, head):
        offset, comps = int(offset), int(comps or 1)
        size = int(np.frombuffer(data[base + offset:base + offset + 8], dtype="<u8")[0])
        dtype = {"Float64": "<f8", "UInt64": "<u8", "Int64": "<i8", "UInt8": "u1"}[kind]
        a = np.frombuffer(data[base + offset + 8:base + offset + 8 + size], dtype=dtype)
        arrays[name] = a.reshape(-1, comps) if comps > 1 else a
    return arrays
