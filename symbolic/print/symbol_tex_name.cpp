#include "symbolic/print/symbol_tex_name.h"

#include <cctype>
#include <set>

namespace secular {

std::string tex_name(const std::string& name, const std::map<std::string, std::string>& names) {
    if (const auto it = names.find(name); it != names.end()) return it->second;
    // Perturbations dchi, dAr: \delta\chi, \delta A_r; theta_s: \theta^*.
    if (name.size() > 2 && name.compare(name.size() - 2, 2, "_s") == 0) return tex_name(name.substr(0, name.size() - 2), names) + "^*";
    if (name.size() > 1 && name[0] == 'd' && name != "delta" && name.rfind("delta", 0) != 0) {
        const std::string rest = name.substr(1);
        if (std::isupper(static_cast<unsigned char>(rest[0])) != 0 || tex_name(rest, names) != rest) {
            if (rest.size() == 2 && std::isupper(static_cast<unsigned char>(rest[0])) != 0 && std::islower(static_cast<unsigned char>(rest[1])) != 0) {
                return "\\delta " + rest.substr(0, 1) + "_" + rest.substr(1);
            }
            return "\\delta " + tex_name(rest, names);
        }
    }
    static const std::set<std::string> greek{"alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota",
                                             "kappa", "lambda", "mu", "nu", "xi", "pi", "rho", "sigma", "tau", "upsilon",
                                             "phi", "chi", "psi", "omega", "Gamma", "Delta", "Theta", "Lambda", "Xi", "Pi",
                                             "Sigma", "Phi", "Psi", "Omega"};
    std::size_t digits = name.size();
    while (digits > 0 && std::isdigit(static_cast<unsigned char>(name[digits - 1])) != 0) --digits;
    std::string head = name.substr(0, digits);
    const std::string sub = name.substr(digits);
    if (const auto it = names.find(head); it != names.end()) head = it->second;
    else if (head == "eps") head = "\\varepsilon";
    else if (greek.count(head) != 0) head = "\\" + head;
    return sub.empty() ? head : head + "_{" + sub + "}";
}

}  // namespace secular
