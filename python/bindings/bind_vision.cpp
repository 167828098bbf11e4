// Bindings of harmonav::vision.
#include <chrono>

#include "harmonav/vision/camera.hpp"
#include "harmonav/vision/floor_appearance.hpp"
#include "harmonav/vision/image_limits.hpp"
#include "harmonav/vision/pipeline.hpp"
#include "harmonav/vision/planner.hpp"
#include "interrupt.hpp"
#include "params.hpp"

namespace harmonav::python {

using namespace harmonav::vision;

namespace {

[[noreturn]] void raise_status(PipelineStatus s, const cv::Mat& image, const std::string& why) {
  switch (s) {
    case PipelineStatus::empty_image:
      throw ConfigError("image", "the image is empty");
    case PipelineStatus::bad_type:
      throw ConfigError("image", "expected an 8-bit image");
    case PipelineStatus::bad_channels:
      throw ConfigError("image", "expected 1 (grey) or 3 (BGR) channels");
    case PipelineStatus::too_large:
      check_image_size(image.cols, image.rows, "image", "image");  // names the size and the limit
      [[fallthrough]];
    default:
      throw ConfigError("image", "the pipeline failed (" + to_string(s) + (why.empty() ? "" : ": " + why) + ")");
  }
}

py::object optional_point(bool ok, const Eigen::Vector2d& p) {
  if (!ok) return py::none();
  return py::make_tuple(p.x(), p.y());
}

Eigen::MatrixXd map_points(const Eigen::Ref<const Eigen::MatrixXd>& in, bool to_floor, const CameraModel& cam) {
  if (in.cols() != 2)
    throw ConfigError("points", "expected an N x 2 array, got " + std::to_string(in.cols()) + " columns");
  Eigen::MatrixXd out(in.rows(), 2);
  for (Eigen::Index i = 0; i < in.rows(); ++i) {
    Eigen::Vector2d p;
    const bool ok =
        to_floor ? cam.image_to_floor(in.row(i).transpose(), p) : cam.floor_to_image(in.row(i).transpose(), p);
    if (!ok) p.setConstant(std::numeric_limits<double>::quiet_NaN());
    out.row(i) = p.transpose();
  }
  return out;
}

}  // namespace

void bind_vision(py::module_& m) {
  m.def(
      "set_num_threads", [](int n) { cv::setNumThreads(n); }, py::arg("threads"),
      "Threads OpenCV may use inside the C++ core (cv::setNumThreads); threads: 0 serial, -1 the default.");
  m.def("get_num_threads", []() { return cv::getNumThreads(); });
  py::enum_<ContrastMethod>(m, "ContrastMethod", "Step 4 of Algorithm 2")
      .value("none", ContrastMethod::none)
      .value("linear", ContrastMethod::linear)
      .value("equalize", ContrastMethod::equalize);
  py::enum_<ThresholdMethod>(m, "ThresholdMethod", "Step 6 of Algorithm 2")
      .value("otsu", ThresholdMethod::otsu)
      .value("fixed", ThresholdMethod::fixed)
      .value("adaptive_mean", ThresholdMethod::adaptive_mean)
      .value("adaptive_gaussian", ThresholdMethod::adaptive_gaussian);
  py::enum_<FreeSide>(m, "FreeSide", "Which side of the threshold is free floor")
      .value("bright", FreeSide::bright)
      .value("dark", FreeSide::dark)
      .value("floor", FreeSide::floor, "the side of the floor just in front of the robot (bottom band of the image)");
  py::enum_<PipelineStatus>(m, "PipelineStatus")
      .value("ok", PipelineStatus::ok)
      .value("empty_image", PipelineStatus::empty_image)
      .value("bad_type", PipelineStatus::bad_type)
      .value("bad_channels", PipelineStatus::bad_channels)
      .value("failed", PipelineStatus::failed)
      .value("too_large", PipelineStatus::too_large);

  ParamsBinder<PipelineParams>(m, "PipelineParams", "Settings of Algorithm 2's stages")
      .field("blur_kernel", &PipelineParams::blur_kernel, "step 3: odd Gaussian kernel size [px]; 0: none")
      .field("blur_sigma", &PipelineParams::blur_sigma, "[px]; 0: from the kernel size")
      .field("contrast", &PipelineParams::contrast, "step 4")
      .field("contrast_gain", &PipelineParams::contrast_gain)
      .field("contrast_pivot", &PipelineParams::contrast_pivot)
      .field("geometric_mean_kernel", &PipelineParams::geometric_mean_kernel, "step 5: odd window [px]; 0/1: none")
      .field("threshold", &PipelineParams::threshold, "step 6")
      .field("fixed_threshold", &PipelineParams::fixed_threshold)
      .field("min_class_separation", &PipelineParams::min_class_separation)
      .field("adaptive_block", &PipelineParams::adaptive_block)
      .field("adaptive_offset", &PipelineParams::adaptive_offset)
      .field("free_side", &PipelineParams::free_side)
      .done();

  ParamsBinder<FloorAppearanceParams>(m, "FloorAppearanceParams",
                                      "The floor appearance model: a (brightness, r, g) histogram learned in front")
      .field("brightness_bins", &FloorAppearanceParams::brightness_bins, "bins of (R + G + B) / 3")
      .field("chroma_bins", &FloorAppearanceParams::chroma_bins, "bins of each of r and g (chromaticity)")
      .field("blur_kernel", &FloorAppearanceParams::blur_kernel, "odd Gaussian kernel first [px]; 0: none")
      .field("min_share", &FloorAppearanceParams::min_share,
             "a pixel is floor when the learned floor's share in its bin and the next ones reaches this")
      .field("region_height", &FloorAppearanceParams::region_height, "reference region: bottom share of the rows")
      .field("region_width", &FloorAppearanceParams::region_width, "reference region: middle share of the columns")
      .field("update_rate", &FloorAppearanceParams::update_rate, "weight of a new look's reference pixels")
      .field("median_kernel", &FloorAppearanceParams::median_kernel, "odd median filter of the binary [px]")
      .field("edge_threshold", &FloorAppearanceParams::edge_threshold,
             "brightness spread over 3 x 3 above which a pixel is an edge, not learned [grey levels]; 0: off")
      .field("edge_gap", &FloorAppearanceParams::edge_gap,
             "an edge pixel is floor within a non-floor run this short with floor at both ends [px]")
      .field("sharp_rows", &FloorAppearanceParams::sharp_rows,
             "top share of the rows (the far floor) also read by the unblurred colour [-]; 0: off")
      .done();
  py::class_<FloorAppearance>(m, "FloorAppearance",
                              "Floor appearance model: learns the floor in front of the robot, reads frames as "
                              "floor (255) or not (0). Holds the GIL throughout: safe to share between threads.")
      .def(py::init<FloorAppearanceParams>(), py::arg_v("params", FloorAppearanceParams{}, "FloorAppearanceParams()"),
           "params: the histogram's bins, the reference region and the floor share (FloorAppearanceParams).")
      .def_property_readonly("params", &FloorAppearance::params, py::return_value_policy::copy)
      .def_property_readonly("learned", &FloorAppearance::learned)
      .def(
          "learn",
          [](FloorAppearance& a, const py::array& image, const py::object& mask, bool only_floor) {
            const cv::Mat in = image_view(image, "image");
            cv::Mat m;
            if (!mask.is_none()) m = image_view(mask.cast<py::array>(), "mask");
            return a.learn(in, m, only_floor);
          },
          py::arg("image"), py::arg("mask") = py::none(), py::arg("only_floor") = false,
          "Learns the floor of the BGR or grey `image` from the mask's non-zero pixels (None: the reference region); "
          "only_floor: only pixels that already read as floor. Returns the number of pixels learned.")
      .def(
          "classify",
          [](const FloorAppearance& a, const py::array& image) {
            const cv::Mat in = image_view(image, "image");
            cv::Mat out;
            a.classify(in, out);
            return to_array(out);
          },
          py::arg("image"), "The binary image (h, w) uint8: 255 where the frame reads as the learned floor.")
      .def(
          "region",
          [](const FloorAppearance& a, int width, int height) {
            const cv::Rect r = a.region(cv::Size(width, height));
            return py::make_tuple(r.x, r.y, r.width, r.height);
          },
          py::arg("width"), py::arg("height"), "The reference region (x, y, width, height) of an image of this size.")
      .def("reset", &FloorAppearance::reset);
  py::class_<Pipeline>(m, "Pipeline",
                       "Algorithm 2: camera frame -> binary image (free floor 255). run() releases the GIL; a\n"
                       "Pipeline is safe to share: concurrent calls take turns (its working buffers are reused, so\n"
                       "a frame of the same size allocates nothing), each getting the image a private Pipeline\n"
                       "gives. For frames in parallel, one Pipeline per thread.")
      .def(py::init<PipelineParams>(), py::arg_v("params", PipelineParams{}, "PipelineParams()"),
           "Algorithm 2 with the given settings.\n\n"
           "Args:\n"
           "    params: blur, contrast, threshold method and free side (PipelineParams, validated).")
      .def_property_readonly("params", &Pipeline::params, py::return_value_policy::copy)
      .def(
          "run",
          [](Pipeline& p, const py::array& image) {
            const cv::Mat in = image_view(image, "image");
            cv::Mat header;
            auto out = new_image(in.rows, in.cols, 1, header);
            PipelineStatus s;
            std::string why;
            {
              py::gil_scoped_release release;
              s = p.run(in, header, &why);
            }
            if (s != PipelineStatus::ok) raise_status(s, in, why);
            return out;
          },
          py::arg("image"),
          "Runs Algorithm 2 on one frame.\n\n"
          "Args:\n"
          "    image: the camera frame, (h, w, 3) BGR or (h, w) grey uint8; it is not copied.\n\n"
          "Returns:\n"
          "    numpy.ndarray: the binary image (h, w) uint8, 255 on free floor, 0 elsewhere.\n\n"
          "Raises:\n"
          "    ConfigError: an empty image, a wrong dtype or shape.")
      .def(
          "run_stages",
          [](Pipeline& p, const py::array& image) {
            const cv::Mat in = image_view(image, "image");
            PipelineStages st;
            std::string why;
            const PipelineStatus s = p.run(in, st, &why);
            if (s != PipelineStatus::ok) raise_status(s, in, why);
            py::dict d;
            d["grey"] = to_array(st.grey);
            d["blurred"] = to_array(st.blurred);
            d["contrast"] = to_array(st.contrast);
            d["geometric_mean"] = to_array(st.geometric_mean);
            d["binary"] = to_array(st.binary);
            d["threshold"] = st.threshold;
            d["single_class"] = st.single_class;
            d["free_side"] = st.free_side;
            return d;
          },
          py::arg("image"),
          "Every stage's output as a dict of arrays, with the threshold used; image: the camera frame,\n"
          "(h, w, 3) BGR or (h, w) grey uint8.")
      .def(
          "time_run",
          [](Pipeline& p, const py::array& image, int repeats) {
            const cv::Mat in = image_view(image, "image");
            cv::Mat out;
            require(repeats >= 1, "repeats", "must be >= 1");
            return interruptible([&] {
              p.run(in, out);
              const auto t0 = std::chrono::steady_clock::now();
              for (int k = 0; k < repeats; ++k) {
                cancel::check();  // Ctrl-C
                p.run(in, out);
              }
              return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / repeats;
            });
          },
          py::arg("image"), py::arg("repeats") = 100,
          "Mean seconds per run() measured in C++ (for benchmarks: no Python in the loop).\n\n"
          "Args:\n"
          "    image: the frame, as for run().\n"
          "    repeats: the runs timed (after one untimed run).")
      .def("__repr__", [](const Pipeline& p) { return "Pipeline(" + pyrepr(p.params()) + ")"; });

  auto grey_op = [](auto&& fn) {
    return [fn](const py::array& image) {
      const cv::Mat in = image_view(image, "image", false);
      cv::Mat header;
      auto out = new_image(in.rows, in.cols, 1, header);
      fn(in, header);
      return out;
    };
  };
  m.def(
      "to_grey",
      [](const py::array& image) {
        const cv::Mat in = image_view(image, "image");
        cv::Mat header;
        auto out = new_image(in.rows, in.cols, 1, header);
        to_grey(in, header);
        return out;
      },
      py::arg("image"),
      "Step 2: BGR to grey (cv::cvtColor COLOR_BGR2GRAY); image: (h, w, 3) BGR or (h, w) grey uint8.");
  m.def(
      "gaussian_blur",
      [grey_op](const py::array& image, int kernel, double sigma) {
        return grey_op([&](const cv::Mat& in, cv::Mat& out) { gaussian_blur(in, out, kernel, sigma); })(image);
      },
      py::arg("image"), py::arg("kernel") = 5, py::arg("sigma") = 0.0,
      "Step 3: Gaussian blur.\n\n"
      "Args:\n"
      "    image: a grey (h, w) uint8 image.\n"
      "    kernel: the odd kernel size [px].\n"
      "    sigma: the Gaussian's standard deviation [px] (0: from the kernel size, as OpenCV).");
  m.def(
      "adjust_contrast",
      [grey_op](const py::array& image, ContrastMethod method, double gain, double pivot) {
        return grey_op([&](const cv::Mat& in, cv::Mat& out) { adjust_contrast(in, out, method, gain, pivot); })(image);
      },
      py::arg("image"), py::arg("method") = ContrastMethod::linear, py::arg("gain") = 1.5, py::arg("pivot") = 128.0,
      "Step 4: contrast adjustment.\n\n"
      "Args:\n"
      "    image: a grey (h, w) uint8 image.\n"
      "    method: none, linear (pivot + gain * (I - pivot), clipped) or equalize (histogram).\n"
      "    gain: the linear method's gain.\n"
      "    pivot: the grey level the linear method keeps.");
  m.def(
      "contrast_table", [](double gain, double pivot) { return to_array(contrast_table(gain, pivot)).attr("ravel")(); },
      py::arg("gain"), py::arg("pivot"),
      "The 256-entry table of the linear contrast adjustment with this gain and pivot (grey level).");
  m.def(
      "geometric_mean_filter",
      [grey_op](const py::array& image, int kernel) {
        return grey_op([&](const cv::Mat& in, cv::Mat& out) { geometric_mean_filter(in, out, kernel); })(image);
      },
      py::arg("image"), py::arg("kernel") = 3,
      "Step 5: round(exp(window mean of ln(1 + I)) - 1); image: grey (h, w) uint8; kernel: the odd window [px].");
  m.def(
      "segment",
      [](const py::array& image, const PipelineParams& params) {
        params.validate();
        const cv::Mat in = image_view(image, "image", false);
        cv::Mat header;
        auto out = new_image(in.rows, in.cols, 1, header);
        bool single = false;
        const double t = segment(in, header, params, &single);
        return py::make_tuple(out, t, single);
      },
      py::arg("image"), py::arg_v("params", PipelineParams{}, "PipelineParams()"),
      "Step 6: (binary, threshold, single_class); image: grey (h, w) uint8; params: the threshold\n"
      "method, level and free side (PipelineParams).");

  // ------------------------------------------------------------------ cameras
  py::class_<CameraModel, std::shared_ptr<CameraModel>>(m, "CameraModel",
                                                        "Image <-> floor; robot frame x right, y forward, z up [m]")
      .def_property_readonly("width", &CameraModel::width)
      .def_property_readonly("height", &CameraModel::height)
      .def(
          "image_to_floor",
          [](const CameraModel& c, double u, double v) {
            Eigen::Vector2d f;
            const bool ok = c.image_to_floor({u, v}, f);
            return optional_point(ok, f);
          },
          py::arg("u"), py::arg("v"), "Floor point (x, y) [m] seen at pixel (u, v), or None")
      .def(
          "floor_to_image",
          [](const CameraModel& c, double x, double y) {
            Eigen::Vector2d p;
            const bool ok = c.floor_to_image({x, y}, p);
            return optional_point(ok, p);
          },
          py::arg("x"), py::arg("y"), "Pixel (u, v) of the floor point (x right, y forward) [m], or None")
      .def(
          "image_to_floor_many",
          [](const CameraModel& c, const Eigen::Ref<const Eigen::MatrixXd>& px) { return map_points(px, true, c); },
          py::arg("pixels"), "N x 2 pixels -> N x 2 floor points (NaN where not on the floor)")
      .def(
          "floor_to_image_many",
          [](const CameraModel& c, const Eigen::Ref<const Eigen::MatrixXd>& f) { return map_points(f, false, c); },
          py::arg("points"), "N x 2 floor points -> N x 2 pixels (NaN where not visible)")
      .def(
          "project",
          [](const CameraModel& c, const Eigen::Vector3d& p) -> py::object {
            Eigen::Vector3d out;
            if (!c.project(p, out)) return py::none();
            return py::make_tuple(out.x(), out.y());
          },
          py::arg("point"), "Pixel (u, v) of a 3-D point of the robot frame, or None")
      .def(
          "ray",
          [](const CameraModel& c, double u, double v) {
            return Eigen::Vector3d(c.ray({u, v}));
          },
          py::arg("u"), py::arg("v"), "Unit viewing ray of the pixel (u, v) (robot frame)")
      .def_property_readonly("centre", [](const CameraModel& c) { return Eigen::Vector3d(c.centre()); })
      .def("to_json", &CameraModel::to_json, py::arg("indent") = 2,
           "The camera file's text; indent: spaces (-1: one line).")
      .def(
          "save", [](const CameraModel& c, const std::string& path) { save_camera(c, path); }, py::arg("path"),
          "Writes the camera file to `path`.")
      .def("__repr__", &CameraModel::describe);

  ParamsBinder<FloorAngleParams>(m, "FloorAngleParams", "The paper's camera measurements (eq. 20)")
      .field("height", &FloorAngleParams::height, "h [m]")
      .field("blind_distance", &FloorAngleParams::blind_distance, "y_b [m]")
      .field("view_depth", &FloorAngleParams::view_depth, "y_l [m]")
      .field("lateral_reach", &FloorAngleParams::lateral_reach, "x_l [m]")
      .field("width", &FloorAngleParams::width, "S_x [px]")
      .field("height_px", &FloorAngleParams::height_px, "S_y [px]")
      .done();
  py::class_<FloorAngleCamera, CameraModel, std::shared_ptr<FloorAngleCamera>>(
      m, "FloorAngleCamera", "The camera of eq. 20-22 (equal angle per pixel)")
      .def(py::init<FloorAngleParams>(), py::arg_v("params", FloorAngleParams{}, "FloorAngleParams()"),
           "params: the camera's height, blind distance, view depth, lateral reach and size (eq. 20).")
      .def_property_readonly("params", &FloorAngleCamera::params, py::return_value_policy::copy)
      .def_property_readonly("alpha", &FloorAngleCamera::alpha)
      .def_property_readonly("beta", &FloorAngleCamera::beta)
      .def_property_readonly("gamma", &FloorAngleCamera::gamma);

  ParamsBinder<PinholeParams>(m, "PinholeParams", "Pinhole intrinsics (OpenCV), distortion and mounting")
      .field("width", &PinholeParams::width)
      .field("height", &PinholeParams::height)
      .field("fx", &PinholeParams::fx)
      .field("fy", &PinholeParams::fy)
      .field("cx", &PinholeParams::cx)
      .field("cy", &PinholeParams::cy)
      .field("k1", &PinholeParams::k1)
      .field("k2", &PinholeParams::k2)
      .field("p1", &PinholeParams::p1)
      .field("p2", &PinholeParams::p2)
      .field("k3", &PinholeParams::k3)
      .field("position", &PinholeParams::position, "camera centre in the robot frame [m]")
      .field("tilt", &PinholeParams::tilt, "downward pitch [rad]")
      .done()
      .def_static("from_fov", &PinholeParams::from_fov, py::kw_only(), py::arg("width"), py::arg("height"),
                  py::arg("horizontal_fov"), py::arg("camera_height"), py::arg("tilt"),
                  "Square pixels, centred principal point, from the horizontal field of view.\n\n"
                  "Args:\n"
                  "    width: the image width [px].\n"
                  "    height: the image height [px].\n"
                  "    horizontal_fov: the horizontal field of view [rad].\n"
                  "    camera_height: the camera centre's height above the floor [m].\n"
                  "    tilt: the downward pitch [rad].");
  py::class_<PinholeCamera, CameraModel, std::shared_ptr<PinholeCamera>>(m, "PinholeCamera",
                                                                         "Pinhole camera (OpenCV's conventions)")
      .def(py::init<PinholeParams>(), py::arg_v("params", PinholeParams{}, "PinholeParams()"),
           "params: intrinsics, distortion and mounting (PinholeParams).")
      .def_property_readonly("params", &PinholeCamera::params, py::return_value_policy::copy);
  m.def("camera_from_json", &camera_from_json, py::arg("text"), py::arg("source") = "",
        "A camera from a camera file's text; `source` names it in errors.");
  m.def("load_camera", &load_camera, py::arg("path"), "Reads the camera file at `path`.");
  m.def("save_camera", &save_camera, py::arg("camera"), py::arg("path"), "Writes `camera` to the file `path`.");

  // ------------------------------------------------------------------ planner
  py::enum_<PlanStatus>(m, "PlanStatus")
      .value("ok", PlanStatus::ok)
      .value("no_path", PlanStatus::no_path)
      .value("bad_image", PlanStatus::bad_image)
      .value("bad_goal", PlanStatus::bad_goal)
      .value("failed", PlanStatus::failed, "an internal error; ImagePath.message says which");
  ParamsBinder<PlannerParams>(m, "PlannerParams", "Settings of the image-plane planner")
      .field("half_width", &PlannerParams::half_width, "[m]")
      .field("margin", &PlannerParams::margin, "[m]")
      .field("grid_columns", &PlannerParams::grid_columns)
      .field("max_heading", &PlannerParams::max_heading, "[rad]")
      .field("max_lateral_cells", &PlannerParams::max_lateral_cells)
      .field("preferred_clearance", &PlannerParams::preferred_clearance, "[m]")
      .field("clearance_weight", &PlannerParams::clearance_weight)
      .field("length_weight", &PlannerParams::length_weight)
      .field("min_length", &PlannerParams::min_length, "[m]")
      .field("smoothing", &PlannerParams::smoothing)
      .done();
  py::class_<ImagePath>(m, "ImagePath", "A planned path")
      .def_readonly("status", &ImagePath::status)
      .def_property_readonly("waypoints", [](const ImagePath& p) { return points(p.waypoints); })
      .def_property_readonly("pixels", [](const ImagePath& p) { return points(p.pixels); })
      .def_property_readonly("floor", [](const ImagePath& p) { return points(p.floor); })
      .def_readonly("length", &ImagePath::length)
      .def_readonly("cost", &ImagePath::cost)
      .def_readonly("message", &ImagePath::message, "what went wrong (bad_image, bad_goal, failed)")
      .def("__bool__", [](const ImagePath& p) { return p.status == PlanStatus::ok; })
      .def("__repr__", [](const ImagePath& p) {
        return repr_call("ImagePath", {{"status", to_string(p.status)},
                                       {"waypoints", std::to_string(p.waypoints.size())},
                                       {"length", pyrepr_double(p.length)}});
      });
  py::class_<ImagePlanner>(m, "ImagePlanner",
                           "Path planning in the binary image (sect. 4.2). plan() releases the GIL; a planner is\n"
                           "safe to share: concurrent calls take turns (its cell grids are reused), each getting the\n"
                           "path a private planner gives; clear_cells and free_cells show the last plan of any thread.")
      .def(py::init<std::shared_ptr<const CameraModel>, PlannerParams>(), py::arg("camera"),
           py::arg_v("params", PlannerParams{}, "PlannerParams()"),
           "camera: the model mapping the image to the floor; params: the planner's settings.")
      .def_property_readonly("params", &ImagePlanner::params, py::return_value_policy::copy)
      .def_property_readonly("cell_size", &ImagePlanner::cell_size)
      .def_property_readonly("grid_rows", &ImagePlanner::grid_rows)
      .def_property_readonly("grid_cols", &ImagePlanner::grid_cols)
      .def_property_readonly("offset", &ImagePlanner::offset)
      .def(
          "plan",
          [](ImagePlanner& p, const py::array& binary, const Eigen::Vector2d& goal) {
            const cv::Mat in = image_view(binary, "binary", false);
            ImagePath path;
            {
              py::gil_scoped_release release;
              p.plan(in, goal, path);
            }
            if (path.status == PlanStatus::bad_image) throw ConfigError("binary", path.message);
            if (path.status == PlanStatus::bad_goal) throw ConfigError("goal", path.message);
            if (path.status == PlanStatus::failed) throw ConfigError("binary", "the planner failed: " + path.message);
            return path;
          },
          py::arg("binary"), py::arg("goal"),
          "Plans in `binary` (the pipeline's (h, w) uint8 image, 255 free) toward goal = (x right,\n"
          "y forward) [m]; status no_path when blocked")
      .def_property_readonly("clear_cells", [](const ImagePlanner& p) { return to_array(p.clear_cells()); })
      .def_property_readonly("free_cells", [](const ImagePlanner& p) { return to_array(p.free_cells()); });
}

}  // namespace harmonav::python
