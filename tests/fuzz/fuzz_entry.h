// The one entry of the file readers' fuzzing: libFuzzer's target (fuzz_files.cpp, clang with
// ASan and UBSan) and the corpus regression test of the normal build (fuzz_corpus.cpp) both
// feed their inputs here.
#pragma once

#include <cstddef>
#include <cstdint>

namespace gyro::fuzz {

// Reads data as a session and as a parameter set. A refusal (InputError) is a correct answer;
// anything else escaping, a crash, or an accepted file that does not read back the same after
// being written is a finding (abort).
int readOneInput(const std::uint8_t* data, std::size_t size);

}  // namespace gyro::fuzz
