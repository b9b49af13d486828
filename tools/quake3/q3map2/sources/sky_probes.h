// The sky box's colour in a direction, for q3map_skyLight's suns: the six
// images <farbox>_lf, _rt, _ft, _bk, _up, _dn of the shader's skyParms, each
// cut into 64 x 64 cells; a cell's colour (its texels' mean over 255, times
// the cosine of its direction off the face's axis) stands at its direction.
// A direction's colour is the mean of the cells within 90 degrees of it,
// weighted by that cosine, counting only cells on the side of `limit`.
#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "image/image.h"

namespace q3 {

class SkyProbes {
public:
    // Empty (and a warning in `missing`) when any of the six images is not found.
    SkyProbes(const std::string& farbox, ImageCache& images, std::string* missing = nullptr);
    bool empty() const { return cells_.empty(); }
    // limit (0,0,1): only cells facing up; (0,0,-1): down; zero: all.
    glm::vec3 colorAt(const glm::vec3& direction, const glm::vec3& limit) const;

private:
    struct Cell {
        glm::vec3 color, direction;
    };
    std::vector<Cell> cells_;
};

}  // namespace q3
