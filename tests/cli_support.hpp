#pragma once
// Running the hydra executable as a user does, for the CLI and validation
// tests: exit code and everything it printed.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

// (Global namespace: test files call these unqualified.)
struct Result {
  int exit_code;
  std::string output;  // stdout and stderr together
};

inline std::string quote(const std::string& s) { return "'" + s + "'"; }

// Runs `ENV hydra ARGS` in `cwd` (ENV: "OMP_NUM_THREADS=1 ..." or empty).
inline Result run_hydra(const std::string& args,
                        const std::filesystem::path& cwd = std::filesystem::temp_directory_path(),
                        const std::string& env = "") {
  const std::string command =
      "cd " + quote(cwd.string()) + " && " + env + " " + quote(HYDRA_EXE) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return {-1, "popen failed"};
  std::string output;
  std::array<char, 4096> buffer;
  while (fgets(buffer.data(), buffer.size(), pipe)) output += buffer.data();
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

inline void expect_contains(const Result& r, const std::string& fragment) {
  EXPECT_NE(r.output.find(fragment), std::string::npos) << "'" << fragment << "' not in:\n" << r.output;
}
