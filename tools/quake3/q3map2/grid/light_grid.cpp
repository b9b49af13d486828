#include "light_grid.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vector_relational.hpp>

#include "common/hash_unit.h"
#include "common/progress.h"
#include "common/strings.h"

namespace q3 {

GridLayout layoutGrid(const Bsp& bsp, const glm::vec3& requestedSize) {
    GridLayout g;
    g.size = requestedSize;
    glm::vec3 requested = g.size;
    for (int i = 0; i < 3; ++i) g.size[i] = std::max(8.0f, std::floor(g.size[i]));
    if (bsp.models.empty()) return g;
    const BspModel& w = bsp.models[0];
    for (int j = 0;;) {
        size_t n = 1;
        for (int i = 0; i < 3; ++i) {
            g.mins[i] = g.size[i] * std::ceil(w.mins[i] / g.size[i]);
            float max = g.size[i] * std::floor(w.maxs[i] / g.size[i]);
            g.bounds[i] = std::max(0, int((max - g.mins[i]) / g.size[i]) + 1);
            n *= size_t(g.bounds[i]);
        }
        if (n <= kMaxGridPoints) break;
        g.size[j++ % 3] += 16.0f;
    }
    g.sizeChanged = g.size != requested;
    return g;
}

glm::vec3 evaluateCube(const AmbientCube& cube, const glm::vec3& n) {
    glm::vec3 c(0);
    for (int a = 0; a < 3; ++a) c += cube[size_t(2 * a + (n[a] < 0 ? 1 : 0))] * (n[a] * n[a]);
    return c;
}

void fillSolidCubes(const GridLayout& grid, std::vector<GridSample>& samples, int passes) {
    const int bx = grid.bounds[0], by = grid.bounds[1], bz = grid.bounds[2];
    std::vector<uint8_t> known(samples.size());
    for (size_t i = 0; i < samples.size(); ++i) known[i] = samples[i].valid;
    for (int pass = 0; pass < passes; ++pass) {
        std::vector<std::pair<size_t, AmbientCube>> filled;
        for (int z = 0; z < bz; ++z)
            for (int y = 0; y < by; ++y)
                for (int x = 0; x < bx; ++x) {
                    const size_t i = (size_t(z) * size_t(by) + size_t(y)) * size_t(bx) + size_t(x);
                    if (known[i]) continue;
                    AmbientCube sum{};
                    int n = 0;
                    const int d[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
                    for (const auto& o : d) {
                        int xx = x + o[0], yy = y + o[1], zz = z + o[2];
                        if (xx < 0 || yy < 0 || zz < 0 || xx >= bx || yy >= by || zz >= bz) continue;
                        const size_t j = (size_t(zz) * size_t(by) + size_t(yy)) * size_t(bx) + size_t(xx);
                        if (!known[j]) continue;
                        for (size_t f = 0; f < 6; ++f) sum[f] += samples[j].cube[f];
                        ++n;
                    }
                    if (n == 0) continue;
                    for (auto& f : sum) f /= float(n);
                    filled.emplace_back(i, sum);
                }
        if (filled.empty()) break;
        for (const auto& [i, cube] : filled) {
            samples[i].cube = cube;
            samples[i].cubeFilled = true;
            known[i] = 1;
        }
    }
}

std::vector<GridSample> computeGrid(const GridLayout& grid, const Illuminator& illum, const GridSettings& settings,
                                    ThreadPool& pool, Log& log, const GridBounce& bounce) {
    const LightVisibility& vis = illum.visibility();
    const BspTree& tree = vis.tree();
    const glm::vec3 ambient = settings.ambient, minGridLight = settings.minLight;
    std::vector<GridSample> out(grid.points());
    Progress progress(log, "light grid", out.size());
    const int bx = grid.bounds[0], by = grid.bounds[1];
    // The grid lights the tree does not hold, in light order.
    std::vector<uint32_t> untreed;
    for (uint32_t li = 0; li < illum.lights().size(); ++li)
        if (illum.lights()[li].grid && (illum.lightTree().empty() || illum.lightTree().position()[li] == ~0u))
            untreed.push_back(li);
    // The PVS cluster of each of the tree's lights, in tree order.
    std::vector<int> treeClusters;
    for (uint32_t li : illum.lightTree().order()) treeClusters.push_back(illum.lights()[li].cluster);
    std::vector<std::vector<CutCandidates>> seenBy(pool.size());
    // Points go in blocks of kBlock, the same blocks at any thread count
    // (a single thread is handed the whole range at once): what a point's
    // light depends on (runs that share form factors, the cut it starts
    // from) never crosses a block.
    constexpr size_t kBlock = 64;
    auto lightBlock = [&](size_t begin, size_t end, unsigned thread) {
        Illuminator::PointScratch scratch;
        std::vector<glm::vec3> origins(end - begin);
        std::vector<int> clusters(end - begin, -1);
        // Where each point samples: its cell corner, or a nearby point out of
        // solid, further out each time, as q3map2 does.
        for (size_t num = begin; num < end; ++num) {
            int z = int(num / size_t(bx * by)), rem = int(num % size_t(bx * by)), y = rem / bx, x = rem % bx;
            glm::vec3 origin = grid.mins + glm::vec3(float(x), float(y), float(z)) * grid.size;
            float p[3] = {origin.x, origin.y, origin.z};
            int cluster = tree.clusterForPoint(p, 0.125f);
            if (cluster < 0) {
                glm::vec3 base = origin;
                int tries = 0;
                for (float step = 0.005f; step <= 1.0f && cluster < 0; step += 0.005f, ++tries) {
                    glm::vec3 r(hashUnit(num * 3 * 256 + size_t(tries) * 3) - 0.5f,
                                hashUnit(num * 3 * 256 + size_t(tries) * 3 + 1) - 0.5f,
                                hashUnit(num * 3 * 256 + size_t(tries) * 3 + 2) - 0.5f);
                    origin = base + r * step * grid.size;
                    float q[3] = {origin.x, origin.y, origin.z};
                    cluster = tree.clusterForPoint(q, 0.125f);
                }
            }
            origins[num - begin] = origin;
            clusters[num - begin] = cluster;
        }
        auto finish = [&](size_t num, const std::vector<Illuminator::PointContribution>& contribs) {
            GridSample& g = out[num];
            g.valid = true;
            glm::vec3 dirSum(0);
            for (const auto& c : contribs) dirSum += c.dir * glm::length(c.color);
            float l = glm::length(dirSum);
            glm::vec3 mainDir = l > 0 ? dirSum / l : glm::vec3(0, 0, 1);
            g.ambient = ambient;
            // The cube: each arrival on the faces its direction looks through.
            AmbientCube& cube = g.cube;
            cube.fill(ambient);
            for (const auto& c : contribs)
                for (int a = 0; a < 3; ++a) {
                    float t = c.dir[a];
                    cube[size_t(2 * a + (t < 0 ? 1 : 0))] += c.color * std::fabs(t);
                }
            for (const auto& c : contribs) {
                // (a dot of two unit vectors may round past 1; the ambient
                // share 1 - d must not go negative)
                float d = std::min(1.0f, glm::dot(c.dir, mainDir));
                d = std::max(0.0f, settings.ambientDirectionality + d * (settings.directionality - settings.ambientDirectionality));
                g.directed += c.color * d;
                g.ambient += c.color * (0.25f * (1.0f - d));
            }
            if (bounce) {
                GridBounceSample b = bounce(origins[num - begin]);
                g.ambient += b.mean;
                for (size_t f = 0; f < 6; ++f) cube[f] += b.cube[f];
            }
            g.ambient = glm::max(g.ambient, minGridLight);
            for (auto& f : cube) f = glm::max(f, minGridLight);
            g.dir = mainDir;
        };
        // Lights no point of this block can receive are dropped from its
        // lists once, instead of once per point.
        glm::vec3 mins(kWorldEnvelope), maxs(-kWorldEnvelope);
        for (size_t i = 0; i < origins.size(); ++i)
            if (clusters[i] >= 0) {
                mins = glm::min(mins, origins[i]);
                maxs = glm::max(maxs, origins[i]);
            }
        // Each cluster's lights for this block: the ones the tree does not
        // hold that may reach the block, in light order, and the tree's ones
        // the cluster sees (kept by the worker for the next blocks).
        const LightTree& lightTree = illum.lightTree();
        std::vector<std::pair<int, std::vector<uint32_t>>> blockLists;
        auto listFor = [&](int cluster) -> const std::vector<uint32_t>& {
            for (const auto& [c, list] : blockLists)
                if (c == cluster) return list;
            std::vector<uint32_t> list;
            for (uint32_t li : untreed) {
                const Light& l = illum.lights()[li];
                if (l.type != LightType::Sun && !vis.clusterSees(cluster, l.cluster)) continue;
                // A point's pushed position lies within 16 units of it.
                if (vis.mayReachBox(l, mins, maxs, ReceiverKind::Point, 16.0f)) list.push_back(li);
            }
            blockLists.emplace_back(cluster, std::move(list));
            return blockLists.back().second;
        };
        std::vector<CutCandidates>& seen = seenBy[thread];
        auto treeVisible = [&](int cluster) -> const CutCandidates& {
            for (const CutCandidates& c : seen)
                if (c.cluster == cluster) return c;
            if (seen.size() >= 16) seen.erase(seen.begin());
            CutCandidates& c = seen.emplace_back();
            c.cluster = cluster;
            vis.visibleCounts(cluster, treeClusters, c.prefix);
            return c;
        };
        // Runs of up to four points in one cluster share the light list and
        // take their area-light form factors together; the tree's lights
        // then come through each point's own cut.
        std::vector<Illuminator::PointContribution> contribs[4];
        CutScratch cutScratch;
        constexpr int kMaxChain = 16;
        size_t lastCut = ~size_t(0);
        int chain = 0;
        for (size_t i = 0; i < origins.size();) {
            const int cluster = clusters[i];
            if (cluster < 0) {
                ++i;
                continue;
            }
            if (tree.clusterCount() > 0 && cluster >= tree.clusterCount()) {
                illum.pointContributions(origins[i], cluster, contribs[0]);
                finish(begin + i, contribs[0]);
                ++i;
                continue;
            }
            size_t run = 1;
            while (run < 4 && i + run < origins.size() && clusters[i + run] == cluster) ++run;
            illum.pointContributions4({&origins[i], run}, {&clusters[i], run}, listFor(cluster), {contribs, run},
                                      scratch);
            for (size_t k = 0; k < run; ++k) {
                if (!lightTree.empty()) {
                    const CutCandidates& cand = treeVisible(cluster);
                    float known = 0;
                    for (const auto& c : contribs[k]) known += lightGray(c.color);
                    // Each cut starts from the one before when that was the
                    // point's neighbour along x, for up to 16 points (a
                    // cut is never coarsened, so a long chain would grow).
                    const size_t num = begin + i + k;
                    const bool fromLast = lastCut + 1 == num && num % size_t(bx) != 0 && chain < kMaxChain;
                    chain = fromLast ? chain + 1 : 0;
                    lastCut = num;
                    illum.pointCut(origins[i + k], cand, known, fromLast, contribs[k], cutScratch);
                }
                finish(begin + i + k, contribs[k]);
            }
            i += run;
        }
        progress.advance(end - begin);
    };
    pool.parallelFor(out.size(), kBlock, [&](size_t begin, size_t end, unsigned thread) {
        for (size_t b = begin; b < end; b = std::min(end, (b / kBlock + 1) * kBlock))
            lightBlock(b, std::min(end, (b / kBlock + 1) * kBlock), thread);
    });
    fillSolidCubes(grid, out);
    return out;
}

}  // namespace q3
