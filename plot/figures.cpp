// The figure records' index (figures.json) and make_figures (plot/figures.h): the symbolic
// stage of every spec in this thread, the drivers' tasks in parallel, then gnuplot.
#include "plot/figures.h"

#include "plot/generic_portrait.h"
#include "plot/toolkit.h"

#include "io/interrupt.h"
#include "io/output_file.h"
#include "parallel/tasks.h"
#include "symbolic/spec/spec.h"

#include <algorithm>
#include <chrono>
#include <exception>

namespace secular::figures {
nlohmann::json FiguresResult::to_json() const {
    nlohmann::json j;
    j["complete"] = true;
    j["state"] = "complete";
    j["systems"] = systems;
    j["skipped"] = skipped;
    j["rendered"] = rendered;
    j["render_message"] = render_message;
    j["missing"] = missing;
    j["timing"] = {{"symbolic_s", symbolic_s}, {"compute_s", compute_s}, {"render_s", render_s}, {"wall_s", wall_s}, {"threads", threads}};
    j["figures"] = nlohmann::json::array();
    for (const auto& f : figures) j["figures"].push_back(detail::to_json(f));
    return j;
}

const FigureRecord* FiguresResult::find(const std::string& name) const {
    for (const auto& f : figures) {
        if (f.name == name) return &f;
    }
    return nullptr;
}

void write_incomplete_index(const std::filesystem::path& dir, const std::string& state, const std::string& reason) {
    const nlohmann::json j{{"complete", false}, {"state", state}, {"reason", reason}};
    io::write_file(dir / "figures.json", j.dump(2) + "\n");
}

void mark_index_incomplete(const std::filesystem::path& dir) noexcept {
    try {
        try {
            throw;
        } catch (const io::Interrupted& e) {
            write_incomplete_index(dir, "interrupted", e.what());
        } catch (const std::exception& e) {
            write_incomplete_index(dir, "failed", e.what());
        } catch (...) {
            write_incomplete_index(dir, "failed", "unknown exception");
        }
    } catch (...) {
        // figures.json itself cannot be written (a full disk): the error in flight says why the run ended
    }
}

void write_figures_index(const std::filesystem::path& dir, const FiguresResult& result) {
    io::write_file(dir / "figures.json", result.to_json().dump(2) + "\n");
}

std::vector<std::filesystem::path> spec_files(const std::filesystem::path& p) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (fs::is_regular_file(p, ec)) return {p};
    if (!fs::is_directory(p, ec)) throw InputError({p.string(), 0, 0}, "no such spec file or folder");
    std::vector<fs::path> out;
    for (const auto& e : fs::directory_iterator(p)) {
        const std::string n = e.path().filename().string();
        if (!e.is_regular_file()) continue;
        if (e.path().extension() != ".yaml" && e.path().extension() != ".yml") continue;
        if (n.find(".claims.") != std::string::npos || n.find(".labels.") != std::string::npos) continue;  // not specs
        out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    if (out.empty()) throw InputError({p.string(), 0, 0}, "the folder holds no spec (*.yaml)");
    return out;
}

namespace {

// make_figures() but for figures.json.
FiguresResult draw_figures(const std::vector<std::filesystem::path>& specs, const FiguresOptions& options) {
    using clock = std::chrono::steady_clock;
    const auto t0 = clock::now();
    FiguresResult result;
    detail::Context ctx;
    detail::init_context(ctx, options);

    // Symbolic stage, in this thread (GiNaC is not thread-safe).
    std::vector<detail::Task> tasks;
    for (const auto& file : specs) {
        io::check_interrupted();
        const auto given = options.prepared.find(file.lexically_normal().string());
        ctx.progress("figures: " + file.string() + (given == options.prepared.end() ? ": derive, analyze" : ": as derived and analysed already"));
        detail::SystemModel m = detail::load_model(file, given == options.prepared.end() ? nullptr : &given->second);
        const std::string& name = m.spec.name;
        bool driven = false;
        for (const auto& driver : options.drivers) {
            if (driver(m, tasks, options)) {
                driven = true;
                break;
            }
        }
        if (!driven) {
            std::string why;
            if (!detail::generic_tasks(m, tasks, why)) {
                result.skipped.push_back(file.string() + ": " + why);
                continue;
            }
        }
        result.systems.push_back(name);
    }
    if (!options.only.empty()) {
        // Keep the tasks that produce a wanted panel: a stem starting with an `only` entry.
        std::vector<detail::Task> kept;
        for (auto& t : tasks) {
            bool want = false;
            for (const auto& stem : t.produces) {
                for (const auto& w : options.only) want = want || stem.rfind(w, 0) == 0;
            }
            if (want) kept.push_back(std::move(t));
        }
        for (const auto& w : options.only) {
            bool any = false;
            for (const auto& t : kept) {
                for (const auto& stem : t.produces) any = any || stem.rfind(w, 0) == 0;
            }
            if (!any) result.skipped.push_back("--only " + w + ": no panel of these specs has a name starting with it");
        }
        tasks = std::move(kept);
    }
    const auto t1 = clock::now();
    result.symbolic_s = std::chrono::duration<double>(t1 - t0).count();

    // Numeric stage: the tasks in parallel (parallel/tasks.h: the first failing task is reported,
    // and after Ctrl-C the remaining tasks are not started).
    const int threads = parallel::task_threads(tasks.size(), options.threads);
    result.threads = threads;
    std::vector<std::vector<FigureRecord>> produced(tasks.size());
    if (const auto failure = parallel::run_tasks(tasks.size(), threads, [&](std::size_t i) { produced[i] = tasks[i].run(ctx); }))
        std::rethrow_exception(failure->error);
    for (auto& p : produced) {
        for (auto& r : p) result.figures.push_back(std::move(r));
    }
    const auto t2 = clock::now();
    result.compute_s = std::chrono::duration<double>(t2 - t1).count();

    if (options.render) {
        ctx.progress("figures: gnuplot, " + std::to_string(result.figures.size()) + " figures");
        std::vector<std::string> names;
        for (const auto& f : result.figures) names.push_back(f.name);
        const RenderResult r = render(ctx.out, names, threads, options.gnuplot);
        result.rendered = r.ok;
        result.render_message = r.message;
        result.missing = r.missing;
    }
    const auto t3 = clock::now();
    result.render_s = std::chrono::duration<double>(t3 - t2).count();
    result.wall_s = std::chrono::duration<double>(t3 - t0).count();
    return result;
}

}  // namespace

FiguresResult make_figures(const std::vector<std::filesystem::path>& specs, const FiguresOptions& options) {
    // First: an earlier run's index no longer describes the folder.
    write_incomplete_index(options.output, "running", "a figures run is under way, or was killed");
    try {
        FiguresResult result = draw_figures(specs, options);
        if (options.final_index) write_figures_index(options.output, result);
        return result;
    } catch (...) {
        mark_index_incomplete(options.output);
        throw;
    }
}

}  // namespace secular::figures
