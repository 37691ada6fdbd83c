// The in-pipe peristaltic gait from Python: Eq. (11), the time-resolved kinematics (cosine
// servo ramp) evaluated over numpy time arrays in C++, the pipe crawler and the paper's
// crawling numbers.
#include <lumbricus/gait.hpp>
#include <lumbricus/presets/fang2021/gait.hpp>

#include "common.hpp"

namespace lumbricus::python {

namespace {

using Kinematics = GaitKinematics<double, CosineRamp>;
using Crawler = PipeCrawler<double, CosineRamp>;
using Times = py::array_t<double, py::array::c_style | py::array::forcecast>;

// f(t_i) for every t of a numpy array (any shape), into an array of the same shape.
template <class F>
py::array_t<double> map_times(const Times& t, F&& f) {
  py::array_t<double> out(std::vector<py::ssize_t>(t.shape(), t.shape() + t.ndim()));
  const double* in = t.data();
  double* o = out.mutable_data();
  for (py::ssize_t i = 0; i < t.size(); ++i) o[i] = f(in[i]);
  return out;
}

py::dict samples(const Kinematics& k, const Times& t) {
  py::dict d;
  d["t"] = map_times(t, [](double x) { return x; });
  d["head"] = map_times(t, [&](double x) { return k.sample(x).head; });
  d["tail"] = map_times(t, [&](double x) { return k.sample(x).tail; });
  d["mean"] = map_times(t, [&](double x) { return k.sample(x).mean; });
  return d;
}

}  // namespace

void bind_gait(py::module_& m) {
  py::class_<GaitParameters>(m, "Gait", R"(A validated peristaltic gait (N, k, nA, nR): N segments,
k driving modules, nA anchoring and nR relaxing/contracting segments per module. Rules:
nA >= 1, nR >= 1, k >= 1, N >= k (nA + nR) (equality: the standing limit V = 0); ValueError
naming "N", "k", "nA" or "nR" otherwise. Eq. (11) of the paper.)")
      .def(py::init<int, int, int, int>(), py::arg("N"), py::arg("k"), py::arg("nA"), py::arg("nR"))
      .def_property_readonly("N", &GaitParameters::segments, "total number of segments")
      .def_property_readonly("k", &GaitParameters::modules, "driving modules")
      .def_property_readonly("nA", &GaitParameters::anchoring_segments,
                             "anchoring segments per module")
      .def_property_readonly("nR", &GaitParameters::relaxing_segments,
                             "relaxing/contracting segments per module")
      .def_property_readonly("moves", &GaitParameters::moves, "N > k (nA + nR)")
      .def("period", &gait_period<double>, py::arg("dt"),
           "T = (N / nR) dt [s] for the actuation time dt [s]. Eq. (11).")
      .def("ideal_speed", &ideal_average_speed<double>, py::arg("dl"), py::arg("dt"),
           "Ideal (no-slip) average speed V = (N - k(nA+nR)) / N * nR dl / dt [m/s] for the "
           "stroke dl [m] and actuation time dt [s]. Eq. (11).")
      .def("__eq__", [](const GaitParameters& a, const GaitParameters& b) { return a == b; })
      .def("__repr__", [](const GaitParameters& g) {
        return "Gait(N=" + std::to_string(g.segments()) + ", k=" + std::to_string(g.modules()) +
               ", nA=" + std::to_string(g.anchoring_segments()) +
               ", nR=" + std::to_string(g.relaxing_segments()) + ")";
      });

  py::class_<Kinematics>(m, "GaitKinematics", R"(Time-resolved kinematics of a gait with stroke
dl [m], actuation time dt [s] and stroke efficiency eta in (0, 1] (cosine servo ramp). Every
method takes a time or a numpy array of times t >= 0 [s] and returns displacements from the
start [m], forward positive, evaluated in C++.)")
      .def(py::init<const GaitParameters&, double, double, double>(), py::arg("gait"),
           py::arg("dl"), py::arg("dt"), py::arg("efficiency") = 1.0)
      .def_static("unanchored", &Kinematics::unanchored, py::arg("gait"), py::arg("dl"),
                  py::arg("dt"), "The same segments with no wall contact (no progress).")
      .def_property_readonly("gait", &Kinematics::gait, "the Gait")
      .def_property_readonly("dl", &Kinematics::dl, "stroke per actuation [m]")
      .def_property_readonly("dt", &Kinematics::dt, "actuation time [s]")
      .def_property_readonly("efficiency", &Kinematics::efficiency, "stroke efficiency eta")
      .def_property_readonly("anchors", &Kinematics::anchors,
                             "the gait anchors: its anchoring segments hold the wall")
      .def_property_readonly("anchored", &Kinematics::anchors, "deprecated name of anchors")
      .def_property_readonly("period", &Kinematics::period, "T = (N / nR) dt [s]")
      .def_property_readonly("ideal_speed", &Kinematics::ideal_speed, "Eq. (11) V [m/s]")
      .def_property_readonly("average_speed", &Kinematics::average_speed, "eta V [m/s]")
      .def(
          "mean_displacement",
          [](const Kinematics& k, const Times& t) {
            return map_times(t, [&](double x) { return k.mean_displacement(x); });
          },
          py::arg("t"), "displacement of the mean of the segment midpoints [m]")
      .def("sample", &samples, py::arg("t"),
           "dict of arrays t, head, tail, mean: node displacements of head and tail and the "
           "midpoints' mean [m]")
      .def(
          "node_displacements",
          [](const Kinematics& k, const Times& t) {
            if (t.ndim() != 1) throw invalid_parameter("t", "must be a 1-D array of times");
            const auto n = static_cast<py::ssize_t>(k.gait().segments()) + 1;
            py::array_t<double> out({t.shape(0), n});
            for (py::ssize_t i = 0; i < t.shape(0); ++i)
              k.node_displacements(t.data()[i], std::span<double>(out.mutable_data(i, 0),
                                                                  static_cast<std::size_t>(n)));
            return out;
          },
          py::arg("t"), "(len(t), N + 1) array: displacement of every node (0 head .. N tail) [m]")
      .def(
          "contracted_fraction",
          [](const Kinematics& k, int segment, const Times& t) {
            return map_times(t, [&](double x) { return k.contracted_fraction(segment, x); });
          },
          py::arg("segment"), py::arg("t"),
          "fraction of dl by which segment j (0-based) is shortened, in [0, 1]");

  py::class_<Crawler>(m, "PipeCrawler", R"(A gait crawling in a pipe: the kinematics when the
contracted segments reach the wall, no progress otherwise.)")
      .def(py::init([](const GaitParameters& gait, double belt_length, double relaxed_diameter,
                       double drum_radius, double dl, double dt, double pipe_diameter,
                       double efficiency) {
             return Crawler(gait,
                            SegmentGeometry<double>(belt_length, relaxed_diameter, drum_radius), dl,
                            dt, pipe_diameter, efficiency);
           }),
           py::arg("gait"), py::arg("belt_length"), py::arg("relaxed_diameter"),
           py::arg("drum_radius"), py::arg("dl"), py::arg("dt"), py::arg("pipe_diameter"),
           py::arg("efficiency") = 1.0,
           "segments of belt length s [m], relaxed diameter [m], servo drum radius [m]; stroke "
           "dl [m], actuation time dt [s], pipe inner diameter [m], efficiency in (0, 1]")
      .def_property_readonly("anchors", &Crawler::anchors, "the segments reach the pipe wall")
      .def_property_readonly("average_speed", &Crawler::average_speed, "eta V or 0 [m/s]")
      .def_property_readonly(
          "kinematics", [](const Crawler& c) { return c.kinematics(); }, "its GaitKinematics")
      .def(
          "sample", [](const Crawler& c, const Times& t) { return samples(c.kinematics(), t); },
          py::arg("t"), "as GaitKinematics.sample");

  py::module_ g = m.def_submodule("_fang2021_gait", "The paper's in-pipe numbers.");
  namespace fg = fang2021_gait;
  g.attr("segments") = fg::segments;
  g.attr("stroke") = fg::stroke;
  g.attr("actuation_time") = fg::actuation_time;
  g.attr("pipe_inner_diameter") = fg::pipe_inner_diameter;
  g.attr("relaxed_body_diameter") = fg::relaxed_body_diameter;
  g.attr("belt_length") = fg::belt_length;
  g.attr("drum_radius") = fg::drum_radius;
  g.attr("stroke_efficiency") = fg::stroke_efficiency;
  g.attr("measured_displacement") = fg::measured_displacement;
  g.attr("measured_speed") = fg::measured_speed;
  g.attr("table1_gaits") =
      std::vector<GaitParameters>(fg::table1_gaits.begin(), fg::table1_gaits.end());
  g.attr("table1_paper_speeds") =
      std::vector<double>(fg::table1_paper_speeds.begin(), fg::table1_paper_speeds.end());
  g.def(
      "table1_speeds",
      [] {
        const auto s = fg::table1_speeds<double>();
        return std::vector<double>(s.begin(), s.end());
      },
      "the library's Eq. (11) speeds of the Table 1 gaits [m/s]");
  g.def("experiment_crawler", &fg::experiment_crawler<double, CosineRamp>,
        "gait (1, 1, 1) in the 129 mm pipe with the fitted efficiency");
}

}  // namespace lumbricus::python
