// The bad-input corpus (tests/cli/bad_inputs/corpus.json): every case is a
// small change to a valid model, scenario, plan, pipeline, fit, design or
// reactor log (a CSV, changed by "replace"), or a bad option,
// run through the built program. Each must end with exit code 2, a message
// "yieldtrack: error: <field> = <value>: <rule>" naming the field and the
// value, no file written, within 5 s and below 500 MB of resident memory.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <thread>

namespace bad_input_corpus_test {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// `word` occurs in `text` with no letter, digit or '_' on either side.
bool contains_word(const std::string& text, const std::string& word) {
  auto inner = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
    const std::size_t end = at + word.size();
    if ((at == 0 || !inner(text[at - 1])) && (end == text.size() || !inner(text[end]))) return true;
  }
  return false;
}

const fs::path kSource = YIELDTRACK_SOURCE_DIR;

Json read_json(const fs::path& file) {
  std::ifstream in(file);
  return Json::parse(in);
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The valid inputs every case starts from, all in one folder.
std::map<std::string, Json> base_files() {
  Json scenario = read_json(kSource / "examples/paper/transition.json");
  Json plan = read_json(kSource / "examples/planner/startup_min_time.json");
  plan["model"] = "model.json";
  Json pipeline = read_json(kSource / "examples/pipeline/paper_startup.json");
  pipeline["plan"] = "plan.json";
  Json fit = read_json(kSource / "examples/fit/fit.json");
  fit["model"] = "fit_model.json";
  Json design = read_json(kSource / "examples/fit/design.json");
  design["model"] = "fit_model.json";
  return {{"model.json", read_json(kSource / "examples/paper/model.json")},
          {"scenario.json", scenario},
          {"plan.json", plan},
          {"pipeline.json", pipeline},
          {"fit_model.json", read_json(kSource / "examples/fit/model.json")},
          {"fit.json", fit},
          {"design.json", design}};
}

// The text files beside them (a reactor log), changed by "replace" only.
std::map<std::string, std::string> base_texts() {
  return {{"run1.csv", read_text(kSource / "examples/fit/run1.csv")}};
}

std::set<fs::path> regular_files(const fs::path& dir) {
  std::set<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    if (entry.is_regular_file()) files.insert(fs::relative(entry.path(), dir));
  return files;
}

// The case's version of its file: the JSON changes, then the text changes.
std::string case_text(const Json& c, const std::map<std::string, Json>& base) {
  if (c.contains("text")) return c["text"].get<std::string>();
  const std::string file = c.value("file", "");
  const auto texts = base_texts();
  if (const auto text = texts.find(c.value("from", file)); text != texts.end()) {
    std::string changed = text->second;
    const std::string from = c["replace"][0], to = c["replace"][1];
    const auto at = changed.find(from);
    EXPECT_NE(at, std::string::npos) << from << " not in " << text->first;
    if (at != std::string::npos) changed.replace(at, from.size(), to);
    return changed;
  }
  Json doc = base.at(c.value("from", file));
  const Json set = c.value("set", Json::object()), remove = c.value("remove", Json::array());
  for (const auto& [pointer, value] : set.items()) {
    const Json::json_pointer p(pointer);
    if (value.is_null()) {
      doc[p.parent_pointer()].erase(p.back());
    } else {
      doc[p] = value;
    }
  }
  for (const auto& pointer : remove) {
    const Json::json_pointer p(pointer.get<std::string>());
    doc[p.parent_pointer()].erase(p.back());
  }
  std::string text = doc.dump();
  if (c.contains("replace")) {
    const std::string from = c["replace"][0], to = c["replace"][1];
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from << " not in " << text;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  return text;
}

struct Outcome {
  int exit_code = -1;
  bool timed_out = false;
  double seconds = 0;
  long max_rss_kb = 0;
  std::string stderr_text;
};

// Runs `yieldtrack ARGS` in `dir` (stdout and stderr to files), killing it after 5 s.
Outcome run_in(const fs::path& dir, const std::string& args) {
  const fs::path err = dir.parent_path() / (dir.filename().string() + ".stderr");
  const std::string command = "cd '" + dir.string() + "' && exec " + YIELDTRACK_CLI + " " + args +
                              " > /dev/null 2> '" + err.string() + "'";
  Outcome out;
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  rusage usage{};
  while (true) {
    const pid_t done = ::wait4(pid, &status, WNOHANG, &usage);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (done == pid) break;
    if (out.seconds > 5.0) {
      out.timed_out = true;
      ::kill(pid, SIGKILL);
      ::wait4(pid, &status, 0, &usage);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  out.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  out.max_rss_kb = usage.ru_maxrss;
  out.stderr_text = read_text(err);
  return out;
}

std::vector<Json> corpus() {
  const Json all = read_json(kSource / "tests/cli/bad_inputs/corpus.json");
  return all.at("cases").get<std::vector<Json>>();
}

class BadInput : public ::testing::TestWithParam<Json> {};

TEST_P(BadInput, ExitsTwoNamingFieldAndValueWritingNothing) {
  const Json& c = GetParam();
  const fs::path dir = fs::temp_directory_path() /
                       ("yieldtrack_bad_" + std::to_string(::getpid())) /
                       c["name"].get<std::string>();
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto base = base_files();
  for (const auto& [name, json] : base) std::ofstream(dir / name) << json.dump(1);
  for (const auto& [name, text] : base_texts()) std::ofstream(dir / name) << text;
  if (c.contains("file")) {
    const fs::path file = dir / c["file"].get<std::string>();
    fs::create_directories(file.parent_path());
    std::ofstream(file) << case_text(c, base);
  }
  const std::set<fs::path> before = regular_files(dir);

  const Outcome out = run_in(dir, c["args"].get<std::string>());

  EXPECT_FALSE(out.timed_out) << "still running after 5 s";
  EXPECT_EQ(out.exit_code, 2) << out.stderr_text;
  EXPECT_LT(out.max_rss_kb, 500 * 1024) << "resident memory " << out.max_rss_kb << " kB";
  EXPECT_EQ(regular_files(dir), before) << "a file was written";
  EXPECT_NE(out.stderr_text.find(c["field"].get<std::string>()), std::string::npos)
      << "the message does not name the field " << c["field"] << ":\n"
      << out.stderr_text;
  if (c.contains("value")) {
    EXPECT_NE(out.stderr_text.find(c["value"].get<std::string>()), std::string::npos)
        << "the message does not name the value " << c["value"] << ":\n"
        << out.stderr_text;
  }
  EXPECT_EQ(out.stderr_text.find("internal error"), std::string::npos) << out.stderr_text;
  EXPECT_FALSE(contains_word(out.stderr_text, "nan")) << out.stderr_text;
  fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInput, ::testing::ValuesIn(corpus()),
                         [](const ::testing::TestParamInfo<Json>& info) {
                           return info.param["name"].get<std::string>();
                         });

TEST(BadInputCorpus, CoversEveryCommandWithAtLeastSixtyCases) {
  const auto cases = corpus();
  EXPECT_GE(cases.size(), 60u);
  for (const char* command : {"analyze-model", "verify-tracking", "certify", "tune",
                              "plan-reference", "pipeline", "fit", "design-experiment"}) {
    int n = 0;
    for (const Json& c : cases) n += c["args"].get<std::string>().rfind(command, 0) == 0;
    EXPECT_GE(n, 5) << command;
  }
}

}  // namespace bad_input_corpus_test
