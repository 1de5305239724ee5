#include "numeric/gnuplot.h"

#include "io/interrupt.h"
#include "io/output_file.h"
#include "io/process.h"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>
#include <atomic>
#include <exception>
#include <functional>
#include <thread>

namespace secular::figures {

namespace fs = std::filesystem;

void DataTable::row(const std::vector<double>& values) {
    char buf[32];
    bool first = true;
    for (double v : values) {
        if (!first) body_ += ' ';
        first = false;
        if (std::isfinite(v)) {
            std::snprintf(buf, sizeof buf, "%.10g", v);
            body_ += buf;
        } else {
            body_ += "NaN";
        }
    }
    body_ += '\n';
    ++rows_;
}

void DataTable::gap() { body_ += '\n'; }

void DataTable::write(const fs::path& file) const {
    std::string header = "#";
    for (const auto& c : columns_) header += " " + c;
    header += '\n';
    io::OutputFile out(file);
    out.append(header);
    out.append(body_);
    out.commit();
}

std::string quote(const std::string& s) {
    // Double quotes (gnuplot 5.4 reads '' inside single quotes as the end of one string and the
    // start of another, so a backquote between them would be run). gnuplot substitutes `cmd`
    // inside double quotes unless the backquote is escaped; a line end would end the command.
    std::string out = "\"";
    for (char c : s) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\' || c == '`') out += '\\';
        out += (u < 0x20 || u == 0x7f) ? ' ' : c;
    }
    return out + "\"";
}

fs::path write_script(const fs::path& dir, const PlotScript& script) {
    const fs::path file = dir / (script.name + ".gp");
    std::ostringstream out;
    out << "# Written by `secular figures`; run from this folder: gnuplot " << script.name << ".gp\n";
    const struct {
        const char* terminal;
        const char* ext;
    } terms[] = {{"pngcairo enhanced font 'DejaVu Sans,13' linewidth 1.3", "png"},
                 {"svg enhanced dynamic font 'DejaVu Sans,13' linewidth 1.3", "svg"}};
    for (const auto& t : terms) {
        out << "reset\n";
        out << "set terminal " << t.terminal << " size " << script.width << "," << script.height << "\n";
        out << "set output " << quote(script.name + "." + t.ext) << "\n";
        out << "set style textbox opaque noborder margins 2,2\n";
        out << script.body << "\n";
        out << "unset multiplot\nset output\n";
    }
    io::write_file(file, out.str());
    return file;
}

bool gnuplot_available(const std::string& gnuplot) { return io::run_process({gnuplot, "--version"}).succeeded(); }

RenderResult render(const fs::path& dir, const std::vector<std::string>& names, int jobs, const std::string& gnuplot) {
    RenderResult result;
    if (names.empty()) {
        result.ok = true;
        return result;
    }
    if (!gnuplot_available(gnuplot)) {
        result.message = "gnuplot (`" + gnuplot + "`) cannot be run: the data and the scripts are written, the images are not";
        for (const auto& n : names) {
            result.missing.push_back(n + ".png");
            result.missing.push_back(n + ".svg");
        }
        return result;
    }
    // The images of a script whose gnuplot did not finish well may be cut short: removed, so
    // that they count as missing and no half-drawn image stays behind.
    const auto remove_images = [&dir](const std::string& name) {
        std::error_code ignored;
        for (const char* ext : {".png", ".svg"}) fs::remove(dir / (name + ext), ignored);
    };
    // One gnuplot process per script (an error in one does not stop the others), `jobs` at once.
    jobs = std::max(1, std::min<int>(jobs, static_cast<int>(names.size())));
    std::vector<io::ProcessResult> runs(names.size());
    std::vector<std::exception_ptr> errors(static_cast<std::size_t>(jobs));
    std::atomic<std::size_t> next{0};
    auto work = [&](std::exception_ptr& error) {
        try {
            for (std::size_t i = next++; i < names.size(); i = next++) {
                try {
                    runs[i] = io::run_process({gnuplot, names[i] + ".gp"}, {.directory = dir});
                } catch (...) {
                    remove_images(names[i]);  // interrupted while it drew them
                    throw;
                }
                if (!runs[i].succeeded()) remove_images(names[i]);
            }
        } catch (...) {
            error = std::current_exception();
            next = names.size();  // the other workers stop after their current script
        }
    };
    std::vector<std::thread> workers;
    for (std::size_t b = 1; b < errors.size(); ++b) workers.emplace_back(work, std::ref(errors[b]));
    work(errors[0]);
    for (auto& w : workers) w.join();
    for (const auto& e : errors) {
        if (e) std::rethrow_exception(e);
    }
    std::string messages;
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (!runs[i].output.empty()) messages += names[i] + ".gp: " + runs[i].output;
        if (!runs[i].succeeded()) messages += names[i] + ".gp: gnuplot " + runs[i].describe() + "\n";
    }
    for (const auto& n : names) {
        for (const char* ext : {".png", ".svg"}) {
            const fs::path f = dir / (n + ext);
            std::error_code ec;
            if (!fs::exists(f, ec) || fs::file_size(f, ec) == 0) result.missing.push_back(n + ext);
        }
    }
    result.message = messages;
    result.ok = result.missing.empty();
    return result;
}

RenderResult write_figure(const fs::path& dir, const PlotScript& script, bool render_it, std::vector<std::string>& files) {
    write_script(dir, script);
    files.push_back(script.name + ".gp");
    if (!render_it) return {};
    RenderResult r = render(dir, {script.name}, 1);
    if (r.ok) files.insert(files.end(), {script.name + ".png", script.name + ".svg"});
    return r;
}

}  // namespace secular::figures
