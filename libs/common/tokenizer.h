// Tokenizer for id-style text (shader scripts, .srf files, entity text):
// whitespace-separated words, "quoted strings", // and /* */ comments,
// with line tracking so parsers can honour "rest of this line" rules and
// report file:line in warnings. Lines end at LF only (CR is white space).
#pragma once

#include <string>
#include <string_view>

namespace q3 {

class Tokenizer {
public:
    explicit Tokenizer(std::string_view text) : text_(text) {}

    // Next token from anywhere; false at end of text.
    bool next(std::string& token);
    // Next token only if it is on the current line (does not cross a newline).
    bool nextOnLine(std::string& token);
    // True when another token exists on the current line.
    bool tokenOnLine();
    // Discards the remaining tokens of the current line.
    void skipRestOfLine();
    // Skips a { ... } block whose opening brace was already consumed.
    void skipBlock();

    // A place in the text to come back to (one token of look-ahead).
    struct Mark {
        size_t pos;
        int line;
        bool quoted;
    };
    Mark mark() const { return {pos_, line_, quoted_}; }
    void reset(const Mark& m) {
        pos_ = m.pos;
        line_ = m.line;
        quoted_ = m.quoted;
    }

    int line() const { return line_; }
    bool lastWasQuoted() const { return quoted_; }

private:
    // Skips whitespace and comments; returns false at end. Sets crossedNewline.
    bool skipSpace(bool& crossedNewline);
    std::string_view text_;
    size_t pos_ = 0;
    int line_ = 1;
    bool quoted_ = false;
};

}  // namespace q3
