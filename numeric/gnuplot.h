// Figures drawn by gnuplot (5.4, pngcairo and svg terminals): data files and one script
// per figure are written into an output folder, then gnuplot renders each script to PNG
// and SVG. The scripts are kept next to the images, so that a figure can be redrawn or
// restyled by hand (`cd DIR && gnuplot NAME.gp`).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace secular::figures {

// Columns of numbers; a row of NaN writes a blank line (a break in a gnuplot line).
class DataTable {
public:
    explicit DataTable(std::vector<std::string> columns) : columns_(std::move(columns)) {}
    void row(const std::vector<double>& values);
    void gap();  // a blank line: the next rows start a new curve
    [[nodiscard]] std::size_t rows() const { return rows_; }
    // Writes "# col1 col2 ..." then the rows, with 10 significant digits.
    void write(const std::filesystem::path& file) const;

private:
    std::vector<std::string> columns_;
    std::string body_;
    std::size_t rows_ = 0;
};

struct PlotScript {
    std::string name;        // file stem: NAME.gp, NAME.png, NAME.svg
    int width = 1000;
    int height = 700;
    std::string body;        // gnuplot commands after the terminal is set (set ..., plot ...)
};

// A gnuplot string literal that holds s as text: double quotes, with \", \\ and \` escaped (gnuplot
// would run a command in backquotes), control characters (line ends) as blanks.
std::string quote(const std::string& s);

// Writes DIR/NAME.gp: for each terminal (pngcairo, svg) the terminal, the output and the body.
std::filesystem::path write_script(const std::filesystem::path& dir, const PlotScript& script);

struct RenderResult {
    bool ok = false;
    std::string message;  // gnuplot's complaints, or why it could not run
    std::vector<std::string> missing;  // expected images that were not produced
};

// Runs gnuplot on the scripts (in DIR, `jobs` processes at once); checks that every
// NAME.png and NAME.svg exists and is not empty. `gnuplot` is the executable's name or path.
RenderResult render(const std::filesystem::path& dir, const std::vector<std::string>& names, int jobs = 2,
                    const std::string& gnuplot = "gnuplot");

// One figure of a command: writes NAME.gp and, with `render`, draws NAME.png and NAME.svg;
// appends the files it made to `files` (relative to DIR).
RenderResult write_figure(const std::filesystem::path& dir, const PlotScript& script, bool render, std::vector<std::string>& files);

// Whether the gnuplot executable can be run (`gnuplot --version`).
bool gnuplot_available(const std::string& gnuplot = "gnuplot");

}  // namespace secular::figures
