// TraceScene over two native BVHs (opaque and special sets).
#include <memory>

#include "trace/native_bvh.h"
#include "trace/trace_scene.h"

namespace q3 {

namespace {

class NativeScene final : public TraceScene {
public:
    explicit NativeScene(std::shared_ptr<const TraceGeometry> g)
        : TraceScene(std::move(g)), opaque_(*geometry_, opaqueTriangles_), special_(*geometry_, specialTriangles_) {
        memoryBytes_ = opaque_.memoryBytes() + special_.memoryBytes();
    }
    const char* backendName() const override { return "native"; }
    bool occluded(const Ray& ray) const override { return opaque_.occluded(ray, *geometry_); }
    Hit closestHit(const Ray& ray, TraceSet set) const override {
        return (set == TraceSet::Opaque ? opaque_ : special_).closestHit(ray, *geometry_);
    }

private:
    NativeBvh opaque_, special_;
};

}  // namespace

std::unique_ptr<TraceScene> makeNativeScene(std::shared_ptr<const TraceGeometry> g) {
    return std::make_unique<NativeScene>(std::move(g));
}

}  // namespace q3
