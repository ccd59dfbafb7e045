#pragma once
// Pixel-space drawing on the offscreen context: anti-aliased shapes, lines
// and text, batched into one vertex stream and drawn in call order (later
// calls paint over earlier ones). Coordinates are canvas pixels, x right,
// y down, pixel (i, j) covering [i, i+1) x [j, j+1).

#include <string_view>
#include <vector>

#include "Color.h"
#include "Font.h"
#include "RenderApi.h"
#include "ShapeShader.h"

namespace hopperlab::render {

class GLContext;
class GlyphAtlas;

struct Point {
    double x = 0.0, y = 0.0;
};

struct Rect {
    double left = 0.0, top = 0.0, right = 0.0, bottom = 0.0;
    double width() const { return right - left; }
    double height() const { return bottom - top; }
    bool intersects(const Rect& other) const {
        return left < other.right && other.left < right && top < other.bottom && other.top < bottom;
    }
    bool contains(Point p) const { return p.x >= left && p.x <= right && p.y >= top && p.y <= bottom; }
};

enum class Cap { Round, Butt };
enum class HAlign { Left, Center, Right };
// Middle centres the capital height on y, which is what a tick label wants.
enum class VAlign { Top, Middle, Baseline, Bottom };
// Up reads bottom to top (a y-axis label); alignment then runs along the text.
enum class TextDirection { Horizontal, Up };
enum class MarkerShape { Circle, Square, Triangle, Diamond, InvertedTriangle, RightTriangle, LeftTriangle };
inline constexpr int kMarkerShapeCount = 7;

class Canvas {
public:
    // Binds a width x height buffer and clears it to white.
    Canvas(GLContext& gl, ShapeShader& shader, GlyphAtlas& atlas, Font& font, int width, int height);

    int width() const { return width_; }
    int height() const { return height_; }

    void fillRect(const Rect& rect, Rgba color);
    void fillGradientRect(const Rect& rect, Rgba top, Rgba bottom);
    void line(Point from, Point to, double width, Rgba color, Cap cap = Cap::Round);
    // Round caps double as round joins; for opaque colours only (overlaps
    // of a translucent line would show).
    void polyline(const std::vector<Point>& points, double width, Rgba color);
    // pattern: alternating on/off lengths in pixels, continued across vertices.
    void dashedPolyline(const std::vector<Point>& points, double width, Rgba color,
                        const std::vector<double>& pattern);
    void disc(Point centre, double radius, Rgba color);
    void ring(Point centre, double radius, double strokeWidth, Rgba color);
    // radius: of the circle; other shapes are sized to look as large.
    void marker(MarkerShape shape, Point centre, double radius, bool open, double strokeWidth, Rgba color);

    TextRun measure(std::string_view text, int pixelSize);
    int lineHeight(int pixelSize);
    // Snaps the anchor to whole pixels so glyphs are copied, not resampled.
    void text(std::string_view text, int pixelSize, Point anchor, HAlign hAlign, VAlign vAlign, Rgba color,
              TextDirection direction = TextDirection::Horizontal);

    // Later drawing is confined to rect (whole pixels) until clearClip().
    void setClip(const Rect& rect);
    void clearClip();

    // Draws everything batched and returns the picture.
    Image finish();

private:
    void shape(Point centre, Point axis, double halfU, double halfV, float sizeA, float sizeB, float ring,
               ShapeKind kind, Rgba color);
    void pushVertex(double x, double y, Rgba color, double localX, double localY, float sizeA, float sizeB,
                    float ring, ShapeKind kind);
    void flush();

    GLContext& gl_;
    ShapeShader& shader_;
    GlyphAtlas& atlas_;
    Font& font_;
    int width_;
    int height_;
    std::vector<Vertex> vertices_;
};

}  // namespace hopperlab::render
