#pragma once
#include <cstdint>
#include <vector>

namespace hopperlab::render {

// What a fragment of a quad computes its coverage from.
enum class ShapeKind : int {
    Flat = 0,      // coverage 1: rectangles, colour-bar cells
    Capsule = 1,   // distance to a segment minus a radius: discs, round-capped lines
    Box = 2,       // rotated rectangle: butt-capped lines, square markers
    Triangle = 3,  // equilateral triangle: triangle markers
    Glyph = 4,     // coverage from the glyph atlas's alpha
};

// One corner of a quad. Shapes are drawn as quads a pixel larger than the
// shape; the fragment shader turns the signed distance to the outline into
// coverage (clamp(0.5 - d, 0, 1)), which is what gives round discs and
// smooth lines without multisampling (OSMesa offers none).
struct Vertex {
    float x, y;                // canvas pixels, y down
    std::uint8_t rgba[4];
    float localX, localY;      // pixels in the shape's own frame (y up), or atlas texture coordinates
    float sizeA, sizeB;        // Capsule: half length, radius; Box: half extents; Triangle: half side
    float ring;                // >= 0: draw only a stroke of this half width along the outline
    float kind;                // ShapeKind
};

// The single GLSL 1.20 program every primitive goes through, and the buffer
// its vertices stream through. Needs a current GL context to construct.
class ShapeShader {
public:
    ShapeShader();
    ~ShapeShader();
    ShapeShader(const ShapeShader&) = delete;
    ShapeShader& operator=(const ShapeShader&) = delete;

    // Draws vertices as triangles onto a width x height canvas, sampling
    // glyph coverage from atlasTexture.
    void draw(const std::vector<Vertex>& vertices, int width, int height, unsigned atlasTexture);

private:
    unsigned program_ = 0;
    unsigned buffer_ = 0;
    int viewportUniform_ = -1;
    int atlasUniform_ = -1;
    int positionAttribute_ = -1, colorAttribute_ = -1, localAttribute_ = -1, shapeAttribute_ = -1;
};

}  // namespace hopperlab::render
