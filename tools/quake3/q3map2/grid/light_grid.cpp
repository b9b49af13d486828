#include "light_grid.h"

#include "cube_fit.h"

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

namespace {

// Where grid point `num` samples: its cell corner, or a nearby point out
// of solid, further out each time, as q3map2 does. Returns the cluster (-1:
// in solid everywhere tried).
int placeGridPoint(const GridLayout& grid, const BspTree& tree, size_t num, glm::vec3& origin) {
    const int bx = grid.bounds[0], by = grid.bounds[1];
    const int z = int(num / size_t(bx * by)), rem = int(num % size_t(bx * by)), y = rem / bx, x = rem % bx;
    origin = grid.mins + glm::vec3(float(x), float(y), float(z)) * grid.size;
    float p[3] = {origin.x, origin.y, origin.z};
    int cluster = tree.clusterForPoint(p, 0.125f);
    if (cluster >= 0) return cluster;
    const glm::vec3 base = origin;
    int tries = 0;
    for (float step = 0.005f; step <= 1.0f && cluster < 0; step += 0.005f, ++tries) {
        glm::vec3 r(hashUnit(num * 3 * 256 + size_t(tries) * 3) - 0.5f,
                    hashUnit(num * 3 * 256 + size_t(tries) * 3 + 1) - 0.5f,
                    hashUnit(num * 3 * 256 + size_t(tries) * 3 + 2) - 0.5f);
        origin = base + r * step * grid.size;
        float q[3] = {origin.x, origin.y, origin.z};
        cluster = tree.clusterForPoint(q, 0.125f);
    }
    return cluster;
}

// A lit cell from the light that reaches it: the main direction weighs each
// arrival by its brightness; light along it is directed, the rest a quarter
// in the ambient; the cube takes each arrival on the faces its direction
// looks through; bounced light goes into the ambient and the cube.
void finishCell(GridSample& g, const std::vector<Illuminator::PointContribution>& contribs,
                const GridSettings& settings, const GridBounceSample* bounce) {
    g.valid = true;
    glm::vec3 dirSum(0);
    for (const auto& c : contribs) dirSum += c.dir * glm::length(c.color);
    float l = glm::length(dirSum);
    glm::vec3 mainDir = l > 0 ? dirSum / l : glm::vec3(0, 0, 1);
    g.ambient = settings.ambient;
    AmbientCube& cube = g.cube;
    cube.fill(settings.ambient);
    for (const auto& c : contribs)
        for (size_t f = 0; f < 6; ++f) cube[f] += c.color * c.face[f];
    for (const auto& c : contribs) {
        // (a dot of two unit vectors may round past 1; the ambient share
        // 1 - d must not go negative)
        float d = std::min(1.0f, glm::dot(c.dir, mainDir));
        d = std::max(0.0f, settings.ambientDirectionality +
                               d * (settings.directionality - settings.ambientDirectionality));
        g.directed += c.color * d;
        g.ambient += c.color * (0.25f * (1.0f - d));
    }
    if (bounce) {
        g.ambient += bounce->mean;
        for (size_t f = 0; f < 6; ++f) cube[f] += bounce->cube[f];
    }
    g.ambient = glm::max(g.ambient, settings.minLight);
    for (auto& f : cube) f = glm::max(f, settings.minLight);
    g.dir = mainDir;
    if (settings.cubeFit) {
        g.q3map2FitError = cubeModelError(cube, g.ambient, g.directed, g.dir);
        const CubeFit fit = fitCube(cube);
        g.ambient = fit.ambient;
        g.directed = fit.directed;
        g.dir = fit.dir;
        g.fitError = fit.relativeError;
    }
}

// What every block shares: the grid lights the tree does not hold (in
// light order) and the cluster of each of the tree's lights (tree order).
struct GridLights {
    std::vector<uint8_t> untreed;  // by light index
    std::vector<int> treeClusters;
    explicit GridLights(const Illuminator& illum) : untreed(illum.lights().size(), 0) {
        const LightTree& tree = illum.lightTree();
        for (uint32_t li = 0; li < illum.lights().size(); ++li)
            untreed[li] = illum.lights()[li].grid && (tree.empty() || tree.position()[li] == ~0u);
        for (uint32_t li : tree.order()) treeClusters.push_back(illum.lights()[li].cluster);
    }
};

// One block of grid points, lit by one worker: what a point's light depends
// on (runs that share form factors, the cut it starts from) never crosses a
// block, so blocks give the same light at any thread count.
class GridBlock {
public:
    GridBlock(const GridLayout& grid, const Illuminator& illum, const GridLights& lights, size_t begin, size_t end,
              std::vector<CutCandidates>& seen)
        : grid_(grid), illum_(illum), vis_(illum.visibility()), lights_(lights), begin_(begin), seen_(seen),
          origins_(end - begin), clusters_(end - begin, -1) {
        for (size_t num = begin; num < end; ++num)
            clusters_[num - begin] = placeGridPoint(grid, vis_.tree(), num, origins_[num - begin]);
        // Lights no point of this block can receive are dropped from its
        // lists once, instead of once per point.
        for (size_t i = 0; i < origins_.size(); ++i)
            if (clusters_[i] >= 0) {
                mins_ = glm::min(mins_, origins_[i]);
                maxs_ = glm::max(maxs_, origins_[i]);
            }
    }

    // Runs of up to four points in one cluster share the light list and
    // take their area-light form factors together; the tree's lights then
    // come through each point's own cut.
    void light(std::vector<GridSample>& out, const GridSettings& settings, const GridBounce& bounce) {
        const BspTree& tree = vis_.tree();
        auto finish = [&](size_t i, const std::vector<Illuminator::PointContribution>& contribs) {
            GridBounceSample b;
            if (bounce) b = bounce(origins_[i]);
            finishCell(out[begin_ + i], contribs, settings, bounce ? &b : nullptr);
        };
        for (size_t i = 0; i < origins_.size();) {
            const int cluster = clusters_[i];
            if (cluster < 0) {
                ++i;
                continue;
            }
            if (tree.clusterCount() > 0 && cluster >= tree.clusterCount()) {
                illum_.pointContributions(origins_[i], cluster, contribs_[0]);
                finish(i, contribs_[0]);
                ++i;
                continue;
            }
            size_t run = 1;
            while (run < 4 && i + run < origins_.size() && clusters_[i + run] == cluster) ++run;
            illum_.pointContributions4({&origins_[i], run}, {&clusters_[i], run}, listFor(cluster), {contribs_, run},
                                       scratch_);
            for (size_t k = 0; k < run; ++k) {
                if (!illum_.lightTree().empty()) cutFor(i + k, contribs_[k], cluster);
                finish(i + k, contribs_[k]);
            }
            i += run;
        }
    }

    // The block's key in `store`: each cluster its points are in (in the
    // order met) and the lights listed for it.
    uint64_t key(const GridBlockStore& store) {
        std::vector<uint32_t> seq;
        std::vector<int> met;
        bool all = false;
        const BspTree& tree = vis_.tree();
        for (int cluster : clusters_) {
            if (cluster < 0 || std::find(met.begin(), met.end(), cluster) != met.end()) continue;
            met.push_back(cluster);
            if (tree.clusterCount() > 0 && cluster >= tree.clusterCount()) {
                all = true;
                continue;
            }
            seq.push_back(kClusterMarker);
            seq.push_back(uint32_t(cluster));
            const std::vector<uint32_t>& list = listFor(cluster);
            seq.insert(seq.end(), list.begin(), list.end());
        }
        return store.key(begin_, seq, !illum_.lightTree().empty(), all);
    }

private:
    static constexpr uint32_t kClusterMarker = ~0u;

    // Each cluster's lights for this block: the ones the tree does not hold
    // that may reach the block, in light order (from the lights whose
    // envelope reaches the block's box).
    const std::vector<uint32_t>& listFor(int cluster) {
        for (const auto& [c, list] : blockLists_)
            if (c == cluster) return list;
        if (!nearFound_) {
            illum_.gridLightsNear(mins_, maxs_, near_);
            nearFound_ = true;
        }
        std::vector<uint32_t> list;
        for (uint32_t li : near_) {
            if (!lights_.untreed[li]) continue;
            const Light& l = illum_.lights()[li];
            if (l.type != LightType::Sun && !vis_.clusterSees(cluster, l.cluster)) continue;
            // A point's pushed position lies within 16 units of it.
            if (vis_.mayReachBox(l, mins_, maxs_, ReceiverKind::Point, 16.0f)) list.push_back(li);
        }
        blockLists_.emplace_back(cluster, std::move(list));
        return blockLists_.back().second;
    }

    // The tree's lights a cluster sees (kept by the worker for its next blocks).
    const CutCandidates& treeVisible(int cluster) {
        for (const CutCandidates& c : seen_)
            if (c.cluster == cluster) return c;
        if (seen_.size() >= 16) seen_.erase(seen_.begin());
        CutCandidates& c = seen_.emplace_back();
        c.cluster = cluster;
        vis_.visibleCounts(cluster, lights_.treeClusters, c.prefix);
        return c;
    }

    // Point i's cut, added to its contributions. Each cut starts from the
    // one before when that was the point's neighbour along x, for up to 16
    // points (a cut is never coarsened, so a long chain would grow).
    void cutFor(size_t i, std::vector<Illuminator::PointContribution>& contribs, int cluster) {
        constexpr int kMaxChain = 16;
        const CutCandidates& cand = treeVisible(cluster);
        float known = 0;
        for (const auto& c : contribs) known += lightGray(c.color);
        const size_t num = begin_ + i;
        const bool fromLast = lastCut_ + 1 == num && num % size_t(grid_.bounds[0]) != 0 && chain_ < kMaxChain;
        chain_ = fromLast ? chain_ + 1 : 0;
        lastCut_ = num;
        illum_.pointCut(origins_[i], cand, known, fromLast, contribs, cutScratch_);
    }
    const GridLayout& grid_;
    const Illuminator& illum_;
    const LightVisibility& vis_;
    const GridLights& lights_;
    size_t begin_;
    std::vector<CutCandidates>& seen_;
    std::vector<glm::vec3> origins_;
    std::vector<int> clusters_;
    glm::vec3 mins_{kWorldEnvelope}, maxs_{-kWorldEnvelope};
    std::vector<std::pair<int, std::vector<uint32_t>>> blockLists_;
    std::vector<uint32_t> near_;
    bool nearFound_ = false;
    Illuminator::PointScratch scratch_;
    std::vector<Illuminator::PointContribution> contribs_[4];
    CutScratch cutScratch_;
    size_t lastCut_ = ~size_t(0);
    int chain_ = 0;
};

}  // namespace

std::vector<GridSample> computeGrid(const GridLayout& grid, const Illuminator& illum, const GridSettings& settings,
                                    ThreadPool& pool, Log& log, const GridBounce& bounce, GridBlockStore* store) {
    std::vector<GridSample> out(grid.points());
    Progress progress(log, "light grid", out.size());
    const GridLights lights(illum);
    std::vector<std::vector<CutCandidates>> seenBy(pool.size());
    // Points go in blocks of kBlock, the same blocks at any thread count
    // (a single thread is handed the whole range at once).
    constexpr size_t kBlock = 64;
    pool.parallelFor(out.size(), kBlock, [&](size_t begin, size_t end, unsigned thread) {
        for (size_t b = begin; b < end; b = std::min(end, (b / kBlock + 1) * kBlock)) {
            const size_t blockEnd = std::min(end, (b / kBlock + 1) * kBlock);
            GridBlock block(grid, illum, lights, b, blockEnd, seenBy[thread]);
            const std::span<GridSample> part(out.data() + b, blockEnd - b);
            uint64_t key = 0;
            if (store && !bounce) {
                key = block.key(*store);
                if (store->take(b, key, part)) {
                    progress.advance(blockEnd - b);
                    continue;
                }
            }
            block.light(out, settings, bounce);
            if (store && !bounce) store->keep(b, key, part);
            progress.advance(blockEnd - b);
        }
    });
    fillSolidCubes(grid, out);
    if (settings.cubeFit) {
        double sum = 0, worst = 0, q3map2Sum = 0;
        size_t lit = 0;
        for (const GridSample& g : out)
            if (g.valid) {
                sum += g.fitError;
                q3map2Sum += g.q3map2FitError;
                worst = std::max(worst, double(g.fitError));
                ++lit;
            }
        log.info(format("grid fitted to the ambient cubes: RMS error over the sphere %.1f%% of a cell's mean light on "
                        "average, %.1f%% at worst (%zu cells; q3map2's split %.1f%% on average)",
                        lit ? 100 * sum / double(lit) : 0.0, 100 * worst, lit, lit ? 100 * q3map2Sum / double(lit) : 0.0));
    }
    return out;
}

}  // namespace q3
