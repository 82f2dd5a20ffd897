#pragma once
// The calibration journal: one line per finished DEM run, appended and flushed to disk as soon
// as the run ends, so a calibration killed at any point and started again with the same
// command repeats no finished run. A torn last line (kill -9 mid-write) is ignored.
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace rockdem::calibrate {

class Journal {
 public:
  /// Thread-safe. Opens (or creates) the journal at path and reads the runs already in it. An empty
  /// path gives an in-memory journal.
  explicit Journal(std::string path);

  /// The values recorded for key, if that run has finished before.
  std::optional<std::vector<double>> find(const std::string& key) const;

  /// Records a finished run durably (write, flush, fsync) before returning.
  void record(const std::string& key, const std::vector<double>& values);

  std::size_t size() const { return entries_.size(); }
  std::size_t reused() const { return reused_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::map<std::string, std::vector<double>> entries_;
  mutable std::size_t reused_ = 0;
  mutable std::mutex mutex_;  // probes on several packings run concurrently
};

}  // namespace rockdem::calibrate
