#include "verify/labels.h"

#include "symbolic/spec/yaml_source.h"

#include <yaml-cpp/yaml.h>

#include <set>
#include <sstream>

namespace secular {

std::string to_string(LabelStatus status) {
    switch (status) {
        case LabelStatus::checked: return "checked";
        case LabelStatus::input: return "input";
        case LabelStatus::not_checkable: return "not_checkable";
    }
    return "not_checkable";
}

std::map<std::string, LabelNote> load_label_notes(const std::filesystem::path& file) {
    const std::string text = yaml::read_input(file, "the labels file");
    const yaml::Reader reader(file.string(), yaml::Reader::Found::named);
    YAML::Node root;
    try {
        root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
        throw InputError(yaml::location(file.string(), e.mark), "not valid YAML: " + e.msg);
    }
    if (!root.IsMap()) throw InputError({file.string(), 1, 1}, "a labels file is a map with `labels:`");
    reader.check_duplicates(root);
    reader.check_keys(root, {"paper", "labels"}, "the labels file");
    const yaml::Entry labels = reader.require(root, "labels", "the labels file");
    reader.expect_map(labels, "labels");
    std::map<std::string, LabelNote> out;
    for (const auto& item : labels.second) {
        const std::string label = item.first.as<std::string>();
        const YAML::Node& value = item.second;
        if (!value.IsMap()) reader.fail(value, "label " + label + ": expected {status, reason}");
        reader.check_keys(value, {"status", "reason"}, "label " + label);
        LabelNote note;
        note.where = reader.at(item.first);
        const std::string status = reader.scalar(reader.require(value, "status", "label " + label), "status");
        if (status == "checked") {
            note.status = LabelStatus::checked;
        } else if (status == "input") {
            note.status = LabelStatus::input;
        } else if (status == "not_checkable") {
            note.status = LabelStatus::not_checkable;
        } else {
            reader.fail(value["status"], "label " + label + ": status is checked, input or not_checkable, got '" + status + "'");
        }
        note.reason = reader.scalar(reader.require(value, "reason", "label " + label), "reason");
        if (note.reason.empty()) reader.fail(value["reason"], "label " + label + ": the reason may not be empty");
        out[label] = std::move(note);
    }
    return out;
}

std::string find_label_notes(const std::filesystem::path& dir) {
    std::vector<std::filesystem::path> found;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
        const std::string n = e.path().filename().string();
        const std::string suffix = ".labels.yaml";
        if (e.is_regular_file() && n.size() > suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0) found.push_back(e.path());
    }
    return found.size() == 1 ? found.front().string() : std::string();
}

int LabelCoverage::count(LabelStatus s) const {
    int n = 0;
    for (const auto& l : labels) n += l.status == s;
    return n;
}

int LabelCoverage::unaccounted() const {
    int n = 0;
    for (const auto& l : labels) n += l.unaccounted;
    return n;
}

LabelCoverage account_labels(const TexSource& tex, const std::vector<SystemVerification>& systems, const std::map<std::string, LabelNote>& notes,
                             const std::string& notes_file) {
    LabelCoverage out;
    out.tex = tex.file;
    out.notes_file = notes_file;
    out.problems = tex.problems;
    std::map<std::string, std::vector<LabelClaim>> by_label;
    for (const auto& s : systems) {
        for (const auto& v : s.verdicts) {
            by_label[v.label.substr(0, v.label.find('#'))].push_back({v.label, v.verdict});
            for (const auto& used : v.uses) by_label[used].push_back({v.label, v.verdict});
        }
    }
    std::set<std::string> in_source;
    for (const auto& l : tex.distinct_labels()) {
        in_source.insert(l.label);
        LabelAccount a;
        a.label = l.label;
        a.line = l.line;
        a.target = l.target;
        const auto claims = by_label.find(l.label);
        const auto note = notes.find(l.label);
        if (claims != by_label.end()) {
            a.status = LabelStatus::checked;
            a.claims = claims->second;
            if (note != notes.end()) a.reason = note->second.reason;
        } else if (note != notes.end()) {
            a.status = note->second.status;
            a.reason = note->second.reason;
        } else {
            a.status = LabelStatus::not_checkable;
            a.unaccounted = true;
            a.reason = "unaccounted: no claim carries it and the labels file gives no reason";
        }
        out.labels.push_back(std::move(a));
    }
    for (const auto& [label, note] : notes) {
        if (!in_source.count(label)) out.problems.push_back(note.where.str() + ": " + label + " is not a label of " + tex.file);
    }
    for (const auto& [label, claims] : by_label) {
        if (!in_source.count(label)) {
            for (const auto& c : claims) out.problems.push_back("claim " + c.claim + ": " + label + " is not a label of " + tex.file);
        }
    }
    return out;
}

void quote_from_source(std::vector<SystemVerification>& systems, const TexSource& tex) {
    std::map<std::string, std::string> body;
    for (const auto& l : tex.distinct_labels()) {
        if (l.target == TexTarget::equation && !l.body.empty()) body[l.label] = l.body;
    }
    for (auto& s : systems) {
        for (auto& v : s.verdicts) {
            if (!v.statement_latex.empty() || v.label.find('#') != std::string::npos) continue;
            const auto it = body.find(v.label);
            if (it != body.end()) v.statement_latex = it->second;
        }
    }
}

nlohmann::json labels_json(const LabelCoverage& c) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& l : c.labels) {
        nlohmann::json claims = nlohmann::json::array();
        for (const auto& cl : l.claims) claims.push_back({{"claim", cl.claim}, {"verdict", to_string(cl.verdict)}});
        j.push_back({{"label", l.label},
                     {"status", to_string(l.status)},
                     {"claims", claims},
                     {"reason", l.reason},
                     {"line", l.line},
                     {"target", to_string(l.target)},
                     {"unaccounted", l.unaccounted}});
    }
    return j;
}

namespace {

std::string verdict_list(const LabelAccount& l) {
    std::map<std::string, int> n;
    for (const auto& c : l.claims) ++n[std::string(to_string(c.verdict))];
    std::string s;
    for (const auto& [verdict, count] : n) s += (s.empty() ? "" : ", ") + std::to_string(count) + " " + verdict;
    return s;
}

std::string cell(std::string s) {
    for (auto& ch : s) {
        if (ch == '|' || ch == '\n') ch = ' ';
    }
    return s;
}

}  // namespace

std::string labels_markdown(const LabelCoverage& c) {
    std::ostringstream md;
    md << "## Coverage of the paper's labels\n\n"
       << "Every `\\label` of `" << c.tex << "`: " << c.labels.size() << " labels, " << c.count(LabelStatus::checked) << " checked, "
       << c.count(LabelStatus::input) << " input, " << c.count(LabelStatus::not_checkable) << " not checkable";
    if (c.unaccounted() > 0) md << " (" << c.unaccounted() << " of them unaccounted for)";
    md << ".";
    if (!c.notes_file.empty()) md << " Reasons from `" << c.notes_file << "`.";
    md << "\n\n| label | line | labels | status | claims | reason |\n|---|---|---|---|---|---|\n";
    for (const auto& l : c.labels) {
        md << "| `" << l.label << "` | " << l.line << " | " << to_string(l.target) << " | " << to_string(l.status) << (l.unaccounted ? " (unaccounted)" : "")
           << " | " << verdict_list(l) << " | " << cell(l.reason) << " |\n";
    }
    if (!c.problems.empty()) {
        md << "\nWhat the source gets wrong as a document, and notes that match no label:\n\n";
        for (const auto& p : c.problems) md << "- " << cell(p) << "\n";
    }
    return md.str();
}

std::string labels_text(const LabelCoverage& c) {
    std::ostringstream os;
    os << c.labels.size() << " labels of " << c.tex << ": " << c.count(LabelStatus::checked) << " checked, " << c.count(LabelStatus::input)
       << " input, " << c.count(LabelStatus::not_checkable) << " not checkable";
    if (c.unaccounted() > 0) {
        os << "; " << c.unaccounted() << " unaccounted:";
        for (const auto& l : c.labels) {
            if (l.unaccounted) os << " " << l.label;
        }
    }
    os << "\n";
    for (const auto& p : c.problems) os << "  " << p << "\n";
    return os.str();
}

}  // namespace secular
