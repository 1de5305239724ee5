// The TeX name of a symbol of a spec, for the claims' printed forms (verify/) and the labels of
// the figures (study/): the spec's own name for it (its `tex:` map) or, for the name's head
// before trailing digits, a Greek letter, eps as \varepsilon; digits a subscript. Below
// study/ because both floors name symbols the same way.
#pragma once

#include <map>
#include <string>

namespace secular {

std::string tex_name(const std::string& name, const std::map<std::string, std::string>& names = {});

}  // namespace secular
