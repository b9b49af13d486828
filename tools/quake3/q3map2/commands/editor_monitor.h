// -connect: the editor's compile monitor gets every line the console does,
// and the points, windings and selections a stage logs with them.
#pragma once

#include <memory>
#include <string>

#include "common/log.h"
#include "net/radiant_feedback.h"

namespace q3 {

// Connects to `address` and forwards `log` there until the result is
// destroyed; without a monitor listening, warns and returns null (the output
// goes to the console only).
class EditorMonitor {
public:
    static std::unique_ptr<EditorMonitor> connect(const std::string& address, Log& log);
    ~EditorMonitor();

private:
    EditorMonitor(std::unique_ptr<RadiantFeedback> feedback, Log& log) : feedback_(std::move(feedback)), log_(log) {}
    std::unique_ptr<RadiantFeedback> feedback_;
    Log& log_;
};

}  // namespace q3
