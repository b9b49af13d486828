// The 3x3 neighbourhood of a luxel in a raw lightmap: shared by filtering,
// filling and dirt.
#pragma once

#include <cstddef>

namespace q3 {

// Calls fn(j, dx, dy) for each luxel j of the 3x3 block around luxel i
// (i itself included) that lies inside the width x height lightmap.
template <typename Fn>
void forEachNeighbour(int width, int height, size_t i, Fn&& fn) {
    int x = int(i % size_t(width)), y = int(i / size_t(width));
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            int xx = x + dx, yy = y + dy;
            if (xx < 0 || yy < 0 || xx >= width || yy >= height) continue;
            fn(size_t(yy) * size_t(width) + size_t(xx), dx, dy);
        }
}

}  // namespace q3
