#include "q3map2_main.h"
#include "common/memory_limit.h"

#include <cstdio>
#include <cstdlib>
#include <exception>

#include "bsp.h"
#include "bsp_options.h"
#include "command_line.h"
#include "common/strings.h"
#include "editor_monitor.h"
#include "fixaas.h"
#include "info.h"
#include "light.h"
#include "lightmap_export.h"
#include "light_options.h"
#include "options_doc.h"
#include "preview.h"
#include "ssbump.h"
#include "upstream.h"

namespace q3 {

namespace {

int helpMain(const CommandLine& cl, Log& log) {
    std::string topic = cl.stageArgs.empty() ? "" : toLower(cl.stageArgs[0]);
    if (!topic.empty() && topic[0] == '-') topic.erase(0, 1);
    if (topic == "light") log.info(lightOptionsHelp());
    else if (topic == "markdown" || topic == "light-markdown") std::fputs(optionsMarkdown().c_str(), stdout);
    else if (topic == "bsp" || topic == "meta") log.info(bspOptionsHelp());
    else if (topic == "preview") log.info(previewHelp());
    else if (topic == "ssbump") log.info(ssbumpHelp());
    else if (topic == "games") std::fputs(gameProfilesMarkdown().c_str(), stdout);
    else if (topic.empty()) log.info(mainHelp());
    else {
        log.error("-help " + cl.stageArgs[0] +
                  ": no such topic (q3map2 -help light, -help bsp, -help preview, -help ssbump, -help games, or -help)");
        return 2;
    }
    return 0;
}

int runStage(const CommandLine& cl, Log& log) {
    switch (cl.stage) {
    case Stage::Light: return lightMain(cl, log);
    case Stage::Upstream: return bspMain(cl, log);
    case Stage::Info: return infoMain(cl, log);
    case Stage::FixAas: return fixAasMain(cl, log);
    case Stage::Preview: return previewMain(cl, log);
    case Stage::Ssbump: return ssbumpMain(cl, log);
    case Stage::Export: return exportMain(cl, log);
    case Stage::Import: return importMain(cl, log);
    case Stage::Version: log.info("q3map2 (q3light) " Q3LIGHT_VERSION); return 0;
    case Stage::Help: return helpMain(cl, log);
    case Stage::None:
    default: log.info(mainHelp()); return 2;
    }
}

}  // namespace

int q3map2Main(const std::vector<std::string>& args) {
    CommandLine cl = parseCommandLine(args);
    Log log(cl.common.verbose);
    try {
        // -bsp runs here unless an upstream q3map2 is named to do it.
        const char* upstream = std::getenv("Q3MAP2_UPSTREAM");
        const bool ownBsp = cl.stage == Stage::Upstream && cl.stageName == "-bsp" && (!upstream || !*upstream);
        if (cl.stage == Stage::Upstream && !ownBsp) return runUpstream(cl.stageName, args, log);
        std::unique_ptr<EditorMonitor> monitor;
        if (!cl.common.connect.empty()) monitor = EditorMonitor::connect(cl.common.connect, log);
        for (const std::string& e : cl.errors) log.error(e);
        if (!cl.errors.empty()) return 2;
        for (const std::string& n : cl.notes) log.info("note: " + n);
        return runStage(cl, log);
    } catch (const std::exception& e) {
        log.error(errorMessage(e));
        return 1;
    }
}

}  // namespace q3
