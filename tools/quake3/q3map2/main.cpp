// q3map2 entry point: parse the command line and hand it to a stage.
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "command_line.h"
#include "common/log.h"
#include "common/strings.h"
#include "bsp.h"
#include "bsp_options.h"
#include "fixaas.h"
#include "preview.h"
#include "ssbump.h"
#include "info.h"
#include "light.h"
#include "light_options.h"
#include "upstream.h"
#include "net/radiant_feedback.h"

int main(int argc, char** argv) {
    std::vector<std::string> args(argv + 1, argv + argc);
    q3::CommandLine cl = q3::parseCommandLine(args);
    q3::Log log(cl.common.verbose);
    try {
        // -bsp runs here unless an upstream q3map2 is named to do it.
        const char* upstream = std::getenv("Q3MAP2_UPSTREAM");
        bool ownBsp = cl.stage == q3::Stage::Upstream && cl.stageName == "-bsp" && (!upstream || !*upstream);
        if (cl.stage == q3::Stage::Upstream && !ownBsp) return q3::runUpstream(cl.stageName, args, log);
        // -connect: the editor's compile monitor gets every line the console does.
        std::unique_ptr<q3::RadiantFeedback> monitor;
        if (!cl.common.connect.empty()) {
            std::string why;
            monitor = q3::RadiantFeedback::connect(cl.common.connect, why);
            if (monitor) {
                log.setForward([m = monitor.get()](q3::LogLevel level, std::string_view text) {
                    m->message(level == q3::LogLevel::Error ? 3 : level == q3::LogLevel::Warning ? 2 : 1, text);
                });
                log.setGeometryForward([m = monitor.get()](q3::LogLevel level, std::string_view text,
                                                           const q3::LogGeometry& g) {
                    int lv = level == q3::LogLevel::Error ? 3 : level == q3::LogLevel::Warning ? 2 : 1;
                    std::vector<glm::vec3> pts;
                    for (const auto& p : g.points) pts.emplace_back(p[0], p[1], p[2]);
                    switch (g.kind) {
                    case q3::LogGeometry::Kind::Point:
                        if (!pts.empty()) m->point(text, pts.front(), lv);
                        break;
                    case q3::LogGeometry::Kind::Winding: m->winding(text, pts, lv); break;
                    case q3::LogGeometry::Kind::Path: m->polyline(pts); break;
                    case q3::LogGeometry::Kind::Select: m->select(text, g.entity, g.brush, lv); break;
                    }
                });
                log.info("Connected to " + cl.common.connect);
            } else {
                log.warning("-connect: " + why + "; the output goes to the console only");
            }
        }
        struct Disconnect {
            q3::Log& log;
            std::unique_ptr<q3::RadiantFeedback>& m;
            ~Disconnect() {
                if (!m) return;
                log.info("Disconnecting");
                log.setForward(nullptr);
                log.setGeometryForward(nullptr);
                m.reset();
            }
        } disconnect{log, monitor};
        for (const std::string& e : cl.errors) log.error(e);
        if (!cl.errors.empty()) return 2;
        for (const std::string& n : cl.notes) log.info("note: " + n);
        switch (cl.stage) {
        case q3::Stage::Light: return q3::lightMain(cl, log);
        case q3::Stage::Upstream: return q3::bspMain(cl, log);
        case q3::Stage::Info: return q3::infoMain(cl, log);
        case q3::Stage::FixAas: return q3::fixAasMain(cl, log);
        case q3::Stage::Preview: return q3::previewMain(cl, log);
        case q3::Stage::Ssbump: return q3::ssbumpMain(cl, log);
        case q3::Stage::Version: log.info("q3map2 (q3light) " Q3LIGHT_VERSION); return 0;
        case q3::Stage::Help: {
            std::string topic = cl.stageArgs.empty() ? "" : q3::toLower(cl.stageArgs[0]);
            if (!topic.empty() && topic[0] == '-') topic.erase(0, 1);
            if (topic == "light") log.info(q3::lightOptionsHelp());
            else if (topic == "light-markdown") std::fputs(q3::lightOptionsMarkdown().c_str(), stdout);
            else if (topic == "bsp" || topic == "meta") log.info(q3::bspOptionsHelp());
            else if (topic == "preview") log.info(q3::previewHelp());
            else if (topic == "ssbump") log.info(q3::ssbumpHelp());
            else if (topic.empty()) log.info(q3::mainHelp());
            else {
                log.error("-help " + cl.stageArgs[0] + ": no such topic (q3map2 -help light, -help bsp, -help preview, -help ssbump, or -help)");
                return 2;
            }
            return 0;
        }
        case q3::Stage::None:
        default: log.info(q3::mainHelp()); return 2;
        }
    } catch (const std::exception& e) {
        log.error(e.what());
        return 1;
    }
}
