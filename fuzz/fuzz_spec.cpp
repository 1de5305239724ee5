// libFuzzer target: the spec loader, what `secular derive` does before the engine runs
// (YAML, the structure, every expression scanned and parsed by GiNaC, the checks).
#include "fuzz/fuzz_common.h"

#include "symbolic/spec/spec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    return secular::fuzz::run(data, size, [](const std::string& text) {
        const secular::Spec spec = secular::parse_spec(text, "fuzz.yaml");
        // What the engine reads first: a loaded spec must answer these without throwing.
        (void)spec.time();
        (void)spec.small();
        for (const auto& c : spec.coordinates) (void)spec.coordinate(c.name);
        for (const auto& l : spec.leading) (void)spec.leading_of(l.unknown);
    });
}
