#pragma once
#include <string>
#include <vector>

#include "Canvas.h"
#include "ColorMap.h"
#include "Ticks.h"

namespace hopperlab::render {

// A vertical colour bar, low values at the bottom, with round-number ticks
// on its right, their labels, and a title running up beside them.
//
// clippedTop: some values lie above valueMax and were drawn in the top
// colour. The bar then ends in a triangle and its top is a tick labelled
// "≥ valueMax", so a reader does not take the top colour for valueMax.
class ColorBar {
public:
    ColorBar(Canvas& canvas, double valueMin, double valueMax, std::string title, int fontSize, double barHeight,
             bool clippedTop = false);

    // Horizontal room taken by bar, ticks, labels and title.
    double width() const { return width_; }
    void draw(Canvas& canvas, const ColorMap& map, Point topLeft) const;

private:
    double valueMin_, valueMax_;
    std::string title_;
    int fontSize_;
    double barHeight_, barWidth_, tickLength_, gap_;
    bool clippedTop_;
    std::vector<double> values_;
    std::vector<std::string> labels_;
    double labelWidth_ = 0.0;
    double width_ = 0.0;
};

}  // namespace hopperlab::render
