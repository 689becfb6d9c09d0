#pragma once
// Typed exceptions of the isc library. Every message is one line that names
// what was wrong and, where there is one, the file it came from. The command
// line front end prints `isc: <what()>` and exits with status 1.
//
// A message that points at a parameter names it as the library (and Python)
// does, underscored, in one of two forms: "(name)" alone, or "name=value"
// ("name='text'" for a word), e.g. "(max_input_vertices)",
// "by='matching'", "points=N". Front ends spell them their own way: the
// command line rewrites just these forms, for the parameters it knows, into
// its flags ("(--max-input-vertices)", "--by matching"; tools/flag_names.h).

#include <new>
#include <stdexcept>
#include <string>
#include <utility>

namespace isc {

/// Base of every error the library throws on purpose.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The caller passed something the function cannot work with (bad options,
/// a mesh that fails a precondition, a value out of range).
class InvalidInput : public Error {
 public:
  using Error::Error;
};

/// A file could not be opened, read, parsed or written.
class IoError : public Error {
 public:
  using Error::Error;
};

/// A numerical solver failed (no convergence, factorization failure, a
/// result that fails its own checks such as a NaN or a negative eigenvalue).
class SolverError : public Error {
 public:
  using Error::Error;
};

/// Throws an error of `e`'s kind (InvalidInput, SolverError, IoError, or
/// else Error) with the message `what`: an error reworded on its way up
/// keeps its kind.
[[noreturn]] inline void throw_same_kind(const Error& e, const std::string& what) {
  if (dynamic_cast<const InvalidInput*>(&e)) throw InvalidInput(what);
  if (dynamic_cast<const SolverError*>(&e)) throw SolverError(what);
  if (dynamic_cast<const IoError*>(&e)) throw IoError(what);
  throw Error(what);
}

/// Runs f() and returns what it returns; an Error whose message does not
/// already begin with "<path>:" is rethrown as the same type with
/// "<path>: " in front, so that every message names its file once. An
/// exhausted memory becomes Error "<path>: out of memory while <stage>"
/// (`stage` says what f() does to the file: "computing its spectrum"), any
/// other exception Error "<path>: internal error: <what>".
template <typename F>
decltype(auto) with_file(const std::string& path, const char* stage, F&& f) {
  const auto prefixed = [&](const std::exception& e) {
    const std::string what = e.what();
    return what.rfind(path + ":", 0) == 0 ? what : path + ": " + what;
  };
  try {
    return std::forward<F>(f)();
  } catch (const Error& e) {
    throw_same_kind(e, prefixed(e));
  } catch (const std::bad_alloc&) {
    // Named here, where the file is known: "isc: out of memory" alone does
    // not say which of a run's inputs was too large.
    throw Error(path + ": out of memory" + (stage ? std::string(" while ") + stage : std::string()));
  } catch (const std::exception& e) {
    // A library's own exception (OpenCV, CGAL, the standard library):
    // still a failure of this file, reported as such.
    throw Error(path + ": internal error: " + e.what());
  }
}

/// with_file without a stage: memory exhausted is "<path>: out of memory".
template <typename F>
decltype(auto) with_file(const std::string& path, F&& f) {
  return with_file(path, nullptr, std::forward<F>(f));
}

}  // namespace isc
