#!/usr/bin/env python3
"""Writes small recordings for the recording fuzzer's seed corpus (scripts/fuzz.sh).

Usage: make_recording_seeds.py OUTDIR

The layout is sim/recording.h's; these files are synthetic (a 2-dof "world" that is never
compiled), so they are a few hundred bytes and let libFuzzer mutate every field quickly. A
real recording of the smoke scenario is added by scripts/fuzz.sh next to them.
"""
import os
import struct
import sys

MAGIC = b"IRLREC\0\n"
FNV_OFFSET = 0xCBF29CE484222325
FNV_PRIME = 0x100000001B3


def fnv1a64(data: bytes) -> int:
    h = FNV_OFFSET
    for b in data:
        h = ((h ^ b) * FNV_PRIME) & 0xFFFFFFFFFFFFFFFF
    return h


def s(text: bytes) -> bytes:
    return struct.pack("<I", len(text)) + text


def recording(nq: int, nmocap: int, ticks: int, version: int = 1) -> bytes:
    b = MAGIC + struct.pack("<I", version)
    b += s(b"<mujoco/>") + s(b'{"schema_version": 1}') + s(b'{"seed": 1}')
    b += struct.pack("<iiii", nq, nmocap, 64, 48)
    for t in range(ticks):
        b += b"T" + struct.pack("<qd", t, 0.02 * t)
        b += struct.pack("<%dd" % nq, *[0.1 * i for i in range(nq)])
        b += struct.pack("<%dd" % (3 * nmocap), *([0.0] * 3 * nmocap))
        b += struct.pack("<%dd" % (4 * nmocap), *([1.0, 0.0, 0.0, 0.0] * nmocap))
        b += struct.pack("<QQ", 0x1234 + t, 0)
        b += s(b"{}" if t else b'{"phase": "start"}')
    b += b"E" + struct.pack("<q", ticks)
    return b + struct.pack("<Q", fnv1a64(b))


def main() -> None:
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    seeds = {
        "tiny_2dof_3ticks.rec": recording(2, 1, 3),
        "tiny_no_ticks.rec": recording(1, 0, 0),
    }
    for name, data in seeds.items():
        with open(os.path.join(out, name), "wb") as f:
            f.write(data)


if __name__ == "__main__":
    main()
