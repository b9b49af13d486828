#include "adaptive_samples.h"

#include <algorithm>

namespace q3 {

namespace {

constexpr float kStampThreshold = 4.0f;  // light per channel a stamp needs to be refined

bool lit(const SampleLight& s) { return s.color.x + s.color.y + s.color.z > 0.0f; }

// Whether four values (some unmapped) are worth refining: enough light, and
// neither all lit nor all dark.
bool partlyLit(const SampleLight* v, const bool* mapped) {
    glm::vec3 total(0);
    int m = 0, l = 0;
    for (int b = 0; b < 4; ++b) {
        if (!mapped[b]) continue;
        ++m;
        total += v[b].color;
        l += lit(v[b]);
    }
    if (total.x <= kStampThreshold && total.y <= kStampThreshold && total.z <= kStampThreshold) return false;
    return l != 0 && l != m;
}

// One refinement level of one luxel: four sub-samples and their light.
struct Level {
    SampleLight value[4];
    bool mapped[4] = {false, false, false, false};
    bool deeper = false;  // the next level was taken
};

// The refinement of one light over one raw lightmap, step by step.
class Refinement {
public:
    Refinement(const RawLightmap& raw, const Bsp& bsp, const BspTree& tree, const Illuminator& illum, int samples,
               float firstOffset, bool random)
        : raw_(raw), bsp_(bsp), tree_(tree), illum_(illum), samples_(samples), firstOffset_(firstOffset),
          random_(random), n_(raw.luxelCount()),
          one_(n_), marked_(n_, 0), stampSeen_(n_, 0), litFlag_(n_, 0), blocks_(raw.samples), single_(1) {}

    // Lights the luxels with light `li` alone and refines its partly lit
    // stamps; adds the result to `out`.
    void run(uint32_t li, std::span<SampleLight> out) {
        single_[0] = li;
        // Only the luxels the previous light reached need clearing.
        for (uint32_t i : touched_) {
            one_[i] = SampleLight{};
            litFlag_[i] = 0;
        }
        touched_.clear();
        illum_.illuminate(raw_.samples, raw_.flags, single_, one_, &blocks_, &touched_, &scratch_);
        bool any = false;
        for (uint32_t i : touched_) {
            litFlag_[i] = lit(one_[i]);
            any |= litFlag_[i] != 0;
        }
        std::vector<size_t> refined;
        if (any && random_) {
            std::vector<size_t> todo = partlyLitLuxels();
            randomSamples(todo, li);
            refined = std::move(todo);
        } else if (any && samples_ > 1) {
            std::vector<size_t> todo = partlyLitLuxels();
            std::vector<std::vector<Level>> levels = sampleLevels(todo);
            averageLevels(todo, levels);
            refined = std::move(todo);
        }
        // Refined luxels were all reached (they are lit or next to lit ones
        // in a stamp the light reached), so the reached list covers them
        // once the refined ones are added.
        for (size_t k : refined) touched_.push_back(uint32_t(k));
        std::sort(touched_.begin(), touched_.end());
        touched_.erase(std::unique(touched_.begin(), touched_.end()), touched_.end());
        for (uint32_t i : touched_) out[i] += one_[i];
    }

private:
    bool mappedAt(size_t i) const { return raw_.samples[i].cluster >= 0; }

    // Luxels of partly lit stamps, sorted. A stamp needs a lit luxel, so
    // only the (up to four) stamps around each lit luxel are looked at;
    // generation counters stand in for clearing the marks.
    std::vector<size_t> partlyLitLuxels() {
        const int w = raw_.width, h = raw_.height;
        ++generation_;
        std::vector<size_t> todo;
        for (uint32_t lit0 : touched_) {
            if (!litFlag_[lit0]) continue;
            int lx = int(lit0 % size_t(w)), ly = int(lit0 / size_t(w));
            for (int y = ly - 1; y <= ly; ++y)
                for (int x = lx - 1; x <= lx; ++x) {
                    if (x < 0 || y < 0 || x + 1 >= w || y + 1 >= h) continue;
                    size_t stamp = size_t(y) * size_t(w) + size_t(x);
                    if (stampSeen_[stamp] == generation_) continue;
                    stampSeen_[stamp] = generation_;
                    size_t idx[4] = {stamp, stamp + 1, stamp + size_t(w), stamp + size_t(w) + 1};
                    int litCount = litFlag_[idx[0]] + litFlag_[idx[1]] + litFlag_[idx[2]] + litFlag_[idx[3]];
                    int mappedCount = 0;
                    for (size_t i : idx) mappedCount += mappedAt(i);
                    if (litCount == mappedCount) continue;
                    SampleLight v[4];
                    bool m[4];
                    for (int b = 0; b < 4; ++b) {
                        m[b] = mappedAt(idx[b]);
                        v[b] = one_[idx[b]];
                    }
                    if (!partlyLit(v, m)) continue;
                    for (size_t i : idx)
                        if (mappedAt(i) && marked_[i] != generation_) {
                            marked_[i] = generation_;
                            todo.push_back(i);
                        }
                }
        }
        std::sort(todo.begin(), todo.end());
        return todo;
    }

    // Levels: positions a quarter luxel off centre, then an eighth, ...
    // (each level's four points are shared by the level above's four),
    // going finer where a level's stamp is itself partly lit.
    std::vector<std::vector<Level>> sampleLevels(const std::vector<size_t>& todo) {
        static const float kDirs[4][2] = {{-1, -1}, {1, -1}, {-1, 1}, {1, 1}};
        const int w = raw_.width;
        const int maxLevels = samples_ - 1;
        std::vector<std::vector<Level>> levels;  // a level is added when some luxel reaches it
        std::vector<size_t> active(todo.size());
        for (size_t k = 0; k < todo.size(); ++k) active[k] = k;
        float bias = firstOffset_;
        for (int level = 0; level < maxLevels && !active.empty(); ++level, bias *= 0.5f) {
            levels.emplace_back(todo.size());
            std::vector<SurfaceSample> subs;
            std::vector<std::pair<size_t, int>> owner;
            for (size_t k : active) {
                size_t i = todo[k];
                float fx = float(i % size_t(w)), fy = float(i / size_t(w));
                for (int b = 0; b < 4; ++b) {
                    SurfaceSample s;
                    if (!subSample(raw_, bsp_, tree_, int(i), fx + bias * kDirs[b][0], fy + bias * kDirs[b][1], s) ||
                        s.cluster < 0)
                        continue;
                    levels[size_t(level)][k].mapped[b] = true;
                    subs.push_back(s);
                    owner.emplace_back(k, b);
                }
            }
            std::vector<SampleLight> subLight(subs.size());
            illum_.illuminate(subs, raw_.flags, single_, subLight, nullptr, nullptr, &scratch_);
            for (size_t j = 0; j < subs.size(); ++j)
                levels[size_t(level)][owner[j].first].value[owner[j].second] = subLight[j];
            std::vector<size_t> next;
            if (level + 1 < maxLevels)
                for (size_t k : active) {
                    Level& L = levels[size_t(level)][k];
                    if (partlyLit(L.value, L.mapped)) {
                        L.deeper = true;
                        next.push_back(k);
                    }
                }
            active.swap(next);
        }
        return levels;
    }

    // Averages, deepest level first: each mapped sample of a level that
    // went finer averages with the finer level's mapped samples; the luxel
    // then averages with its first level.
    void averageLevels(const std::vector<size_t>& todo, std::vector<std::vector<Level>>& levels) {
        const int maxLevels = samples_ - 1;
        auto levelSum = [&](const Level& L, SampleLight& sum) {
            int count = 0;
            sum = SampleLight{};
            for (int b = 0; b < 4; ++b) {
                if (!L.mapped[b]) continue;
                sum += L.value[b];
                ++count;
            }
            return count;
        };
        for (size_t k = 0; k < todo.size(); ++k) {
            int deepest = 0;
            while (deepest + 1 < maxLevels && levels[size_t(deepest)][k].deeper) ++deepest;
            for (int level = deepest; level >= 1; --level) {
                SampleLight sum;
                int count = levelSum(levels[size_t(level)][k], sum);
                Level& up = levels[size_t(level - 1)][k];
                for (int b = 0; b < 4; ++b) {
                    if (!up.mapped[b]) continue;
                    up.value[b] += sum;
                    up.value[b] = up.value[b] / float(1 + count);
                }
            }
            SampleLight sum;
            int count = levelSum(levels[0][k], sum);
            SampleLight& v = one_[todo[k]];
            v += sum;
            v = v / float(1 + count);
        }
    }

    // -randomsamples (q3map2's): each luxel of a partly lit stamp becomes the
    // mean of `samples_` samples at random offsets, the angle uniform and the
    // radius sigma sqrt(7.5) (1 - sqrt(1 - sqrt(u))) luxels with sigma twice
    // the first offset (0.5 x -samplessearchboxsize); its own sample is
    // dropped. Each luxel's offsets are seeded by the lightmap, the luxel and
    // the light, so any thread count gives the same.
    void randomSamples(const std::vector<size_t>& todo, uint32_t li) {
        const int w = raw_.width;
        const float sigma = 2.0f * firstOffset_;
        std::vector<SurfaceSample> subs;
        std::vector<size_t> owner;
        for (size_t i : todo) {
            uint64_t state = (uint64_t(raw_.surfaces.front()) << 40) ^ (uint64_t(i) << 20) ^ uint64_t(li) ^ 0x9e3779b97f4a7c15ull;
            auto next = [&]() {
                state ^= state >> 12, state ^= state << 25, state ^= state >> 27;
                return float((state * 0x2545f4914f6cdd1dull) >> 40) / float(1ull << 24);
            };
            const float fx = float(i % size_t(w)), fy = float(i / size_t(w));
            for (int k = 0; k < samples_; ++k) {
                const float angle = 6.28318530718f * next();
                const float radius = sigma * std::sqrt(7.5f) * (1.0f - std::sqrt(1.0f - std::sqrt(next())));
                SurfaceSample s;
                if (!subSample(raw_, bsp_, tree_, int(i), fx + radius * std::cos(angle), fy + radius * std::sin(angle), s) ||
                    s.cluster < 0)
                    continue;
                subs.push_back(s);
                owner.push_back(i);
            }
        }
        std::vector<SampleLight> subLight(subs.size());
        illum_.illuminate(subs, raw_.flags, single_, subLight, nullptr, nullptr, &scratch_);
        std::vector<SampleLight> sum(todo.size());
        std::vector<int> count(todo.size(), 0);
        for (size_t j = 0, k = 0; j < subs.size(); ++j) {
            while (todo[k] != owner[j]) ++k;
            sum[k] += subLight[j];
            ++count[k];
        }
        for (size_t k = 0; k < todo.size(); ++k)
            if (count[k] > 0) one_[todo[k]] = sum[k] / float(count[k]);
    }

    const RawLightmap& raw_;
    const Bsp& bsp_;
    const BspTree& tree_;
    const Illuminator& illum_;
    const int samples_;
    const float firstOffset_;  // luxels off centre of the first level (0.25 x -samplessearchboxsize)
    const bool random_ = false;
    const size_t n_;
    std::vector<SampleLight> one_;
    std::vector<uint32_t> marked_, stampSeen_;
    uint32_t generation_ = 0;
    std::vector<uint8_t> litFlag_;
    const SampleBlocks blocks_;
    IlluminateScratch scratch_;
    std::vector<uint32_t> single_;
    std::vector<uint32_t> touched_;
};

}  // namespace

void illuminateAdaptive(const RawLightmap& raw, const Bsp& bsp, const BspTree& tree, const Illuminator& illum,
                        const std::vector<uint32_t>& lights, int samples, std::span<SampleLight> out, int searchBox,
                        bool random) {
    Refinement refinement(raw, bsp, tree, illum, samples, 0.25f * float(std::max(1, searchBox)), random);
    for (uint32_t li : lights) refinement.run(li, out);
}

}  // namespace q3
