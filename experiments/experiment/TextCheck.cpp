#include "experiment/TextCheck.h"

#include <cstdio>
#include <vector>

#include "experiment/Experiment.h"

namespace hopperlab {

namespace {

// yaml-cpp parses nesting recursively: deeper flow brackets or block levels
// than this are refused before they cost it its stack.
constexpr int kMaxNesting = 64;

// The characters yaml-cpp 0.7 takes into a tag's name (its Tag() pattern:
// letters, digits, '-' and #;/?:@&=+$_.~*'(), '%' for an escape, and '!'
// of a handle such as "!!").
bool tagCharacter(char c) {
    const unsigned char u = static_cast<unsigned char>(c);
    if (u >= 0x80) return false;
    if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9')) return true;
    for (const char* k = "-#;/?:@&=+$_.~*'()!%"; *k; ++k)
        if (c == *k) return true;
    return false;
}

}  // namespace

// The scan knows just enough YAML to skip comments, quoted, plain and block
// scalars, so `name: a[b` or `x: a, b` is text.
void checkText(const std::string& text, const std::string& file) {
    if (text.size() > kMaxFileBytes)
        throw InputError(file, {}, "", "the file has more than 1 MiB; experiment files are smaller");
    auto fail = [&](int line, int column, const std::string& message) {
        throw InputError(file, {line, column}, "", message);
    };
    const std::string tooDeep = "nesting deeper than " + std::to_string(kMaxNesting) + " levels";
    auto at = [&](std::size_t k) { return k < text.size() ? text[k] : '\n'; };
    auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
    auto flowIndicator = [](char c) { return c == ',' || c == '[' || c == ']' || c == '{' || c == '}'; };
    std::vector<int> indents;  // block indentation levels open at this line
    int line = 1, column = 0, flowDepth = 0, lineIndent = 0;
    int blockScalarParent = -1;  // indentation of the line that opened a | or > scalar
    bool lineStart = true, skipLine = false, afterBlank = true, plain = false;
    // Until a document's first node: a tag or anchor there is refused.
    bool documentStart = true;
    const std::string rootProperty =
        "a tag or anchor on the document's top-level node; an experiment file's top level is a plain map "
        "(name:, scene:, run:, sweep:, outputs:)";
    char quote = 0;  // ' or " inside a quoted scalar
    // The outermost [ or { open, for the error of one never closed.
    struct {
        int line = 0, column = 0;
        char bracket = 0;
    } outerFlow;
    std::size_t i = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;  // a byte-order mark
    while (i < text.size()) {
        unsigned char c = static_cast<unsigned char>(text[i]);
        ++column;
        if (c >= 0x80) {
            const int extra = c >= 0xC2 && c <= 0xDF ? 1 : c >= 0xE0 && c <= 0xEF ? 2 : c >= 0xF0 && c <= 0xF4 ? 3 : -1;
            bool valid = extra > 0 && i + std::size_t(extra) < text.size();
            unsigned code = valid ? c & (0x3F >> extra) : 0;
            for (int k = 1; valid && k <= extra; ++k) {
                const unsigned char next = static_cast<unsigned char>(text[i + k]);
                valid = (next & 0xC0) == 0x80;
                code = (code << 6) | (next & 0x3F);
            }
            // Overlong forms, UTF-16 surrogates and code points past U+10FFFF.
            if (valid && ((extra == 2 && code < 0x800) || (extra == 3 && code < 0x10000) ||
                          (code >= 0xD800 && code <= 0xDFFF) || code > 0x10FFFF))
                valid = false;
            if (!valid) {
                char hex[8];
                std::snprintf(hex, sizeof hex, "0x%02X", c);
                fail(line, column, std::string("byte ") + hex + " is not UTF-8; experiment files must be UTF-8 text");
            }
            i += std::size_t(extra);
            c = 'a';  // a letter as far as YAML is concerned
        } else if (c == '\r' && at(i + 1) != '\n') {
            // A carriage return alone is a line break to yaml-cpp but not to
            // this scan (it would miss a ',' outside [...] on the next line,
            // on which yaml-cpp 0.7 loops forever: " : \r[\n," hangs it).
            fail(line, column, "a carriage return without a line feed; experiment files use LF or CRLF line endings");
        } else if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F) {
            char code[16];
            std::snprintf(code, sizeof code, "U+%04X", c);
            fail(line, column, std::string("control character ") + code + " is not allowed in an experiment file");
        }
        ++i;
        if (c == '\n') {
            ++line;
            column = 0;
            lineStart = afterBlank = true;
            skipLine = plain = false;
            continue;
        }
        if (quote) {
            if (c == '\\' && quote == '"' && at(i) != '\n' && static_cast<unsigned char>(at(i)) < 0x80) {
                ++i, ++column;
            } else if (c == static_cast<unsigned char>(quote)) {
                if (quote == '\'' && at(i) == '\'')
                    ++i, ++column;  // '' inside '...'
                else
                    quote = 0;
            }
            continue;
        }
        if (lineStart && c != ' ') {
            lineStart = false;
            lineIndent = column;
            // The content lines of a | or > scalar are more indented than its parent.
            if (blockScalarParent >= 0 && (column > blockScalarParent || c == '\r'))
                skipLine = true;
            else if (c != '\r')
                blockScalarParent = -1;
            if (!skipLine && c == '\t' && flowDepth == 0)
                fail(line, column, "a tab in the indentation; YAML indents with spaces only");
            if (!skipLine && c != '#' && c != '\r' && flowDepth == 0) {
                while (!indents.empty() && indents.back() >= column) indents.pop_back();
                indents.push_back(column);
                if (int(indents.size()) > kMaxNesting) fail(line, column, tooDeep);
            }
            // yaml-cpp reads a '%' in the first column as a directive, to the end of the line.
            if (!skipLine && column == 1 && c == '%' && flowDepth == 0) {
                skipLine = true;
                continue;
            }
            // "---" and "..." mark documents; a node may follow.
            if (!skipLine && column == 1 &&
                (text.compare(i - 1, 3, "---") == 0 || text.compare(i - 1, 3, "...") == 0) && blank(at(i + 2))) {
                i += 2, column += 2;
                documentStart = true;
                continue;
            }
        }
        if (skipLine || c == '\r') continue;
        if (c == ' ' || c == '\t') {
            afterBlank = true;
            continue;
        }
        const bool separated = afterBlank;
        afterBlank = false;
        if (c == '#' && separated) {
            skipLine = true;  // a comment, to the end of the line
            continue;
        }
        // yaml-cpp 0.7 loops forever on a tagged or anchored top-level
        // scalar followed by a '?' line ("! x\n? :", "&a a\n?"); the top
        // level of an experiment file is a map with no use for either.
        const bool rootNode = documentStart && flowDepth == 0;
        documentStart = false;
        if (plain) {
            // A plain scalar ends at ": ", and in [...] or {...} at , [ ] { }.
            if (c == ':' && (blank(at(i)) || (flowDepth > 0 && flowIndicator(at(i))))) {
                plain = false;
                continue;
            }
            if (flowDepth == 0 || !flowIndicator(char(c))) continue;
            plain = false;
        }
        if (c == ',' && flowDepth == 0) fail(line, column, "',' outside a [...] or {...} list");
        if (c == '"' || c == '\'') {
            quote = char(c);
        } else if (c == '[' || c == '{') {
            if (++flowDepth > kMaxNesting) fail(line, column, tooDeep);
            if (flowDepth == 1) outerFlow = {line, column, char(c)};
        } else if (c == ']' || c == '}') {
            if (flowDepth > 0) --flowDepth;
        } else if ((c == '-' || c == '?' || c == ':') && (blank(at(i)) || (flowDepth > 0 && flowIndicator(at(i))))) {
            // yaml-cpp 0.7 can spend minutes on explicit keys mixed with
            // unclosed flows (a 2 kB file found by the fuzzer ran for more
            // than a minute); an experiment file's keys are plain words.
            if (c == '?')
                fail(line, column, "an explicit key ('?'); experiment files write every key as a plain word before ':'");
            // "- - - x": compact block sequences nest on one line.
            if (c == '-' && flowDepth == 0) {
                indents.push_back(column + 1);
                if (int(indents.size()) > kMaxNesting) fail(line, column, tooDeep);
            }
        } else if (c == '!' && at(i) != '<') {
            // A tag. yaml-cpp ends its name at the first character that is not
            // a tag character, and what follows can loop it forever ("!a^ {\n,"
            // or a non-ASCII letter in the name): the name is refused unless
            // every character up to a blank or flow indicator is one.
            const int from = column;
            while (!blank(at(i)) && !flowIndicator(at(i))) {
                if (!tagCharacter(at(i)))
                    fail(line, from, "a tag ('!...') may hold only ASCII letters, digits and -#;/?:@&=+$_.~*'()!%");
                ++i, ++column;
            }
            if (rootNode) fail(line, from, rootProperty);
        } else if (c == '&' || c == '!' || c == '*') {
            // An anchor or alias name, or a verbatim tag !<...> (yaml-cpp ends
            // it at a flow indicator too). Its bytes skip the UTF-8 check above,
            // so a name holds ASCII only.
            const int from = column;
            while (!blank(at(i)) && !flowIndicator(at(i))) {
                if (static_cast<unsigned char>(at(i)) >= 0x80)
                    fail(line, from, "an anchor, alias or tag name may hold only ASCII characters");
                ++i, ++column;
            }
            if (rootNode && c != '*') fail(line, from, rootProperty);
        } else if ((c == '|' || c == '>') && flowDepth == 0) {
            blockScalarParent = lineIndent;
            skipLine = true;  // the header's indicators and comment
        } else if (c != ',') {
            plain = true;
        }
    }
    // yaml-cpp 0.7 can loop for minutes on a flow left open at the end of
    // the file (82 bytes, "- {p9[39\n,hoppe", found by the fuzzer).
    if (flowDepth > 0)
        fail(outerFlow.line, outerFlow.column,
             std::string("'") + outerFlow.bracket + "' is never closed (no matching '" +
                 (outerFlow.bracket == '[' ? ']' : '}') + "' before the end of the file)");
}

}  // namespace hopperlab
