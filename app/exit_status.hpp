// What a command's exception means to the shell: the exit status (app/commands.hpp) and the one line
// main() says for it. main() reports every command's exception with it; a sweep under MPI tells every rank
// the status of rank 0's (app/sweep_ranks.cpp).
#pragma once

#include <exception>
#include <string>

namespace flapsim::app {

struct Failure {
  int status = 1;
  std::string line;  // "flapsim: error: <what>", "flapsim: numerical error: <what>", ...
};

// The failure of a thrown exception (non-null): InputError 2, NumericalError 3, Unavailable 4, Interrupted
// 128 + its signal, any other exception 1.
Failure failure_of(const std::exception_ptr& thrown);

}  // namespace flapsim::app
