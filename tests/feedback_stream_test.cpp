// -connect: the compile monitor stream an editor (NetRadiant, GtkRadiant)
// reads while a stage runs. A listener here plays the editor: it accepts the
// connection, splits the packets (int32 little-endian length, then bytes)
// and feeds them to libxml2's push parser the way the editor does, then
// checks the document: its root and version, one <message> per console
// line with the right level, and the geometry elements.
#include <gtest/gtest.h>

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <thread>

#include "net/radiant_feedback.h"
#include "support/box_map.h"
#include "support/test_support.h"

using namespace q3test;

namespace {

// Accepts one connection and keeps every packet until the peer closes it.
class Listener {
public:
    Listener() {
        fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        a.sin_port = 0;
        EXPECT_EQ(::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
        EXPECT_EQ(::listen(fd_, 1), 0);
        socklen_t len = sizeof a;
        ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
        port_ = ntohs(a.sin_port);
        thread_ = std::thread([this] { run(); });
    }
    ~Listener() {
        if (thread_.joinable()) thread_.join();
        ::close(fd_);
    }
    std::string address() const { return "127.0.0.1:" + std::to_string(port_); }
    // Waits for the peer to close, then returns the packets.
    const std::vector<std::string>& packets() {
        if (thread_.joinable()) thread_.join();
        return packets_;
    }
    bool framingOk() const { return framingOk_; }

private:
    void run() {
        int c = ::accept(fd_, nullptr, nullptr);
        if (c < 0) return;
        std::string buf;
        char chunk[4096];
        for (ssize_t n; (n = ::recv(c, chunk, sizeof chunk, 0)) > 0;) buf.append(chunk, size_t(n));
        ::close(c);
        size_t pos = 0;
        while (pos + 4 <= buf.size()) {
            uint32_t len = 0;
            for (int b = 0; b < 4; ++b) len |= uint32_t(uint8_t(buf[pos + size_t(b)])) << (8 * b);
            if (len == 0 || len > 1020 || pos + 4 + len > buf.size()) {
                framingOk_ = false;
                break;
            }
            packets_.push_back(buf.substr(pos + 4, len));
            pos += 4 + len;
        }
        if (pos != buf.size()) framingOk_ = false;
    }
    int fd_ = -1;
    uint16_t port_ = 0;
    std::thread thread_;
    std::vector<std::string> packets_;
    bool framingOk_ = true;
};

struct Element {
    std::string name;
    int level = 0;
    std::string text;      // own text, children's text left out
    std::string children;  // "point:x y z;winding:...;"
};

// Parses the packets as the editor does (push parser, one chunk per packet,
// never terminated by the stream itself), then closes the root to check the
// whole is well formed, and lists the root's child elements.
std::vector<Element> parseStream(const std::vector<std::string>& packets, bool& wellFormed, std::string& root,
                                 std::string& version) {
    std::vector<Element> out;
    EXPECT_FALSE(packets.empty());
    if (packets.empty()) return out;
    xmlParserCtxtPtr ctx =
        xmlCreatePushParserCtxt(nullptr, nullptr, packets[0].data(), int(packets[0].size()), "feedback");
    for (size_t i = 1; i < packets.size(); ++i) {
        EXPECT_EQ(packets[i].find('\0'), std::string::npos);
        xmlParseChunk(ctx, packets[i].data(), int(packets[i].size()), 0);
    }
    const std::string end = "</q3map_feedback>";
    xmlParseChunk(ctx, end.data(), int(end.size()), 1);
    wellFormed = ctx->wellFormed != 0;
    xmlDocPtr doc = ctx->myDoc;
    xmlFreeParserCtxt(ctx);
    if (!doc) return out;
    xmlNodePtr r = xmlDocGetRootElement(doc);
    root = reinterpret_cast<const char*>(r->name);
    if (xmlChar* v = xmlGetProp(r, BAD_CAST "version")) {
        version = reinterpret_cast<const char*>(v);
        xmlFree(v);
    }
    for (xmlNodePtr n = r->children; n; n = n->next) {
        if (n->type != XML_ELEMENT_NODE) continue;
        Element e;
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
        out.push_back(e);
    }
    xmlFreeDoc(doc);
    return out;
}

const char* kShaders = "textures/test/wall\n{\n\t{\n\t\tmap $lightmap\n\t}\n}\n";

}  // namespace

TEST(FeedbackStream, ALightRunStreamsItsConsoleToTheEditor) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"0 0 128\"\n\"light\" \"300\"\n}\n";
    std::filesystem::path bsp = m.write(t.path(), "room");
    Listener editor;
    // The build menu's form: -v -connect <address> -game ... -fs_basepath ... <stage> "<map>".
    RunResult r = runCommand({q3map2Binary().string(), "-v", "-connect", editor.address(), "-game", "quake3",
                              "-fs_basepath", t.path().string(), "-light", "-fast", "-nosuchoption", bsp.string()});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const std::vector<std::string>& packets = editor.packets();
    EXPECT_TRUE(editor.framingOk());
    ASSERT_GT(packets.size(), 5u);
    EXPECT_EQ(packets[0], "<?xml version=\"1.0\"?><q3map_feedback version=\"1\">");
    bool wellFormed = false;
    std::string root, version;
    std::vector<Element> els = parseStream(packets, wellFormed, root, version);
    EXPECT_TRUE(wellFormed);
    EXPECT_EQ(root, "q3map_feedback");
    EXPECT_EQ(version, "1");
    std::string normal, warnings;
    for (const Element& e : els) {
        EXPECT_EQ(e.name, "message");
        if (e.level == 1) normal += e.text;
        else if (e.level == 2) warnings += e.text;
        else ADD_FAILURE() << "level " << e.level << ": " << e.text;
    }
    // Every console line went to the editor too, at its level.
    EXPECT_NE(normal.find("Summary:"), std::string::npos) << normal;
    EXPECT_NE(normal.find("wrote "), std::string::npos);
    EXPECT_NE(normal.find("Disconnecting"), std::string::npos);
    EXPECT_NE(warnings.find("WARNING: unknown light option \"-nosuchoption\""), std::string::npos) << warnings;
    EXPECT_NE(r.output.find("Summary:"), std::string::npos) << "the console keeps its output";
}

TEST(FeedbackStream, AFailedStageEndsWithAnErrorMessage) {
    TempDir t;
    Listener editor;
    RunResult r = runCommand({q3map2Binary().string(), "-connect", editor.address(), "-light",
                              (t / "missing.bsp").string()});
    EXPECT_NE(r.exitCode, 0);
    bool wellFormed = false;
    std::string root, version;
    std::vector<Element> els = parseStream(editor.packets(), wellFormed, root, version);
    EXPECT_TRUE(wellFormed);
    bool error = false;
    for (const Element& e : els)
        if (e.level == 3 && e.text.find("missing.bsp") != std::string::npos) error = true;
    EXPECT_TRUE(error) << "an error message at level 3 names the file";
}

TEST(FeedbackStream, GeometryAndEscaping) {
    Listener editor;
    {
        std::string why;
        auto f = q3::RadiantFeedback::connect(editor.address(), why);
        ASSERT_TRUE(f) << why;
        f->message(1, "a < b & c > d \"q\" \x01 caf\xc3\xa9 bad\xff byte");
        f->point("leak here", {1, 2, 3});
        f->winding("bad face", {{0, 0, 0}, {64, 0, 0}, {64, 64, 0}});
        f->select("mixed face contents", 0, 12);
        f->polyline({{0, 0, 0}, {0, 0, 64}});
        f->message(1, std::string(3000, 'x'));  // longer than one packet
    }
    bool wellFormed = false;
    std::string root, version;
    std::vector<Element> els = parseStream(editor.packets(), wellFormed, root, version);
    EXPECT_TRUE(wellFormed);
    for (const std::string& p : editor.packets()) EXPECT_LE(p.size(), 1014u);
    ASSERT_EQ(els.size(), 6u);
    EXPECT_EQ(els[0].text, "a < b & c > d \"q\"  caf\xc3\xa9 bad? byte\n");
    EXPECT_EQ(els[1].name, "pointmsg");
    EXPECT_EQ(els[1].level, 3);
    EXPECT_EQ(els[1].children, "point:1 2 3;");
    EXPECT_EQ(els[2].name, "windingmsg");
    EXPECT_EQ(els[2].children, "winding:3 (0 0 0)(64 0 0)(64 64 0);");
    EXPECT_EQ(els[3].name, "select");
    EXPECT_EQ(els[3].text, "Entity 0, Brush 12: mixed face contents");
    EXPECT_EQ(els[3].children, "brush:0 12;");
    EXPECT_EQ(els[4].name, "polyline");
    EXPECT_EQ(els[4].children, "point:0 0 0;point:0 0 64;");
    EXPECT_EQ(els[5].text, std::string(3000, 'x') + "\n");
}

TEST(FeedbackStream, NoListenerIsAWarningAndTheRunGoesOn) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    std::filesystem::path bsp = BoxMap().write(t.path(), "room");
    // A port nothing listens on (bound, then closed).
    int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
    socklen_t len = sizeof a;
    ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len);
    ::close(fd);
    RunResult r = runCommand({q3map2Binary().string(), "-connect", "127.0.0.1:" + std::to_string(ntohs(a.sin_port)),
                              "-fs_basepath", t.path().string(), "-light", "-fast", bsp.string()});
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("WARNING: -connect: cannot connect"), std::string::npos) << r.output;
}
