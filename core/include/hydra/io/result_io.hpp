#pragma once
// Interfaces of the result plugins, one per role: a writer of one result
// format (config: outputs.formats) and a reader of one (`hydra compare`).
// A plugin's class derives from one of them and is registered with
// hydra::entry<T> (plugin/plugin.hpp), which takes its role from the class.

#include <filesystem>
#include <vector>

#include <boost/config.hpp>

#include "hydra/plugin/plugin.hpp"
#include "hydra/results.hpp"

namespace hydra {

class BOOST_SYMBOL_VISIBLE ResultWriter : public Plugin {
 public:
  using Spec = ResultWriterSpec;
  static constexpr PluginRole kRole = PluginRole::result_writer;
  ~ResultWriter() override;

  // Writes the run's results into `directory` (which exists).
  virtual void write(const RunResults& results, const std::filesystem::path& directory) const = 0;
};

class BOOST_SYMBOL_VISIBLE ResultReader : public Plugin {
 public:
  using Spec = ResultReaderSpec;
  static constexpr PluginRole kRole = PluginRole::result_reader;
  ~ResultReader() override;

  // Reads results back from `paths` (each a file or a stem naming every file
  // of the format that exists with it), merged into one RunResults; `params`
  // were filled from the spec's params. One object serves many calls.
  // Errors are hydra::InputError naming the file and line.
  virtual RunResults read(const std::vector<std::filesystem::path>& paths, const ParamSet& params) const = 0;
};

}  // namespace hydra
