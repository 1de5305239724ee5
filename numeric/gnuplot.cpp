#include "numeric/gnuplot.h"

#include "io/interrupt.h"
#include "io/output_file.h"
#include "io/process.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <atomic>
#include <exception>
#include <functional>
#include <optional>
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

namespace {

constexpr const char* image_extensions[] = {"png", "svg"};

// The temporaries of one drawing, removed however it ends.
struct Staged {
    fs::path script;
    std::vector<std::pair<fs::path, fs::path>> images;  // temporary, final
    Staged() = default;
    Staged(const Staged&) = delete;
    Staged& operator=(const Staged&) = delete;
    ~Staged() {
        std::error_code ignored;
        if (!script.empty()) fs::remove(script, ignored);
        for (const auto& image : images) fs::remove(image.first, ignored);
    }
};

std::optional<std::string> read_text(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

// A script that could not be run as such: its images count as missing, with the reason.
io::ProcessResult not_run(const std::string& why) {
    io::ProcessResult r;
    r.exit_code = 1;
    r.output = why + "\n";
    return r;
}

void replace_all(std::string& text, const std::string& from, const std::string& to) {
    for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) text.replace(at, from.size(), to);
}

// gnuplot on DIR/NAME.gp, every image through a temporary: gnuplot opens its output at `set
// output` and fills it as it draws, so the script it runs (a copy, itself a temporary) names
// temporaries, which are renamed onto NAME.png and NAME.svg only once gnuplot has succeeded.
// An image is complete or absent whatever stops gnuplot (an error, a Ctrl-C, a SIGKILL of the
// run, which leaves an orphaned gnuplot drawing on, a full disk); the script kept beside the
// images is the one the user runs, with the final names.
io::ProcessResult draw(const fs::path& dir, const std::string& name, const std::string& gnuplot) {
    const fs::path script = dir / (name + ".gp");
    const auto remove_images = [&dir, &name] {
        std::error_code ignored;
        for (const char* ext : image_extensions) fs::remove(dir / (name + "." + ext), ignored);
    };
    std::optional<std::string> read = read_text(script);
    if (!read) {
        remove_images();
        return not_run("cannot read " + script.string());
    }
    std::string text = std::move(*read);
    Staged staged;
    for (const char* ext : image_extensions) {
        const fs::path image = dir / (name + "." + ext);
        staged.images.emplace_back(io::temporary_path(image), image);
        // The line write_script() writes; a script without it is not drawn in place either.
        const std::string line = "set output " + quote(image.filename().string()) + "\n";
        if (text.find(line) == std::string::npos) {
            remove_images();
            return not_run("no line `" + line.substr(0, line.size() - 1) + "` (the images are drawn into temporaries that it names)");
        }
        replace_all(text, line, "set output " + quote(staged.images.back().first.filename().string()) + "\n");
    }
    staged.script = io::temporary_path(script);
    io::write_file(staged.script, text);
    io::ProcessResult run = io::run_process({gnuplot, staged.script.filename().string()}, {.directory = dir});
    replace_all(run.output, staged.script.filename().string(), script.filename().string());  // its messages name the script the user has
    for (const auto& [temporary, image] : staged.images) {
        std::error_code ec;
        if (run.succeeded() && fs::file_size(temporary, ec) > 0 && !ec) {
            if (::rename(temporary.c_str(), image.c_str()) != 0) throw io::WriteError(image, std::strerror(errno));
        } else {
            fs::remove(image, ec);  // an image of an earlier run would pass for this one's
        }
    }
    return run;
}

}  // namespace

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
    // The images of a script whose gnuplot was interrupted: removed (an earlier run's would
    // pass for this one's), so that they count as missing.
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
                    runs[i] = draw(dir, names[i], gnuplot);
                } catch (...) {
                    remove_images(names[i]);  // interrupted while it drew them
                    throw;
                }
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
