#include "preview_options.h"

#include <cmath>

#include "common/strings.h"

namespace q3 {

namespace {

using O = PreviewOptions;
using S = Setting<O>;
using Args = S::Args;

const char* const kView = "View";
const char* const kLight = "Light shown";
const char* const kOther = "Files and tracing";

S setting(const char* group, const char* name, SettingKind kind, const char* unit, const char* help,
          std::function<std::string(O&, const Args&)> apply, std::function<std::string(const O&)> show) {
    S s;
    s.group = group;
    s.options = {name};
    s.kind = kind;
    s.unit = unit;
    s.help = help;
    s.apply = std::move(apply);
    s.show = std::move(show);
    return s;
}

// An integer option within [lo, hi] into `field` of the options.
S integer(const char* group, const char* name, int lo, int hi, const char* range, const char* help,
          int& (*field)(O&), int (*read)(const O&)) {
    return setting(group, name, SettingKind::Number, "", help,
                   [=](O& o, const Args& a) {
                       auto n = parseInteger(a[0]);
                       if (!n || *n < lo || *n > hi) return format("%s \"%s\": %s", name, a[0].c_str(), range);
                       field(o) = int(*n);
                       return std::string();
                   },
                   [=](const O& o) { return numberText(read(o)); });
}

S camera() {
    S s = setting(kView, "-camera", SettingKind::Words, "",
                  "eye and Quake angles: x y z yaw pitch (yaw 0 = +x, pitch > 0 looks down), or intermission: the "
                  "map's info_player_intermission (the default when it has one; else the first spawn point, 26 units up)",
                  [](O& o, const Args& a) {
                      if (a.size() == 1) {
                          o.intermission = true;
                          return std::string();
                      }
                      float v[5];
                      for (int k = 0; k < 5; ++k) {
                          auto f = parseNumber(a[size_t(k)]);
                          if (!f) return std::string("-camera wants x y z yaw pitch (numbers) or the word intermission");
                          v[k] = float(*f);
                      }
                      PreviewCamera c;
                      c.origin = glm::vec3(v[0], v[1], v[2]);
                      c.yawDegrees = v[3];
                      c.pitchDegrees = v[4];
                      o.camera = c;
                      return std::string();
                  },
                  [](const O& o) {
                      if (o.intermission) return std::string("intermission");
                      if (!o.camera) return std::string("intermission, else a spawn point");
                      const PreviewCamera& c = *o.camera;
                      return format("%g %g %g %g %g", double(c.origin.x), double(c.origin.y), double(c.origin.z),
                                    double(c.yawDegrees), double(c.pitchDegrees));
                  });
    s.arity = 5;
    s.example = "0 0 64 90 10";
    s.arityOf = [](const std::vector<std::string>& args, size_t next) {
        return next < args.size() && iequals(args[next], "intermission") ? 1 : 5;
    };
    return s;
}

S size() {
    S s = setting(kView, "-size", SettingKind::Word, "pixels", "picture size, width x height",
                  [](O& o, const Args& a) {
                      const std::string& v = a[0];
                      size_t x = v.find_first_of("xX");
                      auto w = x == std::string::npos ? std::nullopt : parseInteger(v.substr(0, x));
                      auto h = x == std::string::npos ? std::nullopt : parseInteger(v.substr(x + 1));
                      if (!w || !h || *w < 1 || *h < 1 || *w > 16384 || *h > 16384)
                          return format("-size \"%s\": give width x height, e.g. 640x360", v.c_str());
                      o.settings.width = int(*w);
                      o.settings.height = int(*h);
                      return std::string();
                  },
                  [](const O& o) { return format("%dx%d", o.settings.width, o.settings.height); });
    s.example = "320x200";
    return s;
}

S source() {
    S s = setting(kLight, "-source", SettingKind::Word, "ldr|hdr|rnm",
                  "ldr: the BSP's lightmaps and vertex colours, as the engine shows them; hdr: the -hdr sidecars "
                  "(maps/<map>/lm_NNNN.exr, vertexlight.q3lf) unclamped, then -exposure and a filmic shoulder; rnm: "
                  "the sidecars with -rnm's basis lightmaps, recombined per pixel with each bumped shader's normal "
                  "map (or SSBump image)",
                  [](O& o, const Args& a) {
                      std::string v = toLower(a[0]);
                      if (v == "ldr") o.source = PreviewSource::Ldr;
                      else if (v == "hdr") o.source = PreviewSource::Hdr;
                      else if (v == "rnm") o.source = PreviewSource::Rnm;
                      else
                          return format("-source %s: ldr (the BSP's lightmaps), hdr (the -hdr sidecars) or rnm (-rnm's "
                                        "basis lightmaps)",
                                        v.c_str());
                      return std::string();
                  },
                  [](const O& o) {
                      return std::string(o.source == PreviewSource::Ldr ? "ldr"
                                         : o.source == PreviewSource::Hdr ? "hdr"
                                                                          : "rnm");
                  });
    s.example = "hdr";
    return s;
}

S trace() {
    S s = setting(kOther, "-trace", SettingKind::Word, "embree|native", "ray tracer",
                  [](O& o, const Args& a) {
                      std::string v = toLower(a[0]);
                      if (v == "embree") o.backend = TraceBackendKind::Embree;
                      else if (v == "native") o.backend = TraceBackendKind::Native;
                      else return format("-trace %s: embree or native", v.c_str());
                      return std::string();
                  },
                  [](const O& o) { return std::string(o.backend == TraceBackendKind::Embree ? "embree" : "native"); });
    s.example = "native";
    return s;
}

std::vector<S> buildTable() {
    std::vector<S> t;
    t.push_back(camera());
    t.push_back(size());
    t.push_back(setting(kView, "-fov", SettingKind::Number, "degrees", "horizontal field of view",
                        [](O& o, const Args& a) {
                            auto f = parseNumber(a[0]);
                            if (!f || *f <= 1 || *f >= 179) return format("-fov \"%s\": degrees between 1 and 179", a[0].c_str());
                            o.fov = float(*f);
                            return std::string();
                        },
                        [](const O& o) { return numberText(o.fov); }));
    t.push_back(integer(kView, "-samples", 1, 16, "1 to 16 per pixel side", "N x N rays a pixel",
                        [](O& o) -> int& { return o.settings.samples; }, [](const O& o) { return o.settings.samples; }));
    t.push_back(settings::flag(kLight, {"-lightmaponly"}, &O::lightmapOnly, true,
                               "white textures: the lighting alone (the engine's r_lightmap 1)"));
    t.push_back(integer(kView, "-picmip", 0, 4, "0 to 4", "the engine's r_picmip (OpenArena's 0; 1 halves textures)",
                        [](O& o) -> int& { return o.picmip; }, [](const O& o) { return o.picmip; }));
    t.push_back(integer(kLight, "-overbrightbits", 0, 4, "0 to 4", "the engine's r_overBrightBits (a fullscreen client's)",
                        [](O& o) -> int& { return o.settings.overBrightBits; },
                        [](const O& o) { return o.settings.overBrightBits; }));
    t.push_back(integer(kLight, "-mapoverbrightbits", 0, 4, "0 to 4", "the engine's r_mapOverBrightBits",
                        [](O& o) -> int& { return o.settings.mapOverBrightBits; },
                        [](const O& o) { return o.settings.mapOverBrightBits; }));
    t.push_back(source());
    t.push_back(setting(kLight, "-exposure", SettingKind::Number, "stops", "exposure for -source hdr and rnm",
                        [](O& o, const Args& a) {
                            auto f = parseNumber(a[0]);
                            if (!f || std::fabs(*f) > 32) return format("-exposure \"%s\": stops, -32 to 32", a[0].c_str());
                            o.settings.exposure = float(*f);
                            return std::string();
                        },
                        [](const O& o) { return numberText(o.settings.exposure); }));
    t.push_back(settings::flag(kOther, {"-lightpages"}, &O::lightPages, true,
                               "also write every lightmap page as a PNG in maps/<map>/ (lm_NNNN.png; with -source hdr "
                               "or rnm lm_NNNN_hdr.png, and lm_NNNN_rnm.png: the basis pages in false colour); the "
                               "picture is then optional"));
    t.push_back(trace());
    return t;
}

}  // namespace

const std::vector<Setting<PreviewOptions>>& previewSettings() {
    static const std::vector<S> table = buildTable();
    return table;
}

PreviewOptions parsePreviewOptions(const std::vector<std::string>& args, std::vector<std::string>& errors) {
    ParseRules rules;
    rules.stage = "preview";
    rules.keepWords = true;
    rules.skipUnknown = false;
    SettingsParse<PreviewOptions> p = parseSettings(previewSettings(), args, rules);
    errors.insert(errors.end(), p.errors.begin(), p.errors.end());
    PreviewOptions o = std::move(p.options);
    const std::vector<std::string>& files = p.words;
    if (files.size() == 2 || (o.lightPages && files.size() == 1)) {
        o.map = files[0];
        if (files.size() == 2) o.output = files[1];
    } else {
        errors.push_back("-preview needs the map and the picture: q3map2 -preview [options] maps/name.bsp out.png");
    }
    return o;
}

std::string previewHelp() {
    return "q3map2 -preview [options] <map.bsp> [<out.png>]: draws the lit map as ioquake3's renderer does\n" +
           settingsHelp(previewSettings());
}

}  // namespace q3
