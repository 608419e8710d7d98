#include <iostream>
#include <new>

#include "app/command.h"
#include "sim/core/atomic_file.h"
#include "sim/core/error.h"

namespace app {

int guarded(const std::function<int()>& body) {
  // Whatever ends a command early, no temporary file stays behind.
  try {
    return body();
  } catch (const sim::InputError& e) {
    sim::remove_temporaries();
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const sim::DivergenceError& e) {
    sim::remove_temporaries();
    std::cerr << "seatsim: " << e.what() << "\n";
    return kExitDiverged;
  } catch (const std::bad_alloc&) {
    sim::remove_temporaries();
    std::cerr << "seatsim: error: out of memory: the input asks for more than this machine has "
                 "(a count or a size in it is too large)\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    sim::remove_temporaries();
    std::cerr << "seatsim: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (...) {
    sim::remove_temporaries();
    std::cerr << "seatsim: error: an unidentified failure (please report it with the input that caused it)\n";
    return kExitBadInput;
  }
}

}  // namespace app
