// The files a light run writes: the BSP, external lightmap pages and the
// -hdr sidecars (docs/formats.md), through one atomic file set.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "light_inputs.h"
#include "light_options.h"
#include "light_run.h"

namespace q3 {

// What the writers read of the options.
struct OutputFileSettings {
    std::string lightmapDir;  // -lightmapdir; empty: maps/<map>/
    bool deluxe = false, hdr = false, rnm = false;
    bool ioq3Hdr = true;      // with -hdr: ioquake3 opengl2's loose files
    float gridScale = 1, gridAmbientScale = 1, vertexScale = 1;  // their raw floats are scaled as the bytes are
    bool exportPages = false;  // -export: lump 14's pages as maps/<map>/lightmap_NNNN.tga
    std::string shaderDir = "scripts";  // custom shaders: <shaderDir>/q3map2_<map>.shader beside maps/
    static OutputFileSettings from(const LightOptions& o) {
        return {o.lightmapDir, o.deluxe, o.hdr, o.rnm, o.ioq3Hdr, o.gridScale, o.gridAmbientScale, o.vertexScale,
                o.exportLightmaps, o.shaderDir};
    }
};

// Where q3map2 puts a map's custom shaders: <shaderDir>/q3map2_<map>.shader
// in the folder above the BSP's.
std::filesystem::path customShaderFile(const std::filesystem::path& bsp, const std::string& shaderDir);

// Writes the BSP (and external lightmaps, the custom shader script and the
// -hdr sidecars) through one atomic file set. The files other than the BSP
// are listed in maps/<map>/q3light-files.txt; files an earlier run listed
// there that this run does not write (-hdr sidecars of a run with -hdr,
// pages of a run with more of them, a custom shader script no longer made)
// are removed after the new files are in place, and named in `log`. A file
// this stage did not list is never touched. Returns the files removed.
std::vector<std::filesystem::path> writeLightOutputs(const LightRun& run, const LightInputs& in,
                                                     const OutputFileSettings& opt, Log& log);

// The list of files a light run wrote beside the BSP (one path a line,
// relative to the BSP's folder, after comment lines starting with #).
std::filesystem::path writtenFilesList(const std::filesystem::path& bsp);

// The -hdr sidecars (file name inside maps/<map>/ and contents).
std::vector<std::pair<std::string, std::vector<uint8_t>>> hdrSidecars(const LightRun& run,
                                                                      const OutputFileSettings& opt);

}  // namespace q3
