// Fig. 6 of the paper: gait (k, nA, nR) = (1, 1, 1) crawling 10 periods (60 s) in the 129 mm
// underwater pipe. The paper measured 0.428 m (7.13 mm/s); Eq. (11) predicts 1.1092 m ideal,
// and the library's stroke efficiency (fitted, `fang2021_gait::stroke_efficiency`) reproduces
// the measurement. Also shows the belt geometry's wall-contact check.
//
//   fig6_pipe_crawl [--csv FILE] [--png FILE]
//
// --png draws the PNG with gnuplot (examples/scripts/plot_gait.sh); a PNG that cannot be drawn
// fails the run (exit 1).
#include <lumbricus/gait.hpp>
#include <lumbricus/io/csv_file.hpp>
#include <lumbricus/presets/fang2021/gait.hpp>

#include <cstdio>
#include <iostream>
#include <string>

#include "support/cli.hpp"
#include "support/plot.hpp"

namespace {
int run(int argc, char** argv) {
  const cli::Args args(argc, argv, {"--csv", "--png"}, {});
  if (args.help()) {
    std::cout << "usage: fig6_pipe_crawl [--csv FILE] [--png FILE]\n"
                 "  --csv FILE  write the CSV\n"
                 "  --png FILE  draw the PNG with gnuplot (examples/scripts/plot_gait.sh)\n"
                 "Exit codes: 0 success, 2 bad arguments, 1 a file could not be written or "
                 "drawn.\n";
    return 0;
  }
  const plot::FigureOutput out(args, /*multi=*/false, "fig6.csv");
  const std::string& csv_path = out.csv();

  namespace paper = lumbricus::fang2021_gait;
  const lumbricus::PipeCrawler<double> crawler = paper::experiment_crawler();
  const lumbricus::GaitKinematics<double> ideal(paper::ExperimentGait{}, paper::stroke,
                                                paper::actuation_time);
  const lumbricus::WallContact<double>& contact = crawler.wall_contact();
  const double duration = paper::measured_duration;
  const double ours = paper::displacement_in_10_periods();

  std::printf(
      "Fig. 6: gait (k, nA, nR) = (1, 1, 1), N = %d, servo %.0f deg -> dl = %.2f mm, "
      "dt = %.0f s, period %.0f s\n",
      paper::segments, paper::servo_angle * 180 / 3.14159265358979323846, 1000 * paper::stroke,
      paper::actuation_time, crawler.kinematics().period());
  std::printf(
      "wall contact: contracted segment %.1f mm in the %.0f mm pipe (relaxed %.0f mm): %s, "
      "interference %.1f mm\n",
      1000 * contact.contracted_diameter, 1000 * contact.pipe_diameter,
      1000 * paper::relaxed_body_diameter, contact.anchors ? "anchors" : "does NOT anchor",
      1000 * contact.radial_interference());
  std::printf("                     paper     lumbricus\n");
  std::printf("displacement, 60 s   %.3f m   %.6f m  (ideal, Eq. 11: %.4f m)\n",
              paper::measured_displacement, ours, ideal.sample(duration).mean);
  std::printf("average speed        %.2f mm/s %.4f mm/s (ideal: %.4f mm/s)\n",
              1000 * paper::measured_speed, 1000 * crawler.average_speed(),
              1000 * ideal.ideal_speed());
  std::printf("stroke efficiency    -         %.6f (fitted: 0.428 m / ideal 60 s displacement)\n",
              paper::stroke_efficiency);

  if (!csv_path.empty()) {
    lumbricus::CsvFile csv(csv_path, "t,ideal_mean,mean,head,tail,paper_average", "--csv");
    lumbricus::CsvRow row;
    const int samples = 20;  // per actuation
    for (int i = 0; i <= static_cast<int>(duration) * samples; ++i) {
      const double t = static_cast<double>(i) / samples * paper::actuation_time;
      const lumbricus::CrawlSample<double> s = crawler.sample(t);
      row.clear();
      row.number(t).number(ideal.mean_displacement(t)).number(s.mean).number(s.head);
      csv.row(row.number(s.tail).number(paper::measured_displacement * t / duration).view());
    }
    csv.close();  // flushes: a full disk shows here (io_error naming the file)
    if (out.csv_requested()) std::cout << "csv: " << csv_path << '\n';
  }
  out.draw("plot_gait.sh", {"fig6"});
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  return cli::guarded("fig6_pipe_crawl", [&] { return run(argc, argv); });
}
