#pragma once
// The renderer's whole public surface: plain data in, RGBA pixels out.
//
// The renderer lives in a separately loaded module (libhopperlab_render.so)
// so that a run which asks for no figure loads no GL library and creates no
// GL context (sim/README.md; only figures need it). Callers get the function table below through
// loadRenderModule() in RenderModule.h; this header therefore carries no GL,
// FreeType or libpng type, only standard C++ values.
//
// Every function reports failure by returning false and writing a readable
// message to *error (error may be null). Nothing throws across the module
// boundary. The functions serialise on one internal lock, so they may be
// called from any thread, one drawing at a time; the OSMesa context is
// created on the first drawing call and reused (resized) for later ones.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hopperlab::render {

// Bumped whenever a struct below or the Api table changes layout; the loader
// refuses a module built against another version.
inline constexpr std::uint32_t kRenderApiVersion = 5;

// Scenes are in SI units (metres, m/s, seconds) with y pointing up.

struct Segment {
    double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
};

struct Disc {
    double x = 0.0, y = 0.0, radius = 0.0;
};

// A rectangle of the scene, e.g. the neck band where density and velocity
// are measured (|y - y0| <= halfHeight, |x - Lx/2| <= W/2).
struct Region {
    double left = 0.0, bottom = 0.0, right = 0.0, top = 0.0;
};

// One instant of one scene. The domain is [0, boxWidth] x [0, boxHeight];
// particles are drawn where they are and clipped to the box, so a disc that
// straddles the periodic edge y = 0 / y = boxHeight shows only its inside part.
// x, y, radius and speed are parallel arrays (one entry per particle).
struct SnapshotFrame {
    double boxWidth = 12.0;
    double boxHeight = 32.0;
    std::vector<Segment> walls;    // hopper and side walls (core lines), drawn as thick dark lines
    double wallRadius = 0.0;       // m: a thick wall is drawn as its capsule, 2 r_w wide
    std::vector<Disc> obstacles;   // drawn as grey discs
    std::optional<Region> band;    // outlined in red and labelled "band"
    std::vector<double> x, y, radius, speed;
    double time = 0.0;             // shown as "t = 20.0 s"
    std::string caption;           // shown above the scene, e.g. "D = 2 m"
};

struct SnapshotStyle {
    int width = 1600;              // image size in pixels
    int height = 1200;
    // Speed range mapped onto the colour map; speeds outside are clamped.
    // speedMax <= speedMin picks [0, a round number above the largest speed].
    // When a disc is faster than speedMax the colour bar ends in a triangle
    // and its top label reads "≥ speedMax".
    double speedMin = 0.0;
    double speedMax = 0.0;
    std::string colorMap = "viridis";  // assets/colormaps/<name>.csv
};

// Where a scene landed in the image, so callers (and tests) can map a point
// of the world to pixels: column = left + x * pixelsPerMetre,
// row = top + (boxHeight - y) * pixelsPerMetre, in continuous pixel
// coordinates (pixel (i, j) covers [i, i+1) x [j, j+1)).
struct SceneRect {
    double left = 0.0;
    double top = 0.0;
    double pixelsPerMetre = 0.0;
};

struct SnapshotLayout {
    std::vector<SceneRect> scenes;  // one per frame, in input order
};

// 8-bit RGBA, rows top to bottom, rgba.size() == 4 * width * height.
struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;
};

enum class SeriesKind {
    MarkersWithLine,  // markers joined by a line, with error bars if yerr is given
    Markers,          // markers only (with error bars if given), e.g. time averages
    Dots,             // small translucent dots, e.g. one per band snapshot
    Line,             // a line only, e.g. a fit
};

enum class MarkerFill { Filled, Open };

// Palette indices (Okabe & Ito's colour-blind-safe colours, then three of
// Paul Tol's): kCurveColors are the ones for curves, in order, nine that
// differ from each other under the common colour-vision deficiencies (black
// and the faint yellow left out); kBlackColor is for fits and references.
inline constexpr int kCurveColors[] = {0, 1, 2, 3, 4, 5, 8, 9, 10};
inline constexpr int kCurveColorCount = sizeof(kCurveColors) / sizeof(kCurveColors[0]);
inline constexpr int kBlackColor = 6;
inline constexpr int curveColor(int k) { return kCurveColors[((k % kCurveColorCount) + kCurveColorCount) % kCurveColorCount]; }
// Marker shapes: circle, square, triangle, diamond, inverted triangle,
// right- and left-pointing triangles. Curve k gets curveColor(k) and marker
// k % kMarkerCount: 63 curves before a colour and shape pair repeats.
inline constexpr int kMarkerCount = 7;
enum class LineStyle { Solid, Dashed };

struct Series {
    SeriesKind kind = SeriesKind::MarkersWithLine;
    std::string label;          // legend text; empty keeps the series out of the legend
    std::vector<double> x, y;
    std::vector<double> yerr;   // empty, or one half-width per point (e.g. standard error)
    int colorIndex = -1;        // into the palette (see kCurveColors); -1: next free curve colour
    int markerIndex = -1;       // 0 .. kMarkerCount-1 (see kMarkerCount); -1: next free
    double opacity = 0.0;       // Dots only: 0 < opacity <= 1, overlapping dots add up; 0: 0.5
    MarkerFill fill = MarkerFill::Filled;
    LineStyle lineStyle = LineStyle::Solid;
};

// A horizontal dashed line across the plot, e.g. the no-obstacle flowrate.
// Several lines of one colour (published values, all black) stay apart in
// the plot and the legend by their dash pattern: dashIndex 0 dashes, 1
// dots, 2 long dashes (modulo kReferenceDashCount).
inline constexpr int kReferenceDashCount = 3;
struct ReferenceLine {
    double y = 0.0;
    std::string label;
    int colorIndex = -1;        // -1: dark grey
    int dashIndex = 0;
    // > 0: a translucent band y ± halfWidth in the line's colour behind the
    // data (e.g. the no-obstacle flowrate's standard error); the legend
    // entry shows the dash over a patch of the band.
    double halfWidth = 0.0;
};

// A vertical dash-dotted line, e.g. a fitted breakpoint (critical density).
struct VerticalMarker {
    double x = 0.0;
    std::string label;
    int colorIndex = -1;        // -1: dark grey
};

// A labelled tick of an axis ticked by hand, e.g. a factor's two levels.
struct AxisTick {
    double value = 0.0;
    std::string label;
};

// Axis limits default to the data (error bars and reference lines included)
// plus a small margin; ticks sit at round numbers (1, 2, 2.5, 5 x 10^k).
// Text is UTF-8 and may use Greek letters, superscripts, ± etc.
// Error bars are drawn over the markers, and their caps are wider than a
// marker, so an error smaller than the marker still shows as two caps.
//
// Subscripts (every text: titles, axis labels, ticks, legend): "_{...}"
// sets what the braces hold as a subscript ("ρ_{c}", "Q_{open}"); so does
// "_" followed by one letter or digit when a letter stands before the "_"
// and no letter, digit or "_" after that character ("G_D", "r_w = 0.16 m",
// "μ_w"), as TeX reads a one-character subscript. Any other "_" is printed
// as it stands, so identifiers such as "mu0.3_theta26" or "thin_wall" read
// as written; so does "a_b_c": a word that follows a "_" takes no
// one-character subscript.
//
// xLog / yLog make an axis logarithmic (base 10):
//  - a point whose value on that axis is not finite or not positive is
//    skipped (and breaks its series' line, like a NaN); the rest of the
//    series is drawn. An error bar whose lower end is at or below zero runs
//    out through the bottom of the axes, without a cap at that end.
//    Reference lines (yLog) and vertical markers (xLog) at or below zero are
//    left out, legend entry included.
//  - default limits: the positive data range widened by 5 % of its decades
//    at each end; xMin/xMax/yMin/yMax still override and must be positive.
//  - lines between points are straight in log coordinates.
//  - ticks: powers of ten with minor ticks at 2..9 x 10^k; 1, 2, 5 x 10^k
//    when fewer than three powers of ten fall inside. Labels are plain
//    decimals (0.001, 0.01, 1, 10, 1000) when every label lies in
//    [10^-3, 10^4], otherwise powers of ten (10⁻⁴, 10⁰, 10², 2×10⁻⁵) for the
//    whole axis. See logTicks() in Ticks.h.
struct PlotSpec {
    int width = 1000;
    int height = 700;
    std::string title;
    std::string xLabel;         // with unit, e.g. "obstacle diameter D (m)"
    std::string yLabel;         // e.g. "flowrate Q (s⁻¹)"
    std::vector<Series> series;
    std::vector<ReferenceLine> referenceLines;
    std::vector<VerticalMarker> verticalMarkers;
    std::optional<double> xMin, xMax, yMin, yMax;
    // Given, the x axis is ticked and labelled at these values only (inside
    // the limits; ascending, finite), instead of at round numbers: for an
    // axis of categories, e.g. a factor's low and high level.
    std::vector<AxisTick> xTicks;
    // The same for the y axis: named categories up the axis (e.g. a
    // factorial's effects, one per row, the effect along x). The left margin
    // grows to hold the longest label.
    std::vector<AxisTick> yTicks;
    bool xLog = false;          // logarithmic x axis (see above)
    bool yLog = false;          // logarithmic y axis
};

// Lines of text on a white image; the figures' text path on its own (used to
// check glyph rendering, and handy for title cards).
struct TextSpec {
    int width = 800;
    int height = 200;
    int pixelSize = 24;         // font size (em height) in pixels
    std::vector<std::string> lines;
};

// The table the module hands out.
struct Api {
    std::uint32_t version;      // == kRenderApiVersion
    std::uint32_t structSize;   // == sizeof(Api)

    // One scene: discs coloured by speed, walls, obstacles, the band, caption,
    // time, a scale bar in metres under the box's left corner and a colour
    // bar "speed (m/s)" beside the box. layout may be null.
    bool (*snapshot)(const SnapshotFrame& frame, const SnapshotStyle& style, Image* image,
                     SnapshotLayout* layout, std::string* error);

    // Several scenes side by side at one size and one speed scale, each
    // captioned, sharing one colour bar. layout may be null.
    bool (*panel)(const std::vector<SnapshotFrame>& frames, const SnapshotStyle& style,
                  Image* image, SnapshotLayout* layout, std::string* error);

    bool (*plot)(const PlotSpec& spec, Image* image, std::string* error);

    bool (*text)(const TextSpec& spec, Image* image, std::string* error);

    // Writes to a temporary file in the same folder and rename()s it into
    // place, so `path` is either the old file or the complete new one. On
    // failure returns false with the path and the errno text.
    bool (*writePng)(const std::string& path, const Image& image, std::string* error);

    // Reads any PNG as 8-bit RGBA.
    bool (*readPng)(const std::string& path, Image* image, std::string* error);

    // The colour a scalar t in [0, 1] gets from a named colour map (clamped),
    // exactly as the snapshot draws it.
    bool (*colorMapLookup)(const std::string& name, double t, std::array<std::uint8_t, 3>* rgb,
                           std::string* error);

    // GL_RENDERER / GL_VERSION of the offscreen context (creates it).
    bool (*rendererInfo)(std::string* info, std::string* error);
};

}  // namespace hopperlab::render

// The module's single exported symbol.
extern "C" const hopperlab::render::Api* hopperlab_render_api();
