#pragma once
// The entry point every fuzz target defines (libFuzzer's; fuzz/replay_main.cpp calls it the same way).
// A target returns 0 for every input a reader handles as it should: read, or refused with InputError.
// Anything else escaping it (another exception, a crash, a sanitizer report) is a finding.

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);
