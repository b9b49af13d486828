#!/usr/bin/env python3
"""Luminance difference between two light stage outputs of the same map: the
light grid (lightgrid.raw, ambient + directed per cell), the faces of its
ambient cubes (lightgrid_cube.q3lf, the light arriving through each axis
direction; cells lit where they stand), vertex light (vertlight.raw, every
drawvert; lightmapped ones hold their vertex colour) and the lightmaps
(lm_NNNN.hdr pages, each surface's rectangle texel by texel when the
BSPs sit beside the folders), of a run under test against a reference run (for the
light tree, the exhaustive -nolighttree run).

  scripts/light-error.py REFERENCE_DIR TEST_DIR [--floor F]

Both folders are the maps/<map>/ sidecar folders written with -hdr. Prints,
per kind, the mean relative difference (sum |test - ref| / sum ref), the
largest relative difference |test - ref| / ref over samples whose reference
luminance is at least the floor (default 1, the grid's and lightmaps' byte
scale), and the 99.9th percentile of it; --worst N lists the N largest."""
import glob
import os
import struct
import sys


def cube_totals(folder):
    # The light arriving at each lit cell: the sum of its six faces.
    faces = cube_values(folder)
    return [sum(faces[6 * i:6 * i + 6]) for i in range(len(faces) // 6)]


def cube_values(folder):
    # lightgrid_cube.q3lf: per cell six RGB faces (0..1, here on the byte
    # scale) and a lit flag; the faces
    # of cells lit where they stand.
    data = open(os.path.join(folder, "lightgrid_cube.q3lf"), "rb").read()
    count, per = struct.unpack("<II", data[12:20])
    vals = struct.unpack("<%df" % (count * per), data[20:20 + 4 * count * per])
    out = []
    for i in range(count):
        r = vals[i * per:(i + 1) * per]
        if r[18] != 1.0:
            continue
        out.extend(255.0 * gray(r[3 * f], r[3 * f + 1], r[3 * f + 2]) for f in range(6))
    return out


def gray(r, g, b):
    return 0.299 * r + 0.587 * g + 0.114 * b


def grid_values(folder):
    data = open(os.path.join(folder, "lightgrid.raw"), "rb").read()
    n = len(data) // 24
    vals = struct.unpack("<%df" % (6 * n), data[: 24 * n])
    return [gray(vals[6 * i] + vals[6 * i + 3], vals[6 * i + 1] + vals[6 * i + 4], vals[6 * i + 2] + vals[6 * i + 5])
            for i in range(n)]


def vertex_values(folder):
    # vertlight.raw: per drawvert float32 RGB on the byte scale.
    path = os.path.join(folder, "vertlight.raw")
    if not os.path.exists(path):
        return []
    data = open(path, "rb").read()
    n = len(data) // 12
    vals = struct.unpack("<%df" % (3 * n), data[: 12 * n])
    return [gray(vals[3 * i], vals[3 * i + 1], vals[3 * i + 2]) for i in range(n)]


def read_page(path):
    # ioquake3's lm_NNNN.hdr: "\n\n\n", then float32 RGB (the last texel cut short).
    data = open(path, "rb").read()[3:]
    n = len(data) // 12
    vals = struct.unpack("<%df" % (3 * n), data[: 12 * n])
    return [gray(vals[3 * i], vals[3 * i + 1], vals[3 * i + 2]) for i in range(n)]


def lightmap_values(folder):
    vals = []
    for p in sorted(glob.glob(os.path.join(folder, "lm_*.hdr"))):
        vals.extend(read_page(p))
    return vals


def surface_rects(bsp, width=128):
    # Each lightmapped surface's page (lump 13: the eighth int32 of its
    # 104 bytes) and the texel box its drawverts' lightmap st span (lump 10,
    # 44 bytes a vertex, lightmap st at byte 20).
    data = open(bsp, "rb").read()

    def lump(i):
        return struct.unpack("<ii", data[8 + 8 * i:16 + 8 * i])

    soff, slen = lump(13)
    voff, _ = lump(10)
    rects = []
    for k in range(slen // 104):
        f = struct.unpack("<12i", data[soff + 104 * k:soff + 104 * k + 48])
        first, count, page = f[3], f[4], f[7]
        if page < 0 or count <= 0:
            rects.append((-1, 0, 0, 0, 0))
            continue
        us, vs = [], []
        for v in range(first, first + count):
            u, w = struct.unpack("<2f", data[voff + 44 * v + 20:voff + 44 * v + 28])
            us.append(u * width)
            vs.append(w * width)
        x0, y0 = int(min(us)), int(min(vs))
        x1, y1 = max(x0 + 1, int(-(-max(us) // 1))), max(y0 + 1, int(-(-max(vs) // 1)))
        rects.append((page, x0, y0, min(width, x1) - x0, min(width, y1) - y0))
    return rects


def luxel_values(ref, test):
    # The lightmaps texel by texel of each surface's own rectangle, so that
    # a different page layout (packing, uniform and shared lightmaps) does
    # not count as a difference: each reference texel is compared with the
    # texel at the same place, in proportion, of the test's rectangle.
    pages = {}

    def page(folder, n):
        key = (folder, n)
        if key not in pages:
            path = os.path.join(folder, "lm_%04d.hdr" % n)
            vals = read_page(path) if os.path.exists(path) else []
            width = int(round((len(vals) + 1) ** 0.5)) if vals else 0
            pages[key] = (vals, width)
        return pages[key]

    ra, ta = [], []
    for (rn, rx, ry, rw, rh), (tn, tx, ty, tw, th) in zip(surface_rects(ref + ".bsp"), surface_rects(test + ".bsp")):
        if rn < 0 or tn < 0 or rw <= 0 or rh <= 0 or tw <= 0 or th <= 0:
            continue
        rv, rwid = page(ref, rn)
        tv, twid = page(test, tn)
        if not rv or not tv:
            continue
        for j in range(rh):
            tj = min(th - 1, int((j + 0.5) * th / rh))
            for i in range(rw):
                ti = min(tw - 1, int((i + 0.5) * tw / rw))
                a = (ry + j) * rwid + rx + i
                b = (ty + tj) * twid + tx + ti
                if a < len(rv) and b < len(tv):
                    ra.append(rv[a])
                    ta.append(tv[b])
    return ra, ta


def report(name, ref, test, floor, worst_count=0):
    if len(ref) != len(test) or not ref:
        print("%s: %d reference samples, %d test samples" % (name, len(ref), len(test)))
        return
    diff = sum(abs(a - b) for a, b in zip(ref, test))
    total = sum(ref)
    rel = sorted(abs(b - a) / a for a, b in zip(ref, test) if a >= floor)
    mean = diff / total if total > 0 else 0.0
    worst = rel[-1] if rel else 0.0
    p999 = rel[int(0.999 * (len(rel) - 1))] if rel else 0.0
    if worst_count:
        ranked = sorted(((abs(b - a) / a, i, a, b) for i, (a, b) in enumerate(zip(ref, test)) if a >= floor), reverse=True)
        for r, i, a, b in ranked[:worst_count]:
            print("  %s %d: reference %.3f, test %.3f (%.2f%%)" % (name, i, a, b, 100 * r))
    print("%s: %d samples (%d at or above %.3g): mean %.3f%%, largest %.2f%%, 99.9th percentile %.2f%%" %
          (name, len(ref), len(rel), floor, 100 * mean, 100 * worst, 100 * p999))


def main():
    args = sys.argv[1:]
    floor = 1.0
    worst = 0
    if "--worst" in args:
        i = args.index("--worst")
        worst = int(args[i + 1])
        del args[i:i + 2]
    if "--floor" in args:
        i = args.index("--floor")
        floor = float(args[i + 1])
        del args[i:i + 2]
    if len(args) != 2:
        print(__doc__)
        sys.exit(2)
    ref, test = args
    report("grid", grid_values(ref), grid_values(test), floor, worst)
    report("cube totals", cube_totals(ref), cube_totals(test), floor, worst)
    report("cube faces", cube_values(ref), cube_values(test), floor, worst)
    if os.path.exists(os.path.join(ref, "vertlight.raw")):
        report("vertex light", vertex_values(ref), vertex_values(test), floor, worst)
    if glob.glob(os.path.join(ref, "lm_*.hdr")):
        if os.path.exists(ref.rstrip("/") + ".bsp") and os.path.exists(test.rstrip("/") + ".bsp"):
            r, t = luxel_values(ref.rstrip("/"), test.rstrip("/"))
            report("lightmaps", r, t, floor, worst)
        else:
            report("lightmap pages", lightmap_values(ref), lightmap_values(test), floor, worst)


main()
