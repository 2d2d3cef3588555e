#!/usr/bin/env python3
"""Write one channel of an OpenFAST binary output (.outb) as a two-column text file (time, value).

Used once to extract Wave1Elev of the r-test 5MW_OC4Semi_WSt_WavesWN baseline into
data/openfast_r_test/OC4Semi_WSt_WavesWN_Wave1Elev.txt (a record for an `elevation_series` sea);
kept so the extraction can be checked and repeated. The .outb layout is OpenFAST's ReadFASTbinary
(FileID 1: with a packed time column, 2: time from start and step, 3: float64 data without
compression, 4: 2 with the channel-name length stored): int16 data (value = (packed - offset) / scale)
except FileID 3. Usage: outb_channel_to_text.py FILE.outb CHANNEL OUT.txt [header line ...]
"""
import sys

import numpy as np


def read_outb(path):
    with open(path, "rb") as f:
        fid = int(np.fromfile(f, np.int16, 1)[0])
        len_name = int(np.fromfile(f, np.int16, 1)[0]) if fid == 4 else 10
        n_ch = int(np.fromfile(f, np.int32, 1)[0])
        n_rec = int(np.fromfile(f, np.int32, 1)[0])
        a, b = np.fromfile(f, np.float64, 2)  # FileID 1: time scale, offset; else first time, step
        if fid != 3:
            scl = np.fromfile(f, np.float32, n_ch).astype(np.float64)
            off = np.fromfile(f, np.float32, n_ch).astype(np.float64)
        len_desc = int(np.fromfile(f, np.int32, 1)[0])
        f.read(len_desc)
        names = [f.read(len_name).decode().strip() for _ in range(n_ch + 1)]  # Time first
        f.read(len_name * (n_ch + 1))  # units
        packed_time = np.fromfile(f, np.int32, n_rec) if fid == 1 else None
        if fid == 3:
            data = np.fromfile(f, np.float64, n_rec * n_ch).reshape(n_rec, n_ch)
        else:
            data = (np.fromfile(f, np.int16, n_rec * n_ch).reshape(n_rec, n_ch) - off) / scl
    t = (packed_time - b) / a if fid == 1 else a + b * np.arange(n_rec)
    return names, t, data


def main(path, channel, out, header):
    names, t, data = read_outb(path)
    if channel not in names[1:]:
        raise SystemExit(f"{path}: no channel {channel}")
    v = data[:, names.index(channel) - 1]
    with open(out, "w") as f:
        for h in header:
            f.write(f"# {h}\n")
        f.write(f"# time [s]  {channel} [m]\n")
        for ti, vi in zip(t, v):
            f.write(f"{ti:.4f} {vi:.7e}\n")


if __name__ == "__main__":
    if len(sys.argv) < 4:
        raise SystemExit(__doc__)
    main(sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:])
