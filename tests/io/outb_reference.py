#!/usr/bin/python3
"""An independent reader of OpenFAST binary output (.outb), for fowtsim's tests.

Written from the layout OpenFAST's writer (NWTC Library, WrBinFAST) and readers (ReadFASTbinary.m,
openfast_toolbox FASTOutputFile) use, separately from fowtsim's C++ reader (io/openfast_binary_read.cpp),
with Debian's /usr/bin/python3 and numpy only. Little-endian:

    int16 FileID (1 WithTime, 2 WithoutTime, 3 NoCompressWithoutTime, 4 ChanLen_In)
    [int16 LenName, FileID 4 only; else 10]
    int32 NumOutChans (without Time), int32 NT
    FileID 1: float64 TimeScl, TimeOff      else: float64 TimeOut1, TimeIncr
    FileID != 3: float32 ColScl[NumOutChans], float32 ColOff[NumOutChans]
    int32 LenDesc, uint8 DescStr[LenDesc]
    (NumOutChans+1) names, then (NumOutChans+1) units "(unit)", LenName bytes each, space padded
    FileID 1: int32 PackedTime[NT]                 time = (PackedTime - TimeOff) / TimeScl
    data NT x NumOutChans, row by row: float64 (FileID 3) or int16 (value = (p - ColOff) / ColScl)
    FileIDs 2-4: time = TimeOut1 + TimeIncr * i

Usage:
    outb_reference.py summary FILE [CHANNEL ...]   header, shape, time grid; per channel the mean
                                                   (numpy), the first, 101st and last value
    outb_reference.py dump FILE OUT                every name, unit and value (float.hex) to OUT
The numbers quoted in tests/io/openfast_binary_test.cpp came from `summary` (see there).
"""
import sys

import numpy as np


def read_outb(path):
    raw = open(path, "rb").read()
    pos = 0

    def take(dtype, count=1):
        nonlocal pos
        dt = np.dtype(dtype).newbyteorder("<")
        n = dt.itemsize * count
        if pos + n > len(raw):
            raise ValueError("%s: truncated at byte %d" % (path, pos))
        a = np.frombuffer(raw, dtype=dt, count=count, offset=pos)
        pos += n
        return a

    file_id = int(take(np.int16)[0])
    if file_id not in (1, 2, 3, 4):
        raise ValueError("%s: FileID %d" % (path, file_id))
    len_name = int(take(np.int16)[0]) if file_id == 4 else 10
    nchan = int(take(np.int32)[0])
    nt = int(take(np.int32)[0])
    a, b = (float(x) for x in take(np.float64, 2))
    if file_id != 3:
        scl = take(np.float32, nchan).astype(np.float64)
        off = take(np.float32, nchan).astype(np.float64)
    len_desc = int(take(np.int32)[0])
    desc = bytes(take(np.uint8, len_desc)).decode("latin-1").strip()
    names = [bytes(take(np.uint8, len_name)).decode("latin-1").strip() for _ in range(nchan + 1)]
    units = [bytes(take(np.uint8, len_name)).decode("latin-1").strip() for _ in range(nchan + 1)]
    units = [u[1:-1] if u.startswith("(") and u.endswith(")") else u for u in units]
    if file_id == 1:
        time = (take(np.int32, nt).astype(np.float64) - b) / a
    else:
        time = a + b * np.arange(nt, dtype=np.float64)
    if file_id == 3:
        data = take(np.float64, nt * nchan).reshape(nt, nchan).astype(np.float64)
    else:
        data = (take(np.int16, nt * nchan).reshape(nt, nchan).astype(np.float64) - off) / scl
    if pos != len(raw):
        raise ValueError("%s: %d bytes after the data" % (path, len(raw) - pos))
    return {
        "file_id": file_id, "len_name": len_name, "nchan": nchan, "nt": nt, "t_a": a, "t_b": b,
        "desc": desc, "names": names, "units": units,
        "columns": [time] + [data[:, k] for k in range(nchan)],
    }


def summary(path, channels):
    t = read_outb(path)
    print("file_id", t["file_id"], "len_name", t["len_name"], "channels_with_time", t["nchan"] + 1, "rows", t["nt"])
    print("time: first %r increment/scale %r last %r" % (t["columns"][0][0], t["t_b"], t["columns"][0][-1]))
    print("desc:", t["desc"])
    print("names:", " ".join(t["names"]))
    print("units:", " ".join(t["units"]))
    for c in channels:
        k = t["names"].index(c)
        x = t["columns"][k]
        print("%s (%s): mean %r first %r row100 %r last %r" % (c, t["units"][k], float(np.mean(x)), x[0], x[100], x[-1]))


def dump(path, out):
    t = read_outb(path)
    with open(out, "w") as f:
        f.write("%d %d %d\n" % (t["file_id"], t["nchan"] + 1, t["nt"]))
        f.write("%s\n" % t["desc"])
        f.write("\t".join(t["names"]) + "\n")
        f.write("\t".join(t["units"]) + "\n")
        for i in range(t["nt"]):
            f.write(" ".join(float(c[i]).hex() for c in t["columns"]) + "\n")


if __name__ == "__main__":
    if len(sys.argv) >= 3 and sys.argv[1] == "summary":
        summary(sys.argv[2], sys.argv[3:])
    elif len(sys.argv) == 4 and sys.argv[1] == "dump":
        dump(sys.argv[2], sys.argv[3])
    else:
        sys.exit(__doc__)
