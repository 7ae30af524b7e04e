#pragma once
// Finished frequencies on disk while a run goes on, so that an interrupted or
// crashed run loses none of them and `hydra run CONFIG --resume` solves only
// the rest (docs/config.md, "Checkpoint and resume"):
//
//   OUTDIR/checkpoint/run.json               what the results depend on
//   OUTDIR/checkpoint/GREEN/omega_W.json     one finished frequency (W: omega
//                                            in rad/s, shortest exact form)
//
// Each file is written to a temporary name and renamed into place, so a file
// that exists is complete. Numbers are JSON numbers in their shortest form
// that reads back to the same double, so a resumed run's results, and the
// files written from them, are bit for bit those of an uninterrupted run.

#include <cstddef>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "hydra/results.hpp"
#include "run/prepare.hpp"

namespace hydra {

// Everything a run keeps of one solved frequency of one Green function.
struct FrequencyRecord {
  FrequencyResults frequency;
  std::vector<DriftResult> drift;
  RunMetadata::FrequencyTiming timing;
  std::optional<PanelPressures> pressures;  // when a writer needs panel fields
};

// The record as the JSON text of a checkpoint file, and back; InputError
// naming `source` if the text is not such a record.
std::string to_json(const FrequencyRecord& record);
FrequencyRecord frequency_record_from_json(const std::string& text, const std::string& source);

class Checkpoint {
 public:
  // Opens OUTDIR/checkpoint for a run whose results depend on `fingerprint`
  // (a JSON object: a key per input). Without `resume` an existing
  // checkpoint is an InputError (it would be lost: resume it or delete it);
  // with `resume` its fingerprint must equal this one key for key
  // (InputError naming the first key that differs) and its frequencies are
  // read. A checkpoint without finished frequencies is deleted either way;
  // a new one is written from the first save on.
  Checkpoint(const std::filesystem::path& output_directory, const std::string& fingerprint, bool resume);

  // The finished frequency of `green` at exactly `omega`, if any (with panel
  // pressures when `need_pressures`).
  const FrequencyRecord* find(const std::string& green, double omega, bool need_pressures) const;
  // The record of `green` at exactly `omega`, moved out of the checkpoint
  // (find no longer finds it); none if the checkpoint holds none.
  std::optional<FrequencyRecord> take(const std::string& green, double omega);
  std::size_t size() const { return records_.size(); }

  // Writes one finished frequency (safe to call from several threads).
  void save(const FrequencyRecord& record);

  // Deletes the checkpoint, once the outputs of a complete run are written.
  void remove();

  const std::filesystem::path& directory() const { return directory_; }

 private:
  std::filesystem::path directory_;
  std::string fingerprint_;
  std::map<std::pair<std::string, double>, FrequencyRecord> records_;  // read by `resume`
  std::mutex mutex_;
  bool started_ = false;  // run.json written (or read)
};

// Every input a frequency's results depend on, as a JSON object with a key
// per part (the key that differs is what a refused --resume names): the
// meshes and lids (a digest of every vertex), mass and external matrices,
// environment, headings, Green function and drift plugins with their versions
// and parameters, the linear solver, kochin_directions, HydRA's version. Left
// out: the frequencies (a resumed run may add some), the outputs (the writers
// run on all frequencies at the end) and the threads (the results do not
// depend on them, docs/performance.md).
std::string run_fingerprint(const PreparedRun& run);

// The checkpoint file name of a frequency: omega_W.json, W in the shortest
// decimal form that reads back to `omega` ("inf" for the infinite limit).
std::string checkpoint_file_name(double omega);

}  // namespace hydra
