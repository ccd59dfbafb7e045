#pragma once
#include <string>

#include "Canvas.h"
#include "ColorMap.h"
#include "Ticks.h"

namespace hopperlab::render {

// A vertical colour bar, low values at the bottom, with round-number ticks
// on its right, their labels, and a title running up beside them.
class ColorBar {
public:
    ColorBar(Canvas& canvas, double valueMin, double valueMax, std::string title, int fontSize, double barHeight);

    // Horizontal room taken by bar, ticks, labels and title.
    double width() const { return width_; }
    void draw(Canvas& canvas, const ColorMap& map, Point topLeft) const;

private:
    double valueMin_, valueMax_;
    std::string title_;
    int fontSize_;
    double barHeight_, barWidth_, tickLength_, gap_;
    TickSet ticks_;
    double labelWidth_ = 0.0;
    double width_ = 0.0;
};

}  // namespace hopperlab::render
