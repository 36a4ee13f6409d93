#include "io/gnuplot.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <system_error>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include "io/atomic_file.h"

extern char** environ;

namespace stalk::io {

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
std::string gp_data_file(const fs::path& csv) {
  return gp_string(csv.is_absolute() ? csv.string() : (fs::path(".") / csv).string());
}

std::string gp_outputs(const std::string& name, const std::string& plot, int width, int height) {
  return fmt::format(
      "\n"
      "set terminal pngcairo size {2},{3} noenhanced font 'sans,11'\n"
      "set output '{0}.png'.tmp_suffix\n"
      "{1}\n"
      "\n"
      "set terminal svg size {2},{3} dynamic noenhanced font 'sans,11'\n"
      "set output '{0}.svg'.tmp_suffix\n"
      "replot\n"
      "set output\n",
      name, plot, width, height);
}

namespace {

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

}  // namespace

PlotOutcome gnuplot_draw(const fs::path& folder, const std::string& name, const std::string& script,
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

}  // namespace stalk::io
