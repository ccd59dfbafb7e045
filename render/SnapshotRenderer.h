#pragma once
#include <vector>

#include "RenderApi.h"
#include "Renderer.h"

namespace hopperlab::render {

// Scenes side by side (one for a plain snapshot), each true to scale and
// captioned, one shared colour bar. Throws RenderError on invalid input.
Image renderScenes(Renderer& renderer, const std::vector<SnapshotFrame>& frames, const SnapshotStyle& style,
                   SnapshotLayout* layout);

}  // namespace hopperlab::render
