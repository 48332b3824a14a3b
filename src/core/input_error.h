// Errors caused by the user's input (scene, config, CLI, files): not programmer errors.
// The message is one line naming the file or key; main() prints "error: <message>" and exits 1.
#pragma once

#include <cstdio>
#include <exception>
#include <string>

namespace lpv {

struct InputError : std::exception {
    explicit InputError(std::string message) : text(std::move(message)) {}
    const char* what() const noexcept override { return text.c_str(); }
    std::string text;
};

// The text with control characters written as escapes (\n, \r, \t, \xNN), so that an error or
// warning line stays one line whatever a scene path, key or mesh name contains.
inline std::string escapeControlCharacters(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (char ch : text) {
        const unsigned char c = static_cast<unsigned char>(ch);
        if (c == '\n') out += "\\n";
        else if (c == '\r') out += "\\r";
        else if (c == '\t') out += "\\t";
        else if (c < 0x20 || c == 0x7f) {
            char code[8];
            std::snprintf(code, sizeof code, "\\x%02x", c);
            out += code;
        } else out += ch;
    }
    return out;
}

}  // namespace lpv
