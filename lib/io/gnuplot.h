// Figures drawn by gnuplot from a script kept beside them, so that each can be restyled and
// redrawn by hand (`gnuplot NAME.gp` in its folder writes NAME.png and NAME.svg).
//
// gnuplot runs as a child process (posix_spawnp: argv, no shell) in the folder; the folder's
// name never enters a command line or the script. Text enters a script as single-quoted
// gnuplot strings (gp_string: no escapes are interpreted there, a quote is doubled, control
// characters become spaces) and is drawn without enhanced-text markup, so no text can run a
// command. The outputs are atomic: the script writes <name>.png.tmp<pid> and
// <name>.svg.tmp<pid> (its variable tmp_suffix), renamed over the targets only once gnuplot
// has finished without error. Without gnuplot, or when it fails, the script stays, nothing else
// is written, and the outcome carries a warning; a missing figure never fails a command.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace stalk::io {

struct PlotOutcome {
  std::filesystem::path script;  ///< the .gp file, always written
  bool is_drawn = false;         ///< the PNG and the SVG were written
  std::string warning;           ///< why they were not; empty when drawn
};

/// A gnuplot string literal of `text`.
std::string gp_string(std::string_view text);

/// A data file name for a script (relative names get "./": a leading '<' would make gnuplot
/// read a command's output).
std::string gp_data_file(const std::filesystem::path& file);

/// Letters, digits, '_', '-' and inner '.': a name safe as a file stem.
bool is_plain_name(const std::string& name);

/// "set terminal pngcairo …; set output '<name>.png'.tmp_suffix; <plot>; the same on svg".
/// `plot` is the whole drawing command (plot …, splot …).
std::string gp_outputs(const std::string& name, const std::string& plot, int width = 1000,
                       int height = 650);

/// Writes folder/<name>.gp, runs `program` on it and renames its outputs into place.
PlotOutcome gnuplot_draw(const std::filesystem::path& folder, const std::string& name,
                         const std::string& script, const std::string& program = "gnuplot");

}  // namespace stalk::io
