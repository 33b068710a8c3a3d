// splitmix64: a small generator whose every output is fixed by the seed, on every machine (the
// seeded random plans and the Python module's environment draw from it).
#pragma once

#include <cstdint>

namespace gyro::app {

class Draws {
public:
    explicit Draws(std::uint64_t seed = 0) : m_state(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (m_state += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
    double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // in [0, 1), 53 random bits

private:
    std::uint64_t m_state;
};

}  // namespace gyro::app
