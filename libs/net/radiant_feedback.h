// The compile monitor stream a Radiant editor listens for when it starts a
// tool with `-connect <host:port>`: a TCP connection that carries one XML
// document, <q3map_feedback version="1">, holding <message level="N">
// elements (1 normal, 2 warning, 3 error) and geometry the editor can jump
// to (<pointmsg>, <windingmsg>, <select>, <polyline>). The bytes go out in
// packets of a little-endian int32 length followed by at most 1014 bytes of
// the document. The root element is never closed: the editor parses the
// stream as it comes and treats the end of the connection as the end of the
// stage (a closed root would stop its build sequence).
//
// Format: docs/toolchain.md. Messages are sent as they are logged, one
// element per line; an error message makes the editor stop the build.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>

namespace q3 {

class RadiantFeedback {
public:
    // Connects to "host:port" (a port alone means localhost). On failure
    // returns nullptr and sets `error`.
    static std::unique_ptr<RadiantFeedback> connect(const std::string& address, std::string& error);
    ~RadiantFeedback();
    RadiantFeedback(const RadiantFeedback&) = delete;
    RadiantFeedback& operator=(const RadiantFeedback&) = delete;

    // One console line (without its newline) at level 1, 2 or 3.
    void message(int level, std::string_view text);
    // A point the editor marks, with its text (q3map2 sends these at error level).
    void point(std::string_view text, const glm::vec3& p, int level = 3);
    // A polygon the editor draws, with its text.
    void winding(std::string_view text, const std::vector<glm::vec3>& points, int level = 3);
    // An entity and brush (their indices in the .map) the editor selects.
    void select(std::string_view text, int entity, int brush, int level = 2);
    // A leak path: the editor draws it like a point file.
    void polyline(const std::vector<glm::vec3>& points);

    bool ok() const { return fd_ >= 0; }

private:
    explicit RadiantFeedback(int fd) : fd_(fd) {}
    void send(const std::string& xml);
    int fd_;
};

// XML text content for a console string: markup characters escaped, bytes
// that are not valid UTF-8 replaced by '?', and control characters other
// than tab and newline dropped (XML 1.0 forbids them).
std::string xmlEscape(std::string_view text);

}  // namespace q3
