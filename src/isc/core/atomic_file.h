#pragma once
// Output files appear whole or not at all: everything isc writes goes to a
// temporary file in the target's folder and is renamed into place once it is
// complete, so an interrupted or failed run leaves no half-written output.
//
// What is at the output path decides how it is written:
// - nothing, or a regular file: the temporary is renamed over it;
// - a symbolic link to a file (or to where a file may be made): the link
//   is followed, links to links too; the file it leads to is replaced (the
//   temporary sits beside that file) and the link stays as it was. A link
//   that leads nowhere (into a missing folder, or in a loop) is refused;
// - a character device or a FIFO (/dev/null, /dev/stdout, a named pipe):
//   nothing is renamed over it. The temporary is made in the system's
//   temporary folder ($TMPDIR, else /tmp) and its bytes are written through
//   to the device on commit; a write the device refuses (/dev/full: "No
//   space left on device", a FIFO whose reader left) is an IoError. Writing
//   to a FIFO waits for a reader, as a shell's redirection does;
// - a block device, a socket, a folder: refused (IoError) before anything is
//   written: no disk or other node is ever replaced or written.

#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace isc {

/// Throws IoError naming `path` if a file could not be written there: it is
/// a folder, a block device, a socket or a link that leads nowhere, or its
/// folder does not exist. Commands call it for every output before they
/// compute, so that a bad destination fails at once.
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
/// nothing there, failed or not, leaves no folders behind; an interrupt
/// (interrupt.h) removes them too when they are empty.
class OutputFolder {
 public:
  explicit OutputFolder(const std::string& dir);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

 private:
  std::vector<std::string> created_;  // deepest first
  std::vector<int> live_;             // their slots in the table an interrupt clears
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
  /// the target, so format sniffing by extension still works); the folder is
  /// the system's temporary folder when the target is a device or a FIFO.
  const std::string& temp_path() const { return temp_; }
  /// The path as the caller gave it: the name every message uses.
  const std::string& path() const { return path_; }
  /// Runs `write(temp_path())`; an error whose message names the temporary
  /// is rethrown, as the same type, naming path() instead (a writer that
  /// knows only the name it was given says "cannot create file" of it), and
  /// any other exception becomes IoError "<path>: cannot write file (...)".
  void fill(const std::function<void(const std::string& temp)>& write) const;
  /// Puts the temporary file in place (see the header's comment). Throws
  /// IoError naming path() if it is missing, the rename fails or the device
  /// refuses the bytes.
  void commit();

 private:
  friend void commit_together(const std::vector<AtomicFile*>& files);
  std::string path_;         // as given
  std::string destination_;  // the file renamed over (path_ with its links followed), or the device written to
  bool through_ = false;     // a character device or FIFO: written through, never renamed over
  std::string temp_;
  bool committed_ = false;
  int live_ = -1;  // the temporary's slot in the table an interrupt clears (interrupt.h)
};

/// Commits several files as one: all of them appear, or (a rename fails,
/// an interrupt arrives) none. Throws IoError naming the file whose rename
/// failed, after removing those already renamed. Devices and FIFOs are
/// written first (what reached a device cannot be taken back), and should
/// one refuse its bytes no file is renamed.
void commit_together(const std::vector<AtomicFile*>& files);

/// Lets `write` fill `file`'s temporary through a stream and checks it, as
/// write_atomically does, without committing: for outputs that must appear
/// together (commit_together). Throws IoError naming file.path().
void write_temporary(const AtomicFile& file, const std::function<void(std::ostream&)>& write, bool binary = false);

/// Opens a temporary file beside `path`, lets `write` fill the stream, checks
/// the stream, and renames it into place. Throws IoError naming `path` if the
/// file cannot be created or written; any exception from `write` is rethrown
/// after the temporary file is removed.
void write_atomically(const std::string& path, const std::function<void(std::ostream&)>& write, bool binary = false);

}  // namespace isc
