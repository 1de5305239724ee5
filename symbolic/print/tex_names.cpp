#include "symbolic/print/tex_names.h"

#include <algorithm>
#include <cctype>
#include <iterator>

namespace secular {

std::string tex_letter(const std::string& word) {
    static constexpr const char* greek[] = {
        "alpha", "beta",  "gamma", "delta", "epsilon", "varepsilon", "zeta",  "eta",     "theta", "vartheta",
        "iota",  "kappa", "lambda", "mu",   "nu",      "xi",         "pi",    "varpi",   "rho",   "sigma",
        "tau",   "upsilon", "phi", "varphi", "chi",    "psi",        "omega", "Gamma",   "Delta", "Theta",
        "Lambda", "Xi",   "Pi",    "Sigma", "Upsilon", "Phi",        "Psi",   "Omega"};
    if (word == "eps") return "\\varepsilon";
    if (std::find(std::begin(greek), std::end(greek), word) != std::end(greek)) return "\\" + word;
    return word;
}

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
    std::size_t digits = name.size();
    while (digits > 0 && std::isdigit(static_cast<unsigned char>(name[digits - 1])) != 0) --digits;
    std::string head = name.substr(0, digits);
    const std::string sub = name.substr(digits);
    if (const auto it = names.find(head); it != names.end()) head = it->second;
    else head = tex_letter(head);
    return sub.empty() ? head : head + "_{" + sub + "}";
}

std::string tex_symbol_name(const std::string& name) {
    // phi_A -> \phi_{A}, c_theta -> c_{\theta}: both sides named, braces where the base has a
    // subscript of its own (delta1_A -> {\delta_1}_{A}, never a double subscript).
    const std::size_t underscore = name.find('_');
    if (underscore != std::string::npos && underscore > 0 && underscore + 1 < name.size()) {
        const std::string head = tex_symbol_name(name.substr(0, underscore));
        const std::string sub = tex_symbol_name(name.substr(underscore + 1));
        return (head.find('_') != std::string::npos ? "{" + head + "}" : head) + "_{" + sub + "}";
    }
    std::size_t cut = name.size();
    while (cut > 0 && std::isdigit(static_cast<unsigned char>(name[cut - 1])) != 0) --cut;
    const std::string base = tex_letter(name.substr(0, cut));
    const std::string digits = name.substr(cut);
    if (digits.empty() || base.empty()) return base.empty() ? name : base;
    return base + (digits.size() == 1 ? "_" + digits : "_{" + digits + "}");
}

}  // namespace secular
