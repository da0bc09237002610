// The Python side of a sweep dataset (docs/dataset.md): python/raceway_dataset.py (load(),
// --summary, --csv) and python/raceway_sweep_plot.py (a figure per output and numeric swept
// parameter, PNG of the requested size + SVG, index.html), run with /usr/bin/python3 on a small
// synthetic dataset written here with the HDF5 C API in the layout of
// include/raceway/sweep/dataset_file.hpp: a 4 speeds × 3 Z grid (Z zipped on both bearings),
// a non-numeric parameter (TOML text), a label, two outputs, one failed case, one signal.
// Skipped when the interpreter lacks h5py (or matplotlib, for the plots).
#include <fmt/core.h>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../support/png_header.hpp"
#include "support/constants.hpp"
#include "support/scratch_directory.hpp"
#include "support/shell_command.hpp"
#include "support/test_paths.hpp"

namespace raceway::test {
namespace {

namespace fs = std::filesystem;

constexpr const char* kPython = "/usr/bin/python3";

bool python_imports(const std::string& modules) {
  const std::string command =
      std::string(kPython) + " -c " + quoted("import " + modules) + " >/dev/null 2>&1";
  return std::system(command.c_str()) == 0;
}

#define SKIP_WITHOUT(modules, package)                                                            \
  if (!python_imports(modules)) {                                                                 \
    GTEST_SKIP() << kPython << " cannot import " << (modules) << " (Debian " << (package) << ")"; \
  }

using ProcessResult = CommandResult;

// `/usr/bin/python3 ARGS` (ARGS shell-quoted) from the source directory.
ProcessResult python(const std::string& args, const std::string& /*err_path*/) {
  return run_shell("cd " + quoted(RACEWAY_SOURCE_DIR) + " && " + kPython + " " + args);
}

// ---- a synthetic dataset, HDF5 C API -------------------------------------------------------

hid_t utf8_string_type() {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5T_CSET_UTF8);
  return type;
}

void text_attribute(hid_t object, const char* name, const std::string& value) {
  const hid_t type = utf8_string_type();
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  const char* data = value.c_str();
  H5Awrite(a, type, &data);
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
}

void number_attribute(hid_t object, const char* name, double value) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t a = H5Acreate2(object, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_DOUBLE, &value);
  H5Aclose(a);
  H5Sclose(space);
}

hid_t numbers(hid_t parent, const std::string& name, const std::vector<double>& values,
              const std::string& unit) {
  const hsize_t dims[1] = {values.size()};
  const hid_t space = H5Screate_simple(1, dims, nullptr);
  const hid_t d = H5Dcreate2(parent, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT,
                             H5P_DEFAULT);
  H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  text_attribute(d, "unit", unit);
  H5Sclose(space);
  return d;  // caller closes (and may add attributes)
}

void texts(hid_t parent, const std::string& name, const std::vector<std::string>& values) {
  const hsize_t dims[1] = {values.size()};
  const hid_t type = utf8_string_type();
  const hid_t space = H5Screate_simple(1, dims, nullptr);
  const hid_t d =
      H5Dcreate2(parent, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  std::vector<const char*> data;
  for (const auto& v : values) data.push_back(v.c_str());
  H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
  H5Dclose(d);
  H5Sclose(space);
  H5Tclose(type);
}

constexpr std::size_t kSpeeds = 4, kZ = 3, kCases = kSpeeds * kZ, kSamples = 256;
constexpr std::size_t kFailed = 5;
using ::raceway::test::constants::kPi;

double speed_of(std::size_t i) {
  return 1000.0 + 1000.0 * double(i % kSpeeds);  // rpm, as a sweep file writes it
}
double z_of(std::size_t i) {
  return std::vector<double>{5.0, 8.0, 12.0}[i / kSpeeds];
}
double p2p_of(std::size_t i) {
  return i == kFailed ? std::numeric_limits<double>::quiet_NaN() : 1e-6 * speed_of(i) * z_of(i);
}

void write_synthetic_dataset(const std::string& path) {
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  text_attribute(file, "program_version", "raceway 0.1.0");
  text_attribute(file, "sweep_path", "synthetic_sweep.toml");
  text_attribute(file, "sweep_text", "[sweep]\nbase = \"thesis_5dof.toml\"\n");
  text_attribute(file, "base_case_text", "[simulation]\nduration = \"0.2 s\"\n");
  text_attribute(file, "combination", "grid");
  text_attribute(file, "status", "complete, 1 of 12 cases failed");
  number_attribute(file, "case_count", double(kCases));
  number_attribute(file, "cases_done", double(kCases));
  number_attribute(file, "cases_failed", 1.0);
  number_attribute(file, "complete", 1.0);

  std::vector<double> speed(kCases), z(kCases), p2p(kCases), rms(kCases), wall(kCases, 0.25);
  std::vector<std::string> label(kCases), defect(kCases), message(kCases), case_text(kCases);
  std::vector<std::int8_t> status(kCases, 1);
  for (std::size_t i = 0; i < kCases; ++i) {
    speed[i] = speed_of(i);
    z[i] = z_of(i);
    p2p[i] = p2p_of(i);
    rms[i] = i == kFailed ? std::numeric_limits<double>::quiet_NaN() : 0.3 * p2p[i];
    // fmt rather than std::string's operator+ or assignment from a literal: GCC 12's -Wrestrict
    // misfires on those once inlined (here, or with other tests in a unity batch).
    label[i] = fmt::format("Z{}", int(z[i]));
    defect[i] = "[ { type = 'pit', surface = 'outer_race', width = '1 mm' } ]";
    case_text[i] = "# case " + std::to_string(i) + "\n";
  }
  status[kFailed] = 2;
  message[kFailed] = "the solver diverged at t = 0.1 s";

  const hid_t parameters = H5Gcreate2(file, "parameters", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dclose(numbers(parameters, "body[0].speed.speed", speed, "rpm"));
  H5Dclose(numbers(parameters, "connector[0].bearing.elements", z, ""));
  H5Dclose(numbers(parameters, "connector[1].bearing.elements", z, ""));
  texts(parameters, "connector[0].defect", defect);
  H5Gclose(parameters);

  const hid_t labels = H5Gcreate2(file, "labels", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  texts(labels, "balls", label);
  H5Gclose(labels);

  const hid_t outputs = H5Gcreate2(file, "outputs", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  hid_t d = numbers(outputs, "x_p2p", p2p, "m");
  text_attribute(d, "description", "peak-to-peak (max - min) of shaft.x");
  H5Dclose(d);
  d = numbers(outputs, "y_rms", rms, "m");
  text_attribute(d, "description", "RMS about the mean of shaft.y");
  H5Dclose(d);
  H5Gclose(outputs);

  const hid_t cases = H5Gcreate2(file, "cases", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  {
    const hsize_t dims[1] = {kCases};
    const hid_t space = H5Screate_simple(1, dims, nullptr);
    const hid_t s =
        H5Dcreate2(cases, "status", H5T_STD_I8LE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(s, H5T_NATIVE_INT8, H5S_ALL, H5S_ALL, H5P_DEFAULT, status.data());
    H5Dclose(s);
    H5Sclose(space);
  }
  texts(cases, "message", message);
  H5Dclose(numbers(cases, "wall_seconds", wall, "s"));
  texts(cases, "case_text", case_text);
  H5Gclose(cases);

  const hid_t signals = H5Gcreate2(file, "signals", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  {
    std::vector<double> rows(kCases * kSamples);
    for (std::size_t i = 0; i < kCases; ++i) {
      for (std::size_t k = 0; k < kSamples; ++k) {
        rows[i * kSamples + k] =
            i == kFailed ? std::numeric_limits<double>::quiet_NaN()
                         : std::sin(2.0 * kPi * 50.0 * double(k) / 1000.0) * double(i + 1);
      }
    }
    const hsize_t dims[2] = {kCases, kSamples};
    const hid_t space = H5Screate_simple(2, dims, nullptr);
    const hid_t s = H5Dcreate2(signals, "housing.acceleration.x", H5T_IEEE_F64LE, space,
                               H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(s, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, rows.data());
    text_attribute(s, "unit", "m/s^2");
    number_attribute(s, "sample_rate", 1000.0);
    H5Dclose(s);
    H5Sclose(space);
  }
  H5Gclose(signals);
  H5Fclose(file);
}

std::string module(const std::string& name) {
  return quoted(std::string(RACEWAY_SOURCE_DIR) + "/python/" + name);
}

// load() gives every column as a numpy array of the right shape, values, units and attrs.
TEST(DatasetPython, LoadReturnsEveryColumn) {
  SKIP_WITHOUT("h5py, numpy", "python3-h5py");
  ScratchDirectory dir;
  const std::string path = dir.file("synthetic.h5");
  write_synthetic_dataset(path);
  const std::string script = dir.file("check.py");
  std::ofstream(script) << R"(import json, math, sys
sys.path.insert(0, "python")
import raceway_dataset
d = raceway_dataset.load(sys.argv[1])
p2p = d["outputs"]["x_p2p"]
print(json.dumps({
    "keys": sorted(d),
    "parameters": sorted(d["parameters"]),
    "speed": d["parameters"]["body[0].speed.speed"].tolist(),
    "speed_dtype": str(d["parameters"]["body[0].speed.speed"].dtype),
    "defect0": d["parameters"]["connector[0].defect"][0],
    "labels": list(d["labels"]["balls"]),
    "p2p": [None if math.isnan(v) else v for v in p2p.tolist()],
    "status": d["status"].tolist(),
    "message": d["message"][5],
    "signal_shape": list(d["signals"]["housing.acceleration.x"].shape),
    "signal_1_3": float(d["signals"]["housing.acceleration.x"][1, 3]),
    "sample_rate": d["sample_rates"]["housing.acceleration.x"],
    "units": d["units"],
    "case_count": raceway_dataset.case_count(d),
    "combination": d["attrs"]["combination"],
    "complete": d["attrs"]["complete"],
}))
)";
  const ProcessResult r = python(quoted(script) + " " + quoted(path), dir.file("err"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("parameters").size(), 4u);
  EXPECT_EQ(j.at("speed_dtype"), "float64");
  ASSERT_EQ(j.at("speed").size(), kCases);
  for (std::size_t i = 0; i < kCases; ++i) {
    EXPECT_EQ(j.at("speed")[i].get<double>(), speed_of(i));  // exact: float64 round trip
    EXPECT_EQ(j.at("labels")[i], fmt::format("Z{}", int(z_of(i))));
    EXPECT_EQ(j.at("status")[i], i == kFailed ? 2 : 1);
    if (i == kFailed) {
      EXPECT_TRUE(j.at("p2p")[i].is_null());  // NaN
    } else {
      EXPECT_EQ(j.at("p2p")[i].get<double>(), p2p_of(i));
    }
  }
  EXPECT_EQ(j.at("defect0"), "[ { type = 'pit', surface = 'outer_race', width = '1 mm' } ]");
  EXPECT_EQ(j.at("message"), "the solver diverged at t = 0.1 s");
  EXPECT_EQ(j.at("signal_shape"), nlohmann::json::array({kCases, kSamples}));
  EXPECT_NEAR(j.at("signal_1_3").get<double>(), 2.0 * std::sin(2.0 * kPi * 0.15), 1e-15);
  EXPECT_EQ(j.at("sample_rate"), 1000.0);
  EXPECT_EQ(j.at("units").at("parameters/body[0].speed.speed"), "rpm");
  EXPECT_EQ(j.at("units").at("outputs/x_p2p"), "m");
  EXPECT_EQ(j.at("units").at("signals/housing.acceleration.x"), "m/s^2");
  EXPECT_EQ(j.at("case_count"), kCases);
  EXPECT_EQ(j.at("combination"), "grid");
  EXPECT_EQ(j.at("complete"), 1.0);
}

TEST(DatasetPython, SummaryAndCsv) {
  SKIP_WITHOUT("h5py, numpy", "python3-h5py");
  ScratchDirectory dir;
  const std::string path = dir.file("synthetic.h5");
  write_synthetic_dataset(path);
  const ProcessResult r =
      python(module("raceway_dataset.py") + " " + quoted(path) + " --summary", dir.file("err"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* expected :
       {"cases: 12 (grid), ok 11, failed 1, not run 0; complete", "body[0].speed.speed: 4 values",
        "1000, 2000, 3000, 4000 rpm", "connector[0].defect: 1 distinct",
        "balls: Z12 x4, Z5 x4, Z8 x4", "x_p2p: 11/12 finite", "[m]",
        "housing.acceleration.x: 12 x 256, 1000 Hz [m/s^2]",
        "case 5: the solver diverged at t = 0.1 s"}) {
    EXPECT_NE(r.out.find(expected), std::string::npos) << expected << "\n" << r.out;
  }
  const std::string csv = dir.file("cases.csv");
  const ProcessResult c = python(
      module("raceway_dataset.py") + " " + quoted(path) + " --csv " + quoted(csv), dir.file("err"));
  ASSERT_EQ(c.exit_code, 0) << c.err;
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("case,status,body[0].speed.speed [rpm],", 0), 0u) << header;
  EXPECT_NE(header.find("x_p2p [m]"), std::string::npos) << header;
  std::size_t rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, kCases);

  const ProcessResult missing =
      python(module("raceway_dataset.py") + " " + quoted(dir.file("none.h5")) + " --summary",
             dir.file("err"));
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("cannot read"), std::string::npos) << missing.err;
}

// A dataset written before the fault-family vocabulary (label `ball`): load() reads a label
// column of fault families with today's spelling and says so; other label columns keep theirs.
TEST(DatasetPython, OldFaultLabelsReadWithTheNewSpelling) {
  SKIP_WITHOUT("h5py, numpy", "python3-h5py");
  ScratchDirectory dir;
  const std::string path = dir.file("old_labels.h5");
  {
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    number_attribute(file, "case_count", 4.0);
    const hid_t labels = H5Gcreate2(file, "labels", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    texts(labels, "fault", {"healthy", "inner", "outer", "ball"});
    texts(labels, "part", {"ball", "ball", "race", "cage"});
    H5Gclose(labels);
    H5Fclose(file);
  }
  const std::string script = dir.file("check.py");
  std::ofstream(script) << R"(import json, sys
sys.path.insert(0, "python")
import raceway_dataset
d = raceway_dataset.load(sys.argv[1])
print(json.dumps({"fault": list(d["labels"]["fault"]), "part": list(d["labels"]["part"]),
                  "renames": d["label_renames"]}))
)";
  const ProcessResult r = python(quoted(script) + " " + quoted(path), dir.file("err"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("fault"), nlohmann::json::array({"healthy", "inner", "outer", "element"}));
  EXPECT_EQ(j.at("part"), nlohmann::json::array({"ball", "ball", "race", "cage"}));
  EXPECT_EQ(j.at("renames"), nlohmann::json::parse(R"({"fault": {"ball": "element"}})"));
  const ProcessResult summary =
      python(module("raceway_dataset.py") + " " + quoted(path) + " --summary", dir.file("err"));
  ASSERT_EQ(summary.exit_code, 0) << summary.err;
  EXPECT_NE(summary.out.find("element x1, healthy x1, inner x1, outer x1 (read from the old "
                             "spelling ball -> element)"),
            std::string::npos)
      << summary.out;
}

// Each output against each numeric parameter; connector[1].bearing.elements always equals
// connector[0]'s (zipped), so it gets no figure of its own; the TOML-text parameter none.
TEST(SweepPlot, FigurePerOutputAndNumericParameter) {
  SKIP_WITHOUT("h5py, numpy, matplotlib", "python3-h5py, python3-matplotlib");
  ScratchDirectory dir;
  const std::string path = dir.file("synthetic.h5");
  write_synthetic_dataset(path);
  const std::string out = dir.file("plots");
  const ProcessResult r = python(module("raceway_sweep_plot.py") + " " + quoted(path) + " -o " +
                                     quoted(out) + " --width 800 --height 500 --dpi 100",
                                 dir.file("err"));
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("4 figure(s)"), std::string::npos) << r.out;
  const std::string index = read_text_file(out + "/index.html");
  EXPECT_NE(index.find("</html>"), std::string::npos);
  EXPECT_NE(index.find("cases: 12 (grid)"), std::string::npos);
  for (const char* id :
       {"x_p2p_vs_body_0_.speed.speed", "x_p2p_vs_connector_0_.bearing.elements",
        "y_rms_vs_body_0_.speed.speed", "y_rms_vs_connector_0_.bearing.elements"}) {
    SCOPED_TRACE(id);
    const std::string png = out + "/" + id + ".png";
    ASSERT_TRUE(fs::is_regular_file(png));
    ASSERT_TRUE(fs::is_regular_file(out + "/" + id + ".svg"));
    EXPECT_NE(index.find(std::string(id) + ".png"), std::string::npos);
    const PngInfo info = read_png_header(png);
    EXPECT_TRUE(info.valid);
    EXPECT_EQ(info.width, 800u);
    EXPECT_EQ(info.height, 500u);
    EXPECT_GT(fs::file_size(png), 8000u);  // a drawn plot, not an empty canvas
  }
  EXPECT_FALSE(fs::exists(out + "/x_p2p_vs_connector_1_.bearing.elements.png"));
  // The speed figure: one curve per Z, named by the label, rpm on the axis (no "krpm").
  const std::string svg = read_text_file(out + "/x_p2p_vs_body_0_.speed.speed.svg");
  for (const char* text : {"balls = Z5", "balls = Z12", "[rpm]"}) {
    EXPECT_NE(svg.find(text), std::string::npos) << text;
  }
  EXPECT_EQ(svg.find("krpm"), std::string::npos);
}

TEST(SweepPlot, UnreadableDatasetExitsWithTwo) {
  SKIP_WITHOUT("h5py, numpy, matplotlib", "python3-h5py, python3-matplotlib");
  ScratchDirectory dir;
  std::ofstream(dir.file("bad.h5")) << "not hdf5";
  const ProcessResult r =
      python(module("raceway_sweep_plot.py") + " " + quoted(dir.file("bad.h5")) + " -o " +
                 quoted(dir.file("plots")),
             dir.file("err"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("cannot read"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.file("plots")));
}

}  // namespace
}  // namespace raceway::test
