#!/usr/bin/env python3
"""Writes a copy of an episode.rec whose recorded wrist hash at one tick is wrong, with a
valid checksum, so that only the re-render check can catch it (layout: sim/recording.h,
versions 1 and 2).

  tamper_recording.py IN.rec OUT.rec TICK
"""
import struct
import sys

FNV_OFFSET, FNV_PRIME = 0xCBF29CE484222325, 0x100000001B3


def fnv1a64(data):
    h = FNV_OFFSET
    for b in data:
        h = ((h ^ b) * FNV_PRIME) & 0xFFFFFFFFFFFFFFFF
    return h


def main(argv):
    src, dst, target = argv[1], argv[2], int(argv[3])
    data = bytearray(open(src, "rb").read())
    (version,) = struct.unpack_from("<I", data, 8)
    if version not in (1, 2):
        sys.exit(f"{src}: recording version {version}: this script knows versions 1 and 2")
    pos = 8 + 4
    for _ in range(3):  # world_xml, scenario_text, meta
        (n,) = struct.unpack_from("<I", data, pos)
        pos += 4 + n
    nq, nmocap, _, _ = struct.unpack_from("<iiii", data, pos)
    pos += 16
    nv = 0
    if version >= 2:
        (nv,) = struct.unpack_from("<i", data, pos)
        pos += 4
    while data[pos] == ord("T"):
        (tick,) = struct.unpack_from("<q", data, pos + 1)
        hash_at = pos + 1 + 8 + 8 + 8 * (nq + 3 * nmocap + 4 * nmocap)
        if tick == target:
            (h,) = struct.unpack_from("<Q", data, hash_at)
            if h == 0:
                sys.exit(f"tick {target} has no recorded wrist hash")
            struct.pack_into("<Q", data, hash_at, h ^ 0x1)
            break
        pos = hash_at + 16
        if version >= 2:  # u8 stepped [f64 command[7] | u8 edited [qpos, qvel, mocap_pos, mocap_quat]]
            stepped = data[pos]
            pos += 1
            if stepped:
                pos += 8 * 7
                edited = data[pos]
                pos += 1
                if edited:
                    pos += 8 * (nq + nv + 3 * nmocap + 4 * nmocap)
        (n,) = struct.unpack_from("<I", data, pos)
        pos += 4 + n
    else:
        sys.exit(f"tick {target} not found")
    body = bytes(data[:-8])
    data[-8:] = struct.pack("<Q", fnv1a64(body))
    open(dst, "wb").write(data)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
