#pragma once
// Finds and loads the renderer module on demand. The program links only this
// small loader (and libdl), never GL: a run that draws no figure never calls
// loadRenderModule() and so maps no GL library and creates no GL context.

#include <string>

#include "RenderApi.h"

namespace hopperlab::render {

// Loads libhopperlab_render.so the first time it is called and returns its
// function table; later calls return the same table. Looks, in order:
//   1. in the folder of the running executable (/proc/self/exe), where the
//      build puts the module next to the hopperlab binary, then in
//      <that folder>/../lib/hopperlab, where `cmake --install` copies it;
//   2. at the module's path in the build tree (compiled in), so test and
//      tool executables elsewhere in the build find it too;
//   3. at the path in the environment variable HOPPERLAB_RENDER_MODULE.
// Returns nullptr, with every path tried and why it failed in *error, when
// no candidate loads or the module was built against another RenderApi.h.
const Api* loadRenderModule(std::string* error);

}  // namespace hopperlab::render
