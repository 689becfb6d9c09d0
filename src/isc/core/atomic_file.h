#pragma once
// Output files appear whole or not at all: everything isc writes goes to a
// temporary file in the target's folder and is renamed into place once it is
// complete, so an interrupted or failed run leaves no half-written output.

#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace isc {

/// Throws IoError naming `path` if a file could not be written there: it is
/// a folder, or its folder does not exist. Commands call it for every output
/// before they compute, so that a bad destination fails at once.
void check_output_path(const std::string& path);

/// Throws IoError naming `dir` if it could not be made by make_output_folder:
/// it, or the nearest of its parents that exists, is a file. Creates nothing
/// (a run that fails later leaves no empty folder).
void check_output_folder(const std::string& dir);

/// Creates the folder `dir` (and its parents) if missing; throws IoError
/// naming it if it cannot be made or a file is in the way.
void make_output_folder(const std::string& dir);

/// A folder made for one run's outputs: the constructor creates `dir` and
/// its missing parents (make_output_folder); the destructor removes those it
/// created that are empty by then, deepest first, so that a run that wrote
/// nothing there, failed or not, leaves no folders behind.
class OutputFolder {
 public:
  explicit OutputFolder(const std::string& dir);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

 private:
  std::vector<std::string> created_;  // deepest first
};

/// A temporary file beside `path` that becomes `path` on commit().
/// Destroying it uncommitted removes the temporary file. Use it with writers
/// that need a file name (cv::imwrite, cv::FileStorage).
class AtomicFile {
 public:
  /// Throws what check_output_path throws, before anything is written.
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// Where to write: "<folder>/.<name>.tmp-<pid>-<n><ext>" (same extension as
  /// the target, so format sniffing by extension still works).
  const std::string& temp_path() const { return temp_; }
  const std::string& path() const { return path_; }
  /// Renames the temporary file to path(). Throws IoError if it is missing or
  /// the rename fails.
  void commit();

 private:
  friend void commit_together(const std::vector<AtomicFile*>& files);
  std::string path_;
  std::string temp_;
  bool committed_ = false;
  int live_ = -1;  // the temporary's slot in the table an interrupt clears (interrupt.h)
};

/// Commits several files as one: all of them appear, or (a rename fails,
/// an interrupt arrives) none. Throws IoError naming the file whose rename
/// failed, after removing those already renamed.
void commit_together(const std::vector<AtomicFile*>& files);

/// Lets `write` fill `file`'s temporary through a stream and checks it, as
/// write_atomically does, without committing: for outputs that must appear
/// together (commit_together). Throws IoError naming file.path().
void write_temporary(const AtomicFile& file, const std::function<void(std::ostream&)>& write, bool binary = false);

/// Lets `write` fill `file`'s temporary through a writer that takes a file
/// name (write_png, write_mesh, cv::FileStorage), without committing. Such a
/// writer's errors name the path it was given, which the user never named:
/// an Error (of any of the kinds in exceptions.h) whose message holds the
/// temporary's name is rethrown as the same kind with file.path() in its
/// place ("out/a.png: cannot write file (No space left on device)").
void write_temporary_file(const AtomicFile& file, const std::function<void(const std::string& temp_path)>& write);

/// Opens a temporary file beside `path`, lets `write` fill the stream, checks
/// the stream, and renames it into place. Throws IoError naming `path` if the
/// file cannot be created or written; any exception from `write` is rethrown
/// after the temporary file is removed.
void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& write, bool binary = false);

}  // namespace isc
