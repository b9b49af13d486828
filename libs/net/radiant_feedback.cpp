#include "net/radiant_feedback.h"

#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>

namespace q3 {

namespace {

// Largest payload of one packet: the editor's buffer holds 1024 bytes with
// the 4-byte length, and q3map2 keeps 10 bytes of margin.
constexpr size_t kMaxPayload = 1024 - 10;

std::string fmt3(const glm::vec3& p) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%g %g %g", double(p.x), double(p.y), double(p.z));
    return buf;
}

// Length of the UTF-8 sequence starting at s[i], or 0 when it is not valid.
size_t utf8Length(std::string_view s, size_t i) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    size_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xe ? 3 : (c >> 3) == 0x1e ? 4 : 0;
    if (n == 0 || i + n > s.size()) return 0;
    for (size_t k = 1; k < n; ++k)
        if ((static_cast<unsigned char>(s[i + k]) >> 6) != 0x2) return 0;
    return n;
}

std::string levelAttr(int level) { return " level=\"" + std::to_string(std::clamp(level, 1, 3)) + "\""; }

}  // namespace

std::string xmlEscape(std::string_view text) {
    std::string out;
    out.reserve(text.size() + 16);
    for (size_t i = 0; i < text.size();) {
        char c = text[i];
        size_t n = utf8Length(text, i);
        if (n == 0) {
            out += '?';
            ++i;
            continue;
        }
        if (n > 1) {
            out.append(text.substr(i, n));
            i += n;
            continue;
        }
        ++i;
        switch (c) {
        case '&': out += "&amp;"; break;
        case '<': out += "&lt;"; break;
        case '>': out += "&gt;"; break;
        case '"': out += "&quot;"; break;
        case '\t':
        case '\n': out += c; break;
        default:
            if (static_cast<unsigned char>(c) >= 0x20) out += c;
        }
    }
    return out;
}

std::unique_ptr<RadiantFeedback> RadiantFeedback::connect(const std::string& address, std::string& error) {
    std::string host = "127.0.0.1", port = address;
    if (size_t colon = address.rfind(':'); colon != std::string::npos) {
        host = address.substr(0, colon);
        port = address.substr(colon + 1);
        if (host.empty()) host = "127.0.0.1";
    }
    addrinfo hints{};
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_STREAM;
    addrinfo* res = nullptr;
    if (int rc = getaddrinfo(host.c_str(), port.c_str(), &hints, &res); rc != 0) {
        error = "cannot resolve " + address + ": " + gai_strerror(rc);
        return nullptr;
    }
    int fd = -1;
    for (addrinfo* a = res; a && fd < 0; a = a->ai_next) {
        fd = ::socket(a->ai_family, a->ai_socktype, a->ai_protocol);
        if (fd >= 0 && ::connect(fd, a->ai_addr, a->ai_addrlen) != 0) {
            error = "cannot connect to " + address + ": " + std::strerror(errno);
            ::close(fd);
            fd = -1;
        }
    }
    freeaddrinfo(res);
    if (fd < 0) return nullptr;
    std::unique_ptr<RadiantFeedback> f(new RadiantFeedback(fd));
    f->send("<?xml version=\"1.0\"?><q3map_feedback version=\"1\">");
    return f;
}

RadiantFeedback::~RadiantFeedback() {
    if (fd_ >= 0) ::close(fd_);
}

void RadiantFeedback::send(const std::string& xml) {
    for (size_t pos = 0; pos < xml.size() && fd_ >= 0;) {
        size_t n = std::min(kMaxPayload, xml.size() - pos);
        uint8_t packet[4 + kMaxPayload];
        uint32_t len = uint32_t(n);
        for (int b = 0; b < 4; ++b) packet[b] = uint8_t(len >> (8 * b));
        std::memcpy(packet + 4, xml.data() + pos, n);
        for (size_t sent = 0; sent < n + 4;) {
            ssize_t w = ::send(fd_, packet + sent, n + 4 - sent, MSG_NOSIGNAL);
            if (w <= 0) {
                // The editor went away: the console output goes on alone.
                ::close(fd_);
                fd_ = -1;
                return;
            }
            sent += size_t(w);
        }
        pos += n;
    }
}

void RadiantFeedback::message(int level, std::string_view text) {
    send("<message" + levelAttr(level) + ">" + xmlEscape(text) + "\n</message>");
}

void RadiantFeedback::point(std::string_view text, const glm::vec3& p, int level) {
    send("<pointmsg" + levelAttr(level) + ">" + xmlEscape(text) + "<point>" + fmt3(p) + "</point></pointmsg>");
}

void RadiantFeedback::winding(std::string_view text, const std::vector<glm::vec3>& points, int level) {
    std::string w = std::to_string(points.size()) + " ";
    for (const glm::vec3& p : points) {
        w += '(';
        w += fmt3(p);
        w += ')';
    }
    send("<windingmsg" + levelAttr(level) + ">" + xmlEscape(text) + "<winding>" + w + "</winding></windingmsg>");
}

void RadiantFeedback::select(std::string_view text, int entity, int brush, int level) {
    std::string head = "Entity " + std::to_string(entity) + ", Brush " + std::to_string(brush) + ": ";
    send("<select" + levelAttr(level) + ">" + xmlEscape(head) + xmlEscape(text) + "<brush>" + std::to_string(entity) +
         " " + std::to_string(brush) + "</brush></select>");
}

void RadiantFeedback::polyline(const std::vector<glm::vec3>& points) {
    std::string s = "<polyline>";
    for (const glm::vec3& p : points) s += "<point>" + fmt3(p) + "</point>";
    send(s + "</polyline>");
}

}  // namespace q3
