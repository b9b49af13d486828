#include "support/feedback_listener.h"

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>

namespace q3test {

FeedbackListener::FeedbackListener() {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a);
    ::listen(fd_, 4);
    socklen_t len = sizeof a;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
    thread_ = std::thread([this] { run(); });
}

FeedbackListener::~FeedbackListener() {
    streams();
    ::close(fd_);
}

const std::vector<std::vector<std::string>>& FeedbackListener::streams(int graceMs) {
    if (thread_.joinable()) {
        graceMs_ = graceMs;
        __atomic_store_n(&stop_, true, __ATOMIC_SEQ_CST);
        thread_.join();
    }
    return streams_;
}

void FeedbackListener::run() {
    for (;;) {
        pollfd p{fd_, POLLIN, 0};
        bool stopping = __atomic_load_n(&stop_, __ATOMIC_SEQ_CST);
        int ready = ::poll(&p, 1, stopping ? graceMs_ : 50);
        if (ready <= 0) {
            if (stopping) return;
            continue;
        }
        int c = ::accept(fd_, nullptr, nullptr);
        if (c < 0) continue;
        std::string buf;
        char chunk[4096];
        for (ssize_t n; (n = ::recv(c, chunk, sizeof chunk, 0)) > 0;) buf.append(chunk, size_t(n));
        ::close(c);
        std::vector<std::string> packets;
        size_t pos = 0;
        while (pos + 4 <= buf.size()) {
            uint32_t len = 0;
            for (int b = 0; b < 4; ++b) len |= uint32_t(uint8_t(buf[pos + size_t(b)])) << (8 * b);
            if (len == 0 || len > 1020 || pos + 4 + len > buf.size()) {
                framingOk_ = false;
                break;
            }
            packets.push_back(buf.substr(pos + 4, len));
            pos += 4 + len;
        }
        if (pos != buf.size()) framingOk_ = false;
        streams_.push_back(std::move(packets));
    }
}

FeedbackDocument parseFeedback(const std::vector<std::string>& packets) {
    FeedbackDocument out;
    if (packets.empty()) return out;
    xmlParserCtxtPtr ctx =
        xmlCreatePushParserCtxt(nullptr, nullptr, packets[0].data(), int(packets[0].size()), "feedback");
    for (size_t i = 1; i < packets.size(); ++i) {
        if (packets[i].find('\0') != std::string::npos) return out;
        xmlParseChunk(ctx, packets[i].data(), int(packets[i].size()), 0);
    }
    const std::string end = "</q3map_feedback>";
    xmlParseChunk(ctx, end.data(), int(end.size()), 1);
    out.wellFormed = ctx->wellFormed != 0;
    xmlDocPtr doc = ctx->myDoc;
    xmlFreeParserCtxt(ctx);
    if (!doc) return out;
    xmlNodePtr r = xmlDocGetRootElement(doc);
    out.root = reinterpret_cast<const char*>(r->name);
    if (xmlChar* v = xmlGetProp(r, BAD_CAST "version")) {
        out.version = reinterpret_cast<const char*>(v);
        xmlFree(v);
    }
    for (xmlNodePtr n = r->children; n; n = n->next) {
        if (n->type != XML_ELEMENT_NODE) continue;
        FeedbackElement e;
        e.name = reinterpret_cast<const char*>(n->name);
        if (xmlChar* l = xmlGetProp(n, BAD_CAST "level")) {
            e.level = std::atoi(reinterpret_cast<const char*>(l));
            xmlFree(l);
        }
        for (xmlNodePtr c = n->children; c; c = c->next) {
            if (c->type == XML_TEXT_NODE) {
                e.text += reinterpret_cast<const char*>(c->content);
            } else if (c->type == XML_ELEMENT_NODE) {
                xmlChar* t = xmlNodeGetContent(c);
                e.children += std::string(reinterpret_cast<const char*>(c->name)) + ":" +
                              reinterpret_cast<const char*>(t) + ";";
                xmlFree(t);
            }
        }
        out.elements.push_back(e);
    }
    xmlFreeDoc(doc);
    return out;
}

}  // namespace q3test
