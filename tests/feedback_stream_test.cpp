// -connect: the compile monitor stream an editor (NetRadiant, GtkRadiant)
// reads while a stage runs. A listener here plays the editor: it accepts the
// connection, splits the packets (int32 little-endian length, then bytes)
// and feeds them to libxml2's push parser the way the editor does, then
// checks the document: its root and version, one <message> per console
// line with the right level, and the geometry elements.
#include <gtest/gtest.h>

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <cstring>

#include "net/radiant_feedback.h"
#include "support/feedback_listener.h"
#include "support/box_map.h"
#include "support/test_support.h"

using namespace q3test;

namespace {

const char* kShaders = "textures/test/wall\n{\n\t{\n\t\tmap $lightmap\n\t}\n}\n";

}  // namespace

TEST(FeedbackStream, ALightRunStreamsItsConsoleToTheEditor) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"0 0 128\"\n\"light\" \"300\"\n}\n";
    std::filesystem::path bsp = m.write(t.path(), "room");
    FeedbackListener editor;
    // The build menu's form: -v -connect <address> -game ... -fs_basepath ... <stage> "<map>".
    RunResult r = runCommand({q3map2Binary().string(), "-v", "-connect", editor.address(), "-game", "quake3",
                              "-fs_basepath", t.path().string(), "-light", "-fast", "-nosuchoption", bsp.string()});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const std::vector<std::string>& packets = editor.packets();
    EXPECT_TRUE(editor.framingOk());
    ASSERT_GT(packets.size(), 5u);
    EXPECT_EQ(packets[0], "<?xml version=\"1.0\"?><q3map_feedback version=\"1\">");
    FeedbackDocument doc = parseFeedback(packets);
    const std::vector<FeedbackElement>& els = doc.elements;
    EXPECT_TRUE(doc.wellFormed);
    EXPECT_EQ(doc.root, "q3map_feedback");
    EXPECT_EQ(doc.version, "1");
    std::string normal, warnings;
    for (const FeedbackElement& e : els) {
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
    FeedbackListener editor;
    RunResult r = runCommand({q3map2Binary().string(), "-connect", editor.address(), "-light",
                              (t / "missing.bsp").string()});
    EXPECT_NE(r.exitCode, 0);
    FeedbackDocument doc = parseFeedback(editor.packets());
    const std::vector<FeedbackElement>& els = doc.elements;
    EXPECT_TRUE(doc.wellFormed);
    bool error = false;
    for (const FeedbackElement& e : els)
        if (e.level == 3 && e.text.find("missing.bsp") != std::string::npos) error = true;
    EXPECT_TRUE(error) << "an error message at level 3 names the file";
}

TEST(FeedbackStream, GeometryAndEscaping) {
    FeedbackListener editor;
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
    FeedbackDocument doc = parseFeedback(editor.packets());
    const std::vector<FeedbackElement>& els = doc.elements;
    EXPECT_TRUE(doc.wellFormed);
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

// A leak found by the BSP stage reaches the editor as a path from the
// entity that sees the void, out through the gap, drawn like a point file.
TEST(FeedbackStream, ALeakIsSentAsAPathFromTheEntityOut) {
    TempDir t;
    writeShaders(t.path(), "textures/test/wall\n{\n\t{\n\t\tmap $lightmap\n\t}\n}\n");
    auto box = [](float x0, float y0, float z0, float x1, float y1, float z1) {
        auto side = [](float nx, float ny, float nz, float d) {
            // three points on the plane n.p = d, clockwise seen from outside
            float ax = std::fabs(nz) < 0.9f ? 0 : 1, ay = 0, az = std::fabs(nz) < 0.9f ? 1 : 0;
            float ux = ay * nz - az * ny, uy = az * nx - ax * nz, uz = ax * ny - ay * nx;
            float vx = ny * uz - nz * uy, vy = nz * ux - nx * uz, vz = nx * uy - ny * ux;
            float px = nx * d, py = ny * d, pz = nz * d;
            char buf[256];
            std::snprintf(buf, sizeof buf, "( %g %g %g ) ( %g %g %g ) ( %g %g %g ) test/wall 0 0 0 0.5 0.5 0 0 0\n",
                          px + ux * 64, py + uy * 64, pz + uz * 64, px, py, pz, px + vx * 64, py + vy * 64, pz + vz * 64);
            return std::string(buf);
        };
        return "{\n" + side(-1, 0, 0, -x0) + side(1, 0, 0, x1) + side(0, -1, 0, -y0) + side(0, 1, 0, y1) +
               side(0, 0, -1, -z0) + side(0, 0, 1, z1) + "}\n";
    };
    // A room with no ceiling.
    std::string map = "{\n\"classname\" \"worldspawn\"\n" + box(-272, -272, -16, -256, 272, 272) +
                      box(256, -272, -16, 272, 272, 272) + box(-256, -272, -16, 256, -256, 272) +
                      box(-256, 256, -16, 256, 272, 272) + box(-256, -256, -16, 256, 256, 0) + "}\n" +
                      "{\n\"classname\" \"info_player_deathmatch\"\n\"origin\" \"0 0 32\"\n}\n";
    writeFile(t / "baseq3/maps/leak.map", map);
    FeedbackListener editor;
    RunResult r = runCommand({q3map2Binary().string(), "-connect", editor.address(), "-fs_basepath", t.path().string(),
                              "-bsp", (t / "baseq3/maps/leak.map").string()});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_NE(r.output.find("map leaks: entity 1"), std::string::npos) << r.output;
    FeedbackDocument doc = parseFeedback(editor.packets());
    EXPECT_TRUE(doc.wellFormed);
    const FeedbackElement* path = nullptr;
    for (const FeedbackElement& e : doc.elements)
        if (e.name == "polyline") path = &e;
    ASSERT_NE(path, nullptr);
    ASSERT_EQ(path->children.rfind("point:0 0 32;point:", 0), 0u) << path->children;
    // The path's end is outside the room, above where the ceiling is missing.
    float x = 0, y = 0, z = 0;
    ASSERT_EQ(std::sscanf(path->children.c_str() + std::strlen("point:0 0 32;point:"), "%f %f %f", &x, &y, &z), 3);
    EXPECT_GT(z, 272.0f);
}

// An incremental relight tells the editor what it took from its cache and how
// long the relight took, on the same stream.
TEST(FeedbackStream, AnIncrementalRelightReportsWhatItReusedToTheEditor) {
    TempDir t;
    writeShaders(t.path(), kShaders);
    BoxMap m;
    m.entities = "{\n\"classname\" \"light\"\n\"origin\" \"0 0 128\"\n\"light\" \"300\"\n}\n";
    std::filesystem::path bsp = m.write(t.path(), "room");
    const std::vector<std::string> argv = {"-fs_basepath", t.path().string(), "-light", "-fast", "-incremental",
                                           bsp.string()};
    std::vector<std::string> first = {q3map2Binary().string()};
    first.insert(first.end(), argv.begin(), argv.end());
    ASSERT_EQ(runCommand(first).exitCode, 0);
    FeedbackListener editor;
    std::vector<std::string> second = {q3map2Binary().string(), "-connect", editor.address()};
    second.insert(second.end(), argv.begin(), argv.end());
    RunResult r = runCommand(second);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    std::string normal;
    for (const FeedbackElement& e : parseFeedback(editor.packets()).elements)
        if (e.level == 1) normal += e.text;
    EXPECT_NE(normal.find("raw lightmaps' direct light reused, 0 lit"), std::string::npos) << normal;
    EXPECT_NE(normal.find("light grid blocks reused, 0 lit"), std::string::npos) << normal;
    EXPECT_NE(normal.find("total "), std::string::npos) << normal;
}
