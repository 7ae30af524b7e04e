#include "hydra/util/log.hpp"

#include <mutex>

#include <spdlog/spdlog.h>

namespace hydra::log {
namespace {

std::mutex& sink_mutex() {
  static std::mutex m;
  return m;
}

Sink& current_sink() {
  static Sink s;
  return s;
}

void emit(Level level, const std::string& message) {
  std::lock_guard<std::mutex> lock(sink_mutex());
  if (current_sink()) return current_sink()(level, message);
  if (level == Level::warning)
    spdlog::warn("{}", message);
  else
    spdlog::info("{}", message);
}

}  // namespace

void info(const std::string& message) { emit(Level::info, message); }
void warning(const std::string& message) { emit(Level::warning, message); }

Sink set_sink(Sink sink) {
  std::lock_guard<std::mutex> lock(sink_mutex());
  Sink previous = std::move(current_sink());
  current_sink() = std::move(sink);
  return previous;
}

}  // namespace hydra::log
