#pragma once
// The library's messages name a parameter as the library does ("(vertices)",
// "by='matching'", "points=N": isc/core/exceptions.h); the command line
// shows its own flags there instead, wherever it prints a message.

#include <string>

namespace isc::cli {

/// `message` with each parameter of the command line that the library names
/// in it spelt as its flag: "(name)" as "(--flag)", "name=value" and
/// "name='value'" as "--flag value", a name counting only after a space, a
/// '(' or at the start. Everything else is left as it is.
std::string with_flags(const std::string& message);

}  // namespace isc::cli
