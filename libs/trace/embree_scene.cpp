// TraceScene over Embree 3: one static, robust scene per set, with a
// context filter that only runs for rays that ignore their own surface.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include "trace/trace_scene.h"

#ifdef Q3L_HAVE_EMBREE
#include <embree3/rtcore.h>
#endif

namespace q3 {

#ifdef Q3L_HAVE_EMBREE

bool embreeAvailable() { return true; }

namespace {

struct FilterContext {
    RTCIntersectContext base;  // must come first: Embree hands this pointer back
    const Ray* ray;
    const TraceGeometry* geometry;
    const std::vector<uint32_t>* ids;
};

void selfFilter(const RTCFilterFunctionNArguments* args) {
    const FilterContext* ctx = reinterpret_cast<const FilterContext*>(args->context);
    if (!ctx->ray || ctx->ray->ignoreSurface == UINT32_MAX) return;
    for (unsigned i = 0; i < args->N; ++i) {
        if (args->valid[i] != -1) continue;
        unsigned prim = RTCHitN_primID(args->hit, args->N, i);
        float t = RTCRayN_tfar(args->ray, args->N, i);
        if (ignoresHit(*ctx->ray, *ctx->geometry, (*ctx->ids)[prim], t)) args->valid[i] = 0;
    }
}

class EmbreeScene final : public TraceScene {
public:
    explicit EmbreeScene(std::shared_ptr<const TraceGeometry> g) : TraceScene(std::move(g)) {
        // One build thread keeps the BVH, and with it the choice between
        // exactly coincident triangles, the same on every run.
        device_ = rtcNewDevice("threads=1,verbose=0");
        if (!device_)
            throw std::runtime_error(rtcGetDeviceError(nullptr) == RTC_ERROR_OUT_OF_MEMORY
                                         ? "Embree could not start: out of memory (give the process more memory, "
                                           "or -trace native)"
                                         : "Embree could not start a device (-trace native traces without it)");
        rtcSetDeviceMemoryMonitorFunction(
            device_,
            [](void* user, ssize_t bytes, bool) {
                static_cast<std::atomic<int64_t>*>(user)->fetch_add(bytes);
                return true;
            },
            &memory_);
        opaque_ = build(opaqueTriangles_);
        special_ = build(specialTriangles_);
        memoryBytes_ = size_t(std::max<int64_t>(0, memory_.load()));
    }
    ~EmbreeScene() override {
        if (opaque_) rtcReleaseScene(opaque_);
        if (special_) rtcReleaseScene(special_);
        if (device_) rtcReleaseDevice(device_);
    }
    const char* backendName() const override { return "embree"; }

    bool occluded(const Ray& ray) const override {
        FilterContext ctx = context(&ray, opaqueTriangles_);
        RTCRay r = toRtc(ray);
        rtcOccluded1(opaque_, &ctx.base, &r);
        return r.tfar == -INFINITY;
    }

    Hit closestHit(const Ray& ray, TraceSet set) const override {
        const auto& ids = set == TraceSet::Opaque ? opaqueTriangles_ : specialTriangles_;
        FilterContext ctx = context(&ray, ids);
        RTCRayHit rh;
        rh.ray = toRtc(ray);
        rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
        rtcIntersect1(set == TraceSet::Opaque ? opaque_ : special_, &ctx.base, &rh);
        Hit h;
        if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
            h.hit = true;
            h.t = rh.ray.tfar;
            h.triangle = ids[rh.hit.primID];
            h.u = rh.hit.u;
            h.v = rh.hit.v;
        }
        return h;
    }

    void occludedBatch(std::span<const Ray> rays, std::span<uint8_t> out) const override {
        constexpr size_t kChunk = 256;
        RTCRay buf[kChunk];
        for (size_t base = 0; base < rays.size(); base += kChunk) {
            size_t n = std::min(kChunk, rays.size() - base);
            bool anyFilter = false;
            for (size_t i = 0; i < n; ++i) {
                buf[i] = toRtc(rays[base + i]);
                anyFilter |= rays[base + i].ignoreSurface != UINT32_MAX;
            }
            if (anyFilter) {  // the filter needs each ray's own settings
                for (size_t i = 0; i < n; ++i) out[base + i] = occluded(rays[base + i]) ? 1 : 0;
                continue;
            }
            FilterContext ctx = context(nullptr, opaqueTriangles_);
            rtcOccluded1M(opaque_, &ctx.base, buf, unsigned(n), sizeof(RTCRay));
            for (size_t i = 0; i < n; ++i) out[base + i] = buf[i].tfar == -INFINITY ? 1 : 0;
        }
    }

    void closestHitBatch(std::span<const Ray> rays, TraceSet set, std::span<Hit> out) const override {
        const auto& ids = set == TraceSet::Opaque ? opaqueTriangles_ : specialTriangles_;
        RTCScene scene = set == TraceSet::Opaque ? opaque_ : special_;
        constexpr size_t kChunk = 128;
        RTCRayHit buf[kChunk];
        for (size_t base = 0; base < rays.size(); base += kChunk) {
            size_t n = std::min(kChunk, rays.size() - base);
            bool anyFilter = false;
            for (size_t i = 0; i < n; ++i) {
                buf[i].ray = toRtc(rays[base + i]);
                buf[i].hit.geomID = RTC_INVALID_GEOMETRY_ID;
                buf[i].hit.primID = RTC_INVALID_GEOMETRY_ID;
                anyFilter |= rays[base + i].ignoreSurface != UINT32_MAX;
            }
            if (anyFilter) {
                for (size_t i = 0; i < n; ++i) out[base + i] = closestHit(rays[base + i], set);
                continue;
            }
            FilterContext ctx = context(nullptr, ids);
            rtcIntersect1M(scene, &ctx.base, buf, unsigned(n), sizeof(RTCRayHit));
            for (size_t i = 0; i < n; ++i) {
                Hit h;
                if (buf[i].hit.geomID != RTC_INVALID_GEOMETRY_ID) {
                    h.hit = true;
                    h.t = buf[i].ray.tfar;
                    h.triangle = ids[buf[i].hit.primID];
                    h.u = buf[i].hit.u;
                    h.v = buf[i].hit.v;
                }
                out[base + i] = h;
            }
        }
    }

private:
    static RTCRay toRtc(const Ray& ray) {
        RTCRay r;
        r.org_x = ray.origin.x;
        r.org_y = ray.origin.y;
        r.org_z = ray.origin.z;
        r.tnear = ray.tmin + kRayMinT;
        r.dir_x = ray.dir.x;
        r.dir_y = ray.dir.y;
        r.dir_z = ray.dir.z;
        r.time = 0;
        r.tfar = ray.tmax - kRayMinT;
        r.mask = 0xffffffff;
        r.id = 0;
        r.flags = 0;
        return r;
    }

    FilterContext context(const Ray* ray, const std::vector<uint32_t>& ids) const {
        FilterContext ctx;
        rtcInitIntersectContext(&ctx.base);
        ctx.base.flags = RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
        ctx.base.filter = ray && ray->ignoreSurface != UINT32_MAX ? selfFilter : nullptr;
        ctx.ray = ray;
        ctx.geometry = geometry_.get();
        ctx.ids = &ids;
        return ctx;
    }

    RTCScene build(const std::vector<uint32_t>& ids) {
        RTCScene scene = rtcNewScene(device_);
        rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST | RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
        rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_HIGH);
        if (!ids.empty()) {
            RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
            float* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0,
                                                                   RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                                                                   ids.size() * 3));
            unsigned* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
                geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), ids.size()));
            for (size_t i = 0; i < ids.size(); ++i) {
                const TraceTriangle& t = geometry_->triangles[ids[i]];
                for (int k = 0; k < 3; ++k) {
                    v[(i * 3 + size_t(k)) * 3 + 0] = t.v[k].x;
                    v[(i * 3 + size_t(k)) * 3 + 1] = t.v[k].y;
                    v[(i * 3 + size_t(k)) * 3 + 2] = t.v[k].z;
                    idx[i * 3 + size_t(k)] = unsigned(i * 3 + size_t(k));
                }
            }
            rtcCommitGeometry(geom);
            rtcAttachGeometry(scene, geom);
            rtcReleaseGeometry(geom);
        }
        rtcCommitScene(scene);
        if (rtcGetDeviceError(device_) != RTC_ERROR_NONE) throw std::runtime_error("Embree: scene build failed");
        return scene;
    }

    RTCDevice device_ = nullptr;
    RTCScene opaque_ = nullptr, special_ = nullptr;
    std::atomic<int64_t> memory_{0};
};

}  // namespace

std::unique_ptr<TraceScene> makeEmbreeScene(std::shared_ptr<const TraceGeometry> g) {
    return std::make_unique<EmbreeScene>(std::move(g));
}

#else

bool embreeAvailable() { return false; }
std::unique_ptr<TraceScene> makeEmbreeScene(std::shared_ptr<const TraceGeometry>) {
    throw std::runtime_error("this build has no Embree backend");
}

#endif

}  // namespace q3
