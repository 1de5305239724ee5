// The report of `secular paper` from what its run found (paper/report_writer.h): report.md
// for a referee, report.json for scripts.
#include "paper/report_writer.h"

#include "symbolic/print/markdown.h"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iterator>
#include <sstream>

namespace secular::paper {

namespace fs = std::filesystem;

std::string code_block(const std::string& lang, const std::string& body) {
    return "```" + lang + "\n" + body + (body.empty() || body.back() == '\n' ? "" : "\n") + "```\n";
}

std::string failed_markdown(const Stage& st) {
    return "**Failed** (exit status " + std::to_string(st.failure.status) + "):\n\n" + code_block("text", st.failure.message);
}

namespace {

// The paper's figures in the order it prints them.
constexpr const char* paper_figure_order[] = {"fig:portraitmathieu", "fig:compaMathieu",   "fig:Tonguenonlin",
                                              "fig:energtrans",      "fig:PortraitPhaseTheo", "fig:PortraitPhaseCalc",
                                              "fig:evoltimedata",    "fig:DimereSlidingRP", "fig:DimereSliding"};

using markdown::fixed;

std::string sci(double value, int digits = 2) {
    std::ostringstream os;
    os << std::scientific << std::setprecision(digits) << value;
    return os.str();
}

std::string cell(const std::string& text) { return markdown::text_cell(text); }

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

std::string claims_cell(const PaperRun& run, const SystemReport& s) {
    std::string claims = "(not the paper's)";
    for (const auto& v : run.verified.systems) {
        if (v.name != s.name) continue;
        const VerdictCounts c = count_verdicts({v});
        claims = v.error ? "not verified: " + v.error->str()
                         : std::to_string(c.holds) + " / " + std::to_string(c.equivalent) + " / " + std::to_string(c.fails);
        if (!v.error && c.uncertified > 0) claims += ", " + std::to_string(c.uncertified) + " hold uncertified";
    }
    return claims;
}

std::string certification_cell(const SystemReport& s) {
    if (!s.certification) return status_word(s.stage("certify"));
    const auto& r = s.certification->result;
    return std::string(to_string(r.verdict)) + " (order " + fixed(r.fitted_order, 2) + ", expected " + (r.expected_is_lower_bound ? ">= " : "") +
           fixed(r.expected_order, 0) + ", with the phase " + fixed(r.phase_fitted_order, 2) + "; largest error with the phase " +
           fixed(r.largest_error, 3) + ", tolerance " + fixed(r.max_error, 3) +
           // A looser bound than the default is the spec's statement: the reader sees it.
           (r.max_error > numeric::certify_default_max_error ? " as the spec states" : "") + ")";
}

std::string comparison_cell(const SystemReport& s) {
    if (!s.comparison) return s.paper ? status_word(s.stage("compare")) : "(no hand-written code)";
    int agree = 0;
    for (const auto& f : s.comparison->comparison.functions) agree += f.agree ? 1 : 0;
    return std::to_string(agree) + " of " + std::to_string(s.comparison->comparison.functions.size()) + " functions agree";
}

// The title, whether the run is complete, the summary table, the systems that do not certify,
// the stage times.
std::string summary_markdown(const PaperRun& run) {
    std::ostringstream md;
    md << "# The paper, regenerated by secular\n\n"
       << "*Parametric resonance in a conservative system of coupled nonlinear oscillators* (Maddi, Coste,\n"
       << "Saint Jean): its three systems, from the specs in `" << run.derivations.string() << "`, by `secular paper` (secular " << version
       << ") in " << fixed(run.seconds, 1) << " s. Every expression below is derived by the engine on this run; every number is "
       << "measured on this run.\n\n";
    if (run.status == ok) {
        md << "**Run complete**: every stage ran and succeeded (exit status 0).\n\n";
    } else {
        md << "**Run complete with failures**: every stage ran; these failed: ";
        for (std::size_t i = 0; i < run.failed.size(); ++i) md << (i ? ", " : "") << run.failed[i];
        md << " (exit status " << run.status << "; each failed section below says why).\n\n";
    }

    md << "## Summary\n\n| system | derive | analyze | claims (hold / equivalent / fail) | certification | compare |\n"
       << "|---|---|---|---|---|---|\n";
    for (const auto& s : run.systems) {
        md << "| " << s.name << " | " << status_word(s.stage("derive")) << " | " << status_word(s.stage("analyze")) << " | " << claims_cell(run, s)
           << " | " << certification_cell(s) << " | " << comparison_cell(s) << " |\n";
    }
    for (const auto& s : run.systems) {
        if (!s.certification || s.certification->result.verdict == numeric::Certification::certified) continue;
        const auto& r = s.certification->result;
        md << "\n**" << s.name << " does not certify**: its amplitude equations, as the engine derives them from the spec's "
           << "expansion, do not follow the full equations at the expected rate (fitted order " << fixed(r.fitted_order, 2)
           << " against " << (r.expected_is_lower_bound ? ">= " : "") << fixed(r.expected_order, 0)
           << "). A claim of this system that holds, holds as algebra from that expansion.\n";
    }
    md << "\nStage times (s): ";
    for (const auto& s : run.systems) {
        md << s.name << " ";
        for (std::size_t i = 0; i < s.stages.size(); ++i) md << (i ? "/" : "") << s.stages[i].name << " " << fixed(s.stages[i].seconds, 2);
        md << "; ";
    }
    md << "verify " << fixed(run.verify.seconds, 2) << "; figures " << fixed(run.figures_stage.seconds, 2) << ".\n\n";
    md << "`dimer_sliding_phase` is not in the paper: it is the sliding dimer expanded consistently (the rotor phase "
          "Theta(T2) as a slow unknown), which the tool adds because the paper's expansion does not certify "
          "(docs/findings.md).\n\n";
    return md.str();
}

// The claims' table, failures first, and the account of the paper's labels.
std::string claims_markdown(const PaperRun& run) {
    const VerdictCounts counts = count_verdicts(run.verified.systems);
    std::ostringstream md;
    md << "## The paper's claims: " << counts.total() << " claims, " << counts.holds << " hold, " << counts.equivalent
       << " equivalent, " << counts.fails << " fail\n\n";
    if (run.verify.failure.status != ok) {
        md << failed_markdown(run.verify) << "\n";
    } else {
        md << "Failures first, with the form the engine derives; each claim in full, with how it was decided, in "
              "[`claims.md`](claims.md) (`claims.json`).\n\n"
           << verification_table_markdown(run.verified.systems) << "\n";
    }
    if (const auto& coverage = run.verified.coverage) {
        md << "Every label of the paper's source: " << coverage->labels.size() << " labels, " << coverage->count(LabelStatus::checked)
           << " checked, " << coverage->count(LabelStatus::input) << " input, " << coverage->count(LabelStatus::not_checkable)
           << " not checkable" << (coverage->unaccounted() ? ", " + std::to_string(coverage->unaccounted()) + " unaccounted" : std::string())
           << "; " << coverage->problems.size() << " problems of the source as a document (the table: [`claims.md`](claims.md)).\n\n";
        for (const auto& p : coverage->problems) md << "- " << p << "\n";
        md << "\n";
    }
    return md.str();
}

}  // namespace

std::string report_markdown(const PaperRun& run) {
    std::ostringstream md;
    md << summary_markdown(run) << claims_markdown(run);

    md << "## Certification of the amplitude equations\n\n"
       << "Each system's amplitude equations are integrated against its full equations of motion for each eps; the error is "
          "that of the slow amplitude over the horizon, relative to the amplitude; the expected order is found by carrying the "
          "expansion further (`secular certify`).\n\n"
       << certification_table(run.systems) << "\n";
    if (run.certification_plot) md << figure_panel_markdown(*run.certification_plot, "figures");

    md << "## Generated code against the paper's printed equations\n\n"
       << "The code generated from the derivation against the functions typed by hand from the paper's equations "
          "(`paper/handwritten/`), at random points (`secular compare`).\n\n"
       << comparison_tables(run.systems) << "\n";

    md << "## The paper's figures\n\n";
    if (run.figures_stage.failure.status != ok) md << failed_markdown(run.figures_stage) << "\n";
    md << "Drawn again from data computed on this run (`figures/`, PNG and SVG, with each panel's data, gnuplot script and "
          "JSON sidecar; `figures/figures.json`). Under each caption, as printed: the numbers it and the text give, measured.\n\n"
       << figures_markdown(run.drawn.figures, "figures", true);
    md << "## Beyond the paper\n\n" << figures_markdown(run.drawn.figures, "figures", false);
    for (const auto& s : run.drawn.skipped) md << "- not drawn: " << s << "\n";
    md << "\n";

    md << "## The systems in full\n\n";
    for (const auto& sys : run.systems) {
        md << "### " << (sys.title.empty() ? sys.name : sys.title) << "\n\n"
           << "Spec `" << sys.spec << "`" << (sys.source.empty() ? "" : " (" + sys.source + ")") << ".\n\n";
        for (const auto& st : sys.stages) {
            md << "#### " << st.name << " (" << fixed(st.seconds, 2) << " s)\n\n"
               << (st.failure.status != ok ? failed_markdown(st) : st.markdown) << "\n";
        }
    }
    return md.str();
}

nlohmann::json report_json(const PaperRun& run) {
    nlohmann::json j;
    j["version"] = version;
    // Every stage ran (`complete`), and how it ended (`status`, the exit status;
    // `failed_stages`). An unfinished run's report.json has complete: false and `state`.
    j["complete"] = true;
    j["state"] = "complete";
    j["status"] = run.status;
    j["failed_stages"] = run.failed;
    j["seconds"] = run.seconds;
    j["systems"] = nlohmann::json::array();
    for (const auto& sys : run.systems) {
        nlohmann::json s{{"name", sys.name}, {"title", sys.title}, {"spec", sys.spec}, {"paper", sys.paper}};
        for (const auto& st : sys.stages) {
            s[st.name] = st.failure.status == ok ? st.json : nlohmann::json{{"error", st.failure.message}};
            s["seconds"][st.name] = st.seconds;
        }
        j["systems"].push_back(std::move(s));
    }
    for (const Stage* st : {&run.verify, &run.figures_stage}) {
        j[st->name] = st->failure.status == ok ? st->json : nlohmann::json{{"error", st->failure.message}};
        j["seconds_" + st->name] = st->seconds;
    }
    if (run.certification_plot) j["certification_figure"] = run.certification_plot->name;
    return j;
}

}  // namespace secular::paper
