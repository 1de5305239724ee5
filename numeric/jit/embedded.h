// What the build embeds for run-time compilation (numeric/jit/embed.cmake): the headers the
// generated code includes and the build id that stamps every cached library.
#pragma once

#include <cstddef>

namespace secular::numeric::jit {

struct EmbeddedHeader {
    const char* path;  // relative include path, e.g. "numeric/dop853.h"
    const char* text;
};

extern const char* const build_id;
extern const EmbeddedHeader embedded_headers[];
extern const std::size_t embedded_header_count;

}  // namespace secular::numeric::jit
