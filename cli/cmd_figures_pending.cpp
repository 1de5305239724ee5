// `secular figures`: in progress (issue 5). Until the figure module lands, the command
// checks its input and says it is not implemented yet (exit 3).
#include "cli/commands.h"

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace secular::cli {

int run_figures(const std::string& spec, const std::string& /*output*/, bool /*no_render*/,
                const std::vector<std::string>& /*only*/, std::ostream& /*out*/, std::ostream& err) {
    if (!spec.empty() && !std::filesystem::exists(spec)) {
        err << spec << ": no such file or directory\n";
        return bad_input;
    }
    return not_implemented("figures", err);
}

}  // namespace secular::cli
