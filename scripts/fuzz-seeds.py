#!/usr/bin/env python3
"""Seed inputs for the fuzz harnesses (tests/fuzz), in each harness's input
format (a selector byte where the harness has one, then the file).

  fuzz-seeds.py OUT --q3map2 BIN [--openarena DIR] [--per-kind N]

Sources: the sample maps (compiled and lit here with -hdr -rnm, giving BSPs
of IBSP and RBSP, .srf files, entity lumps, page images and HDR sidecars),
their shaders, textures and models, and with --openarena the packaged game
data (shader scripts, md3/ase models, TGA and JPG textures, small maps)."""
import argparse, io, os, pathlib, shutil, subprocess, sys, tempfile, zipfile

ROOT = pathlib.Path(__file__).resolve().parent.parent


def put(out, harness, name, data, selector=None):
    d = out / harness
    d.mkdir(parents=True, exist_ok=True)
    if selector is not None:
        data = bytes([selector]) + data
    (d / name).write_bytes(data)


def compile_samples(q3map2, work, maps):
    game = work / "baseq3"
    (game / "maps").mkdir(parents=True)
    for sub in ("scripts", "textures", "models"):
        shutil.copytree(ROOT / "maps" / sub, game / sub)
    built = []
    for m in maps:
        shutil.copy(ROOT / "maps" / (m + ".map"), game / "maps")
        bsp = game / "maps" / (m + ".bsp")
        common = [q3map2, "-fs_basepath", str(work), "-fs_game", "baseq3"]
        run = lambda *a: subprocess.run(common + list(a), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        run("-bsp", str(game / "maps" / (m + ".map")))
        run("-light", "-fast", "-hdr", "-rnm", "-bounce", "1", str(bsp))
        run("-export", str(bsp))
        if bsp.exists():
            built.append(m)
    return game, built


def from_samples(out, q3map2, n):
    with tempfile.TemporaryDirectory() as t:
        work = pathlib.Path(t)
        game, built = compile_samples(q3map2, work, ["point_room", "style_room", "bump_corridor"][:max(1, n)])
        for m in built:
            mdir = game / "maps"
            put(out, "bsp", m + ".bsp", (mdir / (m + ".bsp")).read_bytes())
            put(out, "text", m + ".srf", (mdir / (m + ".srf")).read_bytes(), 0)
            ents = subprocess.run([sys.executable, str(ROOT / "scripts" / "bsp-entities.py"), str(mdir / (m + ".bsp"))],
                                  capture_output=True).stdout
            put(out, "text", m + ".ents", ents, 2)
            for f in sorted((mdir / m).glob("*")) if (mdir / m).is_dir() else []:
                if f.suffix == ".q3lf":
                    put(out, "hdr", m + "_" + f.name, f.read_bytes(), 1)
                elif f.suffix == ".exr" and f.stat().st_size < 200000:
                    put(out, "hdr", m + "_" + f.name, f.read_bytes(), 2)
                elif f.suffix == ".rgbe" or f.name.endswith(".q3lrgbe"):
                    put(out, "hdr", m + "_" + f.name, f.read_bytes(), 0)
                elif f.suffix == ".tga" and f.name.startswith("lightmap_"):
                    put(out, "pages", m + "_" + f.name, f.read_bytes(), 0)
        for f in sorted((ROOT / "maps").glob("*.map"))[:max(2, n)]:
            put(out, "map", f.name, f.read_bytes())
        for f in sorted((ROOT / "maps" / "scripts").glob("*.shader")):
            put(out, "text", f.name, f.read_bytes(), 1)
        for f in sorted((ROOT / "maps" / "models").rglob("*.obj")):
            put(out, "model", f.name, f.read_bytes(), 2)
        textures = sorted(p for p in (ROOT / "maps" / "textures").rglob("*") if p.suffix in (".tga", ".png", ".jpg"))
        for f in textures[:n]:
            put(out, "image", f.name, f.read_bytes(), {".tga": 0, ".png": 1, ".jpg": 2}[f.suffix])
            if f.suffix == ".tga" and f.stat().st_size < 20000:
                put(out, "pages", "height_" + f.name, f.read_bytes(), 1)


def pk3_bytes(entries, compress):
    b = io.BytesIO()
    with zipfile.ZipFile(b, "w", zipfile.ZIP_DEFLATED if compress else zipfile.ZIP_STORED) as z:
        for name, data in entries:
            z.writestr(name, data)
    return b.getvalue()


def tree_record(name, data):
    n = name.encode()
    return bytes([len(n)]) + n + bytes([len(data) & 255, len(data) >> 8]) + data


def vfs_seeds(out):
    shader = (ROOT / "maps" / "scripts" / "samples.shader").read_bytes()
    put(out, "vfs", "stored.pk3", pk3_bytes([("scripts/samples.shader", shader), ("maps/x.bsp", b"IBSP")], False), 0)
    put(out, "vfs", "deflated.pk3", pk3_bytes([("scripts/samples.shader", shader), ("textures/a/b.tga", bytes(64))], True), 0)
    inner = pk3_bytes([("scripts/z.shader", b"textures/z { }")], True)
    put(out, "vfs", "tree", tree_record("scripts/samples.shader", shader[:900]) + tree_record("zz.pk3", inner) +
        tree_record("Textures/Base/A.TGA", bytes(40)), 1)


def from_openarena(out, base, n):
    paks = sorted(pathlib.Path(base, "baseoa").glob("*.pk3"))
    picked = {"shader": [], "md3": [], "ase": [], "tga": [], "jpg": [], "bsp": []}
    limits = {"shader": 40000, "md3": 40000, "ase": 60000, "tga": 20000, "jpg": 20000, "bsp": 400000}
    for pak in paks:
        with zipfile.ZipFile(pak) as z:
            for i in z.infolist():
                ext = i.filename.rsplit(".", 1)[-1].lower()
                if ext in picked and i.file_size <= limits[ext] and len(picked[ext]) < n:
                    picked[ext].append((i.filename, z.read(i)))
    for name, data in picked["shader"]:
        put(out, "text", "oa_" + name.replace("/", "_"), data, 1)
    for ext, sel in (("md3", 0), ("ase", 1)):
        for name, data in picked[ext]:
            put(out, "model", "oa_" + name.replace("/", "_"), data, sel)
    for ext, sel in (("tga", 0), ("jpg", 2)):
        for name, data in picked[ext]:
            put(out, "image", "oa_" + name.replace("/", "_"), data, sel)
    for name, data in picked["bsp"]:
        put(out, "bsp", "oa_" + name.replace("/", "_"), data)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("--q3map2", required=True)
    ap.add_argument("--openarena")
    ap.add_argument("--per-kind", type=int, default=3)
    a = ap.parse_args()
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    from_samples(out, a.q3map2, a.per_kind)
    vfs_seeds(out)
    if a.openarena and pathlib.Path(a.openarena).is_dir():
        from_openarena(out, a.openarena, a.per_kind)
    for d in sorted(out.iterdir()):
        print(f"{d.name}: {len(list(d.iterdir()))} seeds")


if __name__ == "__main__":
    main()
