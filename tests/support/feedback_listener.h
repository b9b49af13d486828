// A stand-in for an editor's compile monitor: listens on a loopback port,
// takes the connections q3map2 stages make with -connect (one per stage),
// splits each stream into its packets, and parses it with libxml2's push
// parser the way the editor does.
#pragma once

#include <string>
#include <thread>
#include <vector>

namespace q3test {

class FeedbackListener {
public:
    FeedbackListener();
    ~FeedbackListener();
    std::string address() const { return "127.0.0.1:" + std::to_string(port_); }
    // Stops accepting (after waiting up to `graceMs` for a last connection to
    // end) and returns every connection's packets, in order.
    const std::vector<std::vector<std::string>>& streams(int graceMs = 200);
    // The packets of the first connection.
    const std::vector<std::string>& packets() { return streams().empty() ? empty_ : streams_.front(); }
    bool framingOk() const { return framingOk_; }

private:
    void run();
    int fd_ = -1;
    int port_ = 0;
    std::thread thread_;
    std::vector<std::vector<std::string>> streams_;
    std::vector<std::string> empty_;
    bool framingOk_ = true;
    bool stop_ = false;
    int graceMs_ = 200;
};

struct FeedbackElement {
    std::string name;
    int level = 0;
    std::string text;      // own text, children's text left out
    std::string children;  // "point:x y z;winding:...;"
};

struct FeedbackDocument {
    bool wellFormed = false;
    std::string root, version;
    std::vector<FeedbackElement> elements;
};

// Parses one stream as the editor does (a chunk per packet, never terminated
// by the stream), then closes the root to check that the whole is well formed.
FeedbackDocument parseFeedback(const std::vector<std::string>& packets);

}  // namespace q3test
