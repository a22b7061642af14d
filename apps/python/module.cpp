// The Python module `rgeso` (docs/python.md): one function per subcommand of the CLI,
// each taking a config (a dict, or the path of a JSON file) and returning what the
// command's report.json holds, as Python objects (json_to_python: numeric lists as
// numpy arrays). The runs are the library's (io/commands.h), the same the CLI calls;
// the GIL is released while they run and taken again for tune's progress callback.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <atomic>
#include <fstream>
#include <optional>
#include <sstream>

#include "algebra/errors.h"
#include "io/commands.h"
#include "io/dob_config.h"
#include "io/fields_json.h"
#include "io/implementation_config.h"
#include "io/json_reader.h"
#include "io/report.h"
#include "io/robust_config.h"
#include "io/command_setup.h"
#include "json_to_python.h"

namespace py = pybind11;
using namespace rgeso;

namespace {

// The Python exception classes (module attributes; alive as long as the module).
py::handle g_config_error;
py::handle g_numerical_error;

// A config as the library reads it: its text and the label of its report header
// (the path as given, or "<dict>").
struct ConfigText {
  std::string text;
  std::string path;
};

ConfigText config_text(const py::object& config) {
  if (py::isinstance<py::dict>(config))
    return {py::module_::import("json").attr("dumps")(config, py::arg("allow_nan") = false).cast<std::string>(),
            "<dict>"};
  const std::string path = py::module_::import("os").attr("fspath")(config).cast<std::string>();
  std::ifstream f(path, std::ios::binary);
  if (!f) throw io::ConfigError("", "cannot read config file '" + path + "'");
  std::ostringstream text;
  text << f.rdbuf();
  return {text.str(), path};
}

// The report with the arrays beside it (CommandOutput::data: responses, series).
py::object result_of(const io::CommandOutput& out) {
  py::dict d = rgeso::python::json_to_python(out.report);
  for (const auto& [key, value] : out.data.items()) d[py::str(key)] = rgeso::python::json_to_python(value);
  return std::move(d);
}

// Runs f without the GIL and converts its output with it.
template <class F>
py::object run_released(F f) {
  std::optional<io::CommandOutput> out;
  {
    py::gil_scoped_release nogil;
    out = f();
  }
  return result_of(*out);
}

py::object py_margins(const py::object& config) {
  const ConfigText c = config_text(config);
  return run_released([&] { return io::margins_output(io::parse_config(c.text), c.path); });
}

// tune's Python callback: called with the progress as a dict; False or an exception
// (KeyboardInterrupt from a signal included) asks the tuner to stop. The exception is
// raised again when the run has ended.
struct PythonProgress {
  py::object callback;
  std::atomic<bool> stop{false};
  std::optional<py::error_already_set> error;

  void operator()(const tuning::Progress& p) {
    py::gil_scoped_acquire gil;
    if (stop) return;
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (!callback.is_none()) {
        py::dict d;
        d["evaluations"] = p.evaluations;
        d["budget"] = p.budget;
        d["best_omega_o"] = p.best_omega_o;
        d["best_violation_db"] = p.best_violation_db;
        const py::object r = callback(d);
        if (py::isinstance<py::bool_>(r) && !r.cast<bool>()) stop = true;
      }
    } catch (py::error_already_set& e) {
      stop = true;
      error = std::move(e);
    }
  }
};

py::object py_tune(const py::object& config, const py::object& progress, const py::object& fs) {
  const ConfigText c = config_text(config);
  std::string fs_text;
  if (py::isinstance<py::str>(fs)) fs_text = fs.cast<std::string>();
  else if (!fs.is_none()) fs_text = format_value(fs.cast<double>());
  PythonProgress p;
  p.callback = progress;
  io::TuneHooks hooks;
  hooks.progress = [&p](const tuning::Progress& x) { p(x); };
  hooks.stop = [&p] { return p.stop.load(); };
  py::object r = run_released([&] { return io::tune_output(io::parse_config(c.text), c.path, fs_text, hooks); });
  if (p.error) {
    p.error->restore();  // the callback's exception, raised again
    throw py::error_already_set();
  }
  return r;
}

py::object py_compare(const py::object& config, const py::object& methods) {
  const ConfigText c = config_text(config);
  std::optional<std::string> list;
  if (!methods.is_none()) list = methods.cast<std::string>();
  return run_released([&] { return io::compare_output(io::parse_config(c.text), c.path, list); });
}

py::object py_robust_check(const py::object& config) {
  const ConfigText c = config_text(config);
  return run_released([&] {
    const io::Config cfg = io::parse_config(c.text);
    return io::robust_check_output(cfg, c.path, cfg.robust);
  });
}

py::object py_export(const py::object& config) {
  const ConfigText c = config_text(config);
  return run_released([&] {
    const io::Config cfg = io::parse_config(c.text);
    implementation::ImplementationOptions opt = cfg.implementation;
    opt.validate();
    return io::export_output(cfg, c.path, opt);
  });
}

py::object py_simulate(const py::object& config) {
  const ConfigText c = config_text(config);
  return run_released([&] { return io::simulate_output(io::parse_config(c.text), c.path, std::nullopt); });
}

py::object py_bsf(const py::object& config) {
  const ConfigText c = config_text(config);
  return run_released([&] { return io::bsf_output(io::parse_bsf_config(c.text), c.path); });
}

py::object py_dob(const py::object& config) {
  const ConfigText c = config_text(config);
  return run_released([&] { return io::dob_output(io::parse_dob_config(c.text), c.path); });
}

py::object py_table_point(const py::object& config, long long index) {
  const ConfigText c = config_text(config);
  io::json report;
  {
    py::gil_scoped_release nogil;
    const io::Config base = io::parse_config(c.text);  // the base config itself must be valid
    const io::TablePlan& plan = base.table_plan();
    if (index < 0 || static_cast<std::size_t>(index) >= plan.grid.size())
      throw py::index_error("table point " + std::to_string(index) + " is outside the table's " +
                            std::to_string(plan.grid.size()) + " points");
    const std::vector<io::PointConfig> configs = io::check_points(plan);
    report = io::table_point_output(plan, configs, static_cast<std::size_t>(index), c.path, false);
  }
  return rgeso::python::json_to_python(report);
}

py::object py_schema() { return rgeso::python::json_to_python(io::every_config_schema()); }

// Raises exc_type(message) with the attributes given.
void raise_with(py::handle exc_type, const std::string& message, const py::dict& attributes) {
  py::object e = exc_type(message);
  for (const auto& [k, v] : attributes) e.attr(k) = v;
  PyErr_SetObject(exc_type.ptr(), e.ptr());
}

void raise_config_error(const std::string& pointer, const std::string& rule) {
  py::dict a;
  a["pointer"] = pointer;
  a["rule"] = rule;
  raise_with(g_config_error, "config error at " + io::display_pointer(pointer) + ": " + rule, a);
}

// By value: the signature py::register_exception_translator takes.
void translate(std::exception_ptr p) {  // NOLINT(performance-unnecessary-value-param)
  try {
    if (p) std::rethrow_exception(p);
  } catch (const io::ConfigError& e) {
    raise_config_error(e.pointer(), e.rule());
  } catch (const InvalidArgument& e) {
    raise_config_error(io::field_location(e.field()), e.rule());
  } catch (const NumericalError& e) {
    PyErr_SetString(g_numerical_error.ptr(), (std::string("numerical failure: ") + e.what()).c_str());
  }
}

py::handle new_exception(py::module_& m, const char* name, PyObject* base, const char* doc) {
  PyObject* t = PyErr_NewExceptionWithDoc((std::string("rgeso.") + name).c_str(), doc, base, nullptr);
  if (!t) throw py::error_already_set();
  m.add_object(name, py::handle(t));
  return py::handle(t);
}

}  // namespace

PYBIND11_MODULE(rgeso, m) {
  m.doc() = "rgeso-tune as a Python module: one function per subcommand (docs/python.md)";
  m.attr("__version__") = io::tool_json().value("version", std::string());
  g_config_error = new_exception(m, "ConfigError", PyExc_ValueError,
                                 "Bad input: .pointer is the JSON pointer of the key, .rule what it must satisfy.");
  g_numerical_error = new_exception(m, "NumericalError", PyExc_RuntimeError, "A numerical failure (CLI exit 3).");
  py::register_exception_translator(&translate);
  const char* cfg = "config: a dict, or the path (str or os.PathLike) of a JSON config file";
  m.def("margins", &py_margins, py::arg("config"),
        (std::string("The report of `rgeso-tune margins` plus `responses`. ") + cfg).c_str());
  m.def("tune", &py_tune, py::arg("config"), py::arg("progress") = py::none(), py::arg("fs") = py::none(),
        "The report of `rgeso-tune tune` plus `responses`. progress(dict) is called during the search; "
        "returning False or raising stops it (status budget_ended; a raised exception is raised again). "
        "fs: the --fs flag (Hz, or 'auto').");
  m.def("compare", &py_compare, py::arg("config"), py::arg("methods") = py::none(),
        "The report of `rgeso-tune compare`; methods: the --methods list ('rgeso,geso,bsf,dob'), or None for "
        "GESO_1..4 against the RGESO.");
  m.def("robust_check", &py_robust_check, py::arg("config"), "The report of `rgeso-tune robust-check`.");
  m.def("export", &py_export, py::arg("config"), "The report of `rgeso-tune export`.");
  m.def("simulate", &py_simulate, py::arg("config"), "The report of `rgeso-tune simulate` plus `series`.");
  m.def("bsf", &py_bsf, py::arg("config"), "The report of `rgeso-tune bsf`.");
  m.def("dob", &py_dob, py::arg("config"), "The report of `rgeso-tune dob`.");
  m.def("table_point", &py_table_point, py::arg("config"), py::arg("index"),
        "The report of point `index` of the config's table (DIR/points/<index>.json of `rgeso-tune table`).");
  m.def("schema", &py_schema, "The JSON Schema of the configs (`rgeso-tune schema`).");
}
