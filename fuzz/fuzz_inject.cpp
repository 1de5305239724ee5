// libFuzzer target: a spec's free text and names on their way into generated code (issue 21).
// A title (any bytes) and a parameter and spec name (when the spec loader takes them) go into
// the generated C++ (codegen::emit), a gnuplot string (figures::quote) and the three exports
// (format_export). Nothing of them may become code:
//  - C++: with comments removed and every string literal's content blanked, the generated
//    text is the text generated for the title "T" (token for token, line ends included), and
//    the descriptor's title literal reads back as the title, byte for byte. The renamed
//    identifiers are no macro of the headers the generated code includes (the preprocessor's
//    own list, read at start-up) nor a keyword; now and then (a name not compiled before, at
//    most every few seconds) the generated source is compiled with -fsyntax-only.
//  - gnuplot (one process for the run): `print` of the quoted title prints the title, its
//    control characters blanks, and nothing else (no error either).
//  - SymPy (one python3 for the run): the file's syntax tree is that of the file for the title
//    "T", and it runs (against a stand-in sympy module, for speed).
//  - Mathematica and Maple (not installed): their comments and strings removed as each language
//    reads them ((* *) nest), the code is the code for the title "T".
// The payloads in the dictionary (fuzz/inject.dict) try to create a file PWNED in the run's
// folder (backquotes, $(...), system(), os.system, Run[], line ends, backslash-newline, comment
// closers, U+2028); that it never appears is checked after every input.
// Input: byte 0 = n, bytes 1..n = "parameter,specname" (either may be empty), the rest the title.
#include "symbolic/codegen/codegen.h"
#include "symbolic/print/export_printers.h"
#include "symbolic/spec/spec.h"
#include "plot/gnuplot.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

[[noreturn]] void finding(const std::string& what, const std::string& detail = "") {
    std::fprintf(stderr, "fuzz_inject: %s\n%s\n", what.c_str(), detail.substr(0, 4000).c_str());
    std::abort();
}

std::string quoted_sh(const std::string& s) {
    std::string q = "'";
    for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

// A child process with its standard input and its standard output (or, with `read_stderr`,
// its standard error: gnuplot prints there, unbuffered) on pipes; the other output to a file.
struct Child {
    pid_t pid = -1;
    FILE* in = nullptr;   // its stdin
    FILE* out = nullptr;  // its stdout or stderr
    Child(const std::vector<std::string>& argv, const fs::path& cwd, const fs::path& err, bool read_stderr = false) {
        int to[2], from[2];
        // Close-on-exec: the next child must not hold this one's stdin open (it would never see EOF).
        if (pipe2(to, O_CLOEXEC) != 0 || pipe2(from, O_CLOEXEC) != 0) finding("pipe failed");
        pid = fork();
        if (pid == 0) {
            dup2(to[0], 0);
            dup2(from[1], read_stderr ? 2 : 1);
            const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
            if (e >= 0) dup2(e, read_stderr ? 1 : 2);
            close(to[1]);
            close(from[0]);
            if (chdir(cwd.c_str()) != 0) _exit(127);
            std::vector<char*> args;
            for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
            args.push_back(nullptr);
            execvp(args[0], args.data());
            _exit(127);
        }
        close(to[0]);
        close(from[1]);
        in = fdopen(to[1], "w");
        out = fdopen(from[0], "r");
    }
    std::string line() {
        std::string s;
        for (int c; (c = std::fgetc(out)) != EOF && c != '\n';) s += static_cast<char>(c);
        return s;
    }
};

const char* const python_server = R"PY(
import ast, sys, types
class D:
    def __init__(self, *a, **k): pass
    def __call__(self, *a, **k): return D()
    def __getattr__(self, n): return D()
for op in ['add', 'sub', 'mul', 'truediv', 'pow', 'neg', 'pos', 'radd', 'rsub', 'rmul', 'rtruediv', 'rpow']:
    setattr(D, '__%s__' % op, lambda self, *a: D())
stand_in = types.ModuleType('sympy')
stand_in.__getattr__ = lambda name: D()
sys.modules['sympy'] = stand_in
data = sys.stdin.buffer
while True:
    head = data.read(16)
    if len(head) < 16: break
    a = data.read(int(head[:8]))
    b = data.read(int(head[8:]))
    try:
        same = ast.dump(ast.parse(a)) == ast.dump(ast.parse(b))
        r = 'ok' if same else 'the syntax tree differs from the one for the title T'
        if same: exec(compile(a, '<export>', 'exec'), {'__name__': 'export'})
    except BaseException as e:
        r = 'raised ' + repr(e)
    sys.stdout.write(r.replace('\n', ' ') + '\n')
    sys.stdout.flush()
)PY";

// ---- C++ -------------------------------------------------------------------------------

// The text with backslash-newlines spliced, comments removed, string and character literals
// blanked to "" (their contents appended to `literals`), blanks runs as one blank or one line
// end: what the compiler sees of the code, less the literals' contents.
std::string cxx_structure(const std::string& raw, std::vector<std::string>* literals) {
    std::string src;
    for (std::size_t i = 0; i < raw.size(); ++i) {
        if (raw[i] == '\\') {
            std::size_t j = i + 1;
            while (j < raw.size() && (raw[j] == ' ' || raw[j] == '\t')) ++j;
            if (j < raw.size() && (raw[j] == '\n' || raw[j] == '\r')) {
                i = (raw[j] == '\r' && j + 1 < raw.size() && raw[j + 1] == '\n') ? j + 1 : j;
                continue;
            }
        }
        src += raw[i] == '\r' ? '\n' : raw[i];
    }
    std::string out;
    bool blank = false, newline = false;
    auto flush_blank = [&] {
        if (newline) out += '\n';
        else if (blank) out += ' ';
        blank = newline = false;
    };
    for (std::size_t i = 0; i < src.size(); ++i) {
        const char c = src[i];
        if (c == '/' && i + 1 < src.size() && src[i + 1] == '/') {
            while (i < src.size() && src[i] != '\n') ++i;
            --i;
            blank = true;
        } else if (c == '/' && i + 1 < src.size() && src[i + 1] == '*') {
            const std::size_t end = src.find("*/", i + 2);
            if (end == std::string::npos) return out + "<unterminated comment>";
            i = end + 1;
            blank = true;
        } else if (c == '"' || c == '\'') {
            std::string content;
            std::size_t j = i + 1;
            for (; j < src.size() && src[j] != c; ++j) {
                if (src[j] == '\n') return out + "<line end in a literal>";
                if (src[j] == '\\' && j + 1 < src.size()) content += src[j++];
                content += src[j];
            }
            if (j >= src.size()) return out + "<unterminated literal>";
            flush_blank();
            out += std::string(1, c) + c;
            if (literals) literals->push_back(content);
            i = j;
        } else if (c == '\n') {
            newline = true;
        } else if (c == ' ' || c == '\t' || c == '\f' || c == '\v') {
            blank = true;
        } else {
            flush_blank();
            out += c;
        }
    }
    return out;
}

// The bytes a C++ string literal's content stands for (the escapes codegen writes, and the rest).
std::string decode_literal(const std::string& s) {
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] != '\\' || i + 1 >= s.size()) {
            out += s[i];
            continue;
        }
        const char e = s[++i];
        if (e >= '0' && e <= '7') {
            int v = 0, n = 0;
            for (; n < 3 && i < s.size() && s[i] >= '0' && s[i] <= '7'; ++n, ++i) v = v * 8 + (s[i] - '0');
            --i;
            out += static_cast<char>(v);
        } else if (e == 'n') {
            out += '\n';
        } else {
            out += e;  // \" \\ and anything codegen does not write (a mismatch then)
        }
    }
    return out;
}

// The value of `.KEY = "..."` in the generated header.
std::string descriptor_string(const std::string& header, const std::string& key) {
    const std::string lead = "." + key + " = \"";
    const std::size_t at = header.rfind(lead);
    if (at == std::string::npos) finding("no ." + key + " in the generated header", header.substr(0, 2000));
    std::string content;
    for (std::size_t j = at + lead.size(); j < header.size() && header[j] != '"'; ++j) {
        if (header[j] == '\\' && j + 1 < header.size()) content += header[j++];
        content += header[j];
    }
    return decode_literal(content);
}

const std::set<std::string>& keywords() {
    // [lex.key] and [lex.digraph] of C++23, and C++26's contract_assert: the standard's list,
    // written here apart from codegen's own.
    static const std::set<std::string> k = {
        "alignas", "alignof", "asm", "auto", "bool", "break", "case", "catch", "char", "char8_t", "char16_t", "char32_t",
        "class", "concept", "const", "consteval", "constexpr", "constinit", "const_cast", "continue", "co_await",
        "co_return", "co_yield", "decltype", "default", "delete", "do", "double", "dynamic_cast", "else", "enum",
        "explicit", "export", "extern", "false", "float", "for", "friend", "goto", "if", "inline", "int", "long",
        "mutable", "namespace", "new", "noexcept", "nullptr", "operator", "private", "protected", "public", "register",
        "reinterpret_cast", "requires", "return", "short", "signed", "sizeof", "static", "static_assert", "static_cast",
        "struct", "switch", "template", "this", "thread_local", "throw", "true", "try", "typedef", "typeid", "typename",
        "union", "unsigned", "using", "virtual", "void", "volatile", "wchar_t", "while", "and", "and_eq", "bitand",
        "bitor", "compl", "not", "not_eq", "or", "or_eq", "xor", "xor_eq", "contract_assert"};
    return k;
}

// ---- Mathematica and Maple ---------------------------------------------------------------

// Blank lines dropped: one comment line more or less leaves the code the same.
std::string without_blank_lines(const std::string& s) {
    std::string out;
    std::size_t start = 0;
    while (start <= s.size()) {
        std::size_t end = s.find('\n', start);
        if (end == std::string::npos) end = s.size();
        const std::string line = s.substr(start, end - start);
        if (line.find_first_not_of(" \t") != std::string::npos) out += line + "\n";
        start = end + 1;
    }
    return out;
}

// Mathematica: (* *) comments nest; strings "..." with \ escapes. The code outside comments.
std::string mathematica_code(const std::string& s) {
    std::string code;
    int depth = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s.compare(i, 2, "(*") == 0) {
            ++depth, ++i;
        } else if (depth > 0 && s.compare(i, 2, "*)") == 0) {
            --depth, ++i;
        } else if (depth == 0 && s[i] == '"') {
            code += s[i];
            for (++i; i < s.size() && s[i] != '"'; ++i) {
                if (s[i] == '\\') code += s[i++];
                if (i < s.size()) code += s[i];
            }
            code += '"';
        } else if (depth == 0) {
            code += s[i];
        }
    }
    return depth == 0 ? without_blank_lines(code) : code + "<open comment>";
}

// Maple: # to the end of the line, outside strings "..." and names `...`.
std::string maple_code(const std::string& s) {
    std::string code;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (s[i] == '#') {
            while (i < s.size() && s[i] != '\n') ++i;
            if (i < s.size()) code += '\n';
        } else if (s[i] == '"' || s[i] == '`') {
            const char q = s[i];
            code += q;
            for (++i; i < s.size() && s[i] != q; ++i) {
                if (s[i] == '\\') code += s[i++];
                if (i < s.size()) code += s[i];
            }
            code += q;
        } else {
            code += s[i];
        }
    }
    return without_blank_lines(code);
}

// Well-formed UTF-8 in the loose sense (lead byte and continuation bytes).
bool valid_utf8(const std::string& s) {
    for (std::size_t i = 0; i < s.size(); ++i) {
        const auto c = static_cast<unsigned char>(s[i]);
        const std::size_t more = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : (c >> 3) == 30 ? 3 : 9;
        if (more == 9 || i + more >= s.size() + (more == 0 ? 1 : 0)) return false;
        for (std::size_t k = 1; k <= more; ++k) {
            if (i + k >= s.size() || (static_cast<unsigned char>(s[i + k]) >> 6) != 2) return false;
        }
        i += more;
    }
    return true;
}

// ---- the run's fixed parts -----------------------------------------------------------------

const char* const base_spec = R"SPEC(name: fz
title: T
parameters: [mu, k]
equations:
  u: "-u - eps*(2*mu*diff(u,t) + k*u^3)"
expansion:
  u: "u0 + eps*u1"
timescales: [T0, T1]
leading:
  u0: {oscillator: 1, amplitude: A}
)SPEC";

// The model of the spec above as build_model() makes it (full and slow flows, initial
// amplitudes, reconstruction), written out: the engine that derives it is not built here.
secular::codegen::Model hand_model() {
    using secular::codegen::Kind;
    secular::codegen::Model m;
    m.name = "fz";
    m.spec_hash = "0123456789abcdef";
    const GiNaC::realsymbol eps("eps"), mu("mu"), k("k"), t("t"), u("u"), v("diff(u,t)"), re("Re(A)"), im("Im(A)");
    m.parameter_names = {"eps", "mu", "k"};
    m.parameters = {eps, mu, k};
    secular::codegen::Flow full{"full", "t", "the equations of motion in first-order form", t, {"u", "diff(u,t)"},
                                {Kind::coordinate, Kind::velocity}, {u, v}, {v, -u - eps * (2 * mu * v + k * GiNaC::pow(u, 3))}};
    const GiNaC::ex r2 = GiNaC::pow(re, 2) + GiNaC::pow(im, 2);
    secular::codegen::Flow slow{"slow", "t", "the amplitude equations in real Cartesian form", t, {"Re(A)", "Im(A)"},
                                {Kind::amplitude_re, Kind::amplitude_im}, {re, im},
                                {eps * (-mu * re + GiNaC::numeric(3, 2) * k * r2 * im), eps * (-mu * im - GiNaC::numeric(3, 2) * k * r2 * re)}};
    m.flows = {full, slow};
    m.initial_amplitudes = {u / 2, -v / 2};
    m.reconstruct = {2 * re * GiNaC::cos(t) - 2 * im * GiNaC::sin(t), -2 * re * GiNaC::sin(t) - 2 * im * GiNaC::cos(t)};
    m.notes = {"no energy: velocity dependence"};
    return m;
}

struct World {
    fs::path dir;
    secular::codegen::Model model;
    std::set<std::string> macros;
    Child* gnuplot = nullptr;
    Child* python = nullptr;
    std::set<std::string> compiled;  // identifier sets compiled already
    std::chrono::steady_clock::time_point last_compile{};
    std::size_t compiles = 0;

    World() {
        char tmpl[] = "/tmp/fuzz_inject.XXXXXX";
        if (mkdtemp(tmpl) == nullptr) finding("mkdtemp failed");
        dir = tmpl;
        model = hand_model();
        // Every macro the generated source can meet: the preprocessor's list for its includes.
        const fs::path probe = dir / "probe.cpp";
        std::ofstream(probe) << "#include \"numeric/generated_registry.h\"\n#include \"numeric/dop853.h\"\n"
                                "#include <algorithm>\n#include <cmath>\n#include <cstddef>\n#include <limits>\n"
                                "#include <string_view>\n#include <vector>\n";
        const std::string command = "c++ -std=c++20 -dM -E -I" + quoted_sh(SECULAR_SOURCE_DIR) + " " + quoted_sh(probe.string());
        FILE* p = popen(command.c_str(), "r");
        if (p == nullptr) finding("cannot run the preprocessor");
        char line[4096];
        while (std::fgets(line, sizeof line, p) != nullptr) {
            std::string s = line;
            if (s.rfind("#define ", 0) != 0) continue;
            s = s.substr(8);
            macros.insert(s.substr(0, s.find_first_of(" (\n")));
        }
        if (pclose(p) != 0 || macros.size() < 100) finding("the preprocessor's macro list is missing");
        gnuplot = new Child({"gnuplot"}, dir, dir / "gnuplot.out", true);  // `print` writes to stderr
        python = new Child({"python3", "-c", python_server}, dir, dir / "python.err");
    }
    World(const World&) = delete;
    World& operator=(const World&) = delete;
    ~World() {  // at a normal exit; after a finding (abort) the folder stays for a look
        for (Child* c : {gnuplot, python}) {
            std::fclose(c->in);
            std::fclose(c->out);
            waitpid(c->pid, nullptr, 0);
            delete c;
        }
        std::error_code ignored;
        fs::remove_all(dir, ignored);
    }
};

World& world() {
    static World w;  // the run's processes and folder, made at the first input
    return w;
}

void check_marker(const World& w, const std::string& stage, const std::string& title) {
    if (fs::exists(w.dir / "PWNED")) finding(stage + ": the title ran a command (PWNED appeared)", title);
}

// A name the spec loader takes for a parameter (and for the spec), else `fallback`.
std::string loader_name(const std::string& name, const std::string& fallback, bool spec_name) {
    if (name.empty() || name.size() > 100) return fallback;
    for (const char c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return fallback;  // keep the YAML plain
    }
    std::string text = base_spec;
    if (spec_name) {
        text.replace(text.find("name: fz"), 8, "name: " + name);
    } else {
        text.replace(text.find("[mu, k]"), 7, "[" + name + ", k]");
        text.replace(text.find("2*mu"), 4, "2*" + name);
    }
    try {
        (void)secular::parse_spec(text, "fz.yaml");
    } catch (const secular::InputError&) {
        return fallback;
    }
    return name;
}

void check_cxx(World& w, const std::string& title, const std::string& parameter, const std::string& spec_name) {
    secular::codegen::Model m = w.model;
    m.parameter_names[1] = parameter;
    m.name = secular::codegen::identifier(spec_name);
    secular::codegen::Model base = m;
    m.title = title;
    m.spec_file = title;  // a path from the command line: free text as well
    base.title = "T";
    base.spec_file = "F";
    const auto files = secular::codegen::emit(m, "fz");
    const auto reference = secular::codegen::emit(base, "fz");
    for (const auto& [text, ref] : {std::pair{files.header, reference.header}, std::pair{files.source, reference.source}}) {
        const std::string a = cxx_structure(text, nullptr), b = cxx_structure(ref, nullptr);
        if (a != b) finding("C++: the title changed the code", text.substr(0, 3000));
    }
    if (descriptor_string(files.header, "title") != title) finding("C++: the title literal does not read back as the title", files.header.substr(0, 2000));
    if (descriptor_string(files.header, "spec_file") != title) finding("C++: the spec_file literal does not read back", files.header.substr(0, 2000));
    // The identifiers of the parameters and the namespace.
    std::vector<std::string> ids{m.name};
    for (std::size_t at = files.header.find("    double "); at != std::string::npos; at = files.header.find("    double ", at + 1)) {
        const std::size_t start = at + 11, end = files.header.find(" = 0;", start);
        if (end == std::string::npos || end - start > 200) break;
        ids.push_back(files.header.substr(start, end - start));
    }
    std::set<std::string> seen;
    for (const auto& id : ids) {
        if (w.macros.count(id) || keywords().count(id)) finding("C++: the identifier " + id + " is a macro or a keyword", parameter + " / " + spec_name);
        if (id.find("__") != std::string::npos || (id.size() > 1 && id[0] == '_' && std::isupper(static_cast<unsigned char>(id[1]))))
            finding("C++: the identifier " + id + " is reserved", parameter + " / " + spec_name);
        if (!seen.insert(id).second && id != m.name) finding("C++: two parameters are both " + id, parameter);
    }
    // The compiler itself, for identifiers not compiled before, at most every 3 s.
    std::string key;
    for (const auto& id : ids) key += id + ",";
    const auto now = std::chrono::steady_clock::now();
    if (w.compiled.count(key) == 0 && (w.compiles == 0 || now - w.last_compile > std::chrono::seconds(3))) {
        w.compiled.insert(key);
        ++w.compiles;
        const fs::path cc = w.dir / "cc";
        fs::create_directories(cc);
        std::ofstream(cc / files.header_name) << files.header;
        std::ofstream(cc / files.source_name) << files.source;
        const std::string command = "c++ -std=c++20 -fsyntax-only -I" + quoted_sh(SECULAR_SOURCE_DIR) + " -I" + quoted_sh(cc.string()) + " " +
                                    quoted_sh((cc / files.source_name).string()) + " > " + quoted_sh((cc / "log").string()) + " 2>&1";
        if (std::system(command.c_str()) != 0) {
            std::ifstream log(cc / "log");
            std::stringstream s;
            s << log.rdbuf();
            finding("C++: the generated source does not compile (" + parameter + ", " + spec_name + ")", s.str());
        }
        w.last_compile = std::chrono::steady_clock::now();
    }
}

void check_gnuplot(World& w, const std::string& title) {
    // Markers of this input around the print: gnuplot has once written a blank line between
    // one input's end marker and the next input's output (seen after 8848 inputs; each input
    // alone passes). Blank lines before the start marker are let by; anything else is a finding.
    static std::size_t round = 0;
    static std::string previous;
    ++round;
    const std::string start = "@@S" + std::to_string(round) + "@@", end = "@@E" + std::to_string(round) + "@@";
    std::fputs(("print \"" + start + "\"\nprint " + secular::figures::quote(title) + "\nprint \"" + end + "\"\n").c_str(), w.gnuplot->in);
    std::fflush(w.gnuplot->in);
    std::string expected;
    for (const char c : title) expected += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? ' ' : c;
    std::vector<std::string> lines;
    bool started = false;
    for (std::string line; (line = w.gnuplot->line()) != end;) {
        if (std::feof(w.gnuplot->out)) finding("gnuplot: it ended (the title broke the command)", title);
        if (line == start) {
            started = true;
        } else if (!started && !line.empty()) {
            finding("gnuplot: output after the previous input's end", "[" + line + "]\nprevious title: [" + previous + "]");
        } else if (started) {
            lines.push_back(line);
        }
    }
    if (lines.size() != 1 || lines[0] != expected) {
        std::string got;
        for (const auto& l : lines) got += "[" + l + "]\n";
        finding("gnuplot: `print` of the quoted title printed something else", "title: [" + title + "]\ngot:\n" + got);
    }
    previous = title;
    check_marker(w, "gnuplot", title);
}

secular::ExportDocument document(const std::string& title, const std::string& parameter) {
    secular::ExportDocument d;
    d.title = title;
    d.command = "secular derive fz.yaml";
    const GiNaC::symbol A("A"), T1("T1");
    const GiNaC::realsymbol p(parameter), k("k"), T0("T0");
    secular::ExportEntry e;
    e.kind = secular::ExportEntry::Kind::derivative;
    e.key = "A";
    e.variable = A;
    e.time = T1;
    e.value = -p * A + GiNaC::numeric(3, 8) * GiNaC::I * k * GiNaC::pow(A, 2) * GiNaC::conjugate(A);
    secular::ExportEntry c;
    c.kind = secular::ExportEntry::Kind::assignment;
    c.key = "u1";
    c.variable = GiNaC::symbol("u1");
    c.value = p * GiNaC::exp(3 * GiNaC::I * T0) * GiNaC::pow(A, 3);
    d.sections = {{"amplitude_equations", false, {e}}, {"corrections", true, {c}}};
    return d;
}

void check_exports(World& w, const std::string& title, const std::string& parameter) {
    const auto doc = document(title, parameter), ref = document("T", parameter);
    using secular::ExportFormat;
    if (valid_utf8(title)) {  // python3 reads its source as UTF-8 (a file that is not does not load)
        const std::string a = secular::format_export(doc, ExportFormat::sympy), b = secular::format_export(ref, ExportFormat::sympy);
        char head[17];
        std::snprintf(head, sizeof head, "%08zu%08zu", a.size(), b.size());
        const auto ask = [&] {
            std::fputs(head, w.python->in);
            std::fwrite(a.data(), 1, a.size(), w.python->in);
            std::fwrite(b.data(), 1, b.size(), w.python->in);
            std::fflush(w.python->in);
            return w.python->line();
        };
        std::string verdict = ask();
        if (verdict.empty()) {
            // python3 ended (once in a ten-minute run, silently: the machine's memory?). Say how,
            // and ask a fresh one: a title that kills it kills the second as well.
            int status = 0;
            waitpid(w.python->pid, &status, 0);
            std::fprintf(stderr, "fuzz_inject: python3 ended (%s %d), restarted\n", WIFSIGNALED(status) ? "signal" : "status",
                         WIFSIGNALED(status) ? WTERMSIG(status) : WEXITSTATUS(status));
            std::fclose(w.python->in);
            std::fclose(w.python->out);
            delete w.python;
            w.python = new Child({"python3", "-c", python_server}, w.dir, w.dir / "python.err");
            verdict = ask();
        }
        if (verdict != "ok") finding("SymPy: " + verdict, a.substr(0, 3000));
        check_marker(w, "SymPy", title);
    }
    const std::string m = secular::format_export(doc, ExportFormat::mathematica);
    if (mathematica_code(m) != mathematica_code(secular::format_export(ref, ExportFormat::mathematica)))
        finding("Mathematica: the title changed the code", m.substr(0, 3000));
    const std::string p = secular::format_export(doc, ExportFormat::maple);
    if (maple_code(p) != maple_code(secular::format_export(ref, ExportFormat::maple))) finding("Maple: the title changed the code", p.substr(0, 3000));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0 || size > 4096) return 0;
    World& w = world();
    const std::size_t n = std::min<std::size_t>(data[0], size - 1);
    const std::string names(reinterpret_cast<const char*>(data) + 1, n);
    const std::string title(reinterpret_cast<const char*>(data) + 1 + n, size - 1 - n);
    const std::size_t comma = names.find(',');
    const std::string parameter = loader_name(names.substr(0, comma), "mu", false);
    const std::string spec_name = loader_name(comma == std::string::npos ? "" : names.substr(comma + 1), "fz", true);
    try {
        check_cxx(w, title, parameter, spec_name);
        check_gnuplot(w, title);
        check_exports(w, title, parameter);
    } catch (const std::exception& e) {
        finding(std::string("an exception: ") + e.what(), title);
    }
    return 0;
}
