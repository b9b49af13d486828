// The one way a stage declares its command-line settings: each setting
// once, with its spellings, the map keys that set the same thing, its
// value's kind, unit, group, help and status, how a value is applied to the
// stage's options struct and how the struct's value reads back. The
// default a setting shows is read back from a default-constructed struct,
// so the struct's initialisers are the only place a default is written.
// Parsing, `-help <stage>` and docs/options.md are all made from the table.
#pragma once

#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "common/strings.h"
#include "map_keys.h"

namespace q3 {

enum class OptionStatus { Implemented, NotSupportedYet, Ignored };

// The value a setting takes on the command line: a switch, one or two
// numbers, an optional number, a word, or `arity` words.
enum class SettingKind { Flag, Number, TwoNumbers, OptionalNumber, Word, Words };

template <class Options>
struct Setting {
    using Args = std::vector<std::string>;
    std::vector<const char*> options;  // command-line spellings, the first shown
    std::vector<const MapKey*> keys;   // worldspawn, entity and shader keys for the same thing
    SettingKind kind = SettingKind::Flag;
    int arity = 0;                     // SettingKind::Words
    const char* unit = "";
    const char* group = "";
    const char* help = "";
    OptionStatus status = OptionStatus::Implemented;
    // Where the default is not one value of the struct (it follows another
    // setting), what the docs say instead of it.
    const char* defaultNote = nullptr;
    // A value to show it with in tests and docs (numbers default to one
    // that differs from the default).
    const char* example = nullptr;
    // How many words follow the option when that depends on them (args and
    // the index of the first): -camera takes one word or five numbers.
    std::function<int(const std::vector<std::string>&, size_t)> arityOf;
    // Applies the values to the options; returns an error, or "".
    std::function<std::string(Options&, const Args&)> apply;
    // The value the options hold, as text.
    std::function<std::string(const Options&)> show;

    bool onCommandLine() const { return !options.empty(); }
    std::string defaultText() const { return defaultNote ? defaultNote : show ? show(Options{}) : "-"; }
    int argumentCount() const {
        switch (kind) {
        case SettingKind::Flag: return 0;
        case SettingKind::TwoNumbers: return 2;
        case SettingKind::OptionalNumber: return -1;
        case SettingKind::Words: return arity;
        default: return 1;
        }
    }
    std::string argumentText() const {
        switch (kind) {
        case SettingKind::Number: return " <N>";
        case SettingKind::TwoNumbers: return " <N N>";
        case SettingKind::OptionalNumber: return " [N]";
        case SettingKind::Word: return " <word>";
        case SettingKind::Words: return " <" + std::to_string(arity) + " values>";
        default: return "";
        }
    }
};

// Text of a number as the tables show it (shortest form: 16, 0.25, 1e+06).
inline std::string numberText(double v) { return format("%g", v); }

// Builders for the common shapes: a switch that sets a field, a number
// into a field, and settings that are accepted but not acted on.
namespace settings {

template <class O, class F>
Setting<O> flag(const char* group, std::vector<const char*> names, F O::*field, F value, const char* help) {
    Setting<O> s;
    s.group = group;
    s.options = std::move(names);
    s.help = help;
    s.apply = [field, value](O& o, const typename Setting<O>::Args&) {
        o.*field = value;
        return std::string();
    };
    s.show = [field, value](const O& o) { return std::string(o.*field == value ? "on" : "off"); };
    return s;
}

// A number into a float, int or double field; an int field takes whole
// numbers only. `min`/`max` bound what is accepted.
template <class O, class F>
Setting<O> number(const char* group, std::vector<const char*> names, F O::*field, const char* unit, const char* help,
                  double min = -1e30, double max = 1e30) {
    Setting<O> s;
    s.group = group;
    s.options = std::move(names);
    s.kind = SettingKind::Number;
    s.unit = unit;
    s.help = help;
    s.apply = [field, min, max, name = std::string(s.options.front())](O& o, const typename Setting<O>::Args& a) {
        std::optional<double> v = parseNumber(a[0]);
        if (!v) return format("option %s: \"%s\" is not a number", name.c_str(), a[0].c_str());
        if (!(*v >= min && *v <= max))  // NaN is outside too
            return format("option %s: %s is outside %s..%s", name.c_str(), a[0].c_str(), numberText(min).c_str(),
                          numberText(max).c_str());
        o.*field = F(*v);
        return std::string();
    };
    s.show = [field](const O& o) { return numberText(double(o.*field)); };
    return s;
}

// A q3map2 setting this build accepts (so replayed command lines run) and
// does not act on: NotSupportedYet warns, Ignored notes that it does not
// apply here.
template <class O>
Setting<O> accepted(const char* group, std::vector<const char*> names, SettingKind kind, const char* shown,
                    const char* help, OptionStatus status) {
    Setting<O> s;
    s.group = group;
    s.options = std::move(names);
    s.kind = kind;
    s.help = help;
    s.status = status;
    s.defaultNote = shown;
    return s;
}

}  // namespace settings

// What a stage's words turned into.
template <class Options>
struct SettingsParse {
    Options options;
    std::vector<std::string> errors;    // bad values, missing values, stray words
    std::vector<std::string> warnings;  // unknown and unsupported options
    std::vector<std::string> notes;     // accepted options that do not apply here
    std::vector<std::string> unknown;   // the unknown options themselves
    std::vector<std::string> words;     // words that are no option (kept when the stage takes them)
};

// How a stage treats what its table does not declare.
struct ParseRules {
    const char* stage = "light";  // named in messages ("unknown light option ...")
    // Words that are no option are kept in `words` (files), else they are
    // errors with this text ("%s" the word).
    bool keepWords = false;
    const char* strayWord = "\"%s\" is not an option";
    // An unknown option is skipped with a warning (q3map2's way, so replayed
    // command lines run; its numeric values go with it), else an error.
    bool skipUnknown = true;
};

template <class Options>
const Setting<Options>* findSetting(const std::vector<Setting<Options>>& table, const std::string& arg) {
    for (const Setting<Options>& s : table)
        for (const char* n : s.options)
            if (iequals(arg, n)) return &s;
    return nullptr;
}

template <class Options>
std::string nearestSetting(const std::vector<Setting<Options>>& table, const std::string& arg, size_t within = 4) {
    std::string best;
    size_t bestD = within;
    for (const Setting<Options>& s : table)
        for (const char* n : s.options)
            if (size_t d = editDistance(arg, n); d < bestD) {
                bestD = d;
                best = n;
            }
    return best;
}

template <class Options>
SettingsParse<Options> parseSettings(const std::vector<Setting<Options>>& table, const std::vector<std::string>& args,
                                     const ParseRules& rules, const Options& start = Options{}) {
    SettingsParse<Options> r;
    r.options = start;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        if (arg.empty() || arg[0] != '-') {
            if (rules.keepWords) r.words.push_back(arg);
            else r.errors.push_back(format(rules.strayWord, arg.c_str()));
            continue;
        }
        const Setting<Options>* spec = findSetting(table, arg);
        if (!spec) {
            std::string near = nearestSetting(table, arg);
            std::string msg = format("unknown %s option \"%s\"%s%s", rules.stage, arg.c_str(),
                                     rules.skipUnknown ? " ignored" : "",
                                     near.empty() ? "" : format(" (did you mean %s?)", near.c_str()).c_str());
            if (!rules.skipUnknown) {
                r.errors.push_back(msg);
                continue;
            }
            r.warnings.push_back(msg);
            r.unknown.push_back(arg);
            while (i + 1 < args.size() && parseNumber(args[i + 1])) ++i;
            continue;
        }
        const int count = spec->arityOf ? spec->arityOf(args, i + 1) : spec->argumentCount();
        std::vector<std::string> values;
        if (count == -1) {
            if (i + 1 < args.size() && parseNumber(args[i + 1])) values.push_back(args[++i]);
        } else {
            if (i + size_t(count) >= args.size()) {
                r.errors.push_back(format("option %s needs %d argument%s", arg.c_str(), count, count == 1 ? "" : "s"));
                break;
            }
            for (int k = 0; k < count; ++k) values.push_back(args[++i]);
        }
        if (spec->kind == SettingKind::Number || spec->kind == SettingKind::TwoNumbers ||
            spec->kind == SettingKind::OptionalNumber) {
            bool numeric = true;
            for (const std::string& v : values) numeric &= parseNumber(v).has_value();
            if (!numeric) {
                r.errors.push_back(format("option %s: \"%s\" is not a number", arg.c_str(), values[0].c_str()));
                continue;
            }
        }
        if (spec->apply)
            if (std::string e = spec->apply(r.options, values); !e.empty()) r.errors.push_back(e);
        if (spec->status == OptionStatus::NotSupportedYet)
            r.warnings.push_back(format("option %s is not supported yet; ignored", arg.c_str()));
        else if (spec->status == OptionStatus::Ignored)
            r.notes.push_back(format("option %s has no effect in this %s stage (accepted for compatibility)",
                                     arg.c_str(), rules.stage));
    }
    return r;
}

// `-help <stage>`: the command-line settings by group.
template <class Options>
std::string settingsHelp(const std::vector<Setting<Options>>& table) {
    std::string s, group;
    for (const Setting<Options>& st : table) {
        if (!st.onCommandLine()) continue;
        if (group != st.group) {
            group = st.group;
            s += "\n" + group + ":\n";
        }
        std::string names;
        for (const char* n : st.options) names += (names.empty() ? "" : ", ") + std::string(n);
        names += st.argumentText();
        std::string tail;
        if (st.kind != SettingKind::Flag) {
            std::string def = st.defaultText();
            if (!def.empty() && def != "-") tail = format(" (default %s%s%s)", def.c_str(), *st.unit ? " " : "", st.unit);
        }
        if (st.status == OptionStatus::NotSupportedYet) tail += " [not supported yet]";
        else if (st.status == OptionStatus::Ignored) tail += " [accepted, no effect]";
        s += format("  %-34s %s%s\n", names.c_str(), st.help, tail.c_str());
    }
    return s;
}

// One markdown table row per setting, grouped, for docs/options.md.
template <class Options>
std::string settingsMarkdown(const std::vector<Setting<Options>>& table) {
    auto cell = [](std::string v) {
        for (size_t p = 0; (p = v.find('|', p)) != std::string::npos; p += 2) v.replace(p, 1, "\\|");
        for (size_t p = 0; (p = v.find('<', p)) != std::string::npos; p += 4) v.replace(p, 1, "&lt;");
        return v.empty() ? std::string("-") : v;
    };
    std::string s, group;
    for (const Setting<Options>& st : table) {
        if (group != st.group) {
            group = st.group;
            s += "\n### " + group + "\n\n| command line | keys | default | unit | what |\n| --- | --- | --- | --- | --- |\n";
        }
        std::string opts;
        for (const char* o : st.options) opts += std::string(opts.empty() ? "" : ", ") + "`" + o + "`";
        if (!opts.empty() && !st.argumentText().empty()) opts += " " + st.argumentText().substr(1);
        std::string what = st.help;
        if (st.status == OptionStatus::NotSupportedYet) what += " (not supported yet)";
        else if (st.status == OptionStatus::Ignored) what += " (accepted, no effect)";
        s += "| " + cell(opts) + " | " + cell(mapKeysText(st.keys)) + " | " +
             cell(st.defaultText()) + " | " +
             cell(st.unit) + " | " + cell(what) + " |\n";
    }
    return s;
}

}  // namespace q3
