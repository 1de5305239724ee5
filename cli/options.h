// Option values shared by the subcommands: a finite number, NAME=VALUE assignments. Each
// bad value is an InputError naming the option (exit 2). And the one place that declares
// the output options, so that every command spells them alike (design.md, "Commands").
#pragma once

#include "io/output_file.h"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace secular::cli {

// The whole text as a finite double (no NaN, no infinity, nothing left over).
double finite_number(const std::string& text, const std::string& option);

// A seed of a random direction: a whole number from 0 to 2^64 - 1, digits only.
std::uint64_t seed_number(const std::string& text, const std::string& option);

// NAME=VALUE items (--set mu=0.1) as a map; `option` names them in messages ("--set").
std::map<std::string, double> assignments(const std::vector<std::string>& items, const std::string& option);

// The output options of one command, bound to its own fields: `--format F` (what stdout
// shows), `--json FILE` (the JSON to a file, whatever --format) and `-o,--output DIR` (where
// it writes files). A null field: the command does not take that option. The help texts
// are the command's own; the spellings are the same everywhere.
struct OutputOptions {
    std::string* format = nullptr;      // its initial value is the default
    std::vector<std::string> formats;   // the values --format takes
    std::string format_help = "Output format";
    std::string* json = nullptr;
    std::string json_help = "Also write the JSON (what --format json prints) to this file, whatever --format";
    std::string* folder = nullptr;
    std::string folder_help = "Output folder";
    bool folder_required = false;
    bool folder_default_shown = false;  // a default folder, shown in --help
};
void add_output_options(CLI::App& command, const OutputOptions& options);

// `j` in --json FILE when one was given (indented by 2, a final newline: what --format json
// prints); a file that cannot be written is an io::WriteError (exit 3).
template <class Json>
void write_json_file(const std::string& file, const Json& j) {
    if (!file.empty()) io::write_file(file, j.dump(2) + "\n");
}

}  // namespace secular::cli
