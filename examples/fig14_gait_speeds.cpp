// Fig. 14 of the paper: the average speed of the six gaits of Table 1 (N = 6, k = 1,
// dl = 2.773 cm, dt = 1 s), Eq. (11), printed beside the paper's numbers.
//
//   fig14_gait_speeds [--csv FILE] [--png FILE]
//
// --png draws the PNG with gnuplot (examples/scripts/plot_gait.sh); a PNG that cannot be drawn
// fails the run (exit 1).
#include <lumbricus/gait.hpp>
#include <lumbricus/io/csv_file.hpp>
#include <lumbricus/presets/fang2021/gait.hpp>

#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include "support/cli.hpp"
#include "support/plot.hpp"

namespace {
int run(int argc, char** argv) {
  const cli::Args args(argc, argv, {"--csv", "--png"}, {});
  if (args.help()) {
    std::cout << "usage: fig14_gait_speeds [--csv FILE] [--png FILE]\n"
                 "  --csv FILE  write the CSV\n"
                 "  --png FILE  draw the PNG with gnuplot (examples/scripts/plot_gait.sh)\n"
                 "Exit codes: 0 success, 2 bad arguments, 1 a file could not be written or "
                 "drawn.\n";
    return 0;
  }
  const plot::FigureOutput out(args, /*multi=*/false, "fig14.csv");
  const std::string& csv_path = out.csv();

  namespace paper = lumbricus::fang2021_gait;
  const auto library = paper::table1_speeds();
  std::printf(
      "Fig. 14: average speed of the Table 1 gaits, Eq. (11), N = %d, dl = %.3f cm, "
      "dt = %.0f s\n",
      paper::segments, 100 * paper::stroke, paper::actuation_time);
  std::printf("gait  k nA nR  period [s]  paper [cm/s]  lumbricus [cm/s]  difference\n");
  // Opened before the table is computed: a file that cannot be written fails the run at once.
  std::optional<lumbricus::CsvFile> csv;
  if (!csv_path.empty()) csv.emplace(csv_path, "gait,k,nA,nR,paper_cm_s,library_cm_s", "--csv");
  lumbricus::CsvRow row;
  for (std::size_t i = 0; i < library.size(); ++i) {
    const lumbricus::GaitParameters& g = paper::table1_gaits[i];
    const double paper_cm = 100 * paper::table1_paper_speeds[i];
    const double ours_cm = 100 * library[i];
    std::printf("%4zu  %d %2d %2d  %10.1f  %12.3f  %16.5f  %+10.5f\n", i + 1, g.modules(),
                g.anchoring_segments(), g.relaxing_segments(),
                lumbricus::gait_period(g, paper::actuation_time), paper_cm, ours_cm,
                ours_cm - paper_cm);
    if (csv) {
      row.clear();
      row.number(static_cast<double>(i + 1)).number(g.modules());
      row.number(g.anchoring_segments()).number(g.relaxing_segments());
      csv->row(row.number(paper_cm).number(ours_cm).view());
    }
  }
  std::printf(
      "maximum: gait 5 (nA = 1, nR = 2) %.3f cm/s; minimum: gait 4 (nA = 4, nR = 1) "
      "%.3f cm/s\n",
      100 * library[4], 100 * library[3]);

  if (csv) {
    csv->close();  // flushes: a full disk shows here (io_error naming the file)
    if (out.csv_requested()) std::cout << "csv: " << csv_path << '\n';
  }
  out.draw("plot_gait.sh", {"fig14"});
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  return cli::guarded("fig14_gait_speeds", [&] { return run(argc, argv); });
}
