#include "loadcase/plot.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string_view>
#include <system_error>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include "io/atomic_file.h"

extern char** environ;

namespace stalk::loadcase {
namespace {

namespace fs = std::filesystem;

// gnuplot takes a single-quoted string literally, except for a doubled quote.
std::string gp_string(std::string_view text) {
  std::string s = "'";
  for (const char ch : text) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '\'')
      s += "''";
    else if (u < 0x20 || u == 0x7f)
      s += ' ';
    else
      s += ch;
  }
  return s + "'";
}

// A data file name for the script. A leading '<' would make gnuplot read a command's output.
std::string data_file(const fs::path& csv) {
  return gp_string(csv.is_absolute() ? csv.string() : (fs::path(".") / csv).string());
}

std::string number(double v) {
  return fmt::format("{:.9g}", v);
}

std::vector<std::string> csv_columns(const fs::path& csv) {
  std::ifstream in(csv);
  std::string header;
  if (!in || !std::getline(in, header))
    throw std::runtime_error("cannot read the header row of " + csv.string());
  std::vector<std::string> columns;
  std::size_t start = 0;
  while (start <= header.size()) {
    const std::size_t end = std::min(header.find(',', start), header.size());
    std::string name = header.substr(start, end - start);
    const auto blank = [](char ch) { return ch == ' ' || ch == '\t' || ch == '\r'; };
    while (!name.empty() && blank(name.back()))
      name.pop_back();
    name.erase(0, std::min(name.size(), name.find_first_not_of(" \t")));
    columns.push_back(name);
    start = end + 1;
  }
  for (const char* required : {"displacement", "force"})
    if (std::find(columns.begin(), columns.end(), required) == columns.end())
      throw std::runtime_error(
          fmt::format("{} has no '{}' column in its header row", csv.string(), required));
  return columns;
}

// The force against the displacement (in mm) of one csv, as a plot element.
std::string force_line(const fs::path& csv, std::string_view title) {
  return fmt::format(
      "{} using (column(\"displacement\")*mm):(column(\"force\")) with lines linewidth 2 title {}",
      data_file(csv), gp_string(title));
}

std::string script_head(const std::string& name, std::string_view what) {
  return fmt::format(
      "# {0}.gp: {1}, written by stalkdem.\n"
      "# Draw it again in this folder with `gnuplot {0}.gp` (gnuplot 5.4 or newer): it writes\n"
      "# {0}.png and {0}.svg. The csv holds SI units (m, N); displacements are drawn in mm.\n"
      "\n"
      "# stalkdem sets tmp_suffix, and renames the files once they are complete.\n"
      "if (!exists(\"tmp_suffix\")) tmp_suffix = \"\"\n"
      "set datafile separator comma\n"
      "set datafile columnheaders\n"
      "mm = 1e3  # m -> mm\n"
      "\n",
      name, what);
}

std::string axes(std::string_view title, std::string_view x_label, std::string_view y_label) {
  return fmt::format(
      "set title {}\n"
      "set xlabel {}\n"
      "set ylabel {}\n"
      "set grid\n"
      "set key top left box opaque width 2\n"
      "set offsets graph 0, graph 0, graph 0.08, graph 0  # room for the peak label\n",
      gp_string(title), gp_string(x_label), gp_string(y_label));
}

// Draws the plot on the PNG terminal, then again on the SVG terminal.
std::string script_outputs(const std::string& name, const std::vector<std::string>& elements) {
  std::string plot = "plot ";
  for (std::size_t k = 0; k < elements.size(); ++k)
    plot += (k ? ", \\\n     " : "") + elements[k];
  return fmt::format(
      "\n"
      "set terminal pngcairo size 1000,650 noenhanced font 'sans,11'\n"
      "set output '{0}.png'.tmp_suffix\n"
      "{1}\n"
      "\n"
      "set terminal svg size 1000,650 dynamic noenhanced font 'sans,11'\n"
      "set output '{0}.svg'.tmp_suffix\n"
      "replot\n"
      "set output\n",
      name, plot);
}

struct ChildResult {
  int spawn_error = 0;  ///< errno of a failed start
  int status = 0;       ///< as waitpid reports it
  std::string stderr_text;
};

// Runs argv[0] (looked up on PATH) in `dir` with argv, stdin and stdout on /dev/null, and
// collects its standard error.
ChildResult run_in(const fs::path& dir, const std::vector<std::string>& args) {
  ChildResult r;
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    r.spawn_error = errno;
    return r;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 2);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  std::vector<char*> argv;
  argv.reserve(args.size() + 1);
  for (const auto& a : args)
    argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  r.spawn_error = posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(fds[1]);
  if (r.spawn_error == 0) {
    char buffer[4096];
    for (;;) {
      const ssize_t got = ::read(fds[0], buffer, sizeof buffer);
      if (got > 0)
        r.stderr_text.append(buffer, static_cast<std::size_t>(got));
      else if (got == 0 || errno != EINTR)
        break;
    }
    while (::waitpid(pid, &r.status, 0) < 0 && errno == EINTR) {
    }
  }
  ::close(fds[0]);
  return r;
}

std::string last_lines(std::string text, std::size_t max_chars) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
    text.pop_back();
  if (text.size() > max_chars) text = "…" + text.substr(text.size() - max_chars);
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text;
}

// Writes folder/<name>.gp, runs gnuplot on it and renames its outputs into place.
PlotOutcome draw(const fs::path& folder, const std::string& name, const std::string& script,
                 const std::string& program) {
  PlotOutcome out;
  out.script = folder / (name + ".gp");
  io::write_atomic(out.script, script);
  const std::string suffix = ".tmp" + std::to_string(::getpid());
  const std::vector<std::string> files = {name + ".png", name + ".svg"};
  const auto remove_temporaries = [&] {
    std::error_code ignored;
    for (const auto& f : files)
      fs::remove(folder / (f + suffix), ignored);
  };
  const ChildResult run =
      run_in(folder, {program, "-e", "tmp_suffix='" + suffix + "'", name + ".gp"});
  const std::string keep = fmt::format("; {}.gp kept: run `gnuplot {}.gp` in {} to draw it", name,
                                       name, folder.string());
  if (run.spawn_error != 0) {
    remove_temporaries();
    out.warning = fmt::format("cannot run {}: {}{}", program, std::strerror(run.spawn_error), keep);
    return out;
  }
  if (!WIFEXITED(run.status) || WEXITSTATUS(run.status) != 0) {
    remove_temporaries();
    const std::string how = WIFEXITED(run.status)
                                ? fmt::format("exited with status {}", WEXITSTATUS(run.status))
                                : fmt::format("was killed by signal {}", WTERMSIG(run.status));
    out.warning = fmt::format("{} {} on {}.gp: {}{}", program, how, name,
                              last_lines(run.stderr_text, 600), keep);
    return out;
  }
  for (const auto& f : files) {
    std::error_code ec;
    fs::rename(folder / (f + suffix), folder / f, ec);
    if (ec) {
      remove_temporaries();
      out.warning = fmt::format("{} wrote no {}: {}", program, f, ec.message());
      return out;
    }
  }
  out.is_drawn = true;
  return out;
}

bool is_plain_name(const std::string& name) {
  if (name.empty() || name.front() == '.' || name.back() == '.') return false;
  return std::all_of(name.begin(), name.end(), [](char ch) {
    return (ch >= 'a' && ch <= 'z') || (ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') ||
           ch == '_' || ch == '-' || ch == '.';
  });
}

}  // namespace

PlotOutcome plot_curve(const fs::path& folder, const CurvePlot& plot) {
  const std::vector<std::string> columns = csv_columns(folder / "curve.csv");
  const bool has_broken = std::find(columns.begin(), columns.end(), "broken") != columns.end();
  std::string s = script_head("curve", "force against displacement of curve.csv");
  s += axes(plot.title, plot.x_label, plot.y_label);
  const double peak_mm = plot.peak_displacement * 1e3;
  std::string peak_text = fmt::format("peak {:.4g} N at {:.4g} mm", plot.peak_force, peak_mm);
  if (plot.stem_diameter > 0.0) {
    peak_text += fmt::format(", strain {:.4g}", plot.peak_displacement / plot.stem_diameter);
    s += fmt::format(
        "\n"
        "b = {}  # stem diameter (m): the top axis is the radial strain δ/b\n"
        "set link x2 via x/(mm*b) inverse x*(mm*b)\n"
        "set x2label 'radial strain Δb/b'\n"
        "set x2tics\n"
        "set xtics nomirror\n",
        number(plot.stem_diameter));
  }
  s += fmt::format(
      "\n"
      "set label 1 {} at {}, {} point pointtype 7 pointsize 1.5 offset 1, 0.8\n",
      gp_string(peak_text), number(peak_mm), number(plot.peak_force));
  std::vector<std::string> elements = {force_line("curve.csv", "force")};
  if (has_broken) {
    s += "set ytics nomirror\n"
         "set y2tics\n"
         "set y2label 'broken bonds'\n"
         "set y2range [0:*]\n";
    elements.push_back(
        "'' using (column(\"displacement\")*mm):(column(\"broken\")) axes x1y2 with steps "
        "linecolor rgb '#888888' title 'broken bonds'");
  }
  return draw(folder, "curve", s + script_outputs("curve", elements), plot.gnuplot);
}

PlotOutcome plot_rate_study(const fs::path& folder, const RatePlot& plot) {
  if (!is_plain_name(plot.name))
    throw std::invalid_argument(
        fmt::format("plot name '{}' must be letters, digits, '_', '-' and inner '.'", plot.name));
  if (plot.series.empty()) throw std::invalid_argument("a rate-study plot needs a series");
  std::string s = script_head(plot.name, "force against displacement of several runs");
  s += axes(plot.title, plot.x_label, plot.y_label);
  std::vector<std::string> elements;
  for (const auto& series : plot.series) {
    if (series.csv.empty()) throw std::invalid_argument("a rate-study series has no csv file");
    csv_columns(series.csv.is_absolute() ? series.csv : folder / series.csv);  // throws if wrong
    elements.push_back(force_line(series.csv, series.label));
  }
  return draw(folder, plot.name, s + script_outputs(plot.name, elements), plot.gnuplot);
}

}  // namespace stalk::loadcase
