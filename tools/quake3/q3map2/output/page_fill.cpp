#include "page_fill.h"
#include <cstddef>

namespace q3 {

void fillUnusedTexels(std::vector<uint8_t>& page, std::vector<uint8_t> used, int size) {
    bool any = false;
    for (uint8_t u : used) any |= u != 0;
    if (!any) return;
    std::vector<uint8_t> next = page, nextUsed = used;
    for (bool filled = true; filled;) {
        filled = false;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const size_t i = size_t(y) * size_t(size) + size_t(x);
                if (used[i]) continue;
                const int nx[4] = {(x + size - 1) % size, (x + 1) % size, x, x};
                const int ny[4] = {y, y, (y + size - 1) % size, (y + 1) % size};
                int sum[3] = {0, 0, 0}, count = 0;
                for (int k = 0; k < 4; ++k) {
                    const size_t j = size_t(ny[k]) * size_t(size) + size_t(nx[k]);
                    if (!used[j]) continue;
                    for (int c = 0; c < 3; ++c) sum[c] += page[j * 3 + size_t(c)];
                    ++count;
                }
                if (count == 0) continue;
                for (int c = 0; c < 3; ++c) next[i * 3 + size_t(c)] = uint8_t(sum[c] / count);
                nextUsed[i] = 1;
                filled = true;
            }
        page = next;
        used = nextUsed;
    }
}

void paintUnusedTexels(std::vector<uint8_t>& page, const std::vector<uint8_t>& used, int size, const uint8_t rgb[3]) {
    const size_t n = size_t(size) * size_t(size);
    for (size_t i = 0; i < n; ++i)
        if (!used[i])
            for (int c = 0; c < 3; ++c) page[i * 3 + size_t(c)] = rgb[c];
}

}  // namespace q3
