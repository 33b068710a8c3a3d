// libFuzzer's target for the session and parameter-set readers (built by scripts/fuzz).
#include "fuzz_entry.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return gyro::fuzz::readOneInput(data, size);
}
