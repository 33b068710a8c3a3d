#include "pluginlibrary.h"

#include <filesystem>

#include <dlfcn.h>
#include <limits.h>
#include <unistd.h>

namespace gyro::app {

namespace {

std::string programFolder() {
    char path[PATH_MAX];
    const ssize_t n = ::readlink("/proc/self/exe", path, sizeof path - 1);
    if (n <= 0) return {};
    const std::string exe(path, static_cast<std::size_t>(n));
    return exe.substr(0, exe.find_last_of('/'));
}

}  // namespace

std::vector<std::string> pluginCandidates(const char* fileName) {
    const std::filesystem::path folder = programFolder();
    std::vector<std::string> places;
    for (const char* relative : {GYRO_WINDOW_LIBRARY_INSTALLED, GYRO_WINDOW_LIBRARY_BUILD})
        places.push_back((folder / relative / fileName).lexically_normal().string());
    return places;
}

const void* loadPlugin(const char* fileName, const char* symbol, bool (*matches)(const void* points),
                       std::string& reasons) {
    for (const std::string& path : pluginCandidates(fileName)) {
        if (::access(path.c_str(), F_OK) != 0) {
            reasons += "\n  " + path + ": not there";
            continue;
        }
        void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            reasons += "\n  " + path + ": " + ::dlerror();
            continue;
        }
        using Entry = const void* (*)();
        const auto entry = reinterpret_cast<Entry>(::dlsym(handle, symbol));
        const void* points = entry ? entry() : nullptr;
        if (!points || !matches(points)) {
            reasons += "\n  " + path + ": from another build of gyrosphere (its entry points do not match)";
            ::dlclose(handle);
            continue;
        }
        return points;
    }
    return nullptr;
}

}  // namespace gyro::app
