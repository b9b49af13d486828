// Writes the .srf q3map2's BSP stage would have written beside a BSP that
// came without one (every released map): per surface its shader, entity,
// shadow flags, sample size and lightmap axis, as this light stage resolves
// them. With it, upstream q3map2's light stage (which needs the .srf for its
// lightmap axes) can relight released maps side by side with this one.
//
//   srf_for_bsp -fs_basepath <path> -fs_game <mod> maps/name.bsp   (writes maps/name.srf)
#include <cstdio>

#include <algorithm>

#include "bsp/patch_mesh.h"
#include "bsp/srf_file.h"
#include "command_line.h"
#include "common/safe_file.h"
#include "light_inputs.h"
#include "surface_settings.h"
#include "world_settings.h"

using namespace q3;

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    args.insert(args.end() - (args.empty() ? 0 : 1), "-light");
    CommandLine cl = parseCommandLine(args);
    if (cl.files.size() != 1) {
        std::fprintf(stderr, "usage: srf_for_bsp [-fs_basepath P] [-fs_game G] maps/name.bsp\n");
        return 2;
    }
    Log log(false);
    LightInputs in = loadLightInputs(cl.files.front(), cl.common, log);
    if (in.haveSrf) {
        std::fprintf(stderr, "%s already exists\n", in.paths.srf.string().c_str());
        return 1;
    }
    LightOptions opt;
    std::vector<SurfaceSettings> ss = resolveSurfaceSettings(in, opt, log);
    SurfaceExtras x;
    x.defaults.sampleSize = opt.sampleSize;
    // q3map2's BSP stage writes worldspawn's ambient (_color x _ambient) as
    // the default surface's; its light stage takes the ambient from there.
    const glm::vec3 ambient = readWorldSettings(in.entities, opt.srgbColors).ambient;
    x.defaults.ambientColor = Vec3f{ambient.x, ambient.y, ambient.z};
    for (size_t i = 0; i < ss.size(); ++i) {
        SurfaceExtra e = x.defaults;
        e.shader = in.bsp.shaders[size_t(in.bsp.surfaces[i].shaderNum)].name;
        e.entity = ss[i].entity;
        e.castShadows = ss[i].castShadows;
        e.receiveShadows = ss[i].receiveShadows;
        if (ss[i].lighting == SurfaceLighting::Lightmap) {
            e.sampleSize = ss[i].sampleSize;
            glm::vec3 n = ss[i].planeNormal;
            Vec3f axis{0, 0, 0};
            axis[ss[i].axis] = n[ss[i].axis] < 0 ? -1.0f : 1.0f;
            const BspSurface& bs = in.bsp.surfaces[i];
            if (bs.surfaceType != SurfacePatch) e.lightmapAxis = axis;
            // Patches as q3map2's BSP stage: a flat one by its plane, a curved
            // one by the axis all its normals face, if any.
            else if (bs.lightmapVecs[2].x != 0 || bs.lightmapVecs[2].y != 0 || bs.lightmapVecs[2].z != 0)
                e.lightmapAxis = srfPlaneAxis(bs.lightmapVecs[2]);
            else
                e.lightmapAxis = srfCurvedPatchAxis(&in.bsp.drawVerts[size_t(bs.firstVert)], size_t(bs.numVerts));
        }
        if (in.bsp.surfaces[i].surfaceType == SurfacePatch) {
            const BspSurface& bs = in.bsp.surfaces[i];
            const BspDrawVert* c = &in.bsp.drawVerts[size_t(bs.firstVert)];
            e.longestCurve = std::max(patchLongestCurve(c, bs.patchWidth, bs.patchHeight, true),
                                      patchLongestCurve(c, bs.patchWidth, bs.patchHeight, false));
        }
        if (ss[i].lighting != SurfaceLighting::Lightmap) e.sampleSize = 0;
        x.surfaces.push_back(e);
    }
    std::string text = formatSrf(x, "written by srf_for_bsp for " + in.paths.bsp.filename().string());
    writeFileAtomic(in.paths.srf, std::vector<uint8_t>(text.begin(), text.end()));
    std::printf("wrote %s (%zu surfaces)\n", in.paths.srf.string().c_str(), x.surfaces.size());
    return 0;
}
