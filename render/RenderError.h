#pragma once
#include <stdexcept>

namespace hopperlab::render {

// Thrown inside the module and turned into (false, message) at the Api
// boundary in ModuleEntry.cpp; it never crosses into the caller.
class RenderError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace hopperlab::render
