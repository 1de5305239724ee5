// The spec model's small helpers; the loading and validation is in spec_loader.cpp.
#include "symbolic/spec/spec.h"

#include <algorithm>
#include <utility>

namespace secular {

std::string SourceLocation::str() const {
    std::string out = file;
    if (line <= 0) return out;
    if (!out.empty()) out += ':';
    out += std::to_string(line);
    if (column > 0) {
        out += ':';
        out += std::to_string(column);
    }
    return out;
}

namespace {
std::string located(const SourceLocation& where, const std::string& message) {
    const std::string prefix = where.str();
    return prefix.empty() ? message : prefix + ": " + message;
}
}  // namespace

InputError::InputError(SourceLocation where, const std::string& message)
    : std::runtime_error(located(where, message)), where_(std::move(where)), message_(message) {}

const GiNaC::realsymbol& Symbols::get(const std::string& name, const std::string& tex_name) {
    auto it = by_name_.find(name);
    if (it == by_name_.end()) {
        GiNaC::realsymbol symbol = tex_name.empty() ? GiNaC::realsymbol(name) : GiNaC::realsymbol(name, tex_name);
        it = by_name_.emplace(name, symbol).first;
    }
    return it->second;
}

bool Symbols::contains(const std::string& name) const { return by_name_.count(name) != 0; }

const GiNaC::realsymbol& Symbols::at(const std::string& name) const { return by_name_.at(name); }

GiNaC::symtab Symbols::table(const std::vector<std::string>& names) const {
    GiNaC::symtab out;
    for (const auto& name : names) out[name] = at(name);
    return out;
}

const Coordinate& Spec::coordinate(const std::string& coordinate_name) const {
    auto it = std::find_if(coordinates.begin(), coordinates.end(),
                           [&](const Coordinate& c) { return c.name == coordinate_name; });
    if (it == coordinates.end()) throw std::out_of_range("no coordinate '" + coordinate_name + "' in spec " + name);
    return *it;
}

std::vector<GiNaC::ex> NormalModes::to_physical(const std::vector<GiNaC::ex>& eta) const {
    std::vector<GiNaC::ex> q(physical.size(), 0);
    for (std::size_t i = 0; i < q.size(); ++i)
        for (std::size_t j = 0; j < modes.size() && j < eta.size(); ++j) q[i] += modes[j].shape[i] * eta[j];
    return q;
}

std::vector<GiNaC::ex> NormalModes::to_modal(const std::vector<GiNaC::ex>& q) const {
    std::vector<GiNaC::ex> eta(inverse.size(), 0);
    for (std::size_t j = 0; j < eta.size(); ++j)
        for (std::size_t i = 0; i < inverse[j].size() && i < q.size(); ++i) eta[j] += inverse[j][i] * q[i];
    return eta;
}

const LeadingMode* Spec::leading_of(const std::string& unknown) const {
    auto it = std::find_if(leading.begin(), leading.end(),
                           [&](const LeadingMode& mode) { return mode.unknown == unknown; });
    return it == leading.end() ? nullptr : &*it;
}

}  // namespace secular
