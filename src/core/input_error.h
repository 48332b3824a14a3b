// Errors caused by the user's input (scene, config, CLI, files): not programmer errors.
// The message is one line naming the file or key; main() prints "error: <message>" and exits 1.
#pragma once

#include <exception>
#include <string>

namespace lpv {

struct InputError : std::exception {
    explicit InputError(std::string message) : text(std::move(message)) {}
    const char* what() const noexcept override { return text.c_str(); }
    std::string text;
};

}  // namespace lpv
