#!/usr/bin/python3
"""grid-agreement.py SHIPPED.bsp RELIT.bsp: how the light grid (lump 15) of a relit
map agrees with the one it shipped with, over the cells lit in both: mean absolute
difference of the ambient and directed bytes, and the mean angle between the directions
of cells whose directed light is at least 16 in both."""
import math
import struct
import sys


def grid(path):
    d = open(path, "rb").read()
    off, length = struct.unpack_from("<ii", d, 8 + 8 * 15)
    return d[off:off + length]


def direction(lat, lng):
    a, b = lng * 2 * math.pi / 255, lat * 2 * math.pi / 255
    return (math.cos(a) * math.sin(b), math.sin(a) * math.sin(b), math.cos(b))


a, b = grid(sys.argv[1]), grid(sys.argv[2])
if len(a) != len(b):
    sys.exit("grids differ in size: %d and %d bytes" % (len(a), len(b)))
n = amb = dirc = 0
angles = []
for i in range(0, len(a), 8):
    ca, cb = a[i:i + 8], b[i:i + 8]
    if not any(ca[:6]) or not any(cb[:6]):
        continue
    n += 1
    amb += sum(abs(ca[k] - cb[k]) for k in range(3)) / 3
    dirc += sum(abs(ca[k] - cb[k]) for k in range(3, 6)) / 3
    if min(max(ca[3:6]), max(cb[3:6])) >= 16:
        u, v = direction(ca[6], ca[7]), direction(cb[6], cb[7])
        angles.append(math.degrees(math.acos(max(-1, min(1, sum(x * y for x, y in zip(u, v)))))))
print("cells lit in both: %d of %d" % (n, len(a) // 8))
print("mean |ambient diff| %.2f, mean |directed diff| %.2f (bytes)" % (amb / max(1, n), dirc / max(1, n)))
if angles:
    angles.sort()
    print("direction angle over %d cells: mean %.1f, median %.1f degrees" %
          (len(angles), sum(angles) / len(angles), angles[len(angles) // 2]))

# With a third argument, the relit map's sidecar folder (maps/<map>/ of a -hdr run): how
# the lump's light model (ambient + directed max(0, n . dir), as the engine lights an
# entity) and the ambient cubes agree for the six axis normals, over lit cells.
if len(sys.argv) > 3:
    import os

    def q3lf(path):
        d = open(path, "rb").read()
        count, comps = struct.unpack_from("<II", d, 12)
        return comps, struct.unpack_from("<%df" % (count * comps), d, 20)

    gc, g = q3lf(os.path.join(sys.argv[3], "lightgrid.q3lf"))
    cc, c = q3lf(os.path.join(sys.argv[3], "lightgrid_cube.q3lf"))
    axes = [(1, 0, 0), (-1, 0, 0), (0, 1, 0), (0, -1, 0), (0, 0, 1), (0, 0, -1)]
    diff = total = 0.0
    cells = len(g) // gc
    for i in range(cells):
        if g[i * gc + 9] < 0.5:
            continue
        amb, dcol, d = g[i * gc:i * gc + 3], g[i * gc + 3:i * gc + 6], g[i * gc + 6:i * gc + 9]
        for f, n in enumerate(axes):
            cos = max(0.0, sum(x * y for x, y in zip(n, d)))
            for k in range(3):
                model = amb[k] + dcol[k] * cos
                face = c[i * cc + f * 3 + k]
                diff += abs(model - face)
                total += face
    print("lump model against the cubes, six axis normals: mean |difference| %.1f%% of the mean face" %
          (100 * diff / max(total, 1e-9)))
