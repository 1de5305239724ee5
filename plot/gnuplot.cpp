#include "plot/gnuplot.h"

#include "io/interrupt.h"
#include "io/output_file.h"
#include "io/process.h"
#include "parallel/tasks.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <exception>
#include <functional>
#include <optional>
#include <algorithm>
#include <cctype>

namespace secular::figures {

namespace fs = std::filesystem;

void DataTable::row(const std::vector<double>& values) {
    char buf[32];
    bool first = true;
    bool all_nan = true;
    std::string csv;
    for (double v : values) {
        if (!first) {
            body_ += ' ';
            csv += ',';
        }
        first = false;
        if (std::isfinite(v)) {
            std::snprintf(buf, sizeof buf, "%.10g", v);
            body_ += buf;
            csv += buf;
            all_nan = false;
        } else {
            body_ += "NaN";
            csv += std::isnan(v) ? "NaN" : (v > 0 ? "Inf" : "-Inf");
            all_nan = all_nan && std::isnan(v);
        }
    }
    body_ += '\n';
    ++rows_;
    if (all_nan && !values.empty()) {
        gap();  // a break of gnuplot's, not data
        return;
    }
    csv_rows_.push_back(std::move(csv));
    csv_segment_.push_back(segment_);
}

void DataTable::gap() {
    body_ += '\n';
    // The next rows are another curve (consecutive breaks are one).
    if (!csv_segment_.empty() && csv_segment_.back() == segment_) ++segment_;
}

void DataTable::write(const fs::path& file) const {
    std::string header = "#";
    for (const auto& c : columns_) header += " " + c;
    header += '\n';
    io::OutputFile out(file);
    out.append(header);
    out.append(body_);
    out.commit();
    if (file.extension() == ".dat") write_csv(fs::path(file).replace_extension(".csv"));
}

std::string csv_field(const std::string& s) {
    if (s.find_first_of(",\"\n\r \t") == std::string::npos && !s.empty()) return s;
    std::string out = "\"";
    for (char c : s) {
        if (c == '"') out += '"';
        out += c;
    }
    return out + "\"";
}

void DataTable::write_csv(const fs::path& file) const {
    const bool segments = !csv_segment_.empty() && csv_segment_.back() > 0;
    std::string text;
    for (std::size_t i = 0; i < columns_.size(); ++i) text += (i ? "," : "") + csv_field(columns_[i]);
    if (segments) text += ",segment";
    text += "\r\n";
    for (std::size_t i = 0; i < csv_rows_.size(); ++i) {
        text += csv_rows_[i];
        if (segments) text += "," + std::to_string(csv_segment_[i]);
        text += "\r\n";
    }
    io::write_file(file, text);
}

std::optional<FigureSize> parse_figure_size(const std::string& s) {
    if (s == "screen") return FigureSize::screen;
    if (s == "single") return FigureSize::single;
    if (s == "double") return FigureSize::double_column;
    return std::nullopt;
}

std::optional<std::vector<std::string>> parse_image_formats(const std::string& s) {
    std::vector<std::string> out;
    std::size_t at = 0;
    while (true) {
        const std::size_t comma = s.find(',', at);
        const std::string f = s.substr(at, comma == std::string::npos ? std::string::npos : comma - at);
        if (f != "png" && f != "svg" && f != "pdf") return std::nullopt;
        if (std::find(out.begin(), out.end(), f) != out.end()) return std::nullopt;
        out.push_back(f);
        if (comma == std::string::npos) break;
        at = comma + 1;
    }
    return out;
}

namespace {

// UTF-8 of a code point (the Greek letters and combining marks below).
std::string utf8(char32_t c) {
    std::string out;
    if (c < 0x80) {
        out += static_cast<char>(c);
    } else if (c < 0x800) {
        out += static_cast<char>(0xC0 | (c >> 6));
        out += static_cast<char>(0x80 | (c & 0x3F));
    } else {
        out += static_cast<char>(0xE0 | (c >> 12));
        out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (c & 0x3F));
    }
    return out;
}

const std::map<std::string, char32_t>& tex_letters() {
    static const std::map<std::string, char32_t> letters{
        {"alpha", 0x3B1},   {"beta", 0x3B2},    {"gamma", 0x3B3},   {"delta", 0x3B4},   {"epsilon", 0x3F5}, {"varepsilon", 0x3B5},
        {"zeta", 0x3B6},    {"eta", 0x3B7},     {"theta", 0x3B8},   {"vartheta", 0x3D1}, {"iota", 0x3B9},   {"kappa", 0x3BA},
        {"lambda", 0x3BB},  {"mu", 0x3BC},      {"nu", 0x3BD},      {"xi", 0x3BE},      {"pi", 0x3C0},      {"varpi", 0x3D6},
        {"rho", 0x3C1},     {"varrho", 0x3F1},  {"sigma", 0x3C3},   {"varsigma", 0x3C2}, {"tau", 0x3C4},    {"upsilon", 0x3C5},
        {"phi", 0x3C6},     {"varphi", 0x3C6},  {"chi", 0x3C7},     {"psi", 0x3C8},     {"omega", 0x3C9},   {"Gamma", 0x393},
        {"Delta", 0x394},   {"Theta", 0x398},   {"Lambda", 0x39B},  {"Xi", 0x39E},      {"Pi", 0x3A0},      {"Sigma", 0x3A3},
        {"Upsilon", 0x3A5}, {"Phi", 0x3A6},     {"Psi", 0x3A8},     {"Omega", 0x3A9},   {"infty", 0x221E},  {"partial", 0x2202},
        {"ell", 0x2113},    {"hbar", 0x210F},   {"cdot", 0x22C5},   {"times", 0xD7},    {"pm", 0xB1}};
    return letters;
}

// Accents as combining marks after their argument.
const std::map<std::string, char32_t>& tex_accents() {
    static const std::map<std::string, char32_t> accents{{"tilde", 0x303}, {"widetilde", 0x303}, {"hat", 0x302}, {"widehat", 0x302},
                                                         {"bar", 0x304},   {"overline", 0x305},  {"dot", 0x307}, {"ddot", 0x308},
                                                         {"vec", 0x20D7},  {"check", 0x30C},     {"breve", 0x306}};
    return accents;
}

// Enhanced text reads these as markup; a backslash before one prints it (quote() then doubles
// the backslash, which gnuplot's string reads back as one).
bool enhanced_special(char c) { return c == '^' || c == '_' || c == '@' || c == '&' || c == '~' || c == '{' || c == '}' || c == '\\'; }

struct TexReader {
    const std::string& s;
    std::size_t at = 0;
    int depth = 0;

    // One argument: a {group} or a single character or command. Nested past 20 levels
    // (x^^^^..., a hostile name), the rest prints as it is: no deep recursion.
    std::string argument() {
        while (at < s.size() && s[at] == ' ') ++at;
        if (at >= s.size()) return "";
        if (depth >= 20) {
            std::string out;
            while (at < s.size()) out += literal(s[at++]);
            return out;
        }
        ++depth;
        std::string inner;
        if (s[at] == '{') {
            ++at;
            inner = group('}');
        } else {
            inner = atom();
        }
        --depth;
        return inner;
    }
    // Up to `end` (consumed) or the end of the text.
    std::string group(char end) {
        std::string out;
        if (++depth > 20) {  // a pathological nesting prints as it is
            --depth;
            while (at < s.size()) out += literal(s[at++]);
            return out;
        }
        while (at < s.size()) {
            if (s[at] == end) {
                ++at;
                break;
            }
            out += atom();
        }
        --depth;
        return out;
    }
    static std::string literal(char c) {
        std::string out;
        if (enhanced_special(c)) out += '\\';
        out += c;
        return out;
    }
    std::string atom() {
        const char c = s[at++];
        if (c == '{') return group('}');
        if (c == '}') return "";  // unbalanced: dropped
        if (c == '_' || c == '^') return std::string(1, c) + "{" + argument() + "}";
        if (c != '\\') return literal(c);
        if (at >= s.size()) return literal('\\');
        if (!std::isalpha(static_cast<unsigned char>(s[at]))) {
            const char d = s[at++];
            if (d == ',' || d == ';' || d == ' ' || d == ':') return " ";
            if (d == '!') return "";
            return literal(d);  // \{ \_ \\ ...
        }
        std::string name;
        while (at < s.size() && std::isalpha(static_cast<unsigned char>(s[at]))) name += s[at++];
        if (const auto l = tex_letters().find(name); l != tex_letters().end()) return utf8(l->second);
        if (const auto a = tex_accents().find(name); a != tex_accents().end()) return argument() + utf8(a->second);
        if (name == "mathrm" || name == "text" || name == "mathit" || name == "mathbf" || name == "operatorname" || name == "mathsf" ||
            name == "boldsymbol" || name == "mathcal")
            return argument();
        if (name == "left" || name == "right") return "";
        std::string out;
        for (char ch : name) out += literal(ch);
        return out;
    }
};

}  // namespace

std::string tex_to_enhanced(const std::string& tex) {
    TexReader r{tex};
    std::string out;
    while (r.at < tex.size()) out += r.atom();
    return out;
}

std::string plot_curves(const std::string& stem, const std::vector<Curve>& curves) {
    std::string out = "plot ";
    bool any = false;
    for (const auto& c : curves) {
        if (c.table.rows() == 0) continue;
        out += std::string(any ? ", \\\n     " : "") + quote("data/" + stem + "_" + c.suffix + ".dat") + " " + c.style + " " +
               (c.title.empty() ? std::string("notitle") : "title " + quote(c.title) + " noenhanced");
        any = true;
    }
    if (!any) out += "NaN notitle";
    return out + "\n";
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

namespace {

// The terminal of one format at the script's size. `single` and `double`: the column widths
// in cm, text at 8 and 9 pt; PNG at 300 dpi (fontscale and linewidth scale with it), SVG at
// 96 px per inch (its font sizes are px: 8 pt = 10.7).
std::string terminal_line(const PlotScript& script, const std::string& format) {
    std::ostringstream t;
    const double aspect = script.width > 0 ? static_cast<double>(script.height) / script.width : 0.7;
    if (script.size == FigureSize::screen) {
        if (format == "png") t << "pngcairo enhanced font 'DejaVu Sans,13' linewidth 1.3 size " << script.width << "," << script.height;
        if (format == "svg") t << "svg enhanced dynamic font 'DejaVu Sans,13' linewidth 1.3 size " << script.width << "," << script.height;
        // 100 pixels per inch: the PDF looks like the PNG, text 13 px -> 9.4 pt.
        if (format == "pdf")
            t << "pdfcairo enhanced font 'DejaVu Sans,9.4' linewidth 0.9 size " << script.width / 100.0 << "in," << script.height / 100.0 << "in";
        return t.str();
    }
    const double cm = script.size == FigureSize::single ? 8.6 : 17.8;
    // One column is narrow: taller, so that the data keep their height beside a key below them.
    const double aspect_here = script.size == FigureSize::single ? std::max(aspect, 0.85) : aspect;
    const int pt = script.size == FigureSize::single ? 8 : 9;
    const double inches = cm / 2.54;
    if (format == "png") {
        const int w = static_cast<int>(std::lround(inches * 300)), h = static_cast<int>(std::lround(inches * 300 * aspect_here));
        // pngcairo sets text and lines at 96 dpi (measured: 72 pt is 94 px): scaled to 300. The
        // points keep their size relative to the width of a screen figure (1000 px).
        t << "pngcairo enhanced font 'DejaVu Sans," << pt << "' fontscale " << 300.0 / 96 << " linewidth " << 300.0 / 96 * 0.8 << " pointscale " << w / 1000.0 << " size " << w
          << "," << h;
    }
    if (format == "svg") {
        const int w = static_cast<int>(std::lround(inches * 96)), h = static_cast<int>(std::lround(inches * 96 * aspect_here));
        t << "svg enhanced dynamic font 'DejaVu Sans," << pt << "' fontscale " << 96.0 / 72 << " linewidth " << 96.0 / 72 * 0.6 << " size " << w
          << "," << h;
    }
    if (format == "pdf") t << "pdfcairo enhanced font 'DejaVu Sans," << pt << "' linewidth 0.6 size " << cm << "cm," << cm * aspect_here << "cm";
    return t.str();
}

}  // namespace

fs::path write_script(const fs::path& dir, const PlotScript& script) {
    const fs::path file = dir / (script.name + ".gp");
    std::ostringstream out;
    out << "# Written by `secular figures`; run from this folder: gnuplot " << script.name << ".gp\n";
    for (const auto& format : script.formats) {
        const std::string terminal = terminal_line(script, format);
        if (terminal.empty()) throw std::invalid_argument("write_script: unknown image format '" + format + "' (png, svg or pdf)");
        out << "reset\n";
        out << "set terminal " << terminal << "\n";
        out << "set output " << quote(script.name + "." + format) << "\n";
        out << "set style textbox opaque noborder margins 2,2\n";
        // One column: the key's text a point smaller, so that a key of long entries fits the
        // width (a script's own `set key` keeps this font unless it names one).
        if (script.size == FigureSize::single) out << "set key font ',6.5'\n";
        out << script.body << "\n";
        out << "unset multiplot\nset output\n";
    }
    io::write_file(file, out.str());
    return file;
}

bool gnuplot_available(const std::string& gnuplot) { return io::run_process({gnuplot, "--version"}).succeeded(); }

namespace {

constexpr const char* image_extensions[] = {"png", "svg", "pdf"};

// The line write_script() writes for one image.
std::string output_line(const std::string& name, const std::string& ext) { return "set output " + quote(name + "." + ext) + "\n"; }

// The formats a script's text draws, by its `set output` lines.
std::vector<std::string> formats_in(const std::string& text, const std::string& name) {
    std::vector<std::string> out;
    for (const char* ext : image_extensions) {
        if (text.find(output_line(name, ext)) != std::string::npos) out.emplace_back(ext);
    }
    return out;
}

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
    const std::vector<std::string> formats = formats_in(text, name);
    if (formats.empty()) {
        // The lines write_script() writes; a script without one is not drawn in place either.
        remove_images();
        const std::string line = output_line(name, "png");
        return not_run("no line `" + line.substr(0, line.size() - 1) + "` (the images are drawn into temporaries that it names)");
    }
    for (const auto& ext : formats) {
        const fs::path image = dir / (name + "." + ext);
        staged.images.emplace_back(io::temporary_path(image), image);
        replace_all(text, output_line(name, ext), "set output " + quote(staged.images.back().first.filename().string()) + "\n");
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

std::vector<std::string> script_images(const fs::path& dir, const std::string& name) {
    std::vector<std::string> out;
    const std::optional<std::string> text = read_text(dir / (name + ".gp"));
    for (const auto& ext : formats_in(text ? *text : std::string(), name)) out.push_back(name + "." + ext);
    if (out.empty()) out = {name + ".png", name + ".svg"};  // what a script of write_script() draws at least
    return out;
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
            for (const auto& image : script_images(dir, n)) result.missing.push_back(image);
        }
        return result;
    }
    // The images of a script whose gnuplot was interrupted: removed (an earlier run's would
    // pass for this one's), so that they count as missing.
    const auto remove_images = [&dir](const std::string& name) {
        std::error_code ignored;
        for (const char* ext : image_extensions) fs::remove(dir / (name + "." + ext), ignored);
    };
    // One gnuplot process per script (an error in one does not stop the others), `jobs` at once.
    std::vector<io::ProcessResult> runs(names.size());
    const auto failure = parallel::run_tasks(names.size(), std::max(jobs, 1), [&](std::size_t i) {
        try {
            runs[i] = draw(dir, names[i], gnuplot);
        } catch (...) {
            remove_images(names[i]);  // interrupted while it drew them
            throw;
        }
    });
    if (failure) std::rethrow_exception(failure->error);
    std::string messages;
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (!runs[i].output.empty()) messages += names[i] + ".gp: " + runs[i].output;
        if (!runs[i].succeeded()) messages += names[i] + ".gp: gnuplot " + runs[i].describe() + "\n";
    }
    for (const auto& n : names) {
        for (const auto& image : script_images(dir, n)) {
            const fs::path f = dir / image;
            std::error_code ec;
            if (!fs::exists(f, ec) || fs::file_size(f, ec) == 0) result.missing.push_back(image);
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
    if (r.ok) {
        for (const auto& f : script.formats) files.push_back(script.name + "." + f);
    }
    return r;
}

}  // namespace secular::figures
