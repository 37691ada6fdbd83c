#pragma once
// The output flags every figure tool shares, and the gnuplot scripts of examples/scripts/ that
// draw their PNGs. Not part of the library.
//
// One spelling in every figure tool (fig6, fig10, fig12, fig13, fig14, actuated_circle):
//   --csv PATH   the CSV file, or for a tool that writes several the path prefix of each
//                ("out/" for a directory: an existing directory gets its slash added)
//   --png PATH   the PNG file, or the path prefix of each PNG; without --csv the CSVs are
//                written to a temporary directory and removed after plotting
// A PNG that was asked for and could not be drawn (gnuplot missing or failing) fails the run:
// exit 1, one line on stderr. scripts/install-deps.sh installs gnuplot-nox.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iostream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <stdlib.h>  // mkdtemp (POSIX)
#include <unistd.h>  // getpid

#include "cli.hpp"

#ifndef LUMBRICUS_EXAMPLES_DIR
#error "support/plot.hpp needs LUMBRICUS_EXAMPLES_DIR (examples/CMakeLists.txt defines it)"
#endif

namespace plot {

/// What became of a plot.
enum class Outcome {
  done,       ///< the script ran and exited 0
  failed,     ///< the script ran and failed (e.g. gnuplot not found)
  no_script,  ///< the script is not there (nothing run)
};

namespace detail {
/// `text` in single quotes for sh, embedded quotes as '\''.
inline std::string shell_quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
}  // namespace detail

/// Runs `bash LUMBRICUS_EXAMPLES_DIR/scripts/<script> <args...>`, the path and every argument
/// shell-quoted, its stderr captured: `message` (when given) receives the first message line
/// the script wrote on stderr, or what was missing. Flushes stdout first. Never throws or exits.
inline Outcome run_script(const std::string& script, const std::vector<std::string>& args,
                          std::string* message = nullptr) {
  const std::filesystem::path path =
      std::filesystem::path(LUMBRICUS_EXAMPLES_DIR) / "scripts" / script;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    if (message) *message = path.string() + " not found";
    return Outcome::no_script;
  }
  const std::filesystem::path err =
      std::filesystem::temp_directory_path(ec) /
      ("lumbricus_plot_" + std::to_string(static_cast<long long>(::getpid())) + ".err");
  std::string command = "bash " + detail::shell_quoted(path.string());
  for (const std::string& a : args) {
    command += ' ';  // not " " + quoted(a): GCC 12 -Wrestrict false positive on that form
    command += detail::shell_quoted(a);
  }
  command += " 2>";
  command += detail::shell_quoted(err.string());
  std::cout.flush();
  std::fflush(stdout);
  const bool ok = std::system(command.c_str()) == 0;
  if (message) {  // the first message line (gnuplot echoes the command and a caret first)
    std::ifstream in(err);
    for (std::string line; message->empty() && std::getline(in, line);) {
      std::string text;
      for (char c : line)
        if (!(c == ' ' && (text.empty() || text.back() == ' '))) text += c;
      while (!text.empty() && text.back() == ' ') text.pop_back();
      if (!text.empty() && text.rfind("gnuplot>", 0) != 0 && text != "^") *message = text;
    }
  }
  std::filesystem::remove(err, ec);
  return ok ? Outcome::done : Outcome::failed;
}

/// The parsed `--csv PATH --png PATH` of a figure tool (see the top of this file). The tool
/// lists "--csv" and "--png" among its valued flags, writes its CSVs to csv() (a file, or a
/// prefix with `multi`), and calls draw() once they are written.
class FigureOutput {
 public:
  /// @param args the tool's parsed flags
  /// @param multi true for a tool that writes several files (PATH is a prefix)
  /// @param temp_name the CSV's file name in the temporary directory (single-file tools)
  FigureOutput(const cli::Args& args, bool multi, const std::string& temp_name = "figure.csv")
      : FigureOutput(args.get_or("--csv", ""), args.get_or("--png", ""), multi, temp_name) {}
  /// The same from the two paths themselves ("" = not given).
  FigureOutput(std::string csv, std::string png, bool multi,
               const std::string& temp_name = "figure.csv")
      : multi_(multi), csv_(std::move(csv)), png_(std::move(png)) {
    if (multi_) {
      csv_ = as_prefix(csv_);
      png_ = as_prefix(png_);
    }
    if (csv_.empty() && !png_.empty()) {
      std::string pattern =
          (std::filesystem::temp_directory_path() / "lumbricus_plot_XXXXXX").string();
      std::vector<char> buf(pattern.begin(), pattern.end());
      buf.push_back('\0');
      if (::mkdtemp(buf.data()) == nullptr)
        throw cli::Failure{"--png: cannot create a temporary directory for the CSVs"};
      temp_dir_ = buf.data();
      csv_ = multi_ ? temp_dir_ + "/" : temp_dir_ + "/" + temp_name;
    }
  }
  FigureOutput(const FigureOutput&) = delete;
  FigureOutput& operator=(const FigureOutput&) = delete;
  /// Removes the temporary CSVs (when --png was given without --csv).
  ~FigureOutput() {
    if (!temp_dir_.empty()) {
      std::error_code ec;
      std::filesystem::remove_all(temp_dir_, ec);
    }
  }
  /// Where the CSVs go: a file, or a prefix for a multi-file tool; "" when none are wanted.
  [[nodiscard]] const std::string& csv() const { return csv_; }
  /// Where the PNGs go (file or prefix); "" when none are wanted.
  [[nodiscard]] const std::string& png() const { return png_; }
  /// True when the user asked for CSVs (not only for the temporary ones of a plot).
  [[nodiscard]] bool csv_requested() const { return !csv_.empty() && temp_dir_.empty(); }
  /// Runs `script [leading...] CSV PNG` when a PNG was asked for and prints "png: PATH".
  /// @throws cli::Failure naming --png, with the script's last message, when it fails
  void draw(const std::string& script, std::initializer_list<std::string> leading = {}) const {
    if (png_.empty()) return;
    std::vector<std::string> argv(leading);
    argv.push_back(csv_);
    argv.push_back(png_);
    std::string message;
    if (run_script(script, argv, &message) != Outcome::done)
      throw cli::Failure{"--png: no PNG written (" + script + ": " +
                         (message.empty() ? std::string("failed") : message) + ")"};
    std::cout << "png: " << png_ << (multi_ ? "*.png" : "") << '\n';
  }

 private:
  static std::string as_prefix(std::string p) {
    std::error_code ec;
    if (!p.empty() && p.back() != '/' && std::filesystem::is_directory(p, ec)) p += '/';
    return p;
  }
  bool multi_;
  std::string csv_, png_, temp_dir_;
};

}  // namespace plot
