// Bindings of harmonav::mcap and the run log of harmonav::nav (docs/mcap.md).
#include <pybind11/typing.h>

#include "common.hpp"
#include "harmonav/mcap/writer.hpp"
#include "harmonav/nav/mcap_log.hpp"
#include "params.hpp"

namespace harmonav::python {

void bind_mcap(py::module_& m) {
  using mcap::Writer;
  using mcap::WriterParams;
  ParamsBinder<WriterParams>(m, "WriterParams", "Options of an MCAP writer")
      .field("profile", &WriterParams::profile, "Header.profile ('ros2': CDR messages with ros2msg schemas)")
      .field("chunk_size", &WriterParams::chunk_size, "a chunk is written when its records reach this size [bytes]")
      .field("flush_interval", &WriterParams::flush_interval,
             "... or when it spans this much log time [s] (0: size only)")
      .done();

  py::class_<Writer>(m, "Writer",
                     "Writes an MCAP file: schemas, channels and chunked, indexed messages; the summary and\n"
                     "footer on close(). A context manager. Not thread-safe: one writer per thread.")
      .def(py::init<const std::string&, WriterParams>(), py::arg("path"),
           py::arg_v("params", WriterParams{}, "WriterParams()"))
      .def("add_schema", &Writer::add_schema, py::kw_only(), py::arg("name"), py::arg("encoding"), py::arg("data"),
           "a schema (name e.g. 'sensor_msgs/msg/Image', encoding 'ros2msg', its text); returns its id")
      .def("add_channel", &Writer::add_channel, py::kw_only(), py::arg("topic"), py::arg("schema_id"),
           py::arg("message_encoding"), py::arg("metadata") = std::map<std::string, std::string>{},
           "a channel on topic with a schema id and message encoding ('cdr'); returns its id")
      .def(
          "write",
          [](Writer& w, std::uint16_t channel, std::uint64_t log_time, const py::bytes& data,
             std::optional<std::uint64_t> publish_time) {
            const std::string_view view = data;
            w.write(channel, log_time, std::vector<std::uint8_t>(view.begin(), view.end()),
                    publish_time ? *publish_time : UINT64_MAX);
          },
          py::arg("channel_id"), py::arg("log_time"), py::arg("data"), py::kw_only(),
          py::arg("publish_time") = py::none(), "a message; times in nanoseconds")
      .def("flush", &Writer::flush, "writes the open chunk out")
      .def("close", &Writer::close, "finishes the file (summary, footer); idempotent")
      .def_property_readonly("message_count", &Writer::message_count)
      .def_property_readonly("path", &Writer::path)
      .def_property_readonly("is_open", &Writer::is_open)
      .def(
          "__enter__", [](Writer& w) -> Writer& { return w; }, py::return_value_policy::reference)
      .def("__exit__", [](Writer& w, const py::args&) { w.close(); })
      .def("__repr__", [](const Writer& w) {
        return repr_call("Writer", {{"path", py::repr(py::str(w.path())).cast<std::string>()},
                                    {"messages", std::to_string(w.message_count())},
                                    {"open", w.is_open() ? "True" : "False"}});
      });

  m.def(
      "write_run",
      [](const nav::NavResult& result, const std::string& path, bool simulated) {
        py::gil_scoped_release release;
        return nav::write_mcap(result, path, simulated);
      },
      py::arg("result"), py::arg("path"), py::kw_only(), py::arg("simulated") = true,
      "Writes a navigation run as MCAP with ROS 2 messages (docs/mcap.md): /camera/image and\n"
      "/camera/binary (sensor_msgs/Image, the looks that kept their frames), /path/planned and\n"
      "/path/tracked (nav_msgs/Path), /pose and, when simulated, /pose/true\n"
      "(geometry_msgs/PoseStamped), /wheels/command (std_msgs/Float64MultiArray, m/s) and\n"
      "/wheels/encoders (std_msgs/Int32MultiArray, cumulative pulses). Returns the message count.");
}

}  // namespace harmonav::python
