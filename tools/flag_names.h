#pragma once
// The library's messages name a parameter as the library does ("(vertices)",
// "by='matching'", "points=N": isc/core/exceptions.h); the command line
// shows its own flags there instead, wherever it prints a message.

#include <string>

namespace CLI {
class App;
}

namespace isc::cli {

/// Takes the flags' spelling from the subcommand that runs: a parameter it
/// declares is named as it declares it ("(-n, --vertices)" for simplify's
/// "-n,--vertices"). Set once, before the command runs; null: none.
void name_flags_as(const CLI::App* command);

/// `message` with each parameter of the command line that the library names
/// in it (any parameter of the tables, isc/core/parameter.h, by its name or
/// alias) spelt as its flag: "(name)" as "(--flag)" (every name of it the
/// running command declares, name_flags_as), "name=value" and "name='value'"
/// as "--flag value", a name counting only after a space, a '(' or at the
/// start. Everything else is left as it is.
std::string with_flags(const std::string& message);

}  // namespace isc::cli
