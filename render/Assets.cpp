#include "Assets.h"

#include <dlfcn.h>
#include <unistd.h>

#include <cstdlib>
#include <vector>

#include "RenderError.h"

namespace hopperlab::render {

namespace {

std::string moduleFolder() {
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&moduleFolder), &info) == 0 || info.dli_fname == nullptr) return {};
    const std::string path = info.dli_fname;
    const size_t slash = path.rfind('/');
    return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

}  // namespace

std::string assetPath(const std::string& relative) {
    std::vector<std::string> folders;
    if (const char* fromEnvironment = std::getenv("HOPPERLAB_ASSETS");
        fromEnvironment != nullptr && *fromEnvironment != '\0') {
        folders.push_back(fromEnvironment);
    }
    // An installed module's own copy first, so that it never draws with the
    // fonts of a source tree that happens to be where it was built.
    if (const std::string folder = moduleFolder(); !folder.empty()) {
        folders.push_back(folder + "/" HOPPERLAB_ASSETS_FROM_MODULE);
    }
    folders.push_back(HOPPERLAB_ASSETS_DIR);
    std::string tried;
    for (const std::string& folder : folders) {
        const std::string path = folder + "/" + relative;
        if (access(path.c_str(), R_OK) == 0) return path;
        tried += "\n  " + path;
    }
    throw RenderError("renderer asset " + relative + " not found; tried:" + tried +
                      "\nset HOPPERLAB_ASSETS to the hopperlab assets folder");
}

}  // namespace hopperlab::render
