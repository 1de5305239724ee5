// The TeX names of symbol names, for every floor that prints one (the LaTeX of derive and
// analyze, verify's verdicts, the figures' gnuplot labels). Here, below the study and the
// verify stage, so that the study's figures do not reach into verify's internals for it; one
// table of letters for both conventions below.
#pragma once

#include <map>
#include <string>

namespace secular {

// A Greek letter's name as its TeX command (sigma -> \sigma, Omega -> \Omega), eps as
// \varepsilon; any other word unchanged.
std::string tex_letter(const std::string& word);

// The TeX name of a symbol for labels and verdicts: the spec's own name for it (`names`, from
// `tex:`) or, for the name's head before trailing digits, tex_letter; the digits a braced
// subscript (kappa4 -> \kappa_{4}); perturbations dchi, dAr as \delta\chi, \delta A_r and
// theta_s as \theta^*.
std::string tex_name(const std::string& name, const std::map<std::string, std::string>& names = {});

// The TeX name of a symbol inside printed expressions (to_latex, for symbols without a TeX
// name of their own): both sides of an underscore named (phi_A -> \phi_{A}, braces where the
// head has a subscript of its own), tex_letter for the head, trailing digits a subscript
// braced only beyond one digit (kappa4 -> \kappa_4). The golden LaTeX of derive keeps this form.
std::string tex_symbol_name(const std::string& name);

}  // namespace secular
