#!/usr/bin/env python3
"""Checks that a PNG (a browser screenshot) is not blank, with only the standard library.

  png_check.py FILE [--min-colours N] [--min-nonwhite F]
      exit 0 when the image has at least N distinct colours and a fraction >= F of pixels
      that are not (near) white; prints the figures either way.
  png_check.py FILE --crop Y0 Y1 OUT.png
      writes rows [Y0, Y1) to OUT.png (to look at part of a tall screenshot).

Decodes 8-bit greyscale, RGB, RGBA, grey+alpha and palette PNGs, non-interlaced (what
chromium writes).
"""
import struct
import sys
import zlib


def read_png(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG file")
    pos, idat, palette = 8, [], None
    width = height = depth = ctype = interlace = None
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            width, height, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
        elif kind == b"PLTE":
            palette = [tuple(body[i:i + 3]) for i in range(0, len(body), 3)]
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
    if width is None:
        raise ValueError(f"{path}: no IHDR")
    if depth != 8 or interlace != 0:
        raise ValueError(f"{path}: only 8-bit non-interlaced PNGs are supported (depth {depth}, interlace {interlace})")
    channels = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}[ctype]
    raw = zlib.decompress(b"".join(idat))
    stride = width * channels
    rows, prev = [], bytearray(stride)
    i = 0
    for _ in range(height):
        ftype = raw[i]
        line = bytearray(raw[i + 1:i + 1 + stride])
        i += 1 + stride
        bpp = channels
        if ftype == 1:
            for x in range(bpp, stride):
                line[x] = (line[x] + line[x - bpp]) & 0xFF
        elif ftype == 2:
            for x in range(stride):
                line[x] = (line[x] + prev[x]) & 0xFF
        elif ftype == 3:
            for x in range(stride):
                left = line[x - bpp] if x >= bpp else 0
                line[x] = (line[x] + ((left + prev[x]) >> 1)) & 0xFF
        elif ftype == 4:
            for x in range(stride):
                a = line[x - bpp] if x >= bpp else 0
                b = prev[x]
                c = prev[x - bpp] if x >= bpp else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[x] = (line[x] + pred) & 0xFF
        elif ftype != 0:
            raise ValueError(f"{path}: bad filter type {ftype}")
        rows.append(bytes(line))
        prev = line

    def rgb(row):
        if ctype == 2:
            return [row[x:x + 3] for x in range(0, stride, 3)]
        if ctype == 6:
            return [row[x:x + 3] for x in range(0, stride, 4)]
        if ctype == 0:
            return [bytes((v, v, v)) for v in row]
        if ctype == 4:
            return [bytes((row[x],) * 3) for x in range(0, stride, 2)]
        return [bytes(palette[v]) for v in row]

    return width, height, [rgb(r) for r in rows]


def write_png(path, rows):
    height, width = len(rows), len(rows[0])
    raw = b"".join(b"\x00" + b"".join(r) for r in rows)

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)) +
                chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b""))


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 2
    path = argv[1]
    width, height, rows = read_png(path)
    if "--crop" in argv:
        k = argv.index("--crop")
        y0, y1, out = int(argv[k + 1]), int(argv[k + 2]), argv[k + 3]
        write_png(out, rows[max(0, y0):min(height, y1)])
        return 0
    min_colours = int(argv[argv.index("--min-colours") + 1]) if "--min-colours" in argv else 8
    min_nonwhite = float(argv[argv.index("--min-nonwhite") + 1]) if "--min-nonwhite" in argv else 0.01
    colours = set()
    nonwhite = 0
    for r in rows:
        for p in r:
            colours.add(p)
            if p[0] < 240 or p[1] < 240 or p[2] < 240:
                nonwhite += 1
    frac = nonwhite / float(width * height)
    ok = len(colours) >= min_colours and frac >= min_nonwhite
    print(f"{path}: {width}x{height}, {len(colours)} distinct colours, {frac:.2%} non-white pixels: "
          f"{'not blank' if ok else 'BLANK'} (need >= {min_colours} colours, >= {min_nonwhite:.2%} non-white)")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
