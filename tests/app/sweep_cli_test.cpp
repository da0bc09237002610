// `raceway sweep`: a sweep killed midway (SIGKILL, in a child process) leaves a readable
// snapshot; rerunning the same command resumes from the journal, runs no case twice and gives
// the uninterrupted result bit for bit. Bad sweep files exit with 2 naming the file and key.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <thread>

#include "app/cli_runner.hpp"
#include "raceway/sweep/case_runner.hpp"
#include "raceway/sweep/dataset_file.hpp"
#include "support/png_header.hpp"
#include "support/same_bits.hpp"
#include "support/scratch_directory.hpp"
#include "support/shell_command.hpp"
#include "support/test_paths.hpp"

namespace raceway::test {
namespace {

// 40 short thesis cases (0.05 s simulated each, a speed axis).
std::string write_sweep(const ScratchDirectory& dir) {
  const std::string path = dir.file("speed_sweep.toml");
  std::ofstream(path) << "[sweep]\nbase = \"" << RACEWAY_SOURCE_DIR
                      << R"(/examples/thesis_2dof.toml"
[[sweep.axis]]
key = "simulation.duration"
values = ["0.05 s"]
[[sweep.axis]]
key = "body[0].speed.speed"
linspace = ["1000 rpm", "8000 rpm", 40]
[[sweep.output]]
type = "peak_to_peak"
signal = "shaft.x"
skip = "0.02 s"
[[sweep.output]]
type = "amplitude"
signal = "shaft.x"
frequency = "bpf"
bearing = "front"
)";
  return path;
}

// Journal lines (after the header) that are complete; the case indices they hold.
std::vector<std::size_t> journaled_cases(const std::string& journal) {
  std::ifstream in(journal, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  std::vector<std::size_t> cases;
  std::size_t at = s.find('\n');
  while (at != std::string::npos) {
    const std::size_t end = s.find('\n', at + 1);
    if (end == std::string::npos) break;
    cases.push_back(sweep::decode(s.substr(at + 1, end - at - 1)).index);
    at = end;
  }
  return cases;
}

// Run `raceway sweep` in a child, SIGKILL it once a few cases are journaled, check the
// snapshot, rerun to completion and compare with an uninterrupted run bit for bit.
void expect_kill_and_resume_bit_identical(const ScratchDirectory& dir,
                                          const std::string& sweep_file, std::size_t cases,
                                          std::size_t outputs) {
  const std::string out = dir.file("killed.h5");
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    execl(RACEWAY_CLI_PATH, "raceway", "sweep", sweep_file.c_str(), "-o", out.c_str(), "--jobs",
          "1", static_cast<char*>(nullptr));
    _exit(127);
  }
  // Kill it once a few cases are journaled (each case takes milliseconds or more).
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  std::size_t seen = 0;
  while (std::chrono::steady_clock::now() < deadline) {
    seen = journaled_cases(out + ".journal").size();
    if (seen >= 4) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep finished before it could be killed";
  ASSERT_GE(seen, 4u);

  // The snapshot under the final name opens and says it is partial.
  const auto snapshot = sweep::read_dataset(out);
  EXPECT_EQ(snapshot.numeric_attributes.at("complete"), 0.0);
  EXPECT_EQ(snapshot.status.size(), cases);
  const std::vector<std::size_t> journaled = journaled_cases(out + ".journal");
  const std::set<std::size_t> unique(journaled.begin(), journaled.end());
  EXPECT_EQ(unique.size(), journaled.size());

  // The same command again: resumes.
  const auto rerun = run_cli("sweep '" + sweep_file + "' -o '" + out + "' --jobs 2 --quiet --json");
  ASSERT_EQ(rerun.exit_code, 0) << rerun.err;
  const auto j = nlohmann::json::parse(rerun.out);
  EXPECT_EQ(j.at("cases_resumed").get<std::size_t>(), journaled.size());
  EXPECT_EQ(j.at("cases_run").get<std::size_t>(), cases - journaled.size()) << "no case twice";
  EXPECT_EQ(j.at("cases_done").get<std::size_t>(), cases);
  EXPECT_FALSE(std::filesystem::exists(out + ".journal"));

  const std::string straight = dir.file("straight.h5");
  const auto once = run_cli("sweep '" + sweep_file + "' -o '" + straight + "' --jobs 1 --quiet");
  ASSERT_EQ(once.exit_code, 0) << once.err;
  const auto a = sweep::read_dataset(out);
  const auto b = sweep::read_dataset(straight);
  EXPECT_EQ(a.numeric_attributes.at("complete"), 1.0);
  ASSERT_EQ(a.outputs.size(), outputs);
  for (const auto& [name, values] : b.outputs) {
    EXPECT_TRUE(same_bits(values, a.outputs.at(name))) << name;
    for (double v : values) EXPECT_TRUE(std::isfinite(v)) << name;
  }
  EXPECT_EQ(a.status, std::vector<int>(cases, 1));
}

TEST(CliSweep, KilledSweepLeavesAReadableFileAndResumesToTheSameResult) {
  ScratchDirectory dir;
  expect_kill_and_resume_bit_identical(dir, write_sweep(dir), 40, 2);
}

// The same over a case whose state has connector-owned blocks (a Maxwell arm's stroke): the
// resumed dataset equals the uninterrupted one bit for bit.
TEST(CliSweep, SweepOverAMaxwellMountResumesBitIdentical) {
  ScratchDirectory dir;
  const std::string path = dir.file("mount_sweep.toml");
  std::ofstream(path) << "[sweep]\nbase = \"" << RACEWAY_SOURCE_DIR
                      << R"(/examples/viscoelastic_mount.toml"
[[sweep.axis]]
key = "simulation.duration"
values = ["0.5 s"]
[[sweep.axis]]
key = "connector[mount_arm].damping"
logspace = ["40 N*s/m", "4000 N*s/m", 40]
[[sweep.output]]
type = "rms"
signal = "instrument.acceleration.z"
skip = "0.1 s"
[[sweep.output]]
type = "peak_to_peak"
signal = "mount_arm.stroke.z"
skip = "0.1 s"
)";
  expect_kill_and_resume_bit_identical(dir, path, 40, 2);
}

TEST(CliSweep, BadSweepFileExitsWithTwoNamingFileAndKey) {
  ScratchDirectory dir;
  const std::string path = dir.file("bad.toml");
  std::ofstream(path) << "[sweep]\nbase = \"" << RACEWAY_SOURCE_DIR
                      << "/examples/thesis_2dof.toml\"\n[[sweep.axis]]\nkey = "
                         "\"body[0].speed.speed\"\nvalues = [\"1000 rpm\"]\n[[sweep.output]]\n"
                         "type = \"rms\"\nsignal = \"shaft.q\"\n";
  const auto r = run_cli("sweep '" + path + "' -o '" + dir.file("bad.h5") + "'");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("bad.toml:8"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("sweep.output[0].signal"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("bad.h5.journal"))) << "no work before the check";
  const auto missing = run_cli("sweep no_such_sweep.toml -o '" + dir.file("x.h5") + "'");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("no_such_sweep.toml"), std::string::npos) << missing.err;
  const auto help = run_cli("sweep --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--jobs"), std::string::npos);
  EXPECT_NE(help.out.find("--restart"), std::string::npos);
}

// `raceway report` on a sweep dataset plots every output against the swept speed (issue 7:
// "plot each with raceway report"), PNG at the requested size, SVG and index.html.
TEST(CliSweep, ReportPlotsOutputsAgainstTheSweptParameter) {
  if (run_shell("/usr/bin/python3 -c 'import matplotlib, h5py' 2>/dev/null").exit_code != 0) {
    GTEST_SKIP() << "/usr/bin/python3 cannot import matplotlib and h5py "
                    "(Debian python3-matplotlib, python3-h5py)";
  }
  ScratchDirectory dir;
  const std::string sweep = write_sweep(dir), out = dir.file("speed.h5");
  auto r = run_cli("sweep '" + sweep + "' -o '" + out + "' --jobs 2 --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The file says what it holds and how to load it (the manifest).
  const auto dataset = sweep::read_dataset(out);
  const std::string& manifest = dataset.text_attributes.at("manifest");
  for (const auto& [name, values] : dataset.outputs) {
    EXPECT_NE(manifest.find("/outputs/" + name), std::string::npos) << name << "\n" << manifest;
  }
  EXPECT_NE(manifest.find("h5py"), std::string::npos);
  EXPECT_NE(manifest.find("h5read("), std::string::npos);
  const std::string plots = dir.file("plots");
  r = run_cli("report '" + out + "' -o '" + plots + "' --size 640x400 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  ASSERT_EQ(json["figures"].size(), 2u) << r.out;  // two outputs × one numeric axis
  const std::string index = read_text_file(plots + "/index.html");
  for (const auto& figure : json["figures"]) {
    const std::string id = figure.get<std::string>();
    const PngInfo png = read_png_header(plots + "/" + id + ".png");
    EXPECT_TRUE(png.valid) << id;
    EXPECT_EQ(png.width, 640u) << id;
    EXPECT_EQ(png.height, 400u) << id;
    EXPECT_TRUE(std::filesystem::is_regular_file(plots + "/" + id + ".svg")) << id;
    EXPECT_NE(index.find(id + ".png"), std::string::npos) << id;
  }
}

}  // namespace
}  // namespace raceway::test
