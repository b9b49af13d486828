#include "common/tokenizer.h"

namespace q3 {

bool Tokenizer::skipSpace(bool& crossedNewline) {
    crossedNewline = false;
    while (pos_ < text_.size()) {
        char c = text_[pos_];
        // Only LF ends a line. A lone CR (old Mac line ends, common in shipped
        // shader files) is plain white space, as it is to q3map2's and the
        // engine's parsers: "surfaceparm nomarks\r q3map_surfacelight 100" is
        // one line to them, and the surface light is never read.
        if (c == '\n') {
            crossedNewline = true;
            ++line_;
            ++pos_;
        } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v' || c == '\0') {
            ++pos_;
        } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '/') {
            while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
        } else if (c == '/' && pos_ + 1 < text_.size() && text_[pos_ + 1] == '*') {
            pos_ += 2;
            while (pos_ < text_.size() && !(text_[pos_] == '*' && pos_ + 1 < text_.size() &&
                                            text_[pos_ + 1] == '/')) {
                if (text_[pos_] == '\n') {
                    crossedNewline = true;
                    ++line_;
                }
                ++pos_;
            }
            pos_ = pos_ + 2 <= text_.size() ? pos_ + 2 : text_.size();
        } else {
            return true;
        }
    }
    return false;
}

bool Tokenizer::next(std::string& token) {
    bool crossed = false;
    token.clear();
    quoted_ = false;
    if (!skipSpace(crossed)) return false;
    char c = text_[pos_];
    if (c == '"') {
        quoted_ = true;
        ++pos_;
        while (pos_ < text_.size() && text_[pos_] != '"') {
            if (text_[pos_] == '\n') ++line_;
            token += text_[pos_++];
        }
        if (pos_ < text_.size()) ++pos_;
        return true;
    }
    if (c == '{' || c == '}' || c == '(' || c == ')') {
        token = c;
        ++pos_;
        return true;
    }
    while (pos_ < text_.size()) {
        c = text_[pos_];
        if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v' ||
            c == '\0' || c == '{' || c == '}' || c == '(' || c == ')' || c == '"')
            break;
        if (c == '/' && pos_ + 1 < text_.size() && (text_[pos_ + 1] == '/' || text_[pos_ + 1] == '*'))
            break;
        token += c;
        ++pos_;
    }
    return true;
}

bool Tokenizer::tokenOnLine() {
    size_t savePos = pos_;
    int saveLine = line_;
    bool crossed = false;
    bool any = skipSpace(crossed);
    pos_ = savePos;
    line_ = saveLine;
    return any && !crossed;
}

bool Tokenizer::nextOnLine(std::string& token) {
    if (!tokenOnLine()) {
        token.clear();
        return false;
    }
    return next(token);
}

void Tokenizer::skipRestOfLine() {
    std::string t;
    while (nextOnLine(t)) {
    }
}

void Tokenizer::skipBlock() {
    int depth = 1;
    std::string t;
    while (depth > 0 && next(t)) {
        if (lastWasQuoted()) continue;
        if (t == "{") ++depth;
        else if (t == "}") --depth;
    }
}

}  // namespace q3
