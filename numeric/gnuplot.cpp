#include "numeric/gnuplot.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <atomic>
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
    fs::create_directories(file.parent_path());
    std::ofstream out(file);
    if (!out) throw std::runtime_error("figures: cannot write " + file.string());
    out << '#';
    for (const auto& c : columns_) out << ' ' << c;
    out << '\n' << body_;
    if (!out) throw std::runtime_error("figures: cannot write " + file.string());
}

std::string quote(const std::string& s) {
    // Double quotes (gnuplot 5.4 does not take '' for a quote inside single quotes).
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

fs::path write_script(const fs::path& dir, const PlotScript& script) {
    fs::create_directories(dir);
    const fs::path file = dir / (script.name + ".gp");
    std::ofstream out(file);
    if (!out) throw std::runtime_error("figures: cannot write " + file.string());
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
    if (!out) throw std::runtime_error("figures: cannot write " + file.string());
    return file;
}

namespace {

std::string shell_quote(const std::string& s) {
    std::string out = "'";
    for (char c : s) {
        if (c == '\'') out += "'\\''";
        else out += c;
    }
    return out + "'";
}

std::string read_file(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

}  // namespace

bool gnuplot_available(const std::string& gnuplot) {
    const std::string cmd = shell_quote(gnuplot) + " --version >/dev/null 2>&1";
    return std::system(cmd.c_str()) == 0;
}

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
    // One gnuplot process per script (an error in one does not stop the others), `jobs` at once.
    jobs = std::max(1, std::min<int>(jobs, static_cast<int>(names.size())));
    std::vector<int> status(names.size(), 0);
    std::vector<std::string> logs(names.size());
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (std::size_t i = next++; i < names.size(); i = next++) {
            const std::string log = "gnuplot_" + names[i] + ".log";
            const std::string cmd = "cd " + shell_quote(dir.string()) + " && " + shell_quote(gnuplot) + " " + shell_quote(names[i] + ".gp") +
                                    " > " + shell_quote(log) + " 2>&1";
            status[i] = std::system(cmd.c_str());
            logs[i] = read_file(dir / log);
            std::error_code ec;
            fs::remove(dir / log, ec);
        }
    };
    std::vector<std::thread> workers;
    for (int b = 1; b < jobs; ++b) workers.emplace_back(work);
    work();
    for (auto& w : workers) w.join();
    std::string messages;
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (!logs[i].empty()) messages += names[i] + ".gp: " + logs[i];
        if (status[i] != 0) messages += names[i] + ".gp: gnuplot exited with status " + std::to_string(status[i]) + "\n";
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
