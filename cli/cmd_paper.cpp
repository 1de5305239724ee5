// `secular paper`: the whole pipeline on the paper's three systems (derive, analyze,
// verify, certify, compare, figures) and a report a referee can read, report.md and
// report.json, in the output folder. Each stage of each system is run on its own: a
// failure is recorded in the report and the run goes on.
#include "cli/commands.h"

#include "symbolic/analysis.h"
#include "symbolic/analysis_printers.h"
#include "symbolic/multiple_scales.h"
#include "symbolic/printers.h"

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace secular::cli {

namespace fs = std::filesystem;

namespace {

constexpr const char* paper_systems[] = {"parametric_duffing", "dimer_well", "dimer_sliding"};

void write_text(const fs::path& path, const std::string& content) {
    std::ofstream out(path, std::ios::binary);
    out << content;
    if (!out) throw std::runtime_error("cannot write " + path.string());
}

std::string fixed(double value, int digits) {
    std::ostringstream os;
    os << std::fixed << std::setprecision(digits) << value;
    return os.str();
}

// One stage of one system: its Markdown section, its JSON, its status and time.
struct Stage {
    std::string name;
    Failure failure{ok, ""};
    double seconds = 0;
    std::string markdown;
    nlohmann::json json;
};

template <class F>
Stage run_stage(const std::string& name, const std::string& context, std::ostream& err, F&& body) {
    Stage s;
    s.name = name;
    const auto start = std::chrono::steady_clock::now();
    try {
        body(s);
    } catch (...) {
        s.failure = classify(std::current_exception(), context);
        err << "secular paper: " << context << ": " << name << " failed: " << s.failure.message << "\n";
    }
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return s;
}

struct SystemReport {
    std::string name;
    std::string title;
    std::string source;
    std::string spec;
    std::vector<Stage> stages;
};

std::string code_block(const std::string& lang, const std::string& body) { return "```" + lang + "\n" + body + (body.empty() || body.back() == '\n' ? "" : "\n") + "```\n"; }

std::string certification_table(const std::vector<SystemReport>& systems) {
    std::ostringstream md;
    md << "| system | eps | error | error with phase | energy drift | expected order | fitted order | verdict |\n"
       << "|---|---|---|---|---|---|---|---|\n";
    for (const auto& s : systems) {
        for (const auto& st : s.stages) {
            if (st.name != "certify" || st.failure.status != ok) continue;
            const auto& j = st.json;
            bool first = true;
            for (const auto& run : j.at("runs")) {
                std::ostringstream row;
                row << "| " << (first ? s.name : "") << " | " << run.at("eps").get<double>() << " | " << std::scientific
                    << std::setprecision(2) << run.at("error").get<double>() << " | " << run.at("phase_error").get<double>()
                    << " | " << run.at("energy_drift").get<double>() << std::defaultfloat << " | ";
                if (first) {
                    row << (j.at("expected_order_is_lower_bound").get<bool>() ? ">= " : "") << j.at("expected_order").get<double>()
                        << " | " << std::setprecision(3) << j.at("fitted_order").get<double>() << " | **" << j.at("verdict").get<std::string>()
                        << "** |";
                } else {
                    row << " | | |";
                }
                md << row.str() << "\n";
                first = false;
            }
        }
    }
    return md.str();
}

}  // namespace

int run_paper(const PaperCommand& command, std::ostream& err) {
    try {
        const fs::path derivations = command.derivations;
        if (!fs::is_directory(derivations)) {
            throw InputError({derivations.string(), 0, 0}, "no such directory; run from the repository root or pass --derivations DIR");
        }
        const fs::path output = command.output;
        fs::create_directories(output);
        const auto start = std::chrono::steady_clock::now();

        std::vector<SystemReport> systems;
        const std::size_t total = std::size(paper_systems);
        for (std::size_t i = 0; i < total; ++i) {
            SystemReport sys;
            sys.name = paper_systems[i];
            sys.spec = (derivations / (sys.name + ".yaml")).string();
            const std::string tag = "[" + std::to_string(i + 1) + "/" + std::to_string(total) + "] " + sys.name;
            std::optional<Spec> spec;
            std::optional<Derivation> derivation;

            err << "secular paper: " << tag << ": derive" << std::endl;
            sys.stages.push_back(run_stage("derive", sys.spec, err, [&](Stage& st) {
                spec = load_spec(sys.spec);
                sys.title = spec->title;
                sys.source = spec->source;
                derivation = derive(*spec);
                st.json = to_json(*derivation);
                write_text(output / (sys.name + ".txt"), format_text(*derivation));
                write_text(output / (sys.name + ".tex"), format_latex(*derivation));
                write_text(output / (sys.name + ".json"), st.json.dump(2) + "\n");
                st.markdown = "Amplitude equations (full output: `" + sys.name + ".txt`, `.tex`, `.json`):\n\n" +
                              code_block("text", format_text_amplitude_equations(*derivation)) + "\n" +
                              code_block("latex", format_latex_amplitude_equations(*derivation));
            }));
            if (!derivation) {
                systems.push_back(std::move(sys));
                continue;
            }

            err << "secular paper: " << tag << ": analyze" << std::endl;
            sys.stages.push_back(run_stage("analyze", sys.spec, err, [&](Stage& st) {
                const Analysis a = analyze(*spec, *derivation);
                st.json = to_json(a);
                const std::string text = format_text(a, sys.title);
                write_text(output / (sys.name + ".analysis.txt"), text);
                write_text(output / (sys.name + ".analysis.json"), st.json.dump(2) + "\n");
                std::ostringstream md;
                md << "Analysis (full output: `" << sys.name << ".analysis.txt`):\n\n";
                for (const auto& t : a.tongues) {
                    md << "- instability tongue about the " << (t.about == "trivial state" ? t.about : "state " + t.about) << ": $"
                       << to_latex(t.lower) << " < " << t.parameter << " < " << to_latex(t.upper) << "$\n";
                }
                for (const auto& inv : a.invariants) {
                    md << "- constant of motion " << inv.name << " (" << inv.origin << "), checked: $" << to_latex(a.autonomous.to_public(inv.expression)) << "$\n";
                }
                md << "- " << a.fixed_points.size() << " fixed points, with their linearisation and type, in the full output\n";
                st.markdown = md.str();
            }));

            err << "secular paper: " << tag << ": certify" << std::endl;
            sys.stages.push_back(run_stage("certify", sys.spec, err, [&](Stage& st) {
                const CertifyOutcome o = certify_spec(sys.spec, {}, false, err);
                st.json = o.json;
                write_text(output / (sys.name + ".certify.json"), o.json.dump(2) + "\n");
                st.markdown = "Certification (`" + sys.name + ".certify.json`):\n\n" + code_block("text", format_certification(sys.name, o));
            }));
            systems.push_back(std::move(sys));
        }
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

        // report.md: the summary tables first, then each system.
        std::ostringstream md;
        md << "# The paper, regenerated by secular\n\n"
           << "*Parametric resonance in a conservative system of coupled nonlinear oscillators* (Maddi, Coste,\n"
           << "Saint Jean): its three systems, from the specs in `" << derivations.string() << "`, by `secular paper` (secular "
           << version << ") in " << fixed(seconds, 1) << " s.\n\n";
        md << "## Certification\n\n" << certification_table(systems) << "\n";
        for (const auto& sys : systems) {
            md << "## " << (sys.title.empty() ? sys.name : sys.title) << "\n\n"
               << "Spec `" << sys.spec << "`" << (sys.source.empty() ? "" : " (" + sys.source + ")") << ".\n\n";
            for (const auto& st : sys.stages) {
                md << "### " << st.name << " (" << fixed(st.seconds, 2) << " s)\n\n";
                if (st.failure.status != ok) {
                    md << "**Failed** (exit status " << st.failure.status << "):\n\n" << code_block("text", st.failure.message) << "\n";
                    continue;
                }
                md << st.markdown << "\n";
            }
        }
        write_text(output / "report.md", md.str());

        nlohmann::json j;
        j["version"] = version;
        j["seconds"] = seconds;
        j["systems"] = nlohmann::json::array();
        int status = ok;
        for (const auto& sys : systems) {
            nlohmann::json s{{"name", sys.name}, {"title", sys.title}, {"spec", sys.spec}};
            for (const auto& st : sys.stages) {
                s[st.name] = st.failure.status == ok ? st.json : nlohmann::json{{"error", st.failure.message}};
                s["seconds"][st.name] = st.seconds;
                status = std::max(status, st.failure.status);
            }
            j["systems"].push_back(std::move(s));
        }
        write_text(output / "report.json", j.dump(2) + "\n");
        err << "secular paper: report in " << (output / "report.md").string() << " (" << fixed(seconds, 1) << " s)" << std::endl;
        return status;
    } catch (...) {
        return report_failure(std::current_exception(), "", err);
    }
}

}  // namespace secular::cli
