// Output files written whole or not at all, and checked writes of standard output (docs/cli.md,
// "Outputs").
#pragma once

#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace hvg::cli {

/// The output files of one command. Each is written to a temporary file beside it (stage) and
/// renamed over its name by commit() once the command has written them all: a run that fails
/// midway leaves no output file (its temporaries are removed) and an existing one unchanged.
class OutputFiles {
 public:
  OutputFiles() = default;
  /// Removes the temporaries that were not committed.
  ~OutputFiles();
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;

  /// The file to write target's content to: a new empty temporary in target's folder (target
  /// itself when it is a device or a pipe, such as /dev/stdout, which is written directly).
  /// Throws hvg::Error naming target when it cannot be created (a missing folder, no permission).
  std::string stage(const std::string& target);
  /// stage(target), opened for writing. Throws hvg::Error naming target if it cannot be opened.
  std::ofstream open(const std::string& target);
  /// Renames every staged file onto its target, in the order staged, with the permissions a new
  /// file gets (0666 less the umask). Throws hvg::Error naming the first target that fails.
  void commit();

 private:
  std::vector<std::pair<std::string, std::string>> staged_;  // (temporary, target)
};

/// Closes out; throws hvg::Error naming target if a write, the flush or the close failed.
void closeWritten(std::ofstream& out, const std::string& target);

/// Flushes standard output; throws hvg::Error with the reason if any write to it failed.
void checkStandardOutput();

}  // namespace hvg::cli
