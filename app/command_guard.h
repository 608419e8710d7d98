#pragma once
// The last line of defence of a subcommand's callback: whatever its body throws becomes a message
// on stderr, prefixed with the command ("seatsim correlate: ..."), and an exit code. Nothing
// escapes to std::terminate. Used by the commands that read test files (criteria, correlate),
// whose tests compile the command files without app/guarded.cpp.
#include <iostream>
#include <new>
#include <stdexcept>
#include <string>

#include "app/command.h"
#include "sim/core/error.h"

namespace app {

// body() -> its exit code; sim::InputError and std::invalid_argument -> 2 with their message;
// std::bad_alloc -> 2 "out of memory"; any other exception -> 2 "error: ...".
template <class Body>
int run_command_guarded(const std::string& command, Body&& body) {
  try {
    return body();
  } catch (const sim::InputError& e) {
    std::cerr << command << ": " << e.what() << "\n";
  } catch (const std::invalid_argument& e) {
    std::cerr << command << ": " << e.what() << "\n";
  } catch (const std::bad_alloc&) {
    std::cerr << command << ": out of memory\n";
  } catch (const std::exception& e) {
    std::cerr << command << ": error: " << e.what() << "\n";
  } catch (...) {
    std::cerr << command << ": error: unknown exception\n";
  }
  return kExitBadInput;
}

}  // namespace app
