#include "work_keys.h"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "bsp/entities.h"
#include "bsp/map_lights.h"
#include "bsp/srf_file.h"
#include "common/stable_hash.h"
#include "common/strings.h"

namespace q3 {

namespace {

// What the light stage reads of a drawvert: where it is, its texture
// coordinates and normal (not the lightmap coordinates or colour it writes).
void hashGeometry(StableHash& h, const Bsp& b) {
    h.value(uint32_t(b.format)).value(b.version).value(b.lightmapPageSize);
    h.values(b.shaders).values(b.planes).values(b.nodes).values(b.leafs).values(b.leafSurfaces);
    h.values(b.leafBrushes).values(b.models).values(b.brushes).values(b.brushSides).values(b.drawIndexes);
    h.values(b.fogs).values(b.visibility).values(b.raven.brushSideSurfaces);
    h.value(uint64_t(b.drawVerts.size()));
    for (const BspDrawVert& v : b.drawVerts) h.value(v.xyz).value(v.st).value(v.normal);
    h.value(uint64_t(b.surfaces.size()));
    for (const BspSurface& s : b.surfaces) {
        h.value(s.shaderNum).value(s.fogNum).value(s.surfaceType).value(s.firstVert).value(s.numVerts);
        h.value(s.firstIndex).value(s.numIndexes).value(s.lightmapVecs).value(s.patchWidth).value(s.patchHeight);
    }
}

// Every entity but the lights, without the compile record the stages add.
void hashEntities(StableHash& h, const std::vector<Entity>& entities) {
    for (const Entity& e : entities) {
        if (isLightEntity(e)) continue;
        h.text("{");
        for (const auto& [k, v] : e.pairs) {
            if (iequals(k, "_q3map2_cmdline") || iequals(k, "_q3map2_version")) continue;
            h.text(k).text(v);
        }
    }
}

void hashFileStamp(StableHash& h, const std::filesystem::path& p) {
    std::error_code ec;
    h.text(p.generic_string());
    h.value(uint64_t(std::filesystem::file_size(p, ec)));
    h.value(int64_t(std::filesystem::last_write_time(p, ec).time_since_epoch().count()));
}

// Each game source: an archive by its stamp, a folder by every file in it
// but those under maps/ (the BSPs, and what the stages write beside them)
// and the map's custom shader script, which this stage writes.
void hashGameFiles(StableHash& h, const Vfs& vfs, const std::string& map) {
    const std::string custom = toLower("scripts/q3map2_" + map + ".shader");
    for (const Vfs::Source& s : vfs.sources()) {
        const std::filesystem::path p(s.description);
        if (s.archive) {
            hashFileStamp(h, p);
            continue;
        }
        std::vector<std::filesystem::path> files;
        std::error_code ec;
        for (auto it = std::filesystem::recursive_directory_iterator(p, ec);
             !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec))
            if (it->is_regular_file(ec)) files.push_back(it->path());
        std::sort(files.begin(), files.end());
        h.text(p.generic_string());
        for (const auto& f : files) {
            const std::string rel = toLower(f.lexically_relative(p).generic_string());
            if (istartsWith(rel, "maps/") || rel == custom) continue;
            hashFileStamp(h, f);
        }
        h.text("end of folder");
    }
}

}  // namespace

void hashLight(StableHash& h, const Light& l) {
    h.value(uint32_t(l.type)).value(l.origin).value(l.normal).value(l.color).value(l.photons).value(l.add);
    h.value(l.fade).value(l.angleScale).value(l.radiusByDist).value(l.extraDist).value(l.filterRadius);
    h.value(l.falloffTolerance).value(l.envelope).value(l.planeDist).value(l.attenLinear).value(l.attenAngle);
    h.value(l.attenDistance).value(l.twoSided).value(l.fast).value(l.grid).value(l.surfaces).values(l.winding);
    h.value(l.area).value(l.radius).value(l.cluster).value(l.emitterSurface).value(l.skyShader).value(l.style);
    h.value(l.pvsMins).value(l.pvsMaxs).value(l.sourceFalloff).value(l.constantAttn).value(l.linearAttn);
    h.value(l.quadraticAttn).value(l.fadeStart).value(l.fadeEnd).value(l.sourceCone).value(l.coneInnerCos);
    h.value(l.coneOuterCos).value(l.coneExponent);
}

uint64_t inputsKey(const LightInputs& in, const std::vector<std::string>& options, const std::string& game) {
    StableHash h;
    h.text("inputs");
    hashGeometry(h, in.bsp);
    hashEntities(h, in.entities);
    h.value(in.haveSrf).text(formatSrf(in.extras, "cache"));
    if (in.vfs) hashGameFiles(h, *in.vfs, in.paths.name);
    h.text(game).value(uint64_t(options.size()));
    for (const std::string& o : options) h.text(o);
    return h.get();
}

std::vector<uint64_t> lightHashes(const std::vector<Light>& lights) {
    std::vector<uint64_t> out(lights.size());
    for (size_t i = 0; i < lights.size(); ++i) {
        StableHash h;
        hashLight(h, lights[i]);
        out[i] = h.get();
    }
    return out;
}

uint64_t rawLightKey(uint64_t inputs, uint32_t pass, uint32_t raw, const std::vector<uint64_t>& lightHashes,
                     const std::vector<uint32_t>& candidates, uint64_t treeKey) {
    StableHash h;
    h.text("raw light").value(inputs).value(pass).value(raw).value(treeKey).value(uint64_t(candidates.size()));
    for (uint32_t li : candidates) h.value(lightHashes[li]);
    return h.get();
}

uint64_t lightTreeKey(const std::vector<Light>& lights, const std::vector<uint64_t>& lightHashes) {
    StableHash h;
    h.text("tree");
    for (size_t i = 0; i < lights.size(); ++i)
        if (lights[i].type == LightType::Area) h.value(lightHashes[i]);
    return h.get();
}

std::vector<std::string> resultArguments(const std::vector<std::string>& stageArgs) {
    std::vector<std::string> out;
    for (size_t i = 0; i < stageArgs.size(); ++i) {
        if (iequals(stageArgs[i], "-incremental")) continue;
        if (iequals(stageArgs[i], "-cachedir")) {
            ++i;
            continue;
        }
        out.push_back(stageArgs[i]);
    }
    return out;
}

}  // namespace q3
