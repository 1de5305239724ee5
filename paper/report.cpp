// `secular paper`: the whole pipeline on the paper's three systems (derive, analyze,
// verify, certify, compare, figures), and on the consistent expansion of the sliding dimer
// that the tool adds, with a report a referee can read, report.md and report.json, in the
// output folder. Each stage is run on its own: a failure is recorded in the report and the
// run goes on.
#include "paper/paper.h"

#include "paper/figures/paper_figures.h"
#include "study/certification.h"
#include "study/failure.h"

#include "numeric/figures.h"
#include "symbolic/analysis.h"
#include "symbolic/analysis_printers.h"
#include "symbolic/markdown.h"
#include "symbolic/multiple_scales.h"
#include "symbolic/printers.h"
#include "symbolic/verify_labels.h"
#include "symbolic/verify_report.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <optional>
#include <sstream>

namespace secular::paper {

namespace fs = std::filesystem;

namespace {

// The systems of the report: the paper's three, then those the tool adds (a spec missing
// from the derivations folder is recorded as a failed stage, not skipped silently).
struct SystemEntry {
    const char* name;
    bool paper;  // one of the paper's (claims, hand-written code to compare)
};
constexpr SystemEntry report_systems[] = {
    {"parametric_duffing", true}, {"dimer_well", true}, {"dimer_sliding", true}, {"dimer_sliding_phase", false}};

// The paper's figures in the order it prints them.
constexpr const char* paper_figure_order[] = {"fig:portraitmathieu", "fig:compaMathieu",   "fig:Tonguenonlin",
                                              "fig:energtrans",      "fig:PortraitPhaseTheo", "fig:PortraitPhaseCalc",
                                              "fig:evoltimedata",    "fig:DimereSlidingRP", "fig:DimereSliding"};

void write_text(const fs::path& path, const std::string& content) {
    std::ofstream out(path, std::ios::binary);
    out << content;
    if (!out) throw std::runtime_error("cannot write " + path.string());
}

using markdown::fixed;

std::string sci(double value, int digits = 2) {
    std::ostringstream os;
    os << std::scientific << std::setprecision(digits) << value;
    return os.str();
}

std::string cell(const std::string& text) { return markdown::text_cell(text); }

std::string code_block(const std::string& lang, const std::string& body) {
    return "```" + lang + "\n" + body + (body.empty() || body.back() == '\n' ? "" : "\n") + "```\n";
}

// One stage: its Markdown section, its JSON, its status and time.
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

std::string failed_markdown(const Stage& st) {
    return "**Failed** (exit status " + std::to_string(st.failure.status) + "):\n\n" + code_block("text", st.failure.message);
}

struct SystemReport {
    std::string name;
    bool paper = true;
    std::string title;
    std::string source;
    std::string spec;
    std::vector<Stage> stages;
    std::optional<CertifyOutcome> certification;
    std::optional<CompareOutcome> comparison;
    std::optional<Study> study;  // loaded once; handed to verification and figures too
    [[nodiscard]] const Stage* stage(const std::string& n) const {
        for (const auto& st : stages) {
            if (st.name == n) return &st;
        }
        return nullptr;
    }
};

std::string status_word(const Stage* st) {
    if (st == nullptr) return "not run";
    return st->failure.status == ok ? "ok" : "**failed**";
}

std::string certification_table(const std::vector<SystemReport>& systems) {
    std::ostringstream md;
    md << "| system | eps | error | error with phase | energy drift | expected order | fitted order | verdict |\n"
       << "|---|---|---|---|---|---|---|---|\n";
    for (const auto& s : systems) {
        if (!s.certification) continue;
        const auto& j = s.certification->json;
        bool first = true;
        for (const auto& run : j.at("runs")) {
            md << "| " << (first ? s.name : "") << " | " << run.at("eps").get<double>() << " | " << sci(run.at("error").get<double>())
               << " | " << sci(run.at("phase_error").get<double>()) << " | " << (run.at("energy_drift").is_null() ? std::string("n/a") : sci(run.at("energy_drift").get<double>())) << " | ";
            if (first) {
                md << (j.at("expected_order_is_lower_bound").get<bool>() ? ">= " : "") << j.at("expected_order").get<double>() << " | "
                   << fixed(j.at("fitted_order").get<double>(), 2) << " | **" << j.at("verdict").get<std::string>() << "** |";
            } else {
                md << " | | |";
            }
            md << "\n";
            first = false;
        }
    }
    return md.str();
}

std::string comparison_tables(const std::vector<SystemReport>& systems) {
    std::ostringstream md;
    md << "| system | generated function | paper | points | max rel. difference | tolerance | agrees | ns generated | ns hand-written |\n"
       << "|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& s : systems) {
        if (!s.comparison) continue;
        for (const auto& f : s.comparison->comparison.functions) {
            md << "| " << s.name << " | `" << f.name << "` | `" << f.label << "` | " << f.points << " | "
               << (f.problem.empty() ? sci(f.max_rel_diff) : "not compared: " + cell(f.problem)) << " | " << sci(f.tolerance, 0) << " | "
               << (f.agree ? "yes" : "**no**") << " | " << fixed(f.ns_generated, 1) << " | " << fixed(f.ns_handwritten, 1) << " |\n";
        }
    }
    md << "\nThe same equations integrated side by side (generated against hand-written, the largest eps of the spec's `certify` "
          "section over its whole horizon):\n\n"
       << "| system | integrated | paper | t_end | max rel. difference of the states | steps (generated / hand-written) |\n"
       << "|---|---|---|---|---|---|\n";
    for (const auto& s : systems) {
        if (!s.comparison) continue;
        for (const auto& in : s.comparison->comparison.integrations) {
            md << "| " << s.name << " | `" << in.name << "` | `" << in.label << "` | " << fixed(in.t_end, 1) << " | "
               << (in.problem.empty() ? sci(in.max_rel_diff) : "failed: " + cell(in.problem)) << " | " << in.steps_generated << " / "
               << in.steps_handwritten << " |\n";
        }
    }
    return md.str();
}

std::string figure_panel_markdown(const figures::FigureRecord& f, const std::string& folder) {
    std::ostringstream md;
    md << "#### " << (f.panel.empty() ? f.name : "panel " + f.panel) << " (`" << f.name << "`)\n\n";
    md << "![" << f.label << (f.panel.empty() ? "" : " " + f.panel) << "](" << folder << "/" << f.name << ".png)\n\n";
    if (!f.shows.empty()) md << f.shows << ". Files: ";
    bool first = true;
    int data_files = 0;
    for (const auto& file : f.files) {
        if (file.rfind("data/", 0) == 0) {
            ++data_files;  // the plotted data: counted, not listed
            continue;
        }
        md << (first ? "" : ", ") << "[`" << fs::path(file).filename().string() << "`](" << folder << "/" << file << ")";
        first = false;
    }
    if (data_files > 0) md << (first ? "" : ", and ") << data_files << " data file" << (data_files > 1 ? "s" : "") << " in `" << folder << "/data/`";
    md << ".\n\n";
    if (!f.against_paper.empty()) {
        md << "| quantity | the paper | measured | agrees |\n|---|---|---|---|\n";
        for (const auto& c : f.against_paper) {
            md << "| " << cell(c.quantity) << " | " << cell(c.paper.empty() ? "(not given)" : c.paper) << " | " << cell(c.measured) << " | "
               << (c.agrees ? "yes" : "**no**") << " |\n";
        }
        md << "\n";
    }
    if (!f.differences.empty()) {
        md << "Where the tool differs from the paper:\n\n";
        for (const auto& d : f.differences) md << "- " << d << "\n";
        md << "\n";
    }
    if (!f.notes.empty()) {
        md << "Notes:\n\n";
        for (const auto& n : f.notes) md << "- " << n << "\n";
        md << "\n";
    }
    return md.str();
}

// The figures grouped by label: the paper's in its order, then the others.
std::string figures_markdown(const std::vector<figures::FigureRecord>& records, const std::string& folder, bool paper) {
    std::vector<std::string> labels;
    if (paper) {
        for (const char* l : paper_figure_order) labels.emplace_back(l);
    } else {
        for (const auto& f : records) {
            const bool known = std::find(std::begin(paper_figure_order), std::end(paper_figure_order), f.label) != std::end(paper_figure_order);
            if (!known && std::find(labels.begin(), labels.end(), f.label) == labels.end()) labels.push_back(f.label);
        }
    }
    std::ostringstream md;
    for (const auto& label : labels) {
        std::vector<const figures::FigureRecord*> panels;
        for (const auto& f : records) {
            if (f.label == label) panels.push_back(&f);
        }
        md << "### " << label << "\n\n";
        if (panels.empty()) {
            md << "**Missing**: not drawn in this run (see the figures stage above).\n\n";
            continue;
        }
        if (panels.front()->caption.empty()) {
            md << "(The caption is the paper's: run with `--tex PAPER.tex` to quote it here.)\n\n";
        } else {
            md << "> " << cell(panels.front()->caption) << "\n\n";
        }
        for (const auto* f : panels) md << figure_panel_markdown(*f, folder);
    }
    return md.str();
}

// Each figure row that disagrees with the paper, as a failing claim of its system (kind
// `figure`), so that the claims table holds every verdict.
void add_figure_claims(std::vector<SystemVerification>& verification, const figures::FiguresResult& drawn) {
    for (const auto& r : drawn.figures) {
        int n = 0;
        for (const auto& row : r.against_paper) {
            if (row.agrees || row.paper.empty()) continue;
            ClaimVerdict v;
            v.system = r.system;
            // One label per row: fig:portraitmathieu#c-figure-2.
            v.label = r.label + "#" + (r.panel.empty() ? std::string() : r.panel + "-") + "figure-" + std::to_string(++n);
            v.kind = "figure";
            v.verdict = "fails";
            v.statement = row.quantity + ": " + row.paper + " (the paper)";
            v.derived = row.measured + " (measured)";
            v.detail = "figure " + r.name + ": " + row.quantity + " is " + row.measured + " on the regenerated figure, the paper prints " + row.paper +
                       " (docs/figures.md).";
            v.location = {"figures/" + r.name + ".json", 0, 0};
            auto it = std::find_if(verification.begin(), verification.end(), [&](const SystemVerification& s) { return s.name == r.system; });
            if (it == verification.end()) {
                SystemVerification s;
                s.name = r.system;
                s.claims_file = "(figures)";
                verification.push_back(std::move(s));
                it = std::prev(verification.end());
            }
            it->verdicts.push_back(std::move(v));
        }
    }
}

}  // namespace

int run_paper(const PaperOptions& command, std::ostream& err) {
    try {
        const fs::path derivations = command.derivations;
        if (!fs::is_directory(derivations)) {
            throw InputError({derivations.string(), 0, 0}, "no such directory; run from the repository root or pass --derivations DIR");
        }
        // The figure captions from the paper's own source, when given (the project keeps no
        // copy of its sentences).
        const std::map<std::string, std::string> captions = command.tex.empty() ? std::map<std::string, std::string>{} : read_captions(command.tex);
        const fs::path output = command.output;
        fs::create_directories(output);
        const auto start = std::chrono::steady_clock::now();

        // 1. Each system: derive, analyze, certify, compare.
        std::vector<SystemReport> systems;
        const std::size_t total = std::size(report_systems);
        for (std::size_t i = 0; i < total; ++i) {
            SystemReport sys;
            sys.name = report_systems[i].name;
            sys.paper = report_systems[i].paper;
            sys.spec = (derivations / (sys.name + ".yaml")).string();
            const std::string tag = "[" + std::to_string(i + 1) + "/" + std::to_string(total) + "] " + sys.name;
            // One study per system: loaded and derived once, handed to every stage.
            std::optional<Study> study;
            const Derivation* derivation = nullptr;

            err << "secular paper: " << tag << ": derive" << std::endl;
            sys.stages.push_back(run_stage("derive", sys.spec, err, [&](Stage& st) {
                study = Study::load(sys.spec);
                sys.title = study->spec().title;
                sys.source = study->spec().source;
                derivation = &study->derivation();
                st.json = to_json(*derivation);
                write_text(output / (sys.name + ".txt"), format_text(*derivation));
                write_text(output / (sys.name + ".tex"), format_latex(*derivation));
                write_text(output / (sys.name + ".json"), st.json.dump(2) + "\n");
                st.markdown = "Amplitude equations (full output with the corrections and the self-checks of each order: `" + sys.name +
                              ".txt`, `.tex`, `.json`):\n\n" + code_block("text", format_text_amplitude_equations(*derivation)) + "\n" +
                              code_block("latex", format_latex_amplitude_equations(*derivation));
            }));
            if (!derivation) {
                systems.push_back(std::move(sys));
                continue;
            }

            err << "secular paper: " << tag << ": analyze" << std::endl;
            sys.stages.push_back(run_stage("analyze", sys.spec, err, [&](Stage& st) {
                const Analysis& a = study->analysis();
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
                    md << "- constant of motion " << inv.name << " (" << inv.origin << "), checked: $" << to_latex(a.autonomous.to_public(inv.expression))
                       << "$\n";
                }
                md << "- " << a.fixed_points.size() << " fixed points, with their linearisation and type, in the full output\n";
                st.markdown = md.str();
            }));

            err << "secular paper: " << tag << ": certify" << std::endl;
            sys.stages.push_back(run_stage("certify", sys.spec, err, [&](Stage& st) {
                CertifyOutcome o = certify(*study);
                st.json = o.json;
                write_text(output / (sys.name + ".certify.json"), o.json.dump(2) + "\n");
                st.markdown = "Certification (`" + sys.name + ".certify.json`):\n\n" + code_block("text", format_certification(sys.name, o));
                sys.certification = std::move(o);
            }));

            if (sys.paper) {
                err << "secular paper: " << tag << ": compare" << std::endl;
                sys.stages.push_back(run_stage("compare", sys.spec, err, [&](Stage& st) {
                    CompareOutcome o = compare_with_paper(*study);
                    st.json = o.json;
                    write_text(output / (sys.name + ".compare.json"), o.json.dump(2) + "\n");
                    write_text(output / (sys.name + ".compare.txt"), numeric::format_text(o.comparison));
                    st.markdown = "Generated code against the paper's printed equations (`" + sys.name + ".compare.txt`): " +
                                  (o.comparison.all_agree() ? "all agree" : "**some disagree**") + "; table in the summary above.\n";
                    sys.comparison = std::move(o);
                }));
            }
            sys.study = std::move(study);
            systems.push_back(std::move(sys));
        }
        // The studies, for the stages that take specs by path: nothing is loaded or derived twice.
        PreparedSpecs prepared;
        for (const auto& s : systems) {
            if (!s.study) continue;
            try {
                prepared[fs::path(s.spec).lexically_normal().string()] = s.study->prepared();
            } catch (...) {
                // Its analysis failed (the analyze stage says so); the stages load it themselves.
            }
        }

        // 2. The paper's claims.
        err << "secular paper: verify the claims of " << (derivations / "*.claims.yaml").string() << std::endl;
        std::vector<SystemVerification> verification;
        std::optional<LabelCoverage> coverage;
        Stage verify = run_stage("verify", derivations.string(), err, [&](Stage& st) {
            verification = run_verification({derivations.string()}, &err, prepared);
            // A claim that holds on an expansion which does not certify is kept apart from holds.
            std::map<std::string, CertificationSummary> certified;
            for (const auto& s : systems) {
                if (s.certification) certified[s.name] = certification_summary(*s.certification, s.name + ".certify.json");
            }
            apply_certification(verification, certified);
            st.json = verification_json(verification);  // claims.md and claims.json after the figures (their rows are claims too)
        });

        // 3. The figures, and the certification figure.
        err << "secular paper: figures" << std::endl;
        const fs::path figures_dir = output / "figures";
        figures::FiguresResult drawn;
        std::optional<figures::FigureRecord> certification_plot;
        Stage figures_stage = run_stage("figures", derivations.string(), err, [&](Stage& st) {
            figures::FiguresOptions options;
            options.output = figures_dir;
            options.drivers = {figure_driver()};
            options.captions = captions;
            options.prepared = prepared;
            options.progress = [&err](const std::string& line) { err << "secular paper: " << line << '\n' << std::flush; };
            drawn = figures::make_figures(figures::spec_files(derivations), options);
            std::vector<figures::ErrorSeries> series;
            for (const auto& s : systems) {
                if (!s.certification) continue;
                figures::ErrorSeries e;
                e.system = s.name;
                for (const auto& run : s.certification->result.runs) {
                    e.eps.push_back(run.eps);
                    e.error.push_back(run.error);
                }
                e.expected_order = s.certification->result.expected_order;
                e.lower_bound = s.certification->result.expected_is_lower_bound;
                e.fitted_order = s.certification->result.fitted_order;
                e.verdict = s.certification->result.verdict;
                series.push_back(std::move(e));
            }
            if (!series.empty()) certification_plot = figures::certification_figure(series, options);
            st.json = drawn.to_json();
            if (!drawn.rendered) {
                throw std::runtime_error("gnuplot did not produce every image (" + std::to_string(drawn.missing.size()) + " missing): " +
                                         drawn.render_message);
            }
        });
        // 4. One table of every verdict: the figure rows that disagree with the paper are claims
        // too; then every label of the paper accounted for, when its source is given.
        if (verify.failure.status == ok) {
            add_figure_claims(verification, drawn);
            verify.json = verification_json(verification);
            try {
                if (!command.tex.empty()) {
                    const std::string notes_file = find_label_notes(derivations);
                    const TexSource source = read_tex(command.tex);
                    quote_from_source(verification, source);
                    coverage = account_labels(source, verification,
                                              notes_file.empty() ? std::map<std::string, LabelNote>{} : load_label_notes(notes_file), notes_file);
                    verify.json["labels"] = labels_json(*coverage);
                    verify.json["tex_problems"] = coverage->problems;
                }
                write_text(output / "claims.md", verification_markdown(verification) + (coverage ? "\n" + labels_markdown(*coverage) : std::string()));
                write_text(output / "claims.json", verify.json.dump(2) + "\n");
            } catch (...) {
                verify.failure = classify(std::current_exception(), "verify");
                err << verify.failure.message << '\n';
            }
        }
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

        // report.md: the summary tables first, then the figures, then each system in full.
        const VerdictCounts counts = count_verdicts(verification);
        std::ostringstream md;
        md << "# The paper, regenerated by secular\n\n"
           << "*Parametric resonance in a conservative system of coupled nonlinear oscillators* (Maddi, Coste,\n"
           << "Saint Jean): its three systems, from the specs in `" << derivations.string() << "`, by `secular paper` (secular " << version
           << ") in " << fixed(seconds, 1) << " s. Every expression below is derived by the engine on this run; every number is "
           << "measured on this run.\n\n";

        md << "## Summary\n\n| system | derive | analyze | claims (hold / equivalent / fail) | certification | compare |\n"
           << "|---|---|---|---|---|---|\n";
        for (const auto& s : systems) {
            std::string claims = "(not the paper's)";
            for (const auto& v : verification) {
                if (v.name != s.name) continue;
                const VerdictCounts c = count_verdicts({v});
                claims = v.error ? "not verified: " + v.error->str()
                                 : std::to_string(c.holds) + " / " + std::to_string(c.equivalent) + " / " + std::to_string(c.fails);
                if (!v.error && c.uncertified > 0) claims += ", " + std::to_string(c.uncertified) + " hold uncertified";
            }
            std::string cert = status_word(s.stage("certify"));
            if (s.certification) {
                const auto& r = s.certification->result;
                cert = r.verdict + " (order " + fixed(r.fitted_order, 2) + ", expected " + (r.expected_is_lower_bound ? ">= " : "") +
                       fixed(r.expected_order, 0) + ")";
            }
            std::string cmp = s.paper ? status_word(s.stage("compare")) : "(no hand-written code)";
            if (s.comparison) {
                int agree = 0;
                for (const auto& f : s.comparison->comparison.functions) agree += f.agree ? 1 : 0;
                cmp = std::to_string(agree) + " of " + std::to_string(s.comparison->comparison.functions.size()) + " functions agree";
            }
            md << "| " << s.name << " | " << status_word(s.stage("derive")) << " | " << status_word(s.stage("analyze")) << " | " << claims
               << " | " << cert << " | " << cmp << " |\n";
        }
        for (const auto& s : systems) {
            if (!s.certification || s.certification->result.verdict == "certified") continue;
            const auto& r = s.certification->result;
            md << "\n**" << s.name << " does not certify**: its amplitude equations, as the engine derives them from the spec's "
               << "expansion, do not follow the full equations at the expected rate (fitted order " << fixed(r.fitted_order, 2)
               << " against " << (r.expected_is_lower_bound ? ">= " : "") << fixed(r.expected_order, 0)
               << "). A claim of this system that holds, holds as algebra from that expansion.\n";
        }
        md << "\nStage times (s): ";
        for (const auto& s : systems) {
            md << s.name << " ";
            for (std::size_t i = 0; i < s.stages.size(); ++i) md << (i ? "/" : "") << s.stages[i].name << " " << fixed(s.stages[i].seconds, 2);
            md << "; ";
        }
        md << "verify " << fixed(verify.seconds, 2) << "; figures " << fixed(figures_stage.seconds, 2) << ".\n\n";
        md << "`dimer_sliding_phase` is not in the paper: it is the sliding dimer expanded consistently (the rotor phase "
              "Theta(T2) as a slow unknown), which the tool adds because the paper's expansion does not certify "
              "(docs/findings.md).\n\n";

        md << "## The paper's claims: " << counts.total() << " claims, " << counts.holds << " hold, " << counts.equivalent
           << " equivalent, " << counts.fails << " fail\n\n";
        if (verify.failure.status != ok) {
            md << failed_markdown(verify) << "\n";
        } else {
            md << "Failures first, with the form the engine derives; each claim in full, with how it was decided, in "
                  "[`claims.md`](claims.md) (`claims.json`).\n\n"
               << verification_table_markdown(verification) << "\n";
        }
        if (coverage) {
            md << "Every label of the paper's source: " << coverage->labels.size() << " labels, " << coverage->count(LabelStatus::checked)
               << " checked, " << coverage->count(LabelStatus::input) << " input, " << coverage->count(LabelStatus::not_checkable)
               << " not checkable" << (coverage->unaccounted() ? ", " + std::to_string(coverage->unaccounted()) + " unaccounted" : std::string())
               << "; " << coverage->problems.size() << " problems of the source as a document (the table: [`claims.md`](claims.md)).\n\n";
            for (const auto& p : coverage->problems) md << "- " << p << "\n";
            md << "\n";
        }

        md << "## Certification of the amplitude equations\n\n"
           << "Each system's amplitude equations are integrated against its full equations of motion for each eps; the error is "
              "that of the slow amplitude over the horizon, relative to the amplitude; the expected order is found by carrying the "
              "expansion further (`secular certify`).\n\n"
           << certification_table(systems) << "\n";
        if (certification_plot) md << figure_panel_markdown(*certification_plot, "figures");

        md << "## Generated code against the paper's printed equations\n\n"
           << "The code generated from the derivation against the functions typed by hand from the paper's equations "
              "(`paper/handwritten/`), at random points (`secular compare`).\n\n"
           << comparison_tables(systems) << "\n";

        md << "## The paper's figures\n\n";
        if (figures_stage.failure.status != ok) md << failed_markdown(figures_stage) << "\n";
        md << "Drawn again from data computed on this run (`figures/`, PNG and SVG, with each panel's data, gnuplot script and "
              "JSON sidecar; `figures/figures.json`). Under each caption, as printed: the numbers it and the text give, measured.\n\n"
           << figures_markdown(drawn.figures, "figures", true);
        md << "## Beyond the paper\n\n" << figures_markdown(drawn.figures, "figures", false);
        for (const auto& s : drawn.skipped) md << "- not drawn: " << s << "\n";
        md << "\n";

        md << "## The systems in full\n\n";
        for (const auto& sys : systems) {
            md << "### " << (sys.title.empty() ? sys.name : sys.title) << "\n\n"
               << "Spec `" << sys.spec << "`" << (sys.source.empty() ? "" : " (" + sys.source + ")") << ".\n\n";
            for (const auto& st : sys.stages) {
                md << "#### " << st.name << " (" << fixed(st.seconds, 2) << " s)\n\n"
                   << (st.failure.status != ok ? failed_markdown(st) : st.markdown) << "\n";
            }
        }
        write_text(output / "report.md", md.str());

        // report.json: everything, by stage.
        nlohmann::json j;
        j["version"] = version;
        j["seconds"] = seconds;
        j["systems"] = nlohmann::json::array();
        int status = ok;
        for (const auto& sys : systems) {
            nlohmann::json s{{"name", sys.name}, {"title", sys.title}, {"spec", sys.spec}, {"paper", sys.paper}};
            for (const auto& st : sys.stages) {
                s[st.name] = st.failure.status == ok ? st.json : nlohmann::json{{"error", st.failure.message}};
                s["seconds"][st.name] = st.seconds;
                status = std::max(status, st.failure.status);
            }
            j["systems"].push_back(std::move(s));
        }
        for (const Stage* st : {&verify, &figures_stage}) {
            j[st->name] = st->failure.status == ok ? st->json : nlohmann::json{{"error", st->failure.message}};
            j["seconds_" + st->name] = st->seconds;
            status = std::max(status, st->failure.status);
        }
        if (certification_plot) j["certification_figure"] = certification_plot->name;
        write_text(output / "report.json", j.dump(2) + "\n");
        err << "secular paper: report in " << (output / "report.md").string() << " (" << fixed(seconds, 1) << " s)" << std::endl;
        return status;
    } catch (...) {
        const Failure f = classify(std::current_exception(), "");
        err << f.message << '\n';
        return f.status;
    }
}

}  // namespace secular::paper
