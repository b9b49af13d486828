#!/usr/bin/env python3
"""Writes the sample maps maps/*.map (Quake 3 .map format, classic brush
planes, as NetRadiant saves them). The .map files are committed; run this
after changing a map here. Each map is documented in maps/README.md and has
its named luxel checks in maps/<name>.points."""
import os
import sys

CAULK = "common/caulk"


def face(normal, point, tex, scale=0.5):
    """A brush plane through `point` with outward `normal` (axis-aligned or
    not), as three points p0 p1 p2 with normal = (p0 - p1) x (p2 - p1)."""
    n = normal
    # a: any vector perpendicular to n; b = n x a, so a x b points along n.
    a = (0, 0, 1) if abs(n[2]) < 0.9 else (1, 0, 0)
    a = cross(a, n)
    b = cross(n, a)
    p1 = point
    p0 = add(p1, mul(a, 64 / length(a)))
    p2 = add(p1, mul(b, 64 / length(b)))
    # (p0 - p1) x (p2 - p1) = a x b = n |a|^2: outward.
    pts = " ".join("( %s )" % " ".join(fmt(c) for c in p) for p in (p0, p1, p2))
    return "%s %s 0 0 0 %g %g 0 0 0" % (pts, tex, scale, scale)


def fmt(v):
    r = round(v, 6)
    return str(int(r)) if r == int(r) else repr(r)


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def add(a, b):
    return tuple(x + y for x, y in zip(a, b))


def mul(a, s):
    return tuple(x * s for x in a)


def length(a):
    return sum(x * x for x in a) ** 0.5


def box(mins, maxs, tex):
    """An axial box; `tex` is one texture or a dict by face name
    (-x +x -y +y -z +z) with "default"."""
    names = ["-x", "+x", "-y", "+y", "-z", "+z"]
    out = ["{"]
    for i, nm in enumerate(names):
        axis, sign = i // 2, (1 if i % 2 else -1)
        n = [0, 0, 0]
        n[axis] = sign
        p = list(mins if sign < 0 else maxs)
        t = tex if isinstance(tex, str) else tex.get(nm, tex.get("default", CAULK))
        out.append(face(tuple(n), tuple(p), t))
    out.append("}")
    return "\n".join(out)


def room(mins, maxs, walls, floor=None, ceiling=None, thick=16, skip=()):
    """Six brushes around the interior mins..maxs; only the inner faces are
    textured (the rest caulk). `skip` leaves out faces by name."""
    floor = floor or walls
    ceiling = ceiling or walls
    x0, y0, z0 = mins
    x1, y1, z1 = maxs
    t = thick
    parts = []
    spec = [
        ("-x", (x0 - t, y0 - t, z0 - t), (x0, y1 + t, z1 + t), "+x", walls),
        ("+x", (x1, y0 - t, z0 - t), (x1 + t, y1 + t, z1 + t), "-x", walls),
        ("-y", (x0, y0 - t, z0 - t), (x1, y0, z1 + t), "+y", walls),
        ("+y", (x0, y1, z0 - t), (x1, y1 + t, z1 + t), "-y", walls),
        ("-z", (x0, y0, z0 - t), (x1, y1, z0), "+z", floor),
        ("+z", (x0, y0, z1), (x1, y1, z1 + t), "-z", ceiling),
    ]
    for name, bmin, bmax, inner, tex in spec:
        if name in skip:
            continue
        texmap = tex if isinstance(tex, dict) else {inner: tex}
        if isinstance(tex, dict):
            texmap = {inner: tex[name]}
        parts.append(box(bmin, bmax, texmap))
    return parts


def entity(keys, brushes=()):
    out = ["{"]
    for k, v in keys:
        out.append('"%s" "%s"' % (k, v))
    for i, b in enumerate(brushes):
        out.append("// brush %d" % i)
        out.append(b)
    out.append("}")
    return "\n".join(out)


def vec(v):
    return " ".join(fmt(c) for c in v)


def patch(tex, columns):
    """patchDef2 from `columns`: a list over the first size of lists of
    (x, y, z, s, t) points."""
    w, h = len(columns), len(columns[0])
    lines = ["{", "patchDef2", "{", tex, "( %d %d 0 0 0 )" % (w, h), "("]
    for col in columns:
        lines.append("( " + " ".join("( %s )" % " ".join(fmt(c) for c in p) for p in col) + " )")
    lines += [")", "}", "}"]
    return "\n".join(lines)


def write_map(path, title, world_keys, world_brushes, entities):
    text = ["// %s" % title, "// Written by scripts/make-sample-maps.py; see maps/README.md."]
    text.append("// entity 0")
    text.append(entity([("classname", "worldspawn")] + world_keys, world_brushes))
    for i, e in enumerate(entities):
        text.append("// entity %d" % (i + 1))
        # An entity is its keys, or (keys, brushes) for a brush entity.
        text.append(entity(*e) if isinstance(e, tuple) else entity(e))
    with open(path, "w") as f:
        f.write("\n".join(text) + "\n")


def player(origin):
    return [("classname", "info_player_deathmatch"), ("origin", vec(origin)), ("angle", "0")]


def main(outdir):
    W, F = "samples/wall", "samples/floor"
    maps = {}

    maps["point_room"] = ("A closed room lit by one point light of 300 in its middle.", [], room(
        (-256, -256, 0), (256, 256, 256), W, F), [
        [("classname", "light"), ("origin", "0 0 128"), ("light", "300")],
        player((-192, -192, 32))])

    maps["spot_wall"] = ("A spot light (400, radius 64 at the target) aimed at a wall.", [], room(
        (-256, -256, 0), (256, 256, 256), W, F), [
        [("classname", "light"), ("origin", "-192 0 128"), ("light", "400"), ("target", "spot1"),
         ("radius", "64")],
        [("classname", "info_null"), ("origin", "256 0 128"), ("targetname", "spot1")],
        player((-192, -192, 32))])

    court = room((-256, -256, 0), (256, 256, 256), W, F, ceiling="samples/sky")
    court.append(box((-16, -16, 0), (16, 16, 192), {"default": W, "-z": CAULK}))
    maps["sun_courtyard"] = ("A courtyard open to a sky with a sun (200, yaw 45, 60 degrees up); a pillar "
                             "casts a shadow.", [], court, [player((-192, 192, 32))])

    lit = room((-192, -192, 0), (192, 192, 256), W, F)
    lit.append(box((-64, -64, 240), (64, 64, 256), {"-z": "samples/panel"}))
    maps["surface_light_room"] = ("A room lit only by a q3map_surfacelight ceiling panel.", [], lit,
                                  [player((-128, -128, 32))])

    grate = room((-192, -192, 0), (192, 192, 384), W, F)
    grate.append(box((-64, -64, 160), (64, 64, 164), {"+z": "samples/grate", "default": "common/nodrawnonsolid"}))
    maps["grate_room"] = ("A point light (400) above a grate that lets half the light through "
                          "(alphashadow).", [], grate, [
        [("classname", "light"), ("origin", "0 0 320"), ("light", "400")],
        player((-160, -160, 32))])

    arch = room((-256, -128, 0), (256, 128, 256), W, F)
    cols = []
    curve = [(-96, 0), (-96, 160), (0, 160), (96, 160), (96, 0)]
    for i, (x, z) in enumerate(curve):
        cols.append([(x, y, z, i / 4.0, (y + 64) / 128.0) for y in (-64, 0, 64)])
    arch.append(patch(W, cols))
    maps["patch_arch"] = ("A bezier patch arch (patchDef2, 5 x 3) with a light (100) above its crown.", [],
                          arch, [
        [("classname", "light"), ("origin", "0 0 224"), ("light", "100")],
        player((-192, -64, 32))])

    maps["trisoup_room"] = ("Two crate models (misc_model, OBJ) lit from one side: a lightmapped one\n"
                            "// (spawnflags 4, as q3map2 forces a model into lightmapped meta surfaces) and a\n"
                            "// half-size vertex-lit triangle soup (q3map2's default for models).", [],
                            room((-192, -192, 0), (192, 192, 256), W, F), [
        [("classname", "misc_model"), ("origin", "0 0 0"), ("model", "models/samples/crate.obj"),
         ("spawnflags", "4")],
        [("classname", "misc_model"), ("origin", "-100 -120 0"), ("model", "models/samples/crate.obj"),
         ("modelscale", "0.5")],
        [("classname", "light"), ("origin", "100 0 192"), ("light", "200")],
        player((-160, 160, 32))])

    maps["md3_statue"] = ("A statue OpenArena ships (misc_model, md3 from pak0.pk3, found through -fs_basepath)\n"
                          "// standing on the floor of a room, a vertex-lit triangle soup, lit by one light.", [],
                          room((-256, -256, 0), (256, 256, 320), W, F), [
        [("classname", "misc_model"), ("origin", "0 0 81"), ("angle", "45"),
         ("model", "models/mapobjects/kit89-models/liz-statue/liz-statue.md3")],
        [("classname", "light"), ("origin", "150 -150 250"), ("light", "1000")],
        player((-192, -192, 32))])

    cb = room((-128, -128, 0), (128, 128, 256),
              {"-x": "samples/white", "+x": "samples/white", "-y": "samples/red", "+y": "samples/green",
               "-z": "samples/white", "+z": "samples/white"})
    cb.append(box((-32, -32, 248), (32, 32, 256), {"-z": "samples/panel"}))
    cb.append(box((-80, -64, 0), (-16, 0, 128), "samples/white"))
    maps["cornell_box"] = ("A white box with a red (-y) and a green (+y) wall, a tall white block and a "
                           "ceiling light panel.", [], cb, [player((64, 64, 32))])

    cor = room((-512, -64, 0), (512, 64, 128),
               {"-x": W, "+x": W, "-y": W, "+y": "samples/bumpy", "-z": F, "+z": W})
    maps["bump_corridor"] = ("A corridor whose +y wall is normal mapped, with three point lights.", [], cor, [
        [("classname", "light"), ("origin", "%d 0 96" % x), ("light", "150")] for x in (-320, 0, 320)
    ] + [player((-448, 0, 32))])

    maps["bright_room"] = ("A small room with a very bright light (20000), far above the LDR range.", [],
                           room((-64, -64, 0), (64, 64, 128), W, F), [
        [("classname", "light"), ("origin", "0 0 64"), ("light", "20000")],
        player((-32, -32, 32))])

    # A mover with an origin brush: the BSP stage stores its cube relative to
    # the origin brush's centre (-96 0 96) and the engine draws it there; a
    # world cube mirrors it.
    maps["mover_room"] = ("A func_bobbing cube with an origin brush at its centre (-96 0 96), and a world\n"
                          "// cube at the mirror place (96 0 96), under one light (300).", [],
                          room((-256, -256, 0), (256, 256, 256), W, F) + [box((80, -16, 80), (112, 16, 112), W)], [
        [("classname", "light"), ("origin", "0 0 128"), ("light", "300")],
        ([("classname", "func_bobbing"), ("height", "0")],
         [box((-112, -16, 80), (-80, 16, 112), W), box((-100, -4, 92), (-92, 4, 100), "common/origin")]),
        player((-192, -192, 32))])

    # Light styles: a static light in the middle, and two spots on the floor
    # that the engine animates: style 1 with q3map2's default flicker, style
    # 2 switched on and off by worldspawn's _style2rgbGen (a square wave).
    # The second has a targetname: in the Raven formats it is a switchable
    # light (style 32, switch_style 2), which the game turns on and off.
    maps["style_room"] = ("A room with a static light (300) and two styled spots on the floor: style 1\n"
                          "// flickers (q3map2's default wave), style 2 blinks (worldspawn _style2rgbGen);\n"
                          "// the second has a targetname (a switchable light in the Raven formats).",
                          [("_style2rgbGen", "wave square 0 1 0 0.5")],
                          room((-256, -256, 0), (256, 256, 256), W, F), [
        [("classname", "light"), ("origin", "0 0 192"), ("light", "300")],
        [("classname", "light"), ("origin", "-160 0 192"), ("light", "600"), ("target", "flicker"),
         ("radius", "48"), ("style", "1")],
        [("classname", "info_null"), ("origin", "-160 0 0"), ("targetname", "flicker")],
        [("classname", "light"), ("origin", "160 0 192"), ("light", "600"), ("target", "blink"),
         ("radius", "48"), ("_style", "2"), ("targetname", "switch1")],
        [("classname", "info_null"), ("origin", "160 0 0"), ("targetname", "blink")],
        player((-192, -192, 32))])

    for name, (title, keys, brushes, ents) in maps.items():
        write_map(os.path.join(outdir, name + ".map"), title, keys, brushes, ents)
        print(os.path.join(outdir, name + ".map"))


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", "maps"))
