// Limits on the JSON the renderer reads (glTF and config files), checked before any parser sees
// the text: a document nested thousands of levels deep overflows the stack of a recursive parser,
// and a config is a flat object of a few dozen keys.
#pragma once

#include <cstddef>
#include <string_view>

namespace lpv {

inline constexpr size_t kMaxJsonNesting = 512;           // arrays and objects inside each other
inline constexpr size_t kMaxConfigFileBytes = 1u << 20;  // 1 MiB

// The deepest nesting of arrays and objects in `text`, brackets inside strings not counted. Stops
// counting once it passes `limit` (the caller only needs to know that it did).
inline size_t jsonNestingDepth(std::string_view text, size_t limit = kMaxJsonNesting) {
    size_t depth = 0, deepest = 0;
    bool inString = false, escaped = false;
    for (char c : text) {
        if (inString) {
            if (escaped) escaped = false;
            else if (c == '\\') escaped = true;
            else if (c == '"') inString = false;
            continue;
        }
        if (c == '"') inString = true;
        else if (c == '[' || c == '{') {
            if (++depth > deepest) deepest = depth;
            if (deepest > limit) return deepest;
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return deepest;
}

}  // namespace lpv
