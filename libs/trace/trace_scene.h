// One interface for every ray query of the light stage. Backends implement
// the two primitives (any-hit occlusion and closest hit, each against the
// opaque or the special set); transmission and sky queries are built on
// them here, so every backend answers them the same way.
#pragma once

#include <memory>
#include <span>
#include <string>

#include "trace/trace_types.h"

namespace q3 {

enum class TraceSet { Opaque, Special };

class TraceScene {
public:
    virtual ~TraceScene() = default;
    virtual const char* backendName() const = 0;

    // Any hit on opaque triangles in (tmin, tmax)?
    virtual bool occluded(const Ray& ray) const = 0;
    // Closest hit within (tmin, tmax) on one set.
    virtual Hit closestHit(const Ray& ray, TraceSet set) const = 0;
    // Closest hit on all triangles.
    Hit closestHitAll(const Ray& ray) const;

    // Batches (the light loops trace many rays at once).
    virtual void occludedBatch(std::span<const Ray> rays, std::span<uint8_t> out) const;
    virtual void closestHitBatch(std::span<const Ray> rays, TraceSet set, std::span<Hit> out) const;

    // Light travelling from ray.origin to origin + dir * tmax: opaque
    // triangles block; alpha-shadow and filter surfaces tint; sky blocks.
    Transmission transmission(const Ray& ray) const;
    // A sun or sky ray: must reach a sky surface (any, or `skyShader` when it
    // is >= 0) before any opaque one, tinted by what it passes through.
    Transmission toSky(const Ray& ray, int skyShader = -1) const;
    // The same answers for many rays, with the opaque tests batched.
    void transmissionBatch(std::span<const Ray> rays, std::span<Transmission> out) const;
    void toSkyBatch(std::span<const Ray> rays, int skyShader, std::span<Transmission> out) const;

    const TraceGeometry& geometry() const { return *geometry_; }
    size_t memoryBytes() const { return memoryBytes_; }
    bool hasSpecial() const { return specialCount_ > 0; }

protected:
    explicit TraceScene(std::shared_ptr<const TraceGeometry> g);
    // Triangle lists per set (indices into geometry().triangles).
    std::vector<uint32_t> opaqueTriangles_, specialTriangles_;
    std::shared_ptr<const TraceGeometry> geometry_;
    size_t memoryBytes_ = 0;
    size_t specialCount_ = 0;

private:
    // Walks special-set hits along the ray up to `limit`, multiplying colour.
    // Returns the distance of the first sky hit (or -1), filling `out`.
    float walkSpecial(const Ray& ray, Transmission& out, bool stopAtSky, int skyShader) const;
    // The same walk given the ray's first special hit already found.
    float walkSpecialFrom(const Ray& ray, Hit first, Transmission& out, bool stopAtSky, int skyShader) const;
    // Walks many rays, their first hits found in one batch; tSky as above.
    void walkSpecialBatch(std::span<const Ray> rays, std::span<Transmission> out, bool stopAtSky, int skyShader,
                          std::span<float> tSky) const;
};

enum class TraceBackendKind { Embree, Native };

bool embreeAvailable();
// Builds a scene; throws std::runtime_error when Embree was asked for and is
// not built in.
std::unique_ptr<TraceScene> buildTraceScene(std::shared_ptr<const TraceGeometry> geometry,
                                            TraceBackendKind kind);

}  // namespace q3
