#pragma once
#include <cstddef>
#include <string>

namespace hopperlab {

// Experiment files hold a few kB: a larger one is a mistake or hostile,
// refused before yaml-cpp spends time on it.
constexpr std::size_t kMaxFileBytes = 1 << 20;

// What yaml-cpp would accept, or choke on, but an experiment file must not
// hold, found before parsing with the place of the first offending
// character: bytes that are not UTF-8, control characters, tabs in the
// indentation, nesting deeper than 64 levels (flow brackets or block
// levels), an anchor, alias or tag name that is not ASCII or a tag name
// with a character yaml-cpp does not take into one, a ',' token outside
// any [...] or {...}, and a tag or anchor on a document's top-level node
// (yaml-cpp 0.7 loops forever on a tag like "!a^ {\n,", on a top-level ','
// and on a tagged top-level scalar followed by a '?' line, "! x\n? :";
// none belongs in an experiment file), and an explicit key ('?') or a
// [...] or {...} never closed, on which it can spend minutes. Throws
// InputError naming `file`.
void checkText(const std::string& text, const std::string& file);

}  // namespace hopperlab
