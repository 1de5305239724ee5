// Figures drawn by gnuplot (5.4, pngcairo, svg and pdfcairo terminals): data files and one
// script per figure are written into an output folder, then gnuplot renders each script to
// PNG and SVG (and PDF when asked). The scripts are kept next to the images, so that a figure can be redrawn or
// restyled by hand (`cd DIR && gnuplot NAME.gp`).
#pragma once

#include <filesystem>
#include <map>
#include <optional>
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
    // Writes "# col1 col2 ..." then the rows, with 10 significant digits; and beside it, the
    // same stem with .csv, the table for any CSV reader (write_csv).
    void write(const std::filesystem::path& file) const;
    // RFC 4180: a header line of the column names (quoted where they hold a comma, a quote or
    // a blank), the rows comma-separated, NaN as NaN; rows that are all NaN (gnuplot's breaks)
    // are left out. A table with breaks gets a last column `segment` (0, 1, ...: the curve of
    // the row), where the .dat has blank lines.
    void write_csv(const std::filesystem::path& file) const;

private:
    std::vector<std::string> columns_;
    std::string body_;
    std::vector<std::string> csv_rows_;
    std::vector<std::size_t> csv_segment_;
    std::size_t segment_ = 0;
    std::size_t rows_ = 0;
};

// A CSV field: as it is, or in double quotes (inner quotes doubled) when it holds a comma, a
// quote, a blank or a line end.
std::string csv_field(const std::string& s);

// The sizes a figure is drawn at: `screen` the pixel size of its script (1000 x 700 or so),
// `single` and `double` a journal's column widths, 8.6 cm and 17.8 cm, with 8 and 9 pt text
// (PNG at 300 dpi), the height from the script's aspect ratio.
enum class FigureSize { screen, single, double_column };
// "screen", "single", "double"; nullopt for anything else.
std::optional<FigureSize> parse_figure_size(const std::string& s);
// "png,svg,pdf" (any of them, any order, no repeats) to the list; nullopt for an unknown or
// repeated format or an empty list.
std::optional<std::vector<std::string>> parse_image_formats(const std::string& s);

struct PlotScript {
    std::string name;        // file stem: NAME.gp, NAME.png, NAME.svg, NAME.pdf
    int width = 1000;
    int height = 700;
    std::string body;        // gnuplot commands after the terminal is set (set ..., plot ...)
    FigureSize size = FigureSize::screen;
    std::vector<std::string> formats{"png", "svg"};  // of png, svg, pdf
};

// The images a script draws, by the `set output` lines write_script() writes: NAME.png, ...
std::vector<std::string> script_images(const std::filesystem::path& dir, const std::string& name);

// A TeX name (the spec's `tex:`, e.g. \widetilde{K}, \sigma_1, \omega^2) as gnuplot enhanced
// text: Greek letters as their Unicode letters, accents as combining marks, _ and ^ as
// subscripts and superscripts, \mathrm{..} and the like as their argument, any other command
// as its name; every other character that enhanced text reads (@ & ~ { } ^ _ \) escaped, so
// that the text prints as it is. The result is user text still: give it to quote(), which
// keeps gnuplot from running anything in it.
std::string tex_to_enhanced(const std::string& tex);

// One curve of a figure: its data (data/STEM_SUFFIX.dat and .csv), how it is drawn, and its
// key. A curve without rows is neither drawn nor listed in the key.
struct Curve {
    std::string suffix;
    DataTable table;
    std::string style;          // "using 1:2 with lines lc rgb 'black' lw 2"
    std::string title;          // the key's text (plain text, noenhanced); empty: notitle
};
// "plot" and one entry per curve with rows ("NaN notitle" when none has), one a line.
std::string plot_curves(const std::string& stem, const std::vector<Curve>& curves);

// A gnuplot string literal that holds s as text: double quotes, with \", \\ and \` escaped (gnuplot
// would run a command in backquotes), control characters (line ends) as blanks.
std::string quote(const std::string& s);

// Writes DIR/NAME.gp: for each format (pngcairo, svg, pdfcairo) the terminal at the script's
// size, the output and the body.
std::filesystem::path write_script(const std::filesystem::path& dir, const PlotScript& script);

struct RenderResult {
    bool ok = false;
    std::string message;  // gnuplot's complaints, or why it could not run
    std::vector<std::string> missing;  // expected images that were not produced
};

// Runs gnuplot on the scripts (in DIR, `jobs` processes at once); checks that every image
// each script draws (script_images: NAME.png and NAME.svg, NAME.pdf when asked) exists and is not empty. `gnuplot` is the executable's name or path.
RenderResult render(const std::filesystem::path& dir, const std::vector<std::string>& names, int jobs = 2,
                    const std::string& gnuplot = "gnuplot");

// One figure of a command: writes NAME.gp and, with `render`, draws its images;
// appends the files it made to `files` (relative to DIR).
RenderResult write_figure(const std::filesystem::path& dir, const PlotScript& script, bool render, std::vector<std::string>& files);

// Whether the gnuplot executable can be run (`gnuplot --version`).
bool gnuplot_available(const std::string& gnuplot = "gnuplot");

}  // namespace secular::figures
