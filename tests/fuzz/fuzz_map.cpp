// .map text (Quake 3, Valve 220 and brush primitives, patches): refused
// with MapError naming the line, or every brush side has a plane or a
// "collinear" answer.
#include "fuzz/fuzz_target.h"

#include "map/map_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        q3::MapFile map = q3::parseMap(std::string(reinterpret_cast<const char*>(data), size), "fuzz.map");
        size_t planes = 0;
        for (const q3::MapEntity& e : map.entities) {
            planes += e.classname().size();
            for (const q3::MapBrush& b : e.brushes)
                for (const q3::MapBrushSide& s : b.sides) {
                    glm::dvec3 n;
                    double d = 0;
                    planes += q3::sidePlane(s, n, d);
                }
        }
        return int(planes & 0);
    } catch (const q3::MapError&) {
    }
    return 0;
}
