// Where a piece of input came from, for messages. Its own header so that the engine's
// result (derivation.h) can carry a place without depending on the spec model.
#pragma once

#include <string>

namespace secular {

// Where a piece of input came from; line and column are 1-based, 0 when unknown.
struct SourceLocation {
    std::string file;
    int line = 0;
    int column = 0;
    [[nodiscard]] std::string str() const;  // "file:line:column" (parts omitted when unknown)
};

}  // namespace secular
