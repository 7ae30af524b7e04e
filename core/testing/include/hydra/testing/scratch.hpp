#pragma once
// Scratch directories of a test process: <tmp>/<name>_<pid>, so that test
// processes running at once (ctest -j, two checkouts on one machine) never
// write into each other's files. Created on the first call for a name,
// removed when the process exits.
#include <filesystem>
#include <string>

namespace hydra::testing {

std::filesystem::path scratch_directory(const std::string& name);

}  // namespace hydra::testing
