#include "RenderModule.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <mutex>
#include <vector>

namespace hopperlab::render {

namespace {

std::string executableFolder() {
    std::vector<char> buffer(4096);
    const ssize_t length = readlink("/proc/self/exe", buffer.data(), buffer.size() - 1);
    if (length <= 0) return {};
    const std::string path(buffer.data(), static_cast<size_t>(length));
    const size_t slash = path.rfind('/');
    return slash == std::string::npos ? std::string() : path.substr(0, slash);
}

std::vector<std::string> candidatePaths() {
    std::vector<std::string> paths;
    const std::string folder = executableFolder();
    // Beside the program in the build tree, in lib/hopperlab installed.
    if (!folder.empty()) {
        paths.push_back(folder + "/" HOPPERLAB_RENDER_MODULE_NAME);
        paths.push_back(folder + "/" HOPPERLAB_MODULE_FROM_PROGRAM "/" HOPPERLAB_RENDER_MODULE_NAME);
    }
    paths.push_back(HOPPERLAB_RENDER_MODULE_BUILD_PATH);
    if (const char* fromEnvironment = std::getenv("HOPPERLAB_RENDER_MODULE");
        fromEnvironment != nullptr && *fromEnvironment != '\0') {
        paths.push_back(fromEnvironment);
    }
    return paths;
}

// Tries one file; on failure appends a line saying why to `report`.
const Api* tryLoad(const std::string& path, std::string& report) {
    if (access(path.c_str(), F_OK) != 0) {
        report += "\n  " + path + ": no such file";
        return nullptr;
    }
    // RTLD_LOCAL keeps OSMesa's GL symbols out of the program's namespace.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
        const char* why = dlerror();
        report += "\n  " + path + ": " + (why != nullptr ? why : "dlopen failed");
        return nullptr;
    }
    using Entry = const Api* (*)();
    auto entry = reinterpret_cast<Entry>(dlsym(handle, "hopperlab_render_api"));
    if (entry == nullptr) {
        report += "\n  " + path + ": no symbol hopperlab_render_api";
        dlclose(handle);
        return nullptr;
    }
    const Api* api = entry();
    if (api == nullptr || api->version != kRenderApiVersion || api->structSize != sizeof(Api)) {
        report += "\n  " + path + ": built against another RenderApi.h (version " +
                  std::to_string(api != nullptr ? api->version : 0) + ", expected " +
                  std::to_string(kRenderApiVersion) + ")";
        dlclose(handle);
        return nullptr;
    }
    // The handle is kept open for the life of the process: the table points into it.
    return api;
}

}  // namespace

const Api* loadRenderModule(std::string* error) {
    static std::mutex mutex;
    static const Api* loaded = nullptr;
    std::lock_guard<std::mutex> lock(mutex);
    if (loaded != nullptr) return loaded;

    // A failure is not cached: setting HOPPERLAB_RENDER_MODULE and calling
    // again is a legitimate way to recover.
    std::string report;
    for (const std::string& path : candidatePaths()) {
        if ((loaded = tryLoad(path, report)) != nullptr) return loaded;
    }
    if (error != nullptr) {
        *error = "cannot load the renderer module " HOPPERLAB_RENDER_MODULE_NAME
                 " (needed for figures); tried:" + report +
                 "\nset HOPPERLAB_RENDER_MODULE to its full path";
    }
    return nullptr;
}

}  // namespace hopperlab::render
