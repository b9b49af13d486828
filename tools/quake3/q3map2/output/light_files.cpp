#include "light_files.h"

#include <algorithm>
#include <cstring>
#include <fstream>

#include "bsp/bsp_file.h"
#include "common/safe_file.h"
#include "common/strings.h"
#include "hdr/hdr_files.h"
#include "hdr/rgbe.h"
#include "image/lightmap_pages.h"
#include "image/tga_write.h"

namespace q3 {

std::filesystem::path customShaderFile(const std::filesystem::path& bsp, const std::string& shaderDir) {
    return bsp.parent_path().parent_path() / shaderDir / ("q3map2_" + bsp.stem().string() + ".shader");
}

std::filesystem::path writtenFilesList(const std::filesystem::path& bsp) {
    return bsp.parent_path() / bsp.stem() / "q3light-files.txt";
}

namespace {

// The set of files a run writes, remembered by path (the BSP aside).
class OutputFiles {
public:
    void add(const std::filesystem::path& p, const std::vector<uint8_t>& bytes) {
        files_.add(p, bytes);
        written_.push_back(p.lexically_normal());
    }
    AtomicFileSet& set() { return files_; }
    const std::vector<std::filesystem::path>& written() const { return written_; }

private:
    AtomicFileSet files_{WriteFaults{}};
    std::vector<std::filesystem::path> written_;
};

std::vector<std::filesystem::path> readWrittenList(const std::filesystem::path& list) {
    std::vector<std::filesystem::path> out;
    std::ifstream f(list);
    std::string line;
    while (std::getline(f, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty() || line[0] == '#') continue;
        std::filesystem::path p(line);
        out.push_back((p.is_absolute() ? p : list.parent_path().parent_path() / p).lexically_normal());
    }
    return out;
}

std::vector<uint8_t> writtenListText(const std::vector<std::filesystem::path>& written, const std::filesystem::path& bspDir) {
    std::string text = "# Files the light stage wrote for this map besides the BSP (a relight removes the ones it\n"
                       "# no longer writes; files not named here are never touched).\n";
    for (const std::filesystem::path& p : written) {
        const std::filesystem::path rel = p.lexically_relative(bspDir);
        text += (rel.empty() ? p : rel).generic_string() + "\n";
    }
    return std::vector<uint8_t>(text.begin(), text.end());
}

// Removes what the old list names and the new run did not write.
std::vector<std::filesystem::path> removeStale(const std::vector<std::filesystem::path>& old,
                                               const std::vector<std::filesystem::path>& written) {
    std::vector<std::filesystem::path> removed;
    for (const std::filesystem::path& p : old) {
        if (std::find(written.begin(), written.end(), p) != written.end()) continue;
        std::error_code ec;
        if (std::filesystem::is_regular_file(p, ec) && std::filesystem::remove(p, ec)) removed.push_back(p);
    }
    return removed;
}

}  // namespace

std::vector<std::filesystem::path> writeLightOutputs(const LightRun& run, const LightInputs& in,
                                                     const OutputFileSettings& opt, Log& log) {
    OutputFiles files;
    const std::filesystem::path dir = opt.lightmapDir.empty() ? in.paths.bsp.parent_path() / in.paths.name
                                                              : std::filesystem::path(opt.lightmapDir);
    if (!run.external()) {
        // Pages with styled lightmaps are images too: the styled stages draw
        // them (numbered among themselves, as q3map2 numbers them).
        int index = 0;
        for (int p : run.stored.stylePages) {
            files.add(dir / format("lm_%04d.tga", index++),
                      encodeTga24(run.stored.pages[size_t(p)], run.stored.pageSize, run.stored.pageSize));
            if (opt.deluxe)
                files.add(dir / format("lm_%04d.tga", index++),
                          encodeTga24(run.stored.deluxePages[size_t(p)], run.stored.pageSize, run.stored.pageSize));
        }
    }
    if (run.external()) {
        int index = 0;
        for (size_t p = 0; p < run.stored.pages.size(); ++p) {
            files.add(dir / format("lm_%04d.tga", index++),
                      encodeTga24(run.stored.pages[p], run.stored.pageSize, run.stored.pageSize));
            if (opt.deluxe)
                files.add(dir / format("lm_%04d.tga", index++),
                          encodeTga24(run.stored.deluxePages[p], run.stored.pageSize, run.stored.pageSize));
        }
    }
    if (opt.hdr) {
        for (const auto& [name, bytes] : hdrSidecars(run, opt)) files.add(in.paths.bsp.parent_path() / in.paths.name / name, bytes);
    }
    // As q3map2's -light -export: the pages of the lump written (none when
    // the lightmaps are external).
    if (opt.exportPages && !run.external())
        for (size_t p = 0; p < run.bsp.lightmapPageCount(); ++p)
            files.add(in.paths.bsp.parent_path() / in.paths.name / lightmapPageFileName(p),
                      encodeLightmapPage(run.bsp.lightmaps.data() + p * run.bsp.lightmapPageBytes(),
                                         run.bsp.lightmapPageSize));
    if (!run.customShaderScript.empty())
        files.add(customShaderFile(in.paths.bsp, opt.shaderDir),
                  std::vector<uint8_t>(run.customShaderScript.begin(), run.customShaderScript.end()));
    const std::filesystem::path list = writtenFilesList(in.paths.bsp);
    const std::vector<std::filesystem::path> old = readWrittenList(list);
    const std::vector<std::filesystem::path> written = files.written();
    if (!written.empty()) files.set().add(list, writtenListText(written, in.paths.bsp.parent_path()));
    files.set().add(in.paths.bsp, serializeBsp(run.bsp));
    files.set().commit();
    std::vector<std::filesystem::path> removed = removeStale(old, written);
    std::error_code ec;
    if (written.empty() && std::filesystem::is_regular_file(list, ec)) {
        std::filesystem::remove(list, ec);
        std::filesystem::remove(list.parent_path(), ec);  // only when empty
    }
    if (!removed.empty()) {
        std::string names;
        for (size_t k = 0; k < removed.size() && k < 6; ++k) names += (k ? ", " : "") + removed[k].filename().string();
        if (removed.size() > 6) names += ", ...";
        log.info(format("removed %zu files an earlier light run wrote and this one does not (%s): %s", removed.size(),
                        list.string().c_str(), names.c_str()));
    }
    return removed;
}

namespace {

std::vector<uint8_t> rawFloats(const std::vector<float>& v) {
    std::vector<uint8_t> out(v.size() * 4);
    for (size_t i = 0; i < v.size(); ++i) {
        uint32_t u;
        std::memcpy(&u, &v[i], 4);
        for (int b = 0; b < 4; ++b) out[i * 4 + size_t(b)] = uint8_t(u >> (8 * b));
    }
    return out;
}

}  // namespace

using Files = std::vector<std::pair<std::string, std::vector<uint8_t>>>;

namespace {

// Per page lm_NNNN.exr (and ioquake3's lm_NNNN.hdr), then lightmaps.rgbe.
void lightmapSidecars(const LightRun& run, const OutputFileSettings& opt, Files& out) {
    const StoredLightmaps& st = run.stored;
    const int P = st.pageSize;
    RgbeSet rgbe;
    rgbe.pageSize = P;
    rgbe.layers = {"light"};
    if (opt.rnm) rgbe.layers = {"light", "rnm0", "rnm1", "rnm2"};
    const size_t texels = size_t(P) * size_t(P);
    auto appendRgbe = [&](std::vector<uint8_t>& page, const std::vector<float>& rgb) {
        size_t at = page.size();
        page.resize(at + texels * 4);
        for (size_t i = 0; i < texels; ++i) {
            auto v = encodeRgbe(rgb[i * 3], rgb[i * 3 + 1], rgb[i * 3 + 2]);
            std::memcpy(&page[at + i * 4], v.data(), 4);
        }
    };
    for (size_t k = 0; k < st.hdrPages.size(); ++k) {
        int lumpPage = int(opt.deluxe ? 2 * k : k);
        std::vector<HdrLayer> layers = {{"", st.hdrPages[k]}};
        if (opt.deluxe) layers.push_back({"deluxe", st.hdrDeluxePages[k]});
        if (opt.rnm)
            for (size_t b = 0; b < 3; ++b) layers.push_back({format("rnm%zu", b), st.hdrBasisPages[b][k]});
        out.emplace_back(format("lm_%04d.exr", lumpPage), encodeExr(P, P, layers));
        std::vector<uint8_t> page;
        appendRgbe(page, st.hdrPages[k]);
        if (opt.rnm)
            for (size_t b = 0; b < 3; ++b) appendRgbe(page, st.hdrBasisPages[b][k]);
        rgbe.pages.push_back(std::move(page));
        if (opt.ioq3Hdr && P == 128) {
            std::vector<float> scaled = st.hdrPages[k];
            for (float& f : scaled) f *= 255.0f;
            out.emplace_back(format("lm_%04d.hdr", lumpPage), encodeIoq3Hdr(scaled, P));
        }
    }
    out.emplace_back("lightmaps.rgbe", encodeRgbeSet(rgbe));
}

// vertexlight.q3lf, and with -rnm vertexrnm.q3lf.
void vertexSidecars(const LightRun& run, const OutputFileSettings& opt, Files& out) {
    std::vector<float> verts;
    verts.reserve(run.vertexes.light.size() * 3);
    for (const glm::vec3& v : run.vertexes.light)
        for (int c = 0; c < 3; ++c) verts.push_back(v[c] / 255.0f);
    out.emplace_back("vertexlight.q3lf", encodeFloatSidecar("VERT", 3, verts));
    if (opt.rnm) {
        // Per drawvert the three basis colours: a bumped vertex-lit surface's
        // own, every other vertex's flat light in all three.
        std::vector<uint8_t> own(run.vertexes.light.size(), 0);
        for (size_t si = 0; si < run.bsp.surfaces.size() && si < run.settings.size(); ++si) {
            const SurfaceSettings& ss = run.settings[si];
            if (!ss.bumped || ss.lighting != SurfaceLighting::Vertex || run.vertexes.basis[0].empty()) continue;
            const BspSurface& s = run.bsp.surfaces[si];
            for (int k = 0; k < s.numVerts; ++k) own[size_t(s.firstVert + k)] = 1;
        }
        std::vector<float> rnm;
        rnm.reserve(run.vertexes.light.size() * 9);
        for (size_t v = 0; v < run.vertexes.light.size(); ++v)
            for (size_t b = 0; b < 3; ++b) {
                const glm::vec3& c = own[v] ? run.vertexes.basis[b][v] : run.vertexes.light[v];
                for (int k = 0; k < 3; ++k) rnm.push_back(c[k] / 255.0f);
            }
        out.emplace_back("vertexrnm.q3lf", encodeFloatSidecar("VRNM", 9, rnm));
    }
}

// lightgrid.q3lf and the ambient cubes' lightgrid_cube.q3lf.
void gridSidecars(const LightRun& run, Files& out) {
    std::vector<float> grid;
    grid.reserve(run.grid.size() * 10);
    for (const GridSample& g : run.grid) {
        for (int c = 0; c < 3; ++c) grid.push_back(g.ambient[c] / 255.0f);
        for (int c = 0; c < 3; ++c) grid.push_back(g.directed[c] / 255.0f);
        for (int c = 0; c < 3; ++c) grid.push_back(g.dir[c]);
        grid.push_back(g.valid ? 1.0f : 0.0f);
    }
    out.emplace_back("lightgrid.q3lf", encodeFloatSidecar("GRID", 10, grid));
    // The ambient cubes: six RGB faces per grid point, then 1 for a point
    // lit where it stands or 0 for one in solid (its cube from neighbours).
    auto cubeFile = [](const std::vector<GridSample>& points) {
        std::vector<float> cubes;
        cubes.reserve(points.size() * 19);
        for (const GridSample& g : points) {
            for (const glm::vec3& f : g.cube)
                for (int c = 0; c < 3; ++c) cubes.push_back(f[c] / 255.0f);
            cubes.push_back(g.valid ? 1.0f : 0.0f);
        }
        return encodeFloatSidecar("CUBE", 19, cubes);
    };
    out.emplace_back("lightgrid_cube.q3lf", cubeFile(run.grid));
    // Each light style's cubes, the same layout (its light alone, no ambient).
    for (size_t k = 0; k < run.styleGrids.size() && k < run.styles.size(); ++k)
        out.emplace_back(format("lightgrid_cube_style%d.q3lf", run.styles[k].style), cubeFile(run.styleGrids[k]));
}

// ioquake3 opengl2's lightgrid.raw and vertlight.raw.
void ioq3Sidecars(const LightRun& run, const OutputFileSettings& opt, Files& out) {
    // ioquake3 opengl2 (r_hdr 1): raw little-endian floats on the byte
    // scale, sized exactly as its loader demands.
    std::vector<float> gridRaw(run.grid.size() * 6, 0.0f);
    for (size_t i = 0; i < run.grid.size(); ++i) {
        const GridSample& g = run.grid[i];
        if (!g.valid) continue;
        for (int c = 0; c < 3; ++c) {
            gridRaw[i * 6 + size_t(c)] = g.ambient[c] * opt.gridScale * opt.gridAmbientScale;
            gridRaw[i * 6 + 3 + size_t(c)] = g.directed[c] * opt.gridScale;
        }
    }
    out.emplace_back("lightgrid.raw", rawFloats(gridRaw));
    std::vector<float> vertRaw(run.vertexes.light.size() * 3, 0.0f);
    for (size_t si = 0; si < run.bsp.surfaces.size(); ++si) {
        const BspSurface& s = run.bsp.surfaces[si];
        const SurfaceSettings* ss = si < run.settings.size() ? &run.settings[si] : nullptr;
        const float scale = (ss && ss->shader ? ss->shader->vertexScale : 1.0f) * opt.vertexScale;
        for (int k = 0; k < s.numVerts; ++k) {
            const size_t v = size_t(s.firstVert + k);
            if (v >= run.vertexes.light.size()) continue;
            for (int c = 0; c < 3; ++c) vertRaw[v * 3 + size_t(c)] = run.vertexes.light[v][c] * scale;
        }
    }
    out.emplace_back("vertlight.raw", rawFloats(vertRaw));
}

}  // namespace

Files hdrSidecars(const LightRun& run, const OutputFileSettings& opt) {
    Files out;
    lightmapSidecars(run, opt, out);
    vertexSidecars(run, opt, out);
    gridSidecars(run, out);
    if (opt.ioq3Hdr) ioq3Sidecars(run, opt, out);
    return out;
}


}  // namespace q3
