#include "app/exit_status.hpp"

#include "app/commands.hpp"
#include "core/common/errors.hpp"
#include "core/common/stop_request.hpp"

namespace flapsim::app {

Failure failure_of(const std::exception_ptr& thrown) {
  try {
    std::rethrow_exception(thrown);
  } catch (const InputError& e) {
    return {kExitInputError, std::string("flapsim: error: ") + e.what()};
  } catch (const Unavailable& e) {
    return {kExitUnavailable, std::string("flapsim: unavailable: ") + e.what()};
  } catch (const Interrupted& e) {
    return {128 + e.signal(), std::string("flapsim: ") + e.what()};  // the shell's convention for a signal
  } catch (const NumericalError& e) {
    return {kExitNumericalError, std::string("flapsim: numerical error: ") + e.what()};
  } catch (const std::exception& e) {
    return {1, std::string("flapsim: error: ") + e.what()};
  }
}

}  // namespace flapsim::app
