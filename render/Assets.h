#pragma once
#include <string>

namespace hopperlab::render {

// Full path of a file under the assets folder (fonts, colour maps). Looks in
// $HOPPERLAB_ASSETS, then the installed copy beside the module
// (<prefix>/share/hopperlab/assets from <prefix>/lib/hopperlab), then the
// source tree's assets/ (compiled in). Throws
// RenderError naming every folder tried when the file is in none of them.
std::string assetPath(const std::string& relative);

}  // namespace hopperlab::render
