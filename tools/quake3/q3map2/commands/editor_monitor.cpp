#include "editor_monitor.h"

#include <vector>

namespace q3 {

namespace {

int levelCode(LogLevel level) { return level == LogLevel::Error ? 3 : level == LogLevel::Warning ? 2 : 1; }

}  // namespace

std::unique_ptr<EditorMonitor> EditorMonitor::connect(const std::string& address, Log& log) {
    std::string why;
    std::unique_ptr<RadiantFeedback> feedback = RadiantFeedback::connect(address, why);
    if (!feedback) {
        log.warning("-connect: " + why + "; the output goes to the console only");
        return nullptr;
    }
    RadiantFeedback* m = feedback.get();
    log.setForward([m](LogLevel level, std::string_view text) { m->message(levelCode(level), text); });
    log.setGeometryForward([m](LogLevel level, std::string_view text, const LogGeometry& g) {
        const int lv = levelCode(level);
        std::vector<glm::vec3> pts;
        for (const auto& p : g.points) pts.emplace_back(p[0], p[1], p[2]);
        switch (g.kind) {
        case LogGeometry::Kind::Point:
            if (!pts.empty()) m->point(text, pts.front(), lv);
            break;
        case LogGeometry::Kind::Winding: m->winding(text, pts, lv); break;
        case LogGeometry::Kind::Path: m->polyline(pts); break;
        case LogGeometry::Kind::Select: m->select(text, g.entity, g.brush, lv); break;
        }
    });
    log.info("Connected to " + address);
    return std::unique_ptr<EditorMonitor>(new EditorMonitor(std::move(feedback), log));
}

EditorMonitor::~EditorMonitor() {
    log_.info("Disconnecting");
    log_.setForward(nullptr);
    log_.setGeometryForward(nullptr);
}

}  // namespace q3
