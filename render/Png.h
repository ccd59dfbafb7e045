#pragma once
#include <string>

#include "RenderApi.h"

namespace hopperlab::render {

// Both throw RenderError with the path and the reason.
void writePngAtomically(const std::string& path, const Image& image);
Image readPngFile(const std::string& path);

}  // namespace hopperlab::render
