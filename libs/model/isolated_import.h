// Runs a model import in a child process, so whatever the importer does
// with a malformed file (a crash, an endless loop, memory without bound)
// ends the child, not the compiler: the parent gets the model back through
// a pipe, or a ModelError naming the file and what happened to the child.
// The importer (Assimp) is a system library this project does not build or
// fuzz with sanitizers; its crash classes are kept out this way.
#pragma once

#include <functional>
#include <string>

#include "model/model_file.h"

namespace q3 {

struct IsolationLimits {
    unsigned seconds = 60;                 // CPU time before the child is stopped
    unsigned long long addressSpace = 8ull << 30;  // the child's `ulimit -v`
};

// Calls `import` in a forked child and returns its model. A ModelError the
// child throws comes back with its message.
Model importIsolated(const std::string& path, const std::function<Model()>& import,
                     const IsolationLimits& limits = {});

// The model as bytes and back (the pipe's format; POD arrays per surface).
std::string serializeModel(const Model& m);
Model deserializeModel(const std::string& bytes);

}  // namespace q3
