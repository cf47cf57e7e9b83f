#!/usr/bin/env python3
"""Renders every glTF sample model of a folder with `curtain render` and default settings, checks
that none comes out black or blown out, and writes one contact sheet (PNG, models in name order,
left to right, top to bottom) and its index (Markdown). Standard library only.

Usage: gltf_gallery.py CURTAIN GLTF_DIR OUT_PNG [--size WxH] [--spp N] [--columns C] [--check]
                      [--skip-missing]

The default sky lights a glTF model but the camera sees its black background behind it
(docs/environment.md), so a tile is judged by its lit pixels, those brighter than 8 of 255 in
some channel: it is black when under 1% of its pixels are lit or their mean sRGB value is below
0.03, blown out when 10% or more of the lit pixels are white in every channel (>= 252 of 255);
with --check the script exits 1 when any model is refused, black or blown out."""
import argparse
import os
import struct
import subprocess
import sys
import tempfile
import zlib


def read_png(path):
    """(width, height, rows of RGB byte triples) of an 8-bit RGB or RGBA PNG."""
    data = open(path, 'rb').read()
    if data[:8] != b'\x89PNG\r\n\x1a\n':
        raise ValueError(path + ': not a PNG')
    pos, idat, width, height, bpp = 8, b'', 0, 0, 0
    while pos < len(data):
        n, kind = struct.unpack('>I4s', data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        if kind == b'IHDR':
            width, height, depth, ctype = struct.unpack('>IIBB', body[:10])
            if depth != 8 or ctype not in (2, 6):
                raise ValueError(path + ': only 8-bit RGB or RGBA')
            bpp = 3 if ctype == 2 else 4
        elif kind == b'IDAT':
            idat += body
        pos += 12 + n
    raw, stride = zlib.decompress(idat), width * bpp
    prev, rows = bytearray(stride), []
    for y in range(height):
        f = raw[y * (stride + 1)]
        row = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = row[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                row[i] = (row[i] + a) & 255
            elif f == 2:
                row[i] = (row[i] + b) & 255
            elif f == 3:
                row[i] = (row[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                row[i] = (row[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(bytes(row[i] for i in range(stride) if i % bpp < 3))
        prev = row
    return width, height, rows


def write_png(path, width, height, rows):
    """An 8-bit RGB PNG from `height` rows of 3 * width bytes."""
    raw = b''.join(b'\x00' + r for r in rows)

    def chunk(kind, body):
        return struct.pack('>I', len(body)) + kind + body + struct.pack(
            '>I', zlib.crc32(kind + body) & 0xffffffff)

    with open(path, 'wb') as f:
        f.write(b'\x89PNG\r\n\x1a\n')
        f.write(chunk(b'IHDR', struct.pack('>IIBBBBB', width, height, 8, 2, 0, 0, 0)))
        f.write(chunk(b'IDAT', zlib.compress(raw, 9)))
        f.write(chunk(b'IEND', b''))


def model_files(folder):
    """(name, file) per model folder: its glTF-Binary .glb, else its glTF .gltf."""
    out = []
    for model in sorted(os.listdir(folder)):
        for variant in ('glTF-Binary', 'glTF'):
            d = os.path.join(folder, model, variant)
            if os.path.isdir(d):
                files = sorted(f for f in os.listdir(d) if f.endswith(('.glb', '.gltf')))
                if files:
                    out.append((model, os.path.join(d, files[0])))
                    break
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('curtain')
    ap.add_argument('folder')
    ap.add_argument('out')
    ap.add_argument('--size', default='160x120')
    ap.add_argument('--spp', default='16')
    ap.add_argument('--columns', type=int, default=6)
    ap.add_argument('--check', action='store_true')
    ap.add_argument('--skip-missing', action='store_true',
                    help='exit 77 (a skip for CTest) when the folder does not exist')
    args = ap.parse_args()
    if args.skip_missing and not os.path.isdir(args.folder):
        print('gltf_gallery: %s not found: skipped' % args.folder)
        return 77
    w, h = (int(v) for v in args.size.split('x'))
    models = model_files(args.folder)
    if not models:
        print('gltf_gallery: no models under ' + args.folder, file=sys.stderr)
        return 1
    tmp = tempfile.mkdtemp()
    env = dict(os.environ)
    env.setdefault('XDG_RUNTIME_DIR', tmp)
    tiles, problems, index = [], [], []
    for name, path in models:
        png = os.path.join(tmp, name + '.png')
        r = subprocess.run([args.curtain, 'render', path, '-o', png, '--size', args.size,
                            '--spp', args.spp, '--quiet'], capture_output=True, text=True,
                           env=env, timeout=600)
        if r.returncode != 0:
            last = (r.stderr.strip().splitlines() or ['?'])[-1]
            problems.append('%s: refused: %s' % (name, last))
            tiles.append([bytes(3 * w)] * h)
            index.append('| %d | %s | refused | %s |' % (len(index) + 1, name, last))
            continue
        _, _, rows = read_png(png)
        pixels = [r_[i:i + 3] for r_ in rows for i in range(0, len(r_), 3)]
        lit = [p for p in pixels if max(p) > 8]
        covered = len(lit) / len(pixels)
        mean = sum(sum(p) for p in lit) / (3 * 255.0 * len(lit)) if lit else 0.0
        white = sum(1 for p in lit if min(p) >= 252) / len(lit) if lit else 0.0
        verdict = ('black' if covered < 0.01 or mean < 0.03 else
                   'blown out' if white >= 0.10 else 'ok')
        if verdict != 'ok':
            problems.append('%s: %s (lit %.1f%%, mean %.3f, white %.1f%%)' % (
                name, verdict, 100 * covered, mean, 100 * white))
        # Warnings name the file by its path; the index names it by its file name.
        warnings = [l.replace(path, os.path.basename(path)) for l in r.stderr.splitlines()
                    if 'warning' in l]
        index.append('| %d | %s | %s, lit %.1f%%, mean %.3f, white %.1f%% | %s |' % (
            len(index) + 1, name, verdict, 100 * covered, mean, 100 * white,
            '; '.join(l.split(': ', 2)[-1] for l in warnings) or '-'))
        tiles.append(rows)
        print('%-32s %-9s lit %5.1f%%  mean %.3f  white %5.1f%%' % (
            name, verdict, 100 * covered, mean, 100 * white))
    cols = max(1, args.columns)
    nrows = (len(tiles) + cols - 1) // cols
    sheet = []
    for ty in range(nrows):
        for y in range(h):
            line = b''
            for tx in range(cols):
                k = ty * cols + tx
                line += tiles[k][y] if k < len(tiles) else bytes([240]) * (3 * w)
            sheet.append(line)
    write_png(args.out, cols * w, nrows * h, sheet)
    with open(os.path.splitext(args.out)[0] + '.md', 'w') as f:
        f.write('# glTF sample models, default settings (%s, %s spp)\n\n' % (args.size, args.spp))
        f.write('Tiles left to right, top to bottom, %d per row.\n\n' % cols)
        f.write('| tile | model | verdict | warnings |\n|---|---|---|---|\n')
        f.write('\n'.join(index) + '\n')
    print('gltf_gallery: %d models, %d plausible; wrote %s' % (
        len(models), len(models) - len(problems), args.out))
    for p in problems:
        print('  ' + p)
    return 1 if args.check and problems else 0


if __name__ == '__main__':
    sys.exit(main())
