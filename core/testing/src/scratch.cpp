#include "hydra/testing/scratch.hpp"

#include <unistd.h>

#include <mutex>
#include <system_error>
#include <vector>

namespace hydra::testing {

std::filesystem::path scratch_directory(const std::string& name) {
  struct Created {
    std::mutex mutex;
    std::vector<std::filesystem::path> dirs;
    ~Created() {
      std::error_code ignored;
      for (const auto& d : dirs) std::filesystem::remove_all(d, ignored);
    }
  };
  static Created created;
  const auto dir = std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  std::lock_guard lock(created.mutex);
  if (std::filesystem::create_directories(dir)) created.dirs.push_back(dir);
  return dir;
}

}  // namespace hydra::testing
