#pragma once
// Messages from core and plugins to the user, through the one logger the
// executable configures (-v, -q). Plugins call these instead of a logging
// library of their own, so their messages obey the same verbosity and format.

#include <functional>
#include <string>

namespace hydra::log {

enum class Level { info, warning };

void info(const std::string& message);
void warning(const std::string& message);

// Replaces where messages go (nullptr: back to the logger); tests use it to
// see what a component reports. Returns the previous sink.
using Sink = std::function<void(Level, const std::string&)>;
Sink set_sink(Sink sink);

}  // namespace hydra::log
