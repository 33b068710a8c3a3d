// A file written as PATH.part and renamed to PATH once complete, for the exports that are
// streamed (a run's CSV): a reader never sees half a file, and a failed write leaves none.
// Whole documents written at once use writeFileAtomically (core/sessionfile.h).
#pragma once

#include "core/parameters.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

namespace gyro::app {

class AtomicFile {
public:
    // An empty path writes nothing (active() is false). Throws InputError naming option.
    AtomicFile(const std::string& option, const std::string& path) : m_path(path), m_temp(path + ".part") {
        if (path.empty()) return;
        m_stream.open(m_temp, std::ios::out | std::ios::trunc);
        if (!m_stream)
            throw InputError("option " + option + ": cannot write '" + path + "' (" + std::strerror(errno) + ")");
    }
    // Not committed: the partial file goes.
    ~AtomicFile() {
        if (m_stream.is_open()) {
            m_stream.close();
            std::remove(m_temp.c_str());
        }
    }
    bool active() const { return m_stream.is_open(); }
    std::ostream& stream() { return m_stream; }
    bool commit(std::string& error) {
        if (!active()) return true;
        m_stream.flush();
        const bool ok = static_cast<bool>(m_stream);
        m_stream.close();
        std::error_code ec;
        if (ok) std::filesystem::rename(m_temp, m_path, ec);
        if (!ok || ec) {
            error = "cannot write '" + m_path + "'" + (ec ? " (" + ec.message() + ")" : std::string(" (write failed)"));
            std::remove(m_temp.c_str());
            return false;
        }
        return true;
    }

private:
    std::string m_path, m_temp;
    std::ofstream m_stream;
};

}  // namespace gyro::app
