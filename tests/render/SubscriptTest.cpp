// Subscripts in text (the rule above PlotSpec in RenderApi.h): which "_"
// make one, and that a subscript is drawn smaller and lower, adds to the
// width and has room below it in text cards, legends and axis labels.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "InkProbe.h"
#include "RenderTestApi.h"
#include "render/Subscripts.h"
#include "render/Utf8.h"

namespace hopperlab::render::testing {
namespace {

std::string utf8(const std::vector<std::uint32_t>& codePoints) {
    std::string out;
    for (std::uint32_t c : codePoints) {
        if (c < 0x80) {
            out += static_cast<char>(c);
        } else if (c < 0x800) {
            out += static_cast<char>(0xC0 | (c >> 6));
            out += static_cast<char>(0x80 | (c & 0x3F));
        } else {
            out += static_cast<char>(0xE0 | (c >> 12));
            out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (c & 0x3F));
        }
    }
    return out;
}

// The spans of a text written back with each subscript in brackets:
// "G_D" -> "G[D]".
std::string marked(const std::string& text) {
    std::string out;
    for (const TextSpan& span : splitSubscripts(decodeUtf8(text)))
        out += span.subscript ? "[" + utf8(span.codePoints) + "]" : utf8(span.codePoints);
    return out;
}

TEST(SubscriptRule, OneCharacterAfterALetterIsASubscript) {
    EXPECT_EQ(marked("G_D"), "G[D]");
    EXPECT_EQ(marked("r_w = 0.1585 m"), "r[w] = 0.1585 m");
    EXPECT_EQ(marked("μ_w"), "μ[w]");
    EXPECT_EQ(marked("t_c"), "t[c]");
    EXPECT_EQ(marked("θ_1, ρ_c"), "θ[1], ρ[c]");
    EXPECT_EQ(marked("A/d − r_w/d"), "A/d − r[w]/d");
}

TEST(SubscriptRule, BracesHoldASubscriptOfAnyLength) {
    EXPECT_EQ(marked("G_{H}"), "G[H]");
    EXPECT_EQ(marked("ρ_{c}"), "ρ[c]");
    EXPECT_EQ(marked("Q_{open} (s⁻¹)"), "Q[open] (s⁻¹)");
    EXPECT_EQ(marked("|Q − Q_{ref}|"), "|Q − Q[ref]|");
    // An unclosed brace is text.
    EXPECT_EQ(marked("Q_{open"), "Q_{open");
}

TEST(SubscriptRule, IdentifiersAndOtherUnderscoresPrintAsWritten) {
    for (const char* text : {"mu0.3_theta26", "thin_wall", "rw0.1585_wallsame_rest_mu0.3_particle", "a_b_c",
                             "Q_open", "run_12", "3_a", "x_", "_x", "x__y", "snapshot_t20.png"}) {
        EXPECT_EQ(marked(text), text);
    }
}

// One line of text, 48 px, on a white card.
Image textCard(const std::vector<std::string>& lines, int pixelSize = 48) {
    TextSpec spec;
    spec.width = 700;
    spec.height = 260;
    spec.pixelSize = pixelSize;
    spec.lines = lines;
    Image image;
    std::string error;
    EXPECT_TRUE(renderApi().text(spec, &image, &error)) << error;
    return image;
}

std::vector<PixelBox> glyphs(const Image& image) { return inkBlocks(image, wholeImage(image), isDark); }

TEST(Subscripts, AreDrawnSmallerAndLowerThanTheBaseText) {
    struct Pair {
        const char* subscripted;
        const char* plain;
    };
    for (const Pair& p : {Pair{"G_D", "GD"}, Pair{"G_{D}", "GD"}, Pair{"μ_w", "μw"}, Pair{"ρ_{c}", "ρc"},
                          Pair{"t_c", "tc"}}) {
        SCOPED_TRACE(p.subscripted);
        const std::vector<PixelBox> sub = glyphs(textCard({p.subscripted})), base = glyphs(textCard({p.plain}));
        ASSERT_EQ(sub.size(), 2u);
        ASSERT_EQ(base.size(), 2u);
        // The first glyph is the same; the second is about 70 % of its size
        // and its bottom lies lower, by about a quarter of the em (12 px).
        EXPECT_EQ(sub[0].height(), base[0].height());
        EXPECT_EQ(sub[0].bottom, base[0].bottom);
        EXPECT_LT(sub[1].height(), 0.8 * base[1].height());
        EXPECT_GT(sub[1].height(), 0.55 * base[1].height());
        EXPECT_LT(sub[1].width(), base[1].width());
        EXPECT_GE(sub[1].bottom - base[1].bottom, 8);
        EXPECT_LE(sub[1].bottom - base[1].bottom, 16);
    }
}

TEST(Subscripts, BracesAroundOneCharacterDrawTheSameAsNone) {
    EXPECT_EQ(textCard({"G_{D}"}).rgba, textCard({"G_D"}).rgba);
}

TEST(Subscripts, EveryCharacterInTheBracesIsASubscript) {
    const std::vector<PixelBox> sub = glyphs(textCard({"G_{HD}"})), base = glyphs(textCard({"GHD"}));
    ASSERT_EQ(sub.size(), 3u);
    ASSERT_EQ(base.size(), 3u);
    for (size_t k = 1; k < 3; ++k) {
        EXPECT_LT(sub[k].height(), 0.8 * base[k].height()) << k;
        EXPECT_GT(sub[k].bottom, base[k].bottom) << k;
    }
}

// Identifiers without descenders, so any ink below the baseline is the "_".
TEST(Subscripts, AnUnderscoreOfAnIdentifierIsDrawnAndNothingShrinks) {
    struct Pair {
        const char* with;
        const char* without;
    };
    for (const Pair& p : {Pair{"thin_wall", "thinwall"}, Pair{"mu0.3_theta26", "mu0.3theta26"}, Pair{"a_b_c", "abc"}}) {
        SCOPED_TRACE(p.with);
        const Image with = textCard({p.with}), without = textCard({p.without});
        const PixelBox letters = boundingBox(without, wholeImage(without), isDark);
        const PixelBox all = boundingBox(with, wholeImage(with), isDark);
        // Letters as tall as without the "_", and ink below them: a stroke
        // about half an em long (the underscore).
        EXPECT_EQ(all.top, letters.top);
        const PixelBox below{0, letters.bottom + 2, with.width - 1, with.height - 1};
        const std::vector<PixelBox> strokes = inkBlocks(with, below, isDark);
        ASSERT_FALSE(strokes.empty());
        for (const PixelBox& stroke : strokes) {
            EXPECT_GE(stroke.width(), 20);
            EXPECT_LE(stroke.height(), 6);
        }
    }
}

TEST(Subscripts, AddToTheWidthLessThanTheBaseCharacterWould) {
    // Where "= 1" starts after "r", "r_w" and "rw".
    const auto equalsAt = [](const char* text) {
        const std::vector<PixelBox> g = glyphs(textCard({text}));
        return g.size() >= 2 ? g[g.size() - 2].left : -1;
    };
    const int r = equalsAt("r = 1"), subscripted = equalsAt("r_w = 1"), plain = equalsAt("rw = 1");
    EXPECT_GT(subscripted, r + 10);
    EXPECT_LT(subscripted, plain - 5);
}

TEST(Subscripts, PushTheNextLineOfATextCardDown) {
    // "p" reaches down to the font's descender, a subscript "p" further.
    const Image sub = textCard({"G_p", "H"}), base = textCard({"Gp", "H"});
    const std::vector<PixelBox> subLines = inkBlocks(sub, wholeImage(sub), isDark, true);
    const std::vector<PixelBox> baseLines = inkBlocks(base, wholeImage(base), isDark, true);
    ASSERT_EQ(subLines.size(), 2u);
    ASSERT_EQ(baseLines.size(), 2u);
    EXPECT_GT(subLines[0].bottom, baseLines[0].bottom + 5);
    // The next line moves down with the subscript, keeping the clear rows a
    // descender leaves (to a pixel: ink and metrics round apart).
    EXPECT_GT(subLines[1].top, baseLines[1].top + 5);
    EXPECT_GE(subLines[1].top - subLines[0].bottom, baseLines[1].top - baseLines[0].bottom - 1);
}

PlotSpec linePlot() {
    PlotSpec spec;
    spec.width = 1000;
    spec.height = 700;
    Series s;
    s.kind = SeriesKind::Line;
    s.x = {0, 10};
    s.y = {0, 10};
    spec.series.push_back(s);
    return spec;
}

Image draw(const PlotSpec& spec) {
    Image image;
    std::string error;
    EXPECT_TRUE(renderApi().plot(spec, &image, &error)) << error;
    return image;
}

// Clear rows between the text lines inside the legend frame.
int legendLineGap(const Image& image) {
    const PixelBox frame = legendFrame(image);
    EXPECT_FALSE(frame.empty());
    const PixelBox inside{frame.left + 1, frame.top + 1, frame.right - 1, frame.bottom - 1};
    const std::vector<PixelBox> lines = inkBlocks(image, inside, isDark, true);
    EXPECT_EQ(lines.size(), 2u);
    if (lines.size() != 2) return -1;
    // The second line's letters stay inside the frame with room to spare.
    EXPECT_LT(lines[1].bottom, frame.bottom - 2);
    return lines[1].top - lines[0].bottom - 1;
}

TEST(Subscripts, LegendRowsMakeRoomForThem) {
    // "p" reaches down to the font's descender; a subscript "p" further.
    PlotSpec plain = linePlot(), sub = linePlot();
    plain.series[0].label = "dp";
    sub.series[0].label = "d_{p}";
    for (PlotSpec* spec : {&plain, &sub}) {
        Series second = spec->series[0];
        second.label = "dp";
        second.y = {0, 5};
        spec->series.push_back(second);
    }
    const int plainGap = legendLineGap(draw(plain)), subGap = legendLineGap(draw(sub));
    EXPECT_GT(plainGap, 0);
    EXPECT_GE(subGap, plainGap);
}

// Clear columns between the turned y label and the tick labels, and clear
// rows between the tick labels and the x label.
int yLabelGap(const Image& image) {
    const PixelBox area = axesArea(image);
    const std::vector<PixelBox> blocks = inkBlocks(image, {0, area.top, area.left - 3, area.bottom}, isDark);
    EXPECT_GE(blocks.size(), 2u);
    return blocks.size() >= 2 ? blocks[1].left - blocks[0].right - 1 : -1;
}

int xLabelGap(const Image& image) {
    const PixelBox area = axesArea(image);
    const std::vector<PixelBox> blocks =
        inkBlocks(image, {area.left, area.bottom + 3, area.right, image.height - 1}, isDark, true);
    EXPECT_GE(blocks.size(), 2u);
    return blocks.size() >= 2 ? blocks[1].top - blocks[0].bottom - 1 : -1;
}

TEST(Subscripts, AxisLabelMarginsMakeRoomForThem) {
    PlotSpec plain = linePlot(), sub = linePlot();
    plain.yLabel = "flowrate Qp (s⁻¹)";
    sub.yLabel = "flowrate Q_{p} (s⁻¹)";
    plain.xLabel = "diameter Dp (m)";
    sub.xLabel = "diameter D_{p} (m)";
    const Image plainImage = draw(plain), subImage = draw(sub);
    EXPECT_GT(yLabelGap(plainImage), 0);
    EXPECT_GE(yLabelGap(subImage), yLabelGap(plainImage));
    // The x label is lifted above its subscript: the tick labels keep their distance.
    EXPECT_GT(xLabelGap(plainImage), 0);
    EXPECT_GE(xLabelGap(subImage), xLabelGap(plainImage));
}

}  // namespace
}  // namespace hopperlab::render::testing
