// `raceway report` and `raceway run --report`: a short run of the shipped thesis example and a
// `raceway curve` CSV are reported; every figure must exist as PNG and SVG, be linked from
// index.html, and each PNG must be a real image of the requested size (IHDR read here). The
// errors users meet (missing file, not a results file, no matplotlib) exit with code 2, and a
// failed plot leaves no output directory. Tests that draw skip when the plotting interpreter
// cannot import matplotlib.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../support/png_header.hpp"
#include "app/cli_runner.hpp"
#include "support/scratch_directory.hpp"
#include "support/shell_command.hpp"
#include "support/test_paths.hpp"

namespace raceway::test {
namespace {

namespace fs = std::filesystem;

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The interpreter raceway uses (report_builder.cpp): $RACEWAY_PYTHON or /usr/bin/python3.
std::string interpreter() {
  const char* env = std::getenv("RACEWAY_PYTHON");
  return env != nullptr && *env != '\0' ? env : "/usr/bin/python3";
}

// Asked once per test process: importing matplotlib takes about half a second.
bool matplotlib_available() {
  static const bool available = [] {
    const std::string command =
        quoted(interpreter()) + " -c 'import matplotlib, numpy' >/dev/null 2>&1";
    return std::system(command.c_str()) == 0;
  }();
  return available;
}

#define SKIP_WITHOUT_MATPLOTLIB()                                      \
  if (!matplotlib_available()) {                                       \
    GTEST_SKIP() << interpreter()                                      \
                 << " cannot import matplotlib (Debian package "       \
                    "python3-matplotlib): raceway report cannot draw"; \
  }

// Every figure as PNG (valid, the given size, more than a few kB: a real plot, not an empty
// canvas) and SVG, each linked from index.html.
void expect_report(const std::string& dir, const std::vector<std::string>& figures,
                   std::uint32_t width, std::uint32_t height) {
  const std::string index = read_file(dir + "/index.html");
  ASSERT_FALSE(index.empty()) << dir << "/index.html";
  EXPECT_NE(index.find("</html>"), std::string::npos);
  for (const auto& id : figures) {
    SCOPED_TRACE(id);
    const std::string png = dir + "/" + id + ".png";
    const std::string svg = dir + "/" + id + ".svg";
    ASSERT_TRUE(fs::is_regular_file(png));
    ASSERT_TRUE(fs::is_regular_file(svg));
    const PngInfo info = read_png_header(png);
    EXPECT_TRUE(info.valid);
    EXPECT_EQ(info.width, width);
    EXPECT_EQ(info.height, height);
    EXPECT_GT(fs::file_size(png), 8000u);
    EXPECT_GT(fs::file_size(svg), 8000u);
    EXPECT_NE(read_file(svg).find("<svg"), std::string::npos);
    EXPECT_NE(index.find("src=\"" + id + ".png\""), std::string::npos);
    EXPECT_NE(index.find("href=\"" + id + ".svg\""), std::string::npos);
  }
}

// No hidden build directory (.NAME.tmp-XXXXXX) may be left next to the report.
void expect_no_leftovers(const std::string& parent) {
  for (const auto& entry : fs::directory_iterator(parent)) {
    const std::string name = entry.path().filename().string();
    EXPECT_EQ(name.find(".tmp-"), std::string::npos) << name;
    EXPECT_EQ(name.find(".old-"), std::string::npos) << name;
  }
}

const std::vector<std::string> kRunFigures = {"time",  "spectrum",      "envelope", "diagnosis",
                                              "orbit", "bearing_loads", "histogram"};

// 0.1 s of examples/thesis_2dof.toml (5000 rpm, 20 kHz): 2001 samples.
std::string run_thesis(const ScratchDirectory& scratch, const std::string& extra = "") {
  const std::string results = scratch.file("thesis.h5");
  const auto r = run_cli("run examples/thesis_2dof.toml --duration '0.1 s' --quiet -o " +
                         quoted(results) + " " + extra);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return results;
}

TEST(ReportCli, RunResultsGiveEveryFigureAtTheDefaultSize) {
  SKIP_WITHOUT_MATPLOTLIB();
  ScratchDirectory scratch;
  const std::string results = run_thesis(scratch);
  const std::string dir = scratch.file("report");
  const auto r = run_cli("report " + quoted(results) + " -o " + quoted(dir) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["figures"].get<std::vector<std::string>>(), kRunFigures);
  EXPECT_EQ(j["width"], 1000);
  EXPECT_EQ(j["height"], 600);
  expect_report(dir, kRunFigures, 1000, 600);
  expect_no_leftovers(scratch.file(""));

  // Metadata table, and the labels come from the bearing in the stored configuration.
  const std::string index = read_file(dir + "/index.html");
  for (const char* text :
       {"program version", "raceway 0.1.0", "config path", "examples/thesis_2dof.toml", "complete",
        "yes", "duration", "0.1 s", "sample rate", "20000 Hz", "thesis-like angular contact"}) {
    EXPECT_NE(index.find(text), std::string::npos) << text;
  }
  const auto data = nlohmann::json::parse(read_file(dir + "/report.json"));
  bool labelled = false;
  for (const auto& figure : data["figures"]) {
    if (figure["id"] != "spectrum") continue;
    EXPECT_EQ(figure["signal"], "shaft.acceleration.x");
    EXPECT_NEAR(figure["labels"]["shaft_hz"].get<double>(), 5000.0 / 60.0, 1e-6);
    for (const auto& p : figure["peaks"]) labelled = labelled || p["label"] != "";
  }
  EXPECT_TRUE(labelled) << "no spectral peak of the thesis run got a fault-family label";
}

// CSV results, per-element loads (a second panel), and a chosen size and resolution.
TEST(ReportCli, CsvResultsWithElementLoadsAtAChosenSize) {
  SKIP_WITHOUT_MATPLOTLIB();
  ScratchDirectory scratch;
  std::string text = read_file(std::string(RACEWAY_SOURCE_DIR) + "/examples/thesis_2dof.toml");
  const std::string anchor = "orientation = \"+z\"\n";
  ASSERT_NE(text.find(anchor), std::string::npos);
  text.insert(text.find(anchor) + anchor.size(), "record_elements = true\n");
  const std::string case_file = scratch.file("elements.toml");
  std::ofstream(case_file) << text;
  const std::string results = scratch.file("elements.csv");
  auto r = run_cli("run " + quoted(case_file) + " --duration '0.05 s' --csv --quiet -o " +
                   quoted(results));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string dir = scratch.file("report");
  r = run_cli("report " + quoted(results) + " -o " + quoted(dir) +
              " --size 800x500 --dpi 80 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_report(dir, kRunFigures, 800, 500);
  const auto data = nlohmann::json::parse(read_file(dir + "/report.json"));
  for (const auto& figure : data["figures"]) {
    if (figure["id"] != "bearing_loads") continue;
    EXPECT_EQ(figure["elements"]["bearing"], "front");
    EXPECT_EQ(figure["elements"]["loads"].size(), 8u);  // 8 balls
  }
}

TEST(ReportCli, RunWithReportOptionReportsInOneGo) {
  SKIP_WITHOUT_MATPLOTLIB();
  ScratchDirectory scratch;
  const std::string dir = scratch.file("report");
  const auto r = run_cli("run examples/thesis_2dof.toml --duration '0.1 s' --quiet --json -o " +
                         quoted(scratch.file("thesis.h5")) + " --report " + quoted(dir));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["report"]["figures"].get<std::vector<std::string>>(), kRunFigures);
  expect_report(dir, kRunFigures, 1000, 600);
}

// An earlier report is replaced whole; a directory with other files in it is refused.
TEST(ReportCli, ReplacesAnEarlierReportButNotOtherDirectories) {
  SKIP_WITHOUT_MATPLOTLIB();
  ScratchDirectory scratch;
  const std::string results = run_thesis(scratch);
  const std::string dir = scratch.file("report");
  ASSERT_EQ(run_cli("report " + quoted(results) + " -o " + quoted(dir)).exit_code, 0);
  std::ofstream(dir + "/stale.png") << "old";
  auto r = run_cli("report " + quoted(results) + " -o " + quoted(dir + "/"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/stale.png"));
  expect_report(dir, kRunFigures, 1000, 600);
  expect_no_leftovers(scratch.file(""));

  const std::string other = scratch.file("notes");
  fs::create_directories(other);
  std::ofstream(other + "/mine.txt") << "keep";
  r = run_cli("report " + quoted(results) + " -o " + quoted(other));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not a Raceway report"), std::string::npos) << r.err;
  EXPECT_EQ(read_file(other + "/mine.txt"), "keep");
}

// The axial curve of the ESA soft-preloaded pair: gapping of the second bearing and the snubber.
TEST(ReportCli, CurveCsvGivesTheLoadDeflectionFigure) {
  SKIP_WITHOUT_MATPLOTLIB();
  ScratchDirectory scratch;
  const std::string curve = scratch.file("curve.csv");
  auto r =
      run_cli("curve examples/static_esa_soft_preload_250.toml --from '-100 N' --to '100 N' -o " +
              quoted(curve));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string dir = scratch.file("curve_report");
  r = run_cli("report " + quoted(curve) + " -o " + quoted(dir) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_report(dir, {"load_deflection"}, 1000, 600);
  const auto data = nlohmann::json::parse(read_file(dir + "/report.json"));
  const auto& figure = data["figures"][0];
  EXPECT_EQ(figure["load"].size(), 201u);
  EXPECT_GE(figure["transitions"].size(), 1u);
  for (const auto& t : figure["transitions"]) {
    EXPECT_NE(read_file(dir + "/index.html").find(t["label"].get<std::string>()),
              std::string::npos);
  }
}

// The same figure from a CSV in `raceway curve -o` form written here, so the report side is
// tested on its own: a stiffening curve with two transition rows (no stiffness, a label; the
// label may hold commas).
TEST(ReportCli, CurveCsvInTheCurveFormat) {
  SKIP_WITHOUT_MATPLOTLIB();
  ScratchDirectory scratch;
  const std::string curve = scratch.file("curve.csv");
  {
    std::ofstream out(curve);
    out << "load [N],deflection [m],tangent_stiffness [N/m],transition\n";
    for (int i = 0; i <= 50; ++i) {
      const double load = -100.0 + 4.0 * i;
      const double deflection = 1e-6 * (load / 10.0 + 0.001 * load * std::abs(load) / 10.0);
      out << load << "," << deflection << "," << 1e7 / (1.0 + 0.002 * std::abs(load)) << ",\n";
      if (i == 30) out << "21.5,2.2e-06,,gapping (second)\n";
      if (i == 40) out << "60.5,6.4e-06,,snubber_contact, upper\n";
    }
  }
  const std::string dir = scratch.file("curve_report");
  const auto r = run_cli("report " + quoted(curve) + " -o " + quoted(dir));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_report(dir, {"load_deflection"}, 1000, 600);
  const auto data = nlohmann::json::parse(read_file(dir + "/report.json"));
  const auto& figure = data["figures"][0];
  EXPECT_EQ(data["kind"], "curve");
  EXPECT_EQ(figure["load"].size(), 51u);
  ASSERT_EQ(figure["transitions"].size(), 2u);
  EXPECT_EQ(figure["transitions"][0]["label"], "gapping (second)");
  EXPECT_EQ(figure["transitions"][1]["label"], "snubber_contact, upper");
  EXPECT_NEAR(figure["transitions"][1]["load"].get<double>(), 60.5, 1e-12);
}

TEST(ReportCli, MissingFileIsAnInputError) {
  ScratchDirectory scratch;
  const auto r = run_cli("report " + quoted(scratch.file("absent.h5")) + " -o " +
                         quoted(scratch.file("report")));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("absent.h5"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("no such file"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(scratch.file("report")));
}

TEST(ReportCli, NotAResultsFileIsAnInputError) {
  SKIP_WITHOUT_MATPLOTLIB();  // the interpreter is checked before the file is read
  ScratchDirectory scratch;
  const std::string path = scratch.file("notes.csv");
  std::ofstream(path) << "hello, world\n1,2\n";
  const auto r = run_cli("report " + quoted(path) + " -o " + quoted(scratch.file("report")));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("notes.csv"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(scratch.file("report")));
  expect_no_leftovers(scratch.file(""));
}

// Without an interpreter that imports matplotlib nothing is done, and the message names the
// Debian package; `run --report` stops before it simulates.
TEST(ReportCli, MissingInterpreterNamesThePackage) {
  ScratchDirectory scratch;
  const std::string results = scratch.file("thesis.h5");
  std::ofstream(results) << "placeholder";  // never read: the interpreter is checked first
  // run_cli starts the executable itself, so the variable is set in a command of our own.
  const auto with_env = [&](const std::string& args) {
    const std::string command = "cd " + quoted(RACEWAY_SOURCE_DIR) +
                                " && RACEWAY_PYTHON=/nonexistent " + quoted(RACEWAY_CLI_PATH) +
                                " " + args + " >/dev/null 2>" + quoted(scratch.file("err.txt"));
    CliResult result;
    const int status = std::system(command.c_str());
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.err = read_file(scratch.file("err.txt"));
    return result;
  };
  auto r = with_env("report " + quoted(results) + " -o " + quoted(scratch.file("report")));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("python3-matplotlib"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("/nonexistent"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(scratch.file("report")));

  r = with_env("run examples/thesis_2dof.toml --quiet -o " + quoted(scratch.file("run.h5")) +
               " --report " + quoted(scratch.file("report")));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("python3-matplotlib"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(scratch.file("run.h5")));
}

// An interpreter that imports matplotlib but whose plotting fails: exit 4 (a bug in the
// script), and neither the report directory nor its hidden build directory is left.
TEST(ReportCli, FailedPlotLeavesNoReport) {
  SKIP_WITHOUT_MATPLOTLIB();
  ScratchDirectory scratch;
  const std::string results = run_thesis(scratch);
  const std::string fake = scratch.file("fake_python");
  {
    std::ofstream out(fake);
    // Passes the `-c "import matplotlib…"` probe, fails on the script after drawing one file.
    out << "#!/bin/sh\n"
           "if [ \"$1\" = -c ]; then exec /usr/bin/python3 \"$@\"; fi\n"
           "while [ $# -gt 0 ]; do [ \"$1\" = --output ] && touch \"$2/time.png\"; shift; done\n"
           "echo 'Traceback: plotting exploded' >&2\nexit 1\n";
  }
  fs::permissions(fake, fs::perms::owner_all);
  const std::string command =
      "cd " + quoted(RACEWAY_SOURCE_DIR) + " && RACEWAY_PYTHON=" + quoted(fake) + " " +
      quoted(RACEWAY_CLI_PATH) + " report " + quoted(results) + " -o " +
      quoted(scratch.file("report")) + " >/dev/null 2>" + quoted(scratch.file("err.txt"));
  const int status = std::system(command.c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 4);
  EXPECT_NE(read_file(scratch.file("err.txt")).find("plotting exploded"), std::string::npos);
  EXPECT_FALSE(fs::exists(scratch.file("report")));
  expect_no_leftovers(scratch.file(""));
}

TEST(ReportCli, BadSizeIsAnInputError) {
  ScratchDirectory scratch;
  const auto r =
      run_cli("report examples/thesis_2dof.toml -o " + quoted(scratch.file("r")) + " --size 10x10");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--size"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace raceway::test
