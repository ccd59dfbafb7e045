#pragma once
#include <string>
#include <vector>

#include "Canvas.h"

namespace hopperlab::render {

// How an entry's sample (the swatch left of its label) is drawn. Reference
// and marker lines both get a horizontal swatch with their dash pattern:
// dashes for a reference level, dash-dots for a vertical marker. A
// reference level with a band gets its dashes over a patch of the band.
enum class SwatchKind { Line, MarkerOnLine, Marker, Dots, Dashes, DashesOverBand };

// How opaque a reference line's band is, in the plot and in its swatch:
// light enough that the data drawn over it keep their colours.
inline constexpr double kReferenceBandAlpha = 0.18;

struct LegendEntry {
    SwatchKind swatch = SwatchKind::Line;
    std::string label;
    Rgba color;
    MarkerShape marker = MarkerShape::Circle;
    bool openMarker = false;
    std::vector<double> dashPattern;  // empty: solid
};

// Sizes shared by the plot and its legend, so swatches match the data.
struct PlotStroke {
    double lineWidth;
    double markerRadius;
    double markerStroke;
    double dotRadius;
};

class PlotLegend {
public:
    PlotLegend(Canvas& canvas, std::vector<LegendEntry> entries, int fontSize, const PlotStroke& stroke);

    // Lays the entries out in as many columns as it takes to stay within
    // maxHeight, but no wider than maxWidth. Where even that is too little,
    // the last data-point entries (marker swatches, the most numerous and
    // the least telling one by one) give way to one saying how many are
    // left out; lines, clouds, reference lines and vertical markers stay.
    // The legend never runs off the image.
    void wrapWithin(Canvas& canvas, double maxWidth, double maxHeight);

    bool empty() const { return entries_.empty(); }
    double width() const { return width_; }
    double height() const { return height_; }

    // Where inside `area` the legend covers the fewest of `occupied` (data
    // marks sampled in pixels), trying corners first; *covered gets that count.
    Point bestPlacement(const Rect& area, const std::vector<Point>& occupied, int* covered) const;

    void draw(Canvas& canvas, Point topLeft) const;

private:
    std::vector<LegendEntry> entries_;
    int fontSize_;
    PlotStroke stroke_;
    double padding_, rowHeight_, swatchWidth_, gap_;
    std::vector<double> labelWidths_;   // one per entry
    std::vector<double> columnLeft_;    // from the box's left edge, one per column
    std::size_t rows_ = 0;
    double width_ = 0.0, height_ = 0.0;

    // The width of labels of these widths laid out in columns of `rows`;
    // fills *columnLeft with each column's left edge.
    double layOut(const std::vector<double>& labelWidths, std::size_t rows, std::vector<double>* columnLeft) const;
    // Lays the entries out in columns of `rows`: rows_, columnLeft_, width_, height_.
    void setRows(std::size_t rows);
};

}  // namespace hopperlab::render
