#include "cli/options.h"

#include "symbolic/spec/spec.h"

#include <CLI/CLI.hpp>

#include <cmath>
#include <exception>

namespace secular::cli {

double finite_number(const std::string& text, const std::string& option) {
    try {
        std::size_t used = 0;
        const double v = std::stod(text, &used);
        if (used == text.size() && std::isfinite(v)) return v;
    } catch (const std::exception&) {
    }
    throw InputError({option, 0, 0}, "not a finite number: '" + text + "'");
}

std::uint64_t seed_number(const std::string& text, const std::string& option) {
    const bool digits = !text.empty() && text.size() <= 20 && text.find_first_not_of("0123456789") == std::string::npos;
    if (digits) {
        try {
            std::size_t used = 0;
            const unsigned long long v = std::stoull(text, &used);
            if (used == text.size()) return static_cast<std::uint64_t>(v);
        } catch (const std::exception&) {
        }
    }
    throw InputError({option, 0, 0}, "not a seed (a whole number from 0 to 18446744073709551615): '" + text + "'");
}

std::map<std::string, double> assignments(const std::vector<std::string>& items, const std::string& option) {
    std::map<std::string, double> out;
    for (const auto& item : items) {
        const auto eq = item.rfind('=');
        if (eq == std::string::npos || eq == 0) throw InputError({option, 0, 0}, "expected NAME=VALUE, got '" + item + "'");
        out[item.substr(0, eq)] = finite_number(item.substr(eq + 1), option + " " + item.substr(0, eq));
    }
    return out;
}

void add_output_options(CLI::App& command, const OutputOptions& o) {
    if (o.format != nullptr) command.add_option("--format", *o.format, o.format_help)->capture_default_str()->check(CLI::IsMember(o.formats));
    if (o.json != nullptr) command.add_option("--json", *o.json, o.json_help);
    if (o.folder != nullptr) {
        CLI::Option* folder = command.add_option("-o,--output", *o.folder, o.folder_help);
        if (o.folder_required) folder->required();
        if (o.folder_default_shown) folder->capture_default_str();
    }
}

}  // namespace secular::cli
