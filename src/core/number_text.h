// A whole word as a finite number, for the hand-written text formats and flags (film curves,
// .cube tables, --timeout, --range): the strtod check each of them needs, once.
#pragma once

#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>

namespace lpv {

// The word's value if all of it is one finite number ("1e3", "-0.5"), else nothing ("", "0.5x",
// "nan", "inf", "1e999").
inline std::optional<double> parseFiniteNumber(const std::string& word) {
    char* end = nullptr;
    const double value = std::strtod(word.c_str(), &end);
    if (word.empty() || end != word.c_str() + word.size() || !std::isfinite(value)) return std::nullopt;
    return value;
}

}  // namespace lpv
