// An example program on secular's C++ library (examples/cpp/CMakeLists.txt, docs/library.md):
// it derives, analyses or certifies a spec through the public headers alone and prints what
// the `secular` program prints.
//
//   use_secular SPEC            the derivation, as `secular derive SPEC --format json`
//   use_secular SPEC analyze    the analysis, as `secular analyze SPEC --format json`
//   use_secular SPEC certify    the certification, as `secular certify SPEC` (the wall times
//                               of the runs aside); exit status 1 when not certified
//
// Errors as `secular` reports them: the message on stderr, exit status 2 for a bad spec, 3 for
// an internal or numerical failure.
#include <secular/secular.h>

#include <exception>
#include <iostream>
#include <string>

namespace {

int print_derivation(const secular::Study& study) {
    const secular::Derivation& d = study.derivation();
    for (const auto& w : d.warnings) std::cerr << "use_secular: warning: " << w << '\n';
    std::cout << secular::to_json(d).dump(2) << '\n';
    return secular::ok;
}

int print_analysis(const secular::Study& study) {
    nlohmann::json j = secular::to_json(study.analysis());
    j["name"] = study.name();
    std::cout << j.dump(2) << '\n';
    return secular::ok;
}

int print_certification(const secular::Study& study) {
    const secular::CertifyOutcome outcome = secular::certify(study);
    for (const auto& note : outcome.code_notes) std::cerr << "use_secular: " << note << '\n';
    for (const auto& w : outcome.warnings) std::cerr << "use_secular: warning: " << w << '\n';
    std::cout << secular::format_certification(study.name(), outcome);
    return outcome.result.verdict == secular::numeric::Certification::certified ? secular::ok : secular::findings;
}

}  // namespace

int main(int argc, char** argv) {
    const std::string stage = argc == 3 ? argv[2] : "derive";
    if ((argc != 2 && argc != 3) || (stage != "derive" && stage != "analyze" && stage != "certify")) {
        std::cerr << "usage: use_secular SPEC [derive|analyze|certify]\n";
        return secular::bad_input;
    }
    const std::string spec = argv[1];
    try {
        const secular::Study study = secular::Study::load(spec);
        if (stage == "analyze") return print_analysis(study);
        if (stage == "certify") return print_certification(study);
        return print_derivation(study);
    } catch (...) {
        const secular::Failure failure = secular::classify(std::current_exception(), spec);
        std::cerr << failure.message << '\n';
        return failure.status;
    }
}
