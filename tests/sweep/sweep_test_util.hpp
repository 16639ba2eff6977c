#pragma once
// Helpers of the sweep tests: scratch folders, sweep files over the tiny test scene (data/tiny_bed.toml,
// under a second per case), the sievelab executable as a child process, and reading results.csv.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "sweep_test_paths.hpp"

namespace sievelab::sweep::test {

namespace fs = std::filesystem;

inline std::string tiny_scene() { return std::string(SIEVELAB_SWEEP_TEST_DATA) + "/tiny_bed.toml"; }

inline std::string scratch_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("sievelab-sweep-test-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

inline void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline nlohmann::json read_json(const std::string& path) { return nlohmann::json::parse(read_text(path)); }

// "[sweep]" with the tiny scene as base, then `body`.
inline std::string sweep_text(const std::string& body, const std::string& name = "test") {
  return "[sweep]\nname = \"" + name + "\"\nbase = \"" + tiny_scene() + "\"\n\n" + body;
}

// The message of what `f` throws, or a marker when it throws nothing.
template <class F>
std::string error_message_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

// Starts `sievelab <args>` with its output in `log`; returns its pid.
inline pid_t start_sievelab(const std::vector<std::string>& args, const std::string& log,
                            const std::vector<std::string>& prefix = {}) {
  std::vector<std::string> argv = prefix;
  argv.push_back(SIEVELAB_EXE);
  argv.insert(argv.end(), args.begin(), args.end());
  const pid_t pid = fork();
  if (pid == 0) {
    FILE* f = std::freopen(log.c_str(), "w", stdout);
    if (!f) _exit(126);
    dup2(1, 2);
    std::vector<char*> p;
    for (std::string& a : argv) p.push_back(a.data());
    p.push_back(nullptr);
    execvp(p[0], p.data());
    _exit(127);
  }
  return pid;
}

// Its exit code (128 + signal when a signal ended it).
inline int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

inline int run_sievelab(const std::vector<std::string>& args, const std::string& log,
                        const std::vector<std::string>& prefix = {}) {
  return wait_exit(start_sievelab(args, log, prefix));
}

// Case folders holding a summary.json.
inline int done_cases(const std::string& sweep_dir) {
  int n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(sweep_dir + "/cases", ec))
    n += fs::exists(e.path() / "summary.json") ? 1 : 0;
  return n;
}

inline bool wait_for(const std::function<bool()>& cond, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < end) {
    if (cond()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return cond();
}

// results.csv as rows of column -> text (RFC 4180 quoting).
struct Csv {
  std::vector<std::string> header;
  std::vector<std::map<std::string, std::string>> rows;
};

inline Csv read_csv(const std::string& path) {
  const std::string text = read_text(path);
  std::vector<std::vector<std::string>> records(1, std::vector<std::string>(1));
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') records.back().back() += '"', ++i;
      else if (c == '"') quoted = false;
      else records.back().back() += c;
    } else if (c == '"') quoted = true;
    else if (c == ',') records.back().emplace_back();
    else if (c == '\n') records.emplace_back(1);
    else records.back().back() += c;
  }
  if (records.back().size() == 1 && records.back()[0].empty()) records.pop_back();
  Csv csv;
  if (records.empty()) return csv;
  csv.header = records[0];
  for (std::size_t r = 1; r < records.size(); ++r) {
    std::map<std::string, std::string> row;
    for (std::size_t c = 0; c < csv.header.size() && c < records[r].size(); ++c) row[csv.header[c]] = records[r][c];
    csv.rows.push_back(std::move(row));
  }
  return csv;
}

}  // namespace sievelab::sweep::test
