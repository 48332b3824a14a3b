// Shared by the libFuzzer targets (tests/fuzz/, docs/RELIABILITY.md): the readers under test take
// file paths, so each input is written to a per-process temporary file first. An InputError is
// the readers' contract for bad input and ends the case normally; anything else (a crash, another
// exception, a sanitizer report) is a finding.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>

#include <unistd.h>

namespace lpv::fuzz {

inline std::string writeInput(const uint8_t* data, size_t size, const char* extension) {
    const std::string path = "/tmp/lpv_fuzz_" + std::to_string(::getpid()) + extension;
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    return path;
}

}  // namespace lpv::fuzz
